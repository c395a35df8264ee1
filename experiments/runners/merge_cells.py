#!/usr/bin/env python3
"""Joins the cells' parts (RESULTS_DIR/parts/, written by the commands of cells.txt) into
the canonical results, in the order of RESULTS_DIR/cells.csv (`make merge`):
  shoot.csv, drop.csv         every cell's per-frame rows (ccd-bench --out), header once
  models.csv                  every cell's row of build time and memory (ccd-bench --models_out)
  shoot-benchmark.json, drop-benchmark.json   Google Benchmark's output: the first line's
                              context, every line's benchmarks (a line of methods timed
                              together writes one file for them)
The order depends only on the plan, never on which cell finished first, so a serial and a
parallel run merge into files that differ only in timing columns. Names every missing part
with the command that writes it. Standard library only.

Usage: merge_cells.py RESULTS_DIR
"""
import csv
import json
import os
import sys


def read_text(path):
    with open(path) as f:
        return f.read()


def join_csv(parts):
    """The parts' text with one header: each part's first line must be the same."""
    header, body = None, []
    for path in parts:
        lines = read_text(path).splitlines(keepends=True)
        if header is None:
            header = lines[0]
        elif lines[0] != header:
            sys.exit(f"merge_cells: {path}: columns differ from {parts[0]}")
        body += lines[1:]
    return header + "".join(body)


def join_benchmarks(parts):
    """The benchmarks of every file, each file once (the cells of one line share it)."""
    merged = None
    for path in dict.fromkeys(parts):
        data = json.loads(read_text(path))
        if merged is None:
            merged = data
        else:
            merged["benchmarks"] += data["benchmarks"]
    return json.dumps(merged, indent=2) + "\n"


def write_whole(path, text):
    with open(path + ".partial", "w") as f:
        f.write(text)
    os.replace(path + ".partial", path)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    results = sys.argv[1]
    manifest = os.path.join(results, "cells.csv")
    if not os.path.exists(manifest):
        sys.exit(f"merge_cells: {manifest}: missing (make cells writes it)")
    with open(manifest, newline="") as f:
        cells = list(csv.DictReader(f))
    with open(os.path.join(results, "cells.txt")) as f:
        commands = f.read().splitlines()
    missing = [(c, commands[int(c["line"]) - 1]) for c in cells
               if not all(os.path.exists(c[k]) for k in ("rows", "models", "benchmark"))]
    if missing:
        for c, line in missing:
            print(f"merge_cells: {c['scenario']}/{c['frame_set']}/{c['model']}/{c['method']}: no parts; "
                  f"its command: {line}", file=sys.stderr)
        sys.exit(f"merge_cells: {len(missing)} of {len(cells)} cells have not run")
    for scenario in dict.fromkeys(c["scenario"] for c in cells):
        mine = [c for c in cells if c["scenario"] == scenario]
        write_whole(os.path.join(results, scenario + ".csv"), join_csv([c["rows"] for c in mine]))
        write_whole(os.path.join(results, scenario + "-benchmark.json"), join_benchmarks([c["benchmark"] for c in mine]))
    write_whole(os.path.join(results, "models.csv"), join_csv([c["models"] for c in cells]))
    print(f"merge_cells: {len(cells)} cells into {results}/: "
          + ", ".join(s + ".csv" for s in dict.fromkeys(c["scenario"] for c in cells)) + ", models.csv",
          file=sys.stderr)


if __name__ == "__main__":
    main()

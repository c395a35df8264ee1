#!/usr/bin/env python3
"""Checks a results folder written by `make reproduce` (or `make reproduce QUICK=1`):
the CSVs' schema, one (scenario, frame set, model, method) cell of rows each (frames, or a
'not applicable' row with its reason) with its row in models.csv, every method of the rows
in methods.csv, verdicts from the known set, and RSS-CA correct on every frame. Lists every
answer of any method that is not correct. Standard library only.

Usage: check_results.py RESULTS_DIR [--frames N]   (shoot.csv, and drop.csv when present)
Exit status: 0 all checks hold, 1 a check failed, 2 a file is missing or malformed.
"""
import argparse
import collections
import csv
import os
import sys

SHOOT_COLUMNS = ["scenario", "frame_set", "model", "method", "frame", "collide", "toc", "tri_moving", "tri_fixed", "distance",
                 "iterations", "iterations_sphere", "iterations_upper", "iterations_exact", "bv_tests", "tri_tests",
                 "time_us", "time_us_min", "repeats", "status", "verdict", "toc_error", "reference_distance",
                 "t_thr", "t_touch", "note"]
MODEL_COLUMNS = ["scenario", "frame_set", "model", "method", "triangles", "status", "build_ms", "memory_bytes", "bytes_per_triangle", "note"]
METHOD_COLUMNS = ["method", "label", "summary"]
VERDICTS = {"correct", "missed", "false_contact", "early", "late", "gave_up", "not_applicable", "error"}


def read_csv(path, columns):
    if not os.path.exists(path):
        sys.exit(f"check_results: {path}: missing")
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        if reader.fieldnames != columns:
            sys.exit(f"check_results: {path}: columns {reader.fieldnames}, expected {columns}")
        return list(reader)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("results_dir")
    ap.add_argument("--frames", type=int, help="frames expected per cell")
    args = ap.parse_args()
    failures = []
    for name in ["machine.json"]:
        if not os.path.exists(os.path.join(args.results_dir, name)):
            failures.append(f"{name} missing")

    rows = read_csv(os.path.join(args.results_dir, "shoot.csv"), SHOOT_COLUMNS)
    drop_path = os.path.join(args.results_dir, "drop.csv")
    if os.path.exists(drop_path):
        rows += read_csv(drop_path, SHOOT_COLUMNS)
    models = read_csv(os.path.join(args.results_dir, "models.csv"), MODEL_COLUMNS)
    methods = {m["method"] for m in read_csv(os.path.join(args.results_dir, "methods.csv"), METHOD_COLUMNS)}
    cells = collections.defaultdict(list)
    for r in rows:
        cells[(r["scenario"], r["frame_set"], r["model"], r["method"])].append(r)
        if r["verdict"] not in VERDICTS:
            failures.append(f"{r['model']} {r['method']} frame {r['frame']}: unknown verdict {r['verdict']!r}")
    model_cells = [(m["scenario"], m["frame_set"], m["model"], m["method"]) for m in models]
    if sorted(model_cells) != sorted(cells):
        failures.append("models.csv and shoot.csv, drop.csv name different (scenario, frame_set, model, method) cells")
    unknown = {method for *_, method in cells} - methods
    if unknown:
        failures.append(f"methods not in methods.csv: {', '.join(sorted(unknown))}")

    for (scenario, frame_set, model, method), cell in sorted(cells.items()):
        model = f"{scenario}/{frame_set}/{model}"
        if len(cell) == 1 and cell[0]["frame"] == "-1":
            if not cell[0]["note"]:
                failures.append(f"{model} {method}: {cell[0]['status']} without a reason")
            print(f"{model:32} {method:13} {cell[0]['status']}: {cell[0]['note']}")
            continue
        frames = [int(r["frame"]) for r in cell]
        if frames != list(range(len(frames))) or (args.frames and len(frames) != args.frames):
            failures.append(f"{model} {method}: frames {frames[:3]}... not 0..{(args.frames or len(frames)) - 1}")
        wrong = [r for r in cell if r["verdict"] != "correct"]
        counts = collections.Counter(r["verdict"] for r in wrong)
        print(f"{model:32} {method:13} {len(cell)} frames, not correct: "
              + (", ".join(f"{v} {n}" for v, n in sorted(counts.items())) or "none"))
        for r in wrong:
            print(f"    frame {r['frame']}: {r['verdict']} (toc {r['toc']}, t_thr {r['t_thr']}, "
                  f"t_touch {r['t_touch']}, reference distance {r['reference_distance']})")
        if method == "rssca" and wrong:
            failures.append(f"{model} rssca: {len(wrong)} answers not correct")
        for r in cell:
            if r["collide"] not in ("0", "1") or float(r["time_us"]) < 0 or int(r["repeats"]) < 1:
                failures.append(f"{model} {method} frame {r['frame']}: malformed row")
                break
    for m in models:
        if m["status"] == "ok" and not (float(m["memory_bytes"]) > 0 and float(m["build_ms"]) >= 0):
            failures.append(f"models.csv {m['model']} {m['method']}: no memory or build time")

    for f in failures:
        print("FAILED:", f)
    print(f"check_results: {len(cells)} cells, {len(failures)} failed checks")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Checks that two results folders of the same cells hold the same answers: every column of
shoot.csv, drop.csv and models.csv except the timing ones (TIMING) equal, row by row, in
the same order. `make test` runs it on the quick set run serially and through GNU parallel.
Standard library only.

Usage: check_same_answers.py DIR_A DIR_B
Exit status: 0 the same, 1 a difference (each one listed, up to 20 a file), 2 a file missing.
"""
import csv
import os
import sys

FILES = ["shoot.csv", "drop.csv", "models.csv"]
# Measured times and how many times a frame ran (Google Benchmark's iterations follow the time).
TIMING = {"time_us", "time_us_min", "repeats", "build_ms"}
SHOWN = 20


def read(path):
    if not os.path.exists(path):
        sys.exit(f"check_same_answers: {path}: missing")
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        return reader.fieldnames, list(reader)


def differences(name, a_dir, b_dir):
    a_columns, a_rows = read(os.path.join(a_dir, name))
    b_columns, b_rows = read(os.path.join(b_dir, name))
    if a_columns != b_columns:
        return [f"{name}: columns differ: {a_columns} / {b_columns}"]
    if len(a_rows) != len(b_rows):
        return [f"{name}: {len(a_rows)} rows / {len(b_rows)} rows"]
    compared = [c for c in a_columns if c not in TIMING]
    found = []
    for k, (a, b) in enumerate(zip(a_rows, b_rows)):
        for c in compared:
            if a[c] != b[c]:
                cell = "/".join(a[key] for key in ("scenario", "frame_set", "model", "method") if key in a)
                found.append(f"{name} row {k + 1} ({cell}, frame {a.get('frame', '-')}): {c} {a[c]!r} / {b[c]!r}")
    return found


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    a_dir, b_dir = sys.argv[1:]
    failed = 0
    for name in FILES:
        found = differences(name, a_dir, b_dir)
        failed += len(found)
        for line in found[:SHOWN]:
            print("DIFFERS:", line)
        if len(found) > SHOWN:
            print(f"DIFFERS: {name}: {len(found) - SHOWN} more")
    print(f"check_same_answers: {a_dir} and {b_dir}: "
          + (f"{failed} differences in non-timing columns" if failed else "every non-timing column equal"))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

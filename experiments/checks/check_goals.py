#!/usr/bin/env python3
"""The targets of the RSS-CA issue (issue 9) against what a run measured, per cell
(scenario, frame set, model, method). The one definition of them: `make goals` runs it on a
merged results folder, `ccd-bench --goals` on the rows of its own run.

    check_goals.py RESULTS_DIR                  reads shoot.csv, drop.csv (when there), models.csv;
                                                writes RESULTS_DIR/goals.md and prints it
    check_goals.py --rows A.csv [B.csv ...] --models M.csv [N.csv ...]    prints the table only

Targets (TARGETS below): for the improved method `rssca-toc`, every answer correct; average
at most 0.5 x the FAST-like's on every model it applies to (closed models; same scenario and
frame set), at most 0.2 x fcl-oriented's on every model; worst frame at most 10 x its own
median in every shoot cell, and in the drop at most 10 x the median of the steps that end in
contact; at most 100 bytes a triangle; on shoot-1, torus knot average at most 0.4 ms and golf
ball 0.2 ms (on shoot-1's distribution: also on shoot-2 and on its other seeds, `shoot-1-seedN`,
which `make seed-check` draws). For `rssca`: every answer correct, at most 120 bytes a triangle. A target whose
methods did not run (or do not apply) is listed as skipped. The spike target also names the
worst frame and, when the rows count them, its evaluations against the median's (work, not
time). Exit status 0 (a missed target is a result, not an error); 2 when a file is missing or
malformed. Standard library only.
"""
import argparse
import csv
import os
import statistics
import sys

IMPROVED, THESIS = "rssca-toc", "rssca"
ROW_KEYS = ["scenario", "frame_set", "model", "method", "frame", "collide", "time_us", "verdict"]
MODEL_KEYS = ["scenario", "frame_set", "model", "method", "status", "bytes_per_triangle"]


def read(path, keys):
    if not os.path.exists(path):
        sys.exit(f"check_goals: {path}: missing")
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        missing = [k for k in keys if k not in (reader.fieldnames or [])]
        if missing:
            sys.exit(f"check_goals: {path}: no column {', '.join(missing)}")
        return list(reader)


class Cell:
    """One (scenario, frame set, model, method) cell's per-frame times and verdicts."""

    def __init__(self, rows):
        self.rows = [r for r in rows if r["frame"] != "-1"]  # a status row: the method did not run
        self.times_ms = [float(r["time_us"]) / 1000 for r in self.rows]
        # Volume and triangle tests a frame, when the rows have them: they do not move with the
        # machine's speed, so they tell a slow frame's work from a slow moment of the machine.
        counted = self.rows and all(r.get("bv_tests") and r.get("tri_tests") for r in self.rows)
        self.evaluations = [int(r["bv_tests"]) + int(r["tri_tests"]) for r in self.rows] if counted else None

    def ran(self):
        return bool(self.rows)

    def average(self):
        return statistics.fmean(self.times_ms)

    def worst_frame(self):
        """Index of the slowest frame in `rows`."""
        return max(range(len(self.rows)), key=lambda k: self.times_ms[k])

    def worst(self):
        return self.times_ms[self.worst_frame()]

    def not_correct(self):
        return sum(r["verdict"] != "correct" for r in self.rows)

    def contact_frames(self):
        """Indices in `rows` of the frames that end in contact."""
        return [k for k, r in enumerate(self.rows) if r["collide"] == "1"]

    def contact_median(self):
        contact = [self.times_ms[k] for k in self.contact_frames()]
        return statistics.median(contact) if contact else None


def correct(method):
    def check(key, cells, memory):
        c = cells.get(key + (method,))
        if c is None or not c.ran():
            return None
        return f"{c.not_correct()} of {len(c.rows)} not correct", "0", c.not_correct() == 0
    return check


def bytes_per_triangle(method, limit):
    def check(key, cells, memory):
        b = memory.get(key + (method,))
        if b is None:
            return None
        return f"{b:.1f} B/tri", f"<= {limit}", b <= limit
    return check


def ratio_to(other, limit):
    def check(key, cells, memory):
        mine, theirs = cells.get(key + (IMPROVED,)), cells.get(key + (other,))
        if mine is None or theirs is None or not mine.ran() or not theirs.ran():
            return None
        r = mine.average() / theirs.average()
        return (f"{mine.average():.4g} / {theirs.average():.4g} ms = {r:.3g}", f"<= {limit} x {other}",
                r <= limit)
    return check


# The no-spike target: a cell's worst frame at most this many times its median.
SPIKE_FACTOR = 10


def no_spikes(key, cells, memory):
    c = cells.get(key + (IMPROVED,))
    if c is None or not c.ran():
        return None
    if key[0] == "drop":
        median, of, of_work = c.contact_median(), "median of contact steps", "the contact steps' median"
        among = c.contact_frames()
    else:
        median, of, of_work = statistics.median(c.times_ms), "median", "the median's"
        among = range(len(c.rows))
    if not median:
        return None
    worst = c.worst_frame()
    work = ""
    if c.evaluations is not None:
        usual = statistics.median(c.evaluations[k] for k in among)
        work = (f" (frame {c.rows[worst]['frame']}: {c.evaluations[worst]:,} evaluations, "
                f"{c.evaluations[worst] / max(usual, 1):.1f} x {of_work})")
    return (f"worst {c.worst():.3f} ms{work}, {of} {median:.3f} ms", f"worst <= {SPIKE_FACTOR} x {of}",
            c.worst() <= SPIKE_FACTOR * median)


# Public sets drawn from another public set's distribution with a seed of their own
# (../shared/bench/scenario.md: shoot-2 is shoot-1's, another seed).
SAME_DISTRIBUTION = {"shoot-2": "shoot-1"}


def of_distribution(frame_set, public_set):
    """Whether `frame_set` is `public_set`, a public set of its distribution, or one of them drawn
    again with another seed (seed_frames.py)."""
    base = frame_set.split("-seed")[0]
    return SAME_DISTRIBUTION.get(base, base) == public_set


def average_at_most(frame_set, model, limit_ms):
    def check(key, cells, memory):
        if key[0] != "shoot" or not of_distribution(key[1], frame_set) or key[2] != model:
            return None
        c = cells.get(key + (IMPROVED,))
        if c is None or not c.ran():
            return None
        return f"{c.average():.3f} ms", f"<= {limit_ms} ms", c.average() <= limit_ms
    return check


# (method the target is about, what it says, the check of one (scenario, frame set, model)).
TARGETS = [
    (IMPROVED, "every answer correct", correct(IMPROVED)),
    (IMPROVED, "average <= 0.5 x fast (closed models)", ratio_to("fast", 0.5)),
    (IMPROVED, "average <= 0.2 x fcl-oriented", ratio_to("fcl-oriented", 0.2)),
    (IMPROVED, "no spikes", no_spikes),
    (IMPROVED, "<= 100 bytes a triangle", bytes_per_triangle(IMPROVED, 100)),
    (IMPROVED, "torus knot shoot-1 average", average_at_most("shoot-1", "torusknot.obj", 0.4)),
    (IMPROVED, "golf ball shoot-1 average", average_at_most("shoot-1", "golf.obj", 0.2)),
    (THESIS, "every answer correct", correct(THESIS)),
    (THESIS, "<= 120 bytes a triangle", bytes_per_triangle(THESIS, 120)),
]


def goals_table(rows, models):
    grouped = {}
    for r in rows:
        grouped.setdefault((r["scenario"], r["frame_set"], r["model"], r["method"]), []).append(r)
    cells = {k: Cell(v) for k, v in grouped.items()}
    memory = {(m["scenario"], m["frame_set"], m["model"], m["method"]): float(m["bytes_per_triangle"])
              for m in models if m["status"] == "ok" and m["bytes_per_triangle"]}
    places = sorted({k[:3] for k in cells}, key=lambda k: (k[0] != "shoot", k[1], k[2]))
    ran = {k[3] for k, c in cells.items() if c.ran()}
    lines = ["| method | target | scenario | frame set | model | measured | goal | result |",
             "|---|---|---|---|---|---|---|---|"]
    counts = {"met": 0, "MISSED": 0}
    for method, target, check in TARGETS:
        if method not in ran:
            continue
        for place in places:
            outcome = check(place, cells, memory)
            if outcome is None:
                continue
            measured, goal, met = outcome
            result = "met" if met else "MISSED"
            counts[result] += 1
            lines.append(f"| {method} | {target} | {' | '.join(place)} | {measured} | {goal} | {result} |")
    skipped = sorted({m for m, _, _ in TARGETS} - ran)
    summary = f"{counts['met']} met, {counts['MISSED']} missed"
    if skipped:
        summary += f"; not run, so their targets are skipped: {', '.join(skipped)}"
    return "\n".join(["# Targets of the RSS-CA issue against this run", "", summary, ""] + lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("results_dir", nargs="?")
    ap.add_argument("--rows", nargs="+", help="per-frame CSVs (shoot.csv's columns) instead of a results folder")
    ap.add_argument("--models", nargs="+", help="models.csv files (their columns) with --rows")
    args = ap.parse_args()
    if bool(args.results_dir) == bool(args.rows) or bool(args.rows) != bool(args.models):
        ap.error("give RESULTS_DIR, or --rows and --models")
    if args.results_dir:
        row_files = [os.path.join(args.results_dir, n) for n in ("shoot.csv", "drop.csv")]
        row_files = row_files[:1] + [p for p in row_files[1:] if os.path.exists(p)]
        model_files = [os.path.join(args.results_dir, "models.csv")]
    else:
        row_files, model_files = args.rows, args.models
    rows = [r for path in row_files for r in read(path, ROW_KEYS)]
    text = goals_table(rows, [m for path in model_files for m in read(path, MODEL_KEYS)])
    if args.results_dir:
        out = os.path.join(args.results_dir, "goals.md")
        with open(out + ".partial", "w") as f:
            f.write(text)
        os.replace(out + ".partial", out)
    print(text, end="")


if __name__ == "__main__":
    main()

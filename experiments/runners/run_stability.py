#!/usr/bin/python3
"""Runs every method on every stability case and classes each outcome (README.md, "Stability").

    run_stability.py --cases DIR --out stability.csv [--build-dir build] [--methods a,b]
                     [--timeout 60] [--check] [--quiet]

DIR is what `ccd-stability-gen --out DIR --reference` wrote (cases.csv and the files it
names). Each (case, method) runs `ccd-query` in a child process with a time limit, so a
crash or a hang costs one cell, not the suite. Verdicts:
  correct          contact reported at a time whose distance is at most the threshold and
                   before the models touch, or no contact where none exists
  correct_refusal  bad input refused (exit 2) with a message naming the offending file
  missed           no contact reported where the known answer has one
  false_contact    contact reported where the distance never reaches the threshold
  early            contact reported at a time whose distance is above the threshold (the
                   row's own distance, or the independent one: the closed form where the
                   case has one, else the reference oracle's; or a time before the known t_thr)
  late             contact reported at or after the known t_touch (after 0 when touching at t = 0)
  gave_up          the method stopped (status iteration_limit)
  refused          a valid case refused (exit 2 or 3), with the method's reason
  unclear_refusal  bad input refused without naming the offending file
  accepted_bad_input  bad input answered as if valid
  crashed          killed by a signal, another exit status, or no row written
  timed_out        the time limit passed
  no_known_answer  the case's answer needs --reference and cases.csv has none
Writes `case,method,verdict,detail,time_us` to --out, whole or not at all. With --check the
exit status is 1 when any verdict is neither correct nor correct_refusal.
Standard library only.
"""
import argparse
import csv
import io
import math
import os
import signal
import subprocess
import sys
import tempfile
import time

from registry import registry_methods

PASSING = ("correct", "correct_refusal")
# Distances are compared with the threshold up to this relative rounding slack.
DISTANCE_SLACK = 1e-6
# A reported time this much before the known t_thr is early (rounding of the closed form
# and the reference's 1e-9 resolution stay below it).
TIME_SLACK = 1e-8


def read_cases(folder):
    with open(os.path.join(folder, "cases.csv"), newline="") as f:
        return list(csv.DictReader(f))


def message_of(stderr):
    """The tool's own message: its first line (the usage text that may follow is not it)."""
    lines = [line.strip() for line in stderr.splitlines() if line.strip()]
    return lines[0] if lines else ""


def independent_distance(gen, folder, case, t):
    """The closed-form distance at t (nan when none) and the reference oracle's."""
    out = subprocess.run([gen, "--distance", case, "--dir", folder, "--times", repr(t)],
                         capture_output=True, text=True, timeout=120)
    if out.returncode != 0:
        return math.nan, math.nan
    row = next(csv.DictReader(io.StringIO(out.stdout)))
    return float(row["analytic"]), float(row["reference"])


def classify_row(case, row, gen, folder):
    """Verdict and detail of one ccd-query row against the case's known answer."""
    if row["status"] != "ok":
        return "gave_up", "status " + row["status"]
    expected = case["expected"]
    if expected not in ("contact", "none"):
        return "no_known_answer", "cases.csv has no answer (run the generator with --reference)"
    threshold = float(case["threshold"])
    collide = row["collide"] == "1"
    toc, distance = float(row["toc"]), float(row["distance"])
    if not collide:
        return ("missed", "no contact; known t_thr " + case["t_thr"]) if expected == "contact" else ("correct", "no contact")
    found = "toc %.17g, distance %.6g" % (toc, distance)
    if expected == "none":
        return "false_contact", found + "; the distance never reaches the threshold (minimum " + \
            (case["min_distance"] or "?") + ")"
    t_thr, t_touch = float(case["t_thr"]), float(case["t_touch"])
    if t_touch >= 0.0 and (toc >= t_touch if t_touch > 0.0 else toc > 0.0):
        return "late", found + "; known t_touch %.17g" % t_touch
    limit = threshold * (1.0 + DISTANCE_SLACK)
    analytic, reference = independent_distance(gen, folder, case["case"], toc)
    independent, source = (analytic, "closed form") if not math.isnan(analytic) else (reference, "reference")
    if not distance <= limit:
        return "early", found + "; the row's own distance is above the threshold %g" % threshold
    if not independent <= limit:
        return "early", found + "; %s distance there %.6g above the threshold %g" % (source, independent, threshold)
    if toc < t_thr - TIME_SLACK:
        return "early", found + "; before the known t_thr %.17g" % t_thr
    return "correct", found + "; %s distance %.6g; t_thr %.17g, error %.3g" % (source, independent, t_thr, toc - t_thr)


def run_one(case, method, args, folder, scratch):
    out_csv = os.path.join(scratch, "%s--%s.csv" % (case["case"], method))
    cmd = [args.query, "--method", method,
           "--moving", os.path.join(folder, case["moving"]), "--fixed", os.path.join(folder, case["fixed"]),
           "--frames", os.path.join(folder, case["frames"]), "--csv", out_csv,
           "--no-normalize", "--threshold", case["threshold"], "--quiet"]
    bad = case["expected"] == "refusal"
    try:
        done = subprocess.run(cmd, capture_output=True, text=True, timeout=args.timeout)
    except subprocess.TimeoutExpired:
        return "timed_out", "no answer within %g s" % args.timeout, ""
    rc, message = done.returncode, message_of(done.stderr)
    if rc < 0:
        try:
            name = signal.Signals(-rc).name
        except ValueError:
            name = "signal %d" % -rc
        return "crashed", ("killed by %s %s" % (name, message)).strip(), ""
    if rc in (2, 3):
        if not message:
            return ("unclear_refusal" if bad else "refused"), "exit %d without a message" % rc, ""
        if bad:
            offender = case["offender"]
            if rc == 2 and offender in message:
                return "correct_refusal", message, ""
            return "unclear_refusal", "exit %d, message does not name %s: %s" % (rc, offender, message), ""
        return "refused", "exit %d: %s" % (rc, message), ""
    if rc != 0:
        return "crashed", ("exit status %d %s" % (rc, message)).strip(), ""
    try:
        with open(out_csv, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError:
        rows = []
    if not rows:
        return ("accepted_bad_input" if bad else "crashed"), "exit 0 without a CSV row", ""
    row = rows[0]
    if bad:
        return "accepted_bad_input", "answered collide=%s toc=%s" % (row["collide"], row["toc"]), row["time_us"]
    verdict, detail = classify_row(case, row, args.gen, folder)
    return verdict, detail, row["time_us"]


def write_whole(path, text):
    partial = path + ".partial"
    with open(partial, "w", newline="") as f:
        f.write(text)
    os.replace(partial, path)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--cases", required=True, help="folder written by ccd-stability-gen")
    parser.add_argument("--out", required=True, help="the stability CSV")
    parser.add_argument("--build-dir", default="build", help="where bin/ccd-query and bin/ccd-stability-gen are")
    parser.add_argument("--methods", default="", help="comma-separated (default: every method of the registry)")
    parser.add_argument("--timeout", type=float, default=60.0, help="seconds a (case, method) may take")
    parser.add_argument("--check", action="store_true", help="exit 1 unless every verdict passes")
    parser.add_argument("--quiet", action="store_true")
    args = parser.parse_args()
    args.query = os.path.join(args.build_dir, "bin", "ccd-query")
    args.gen = os.path.join(args.build_dir, "bin", "ccd-stability-gen")
    for tool in (args.query, args.gen):
        if not os.access(tool, os.X_OK):
            sys.exit("run_stability.py: %s is missing (build it first)" % tool)

    cases = read_cases(args.cases)
    methods = [m for m in args.methods.split(",") if m] or registry_methods(os.path.join(args.build_dir, "bin"))
    results = []
    start = time.time()
    with tempfile.TemporaryDirectory(prefix="ccd-stability-") as scratch:
        for case in cases:
            for method in methods:
                verdict, detail, time_us = run_one(case, method, args, args.cases, scratch)
                results.append((case["case"], method, verdict, detail, time_us))
                if not args.quiet:
                    print("%-26s %-13s %-16s %s" % (case["case"], method, verdict, detail), file=sys.stderr)

    text = io.StringIO()
    w = csv.writer(text, lineterminator="\n")
    w.writerow(["case", "method", "verdict", "detail", "time_us"])
    w.writerows(results)
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    write_whole(args.out, text.getvalue())

    failing = [r for r in results if r[2] not in PASSING]
    if not args.quiet:
        print("run_stability.py: %d cases x %d methods in %.0f s, %d not passing; wrote %s"
              % (len(cases), len(methods), time.time() - start, len(failing), args.out), file=sys.stderr)
    if args.check and failing:
        for r in failing:
            print("FAIL %s %s: %s (%s)" % (r[0], r[1], r[2], r[3]), file=sys.stderr)
        sys.exit(1)


if __name__ == "__main__":
    main()

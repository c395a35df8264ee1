#!/usr/bin/env python3
"""The no-spike target over many seeds, quickly (`make seed-sweep`): each public shoot set drawn
again with every seed of a range (seed_frames.py: the options its file records), on every model,
for one method. A spike is a frame far costlier than its cell's median, and a seed the suite was
not developed on is where one shows; `make seed-check` runs every method and target on one seed
in about 45 minutes, this one method on thirty seeds in about 6.

Two passes:
1. ccd-query over every cell, ranked by the worst frame's evaluations (bv_tests + tri_tests)
   over the median frame's: a count, the same on every machine and every run, which the
   time ratio follows to within about a sixth (a frame of many pairs taken again costs more
   an evaluation; ccd/MEASUREMENTS.md, "Grazing passes and unseen seeds"), so a wider
   `--bench` casts a wider net;
2. ccd-bench --goals on the `--bench` cells of the largest ratios, against references it
   computes: the targets as `make reproduce` measures them (every answer correct, the spike
   target in wall-clock time, memory).

    seed_sweep.py --build-dir build --models-dir ../shared/models --frames-dir ../shared/bench/frames
                  --gen-frames ../shared/bench/gen_frames.py --sets "shoot-1 shoot-3 shoot-4"
                  --seeds 200-229 --models car.stl,golf.obj --method rssca-toc --bench 10
                  --out-dir build/seed-sweep

writes OUT/frames/SET-seedN.json, OUT/query/SET-seedN/MODEL.csv (ccd-query's rows),
OUT/screen.csv (a row a cell, the largest ratio first), OUT/bench/ (ccd-bench's rows and
output), OUT/reference/ (or --reference-dir), OUT/summary.md and OUT/machine.json
(machine_info.py: the command, commit and machine). Pass 1 checks no answer unless `--check`
is given: then it runs each cell with ccd-bench (one untimed pass, `--min_time` of a
millisecond) against references computed into the reference folder (about 5 to 12 s a cell of
200 frames on this machine, most of the time), and the screen and the summary count every
answer that is not correct, on every cell; pass 2 checks those of the cells it times either
way. Exit status 0, a target missed or a wrong answer included (it is a result: summary.md); 2
on bad arguments or when a tool fails. Standard library only.
"""
import argparse
import concurrent.futures
import csv
import os
import shlex
import statistics
import subprocess
import sys
import time

from seed_frames import draw_set, seed_set_name

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "checks"))
from check_goals import SPIKE_FACTOR  # noqa: E402

SCREEN_COLUMNS = ("frame_set", "seed", "model", "method", "status", "frames", "median_evaluations",
                  "worst_evaluations", "worst_frame", "evaluation_ratio", "median_us", "worst_us", "not_correct",
                  "note")
# ccd-query's exit status when the method does not apply to the model (a reported refusal).
NOT_APPLICABLE = 3
# ccd-bench's --min_time under --check: each frame run once, the answers are what is wanted.
CHECK_MIN_TIME = 0.001


def fail(message):
    print(f"seed_sweep: {message}", file=sys.stderr)
    sys.exit(2)


def parse_seeds(spec):
    """Seeds from "200-229", "7,11,13" or both ("1-3,9"), in the order given, each once."""
    seeds = []
    for part in spec.split(","):
        part = part.strip()
        try:
            if "-" in part:
                first, last = (int(x) for x in part.split("-", 1))
                if last < first:
                    raise ValueError
                seeds.extend(range(first, last + 1))
            else:
                seeds.append(int(part))
        except ValueError:
            fail(f"--seeds: {part!r} is neither a seed nor a range FIRST-LAST")
    return list(dict.fromkeys(seeds))


def cell_summary(rows):
    """The screen's columns of one cell from ccd-query's rows: the frame with the most
    evaluations against the median frame's, and that frame's time beside the median time (one
    run of each query: indicative only; pass 2 times the cells that matter)."""
    evaluations = [int(r["bv_tests"]) + int(r["tri_tests"]) for r in rows]
    times = [float(r["time_us"]) for r in rows]
    worst = max(range(len(rows)), key=lambda k: evaluations[k])
    median = statistics.median(evaluations)
    return {"frames": len(rows), "median_evaluations": median, "worst_evaluations": evaluations[worst],
            "worst_frame": rows[worst]["frame"], "evaluation_ratio": round(evaluations[worst] / max(median, 1), 3),
            "median_us": round(statistics.median(times), 1), "worst_us": round(times[worst], 1)}


def goal_rows(bench_output, method):
    """The targets' rows of ccd-bench --goals' table for `method`: (target, measured, goal, result)."""
    rows = []
    for line in bench_output.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if line.startswith("|") and len(cells) == 8 and cells[0] == method:
            rows.append((cells[1], cells[5], cells[6], cells[7]))
    return rows


def run(command):
    done = subprocess.run(command, capture_output=True, text=True)
    return done.returncode, done.stdout, done.stderr.strip()


def draw_frames(args, seeds, frames_dir):
    """Every set drawn with every seed: [(set name, seed, path)]."""
    os.makedirs(frames_dir, exist_ok=True)
    return [(frame_set, seed, draw_set(args.python, args.gen_frames, args.frames_dir, frame_set, seed, frames_dir)[0])
            for frame_set in args.sets.split() for seed in seeds]


def bench_command(args, frames, model, *options):
    """ccd-bench on one cell of the sweep's method, against the sweep's references."""
    return [os.path.join(args.build_dir, "bin", "ccd-bench"), f"--frames={frames}", f"--models_dir={args.models_dir}",
            f"--models={model}", f"--methods={args.method}", f"--reference_dir={args.reference_dir}", *options]


def query_cell(args, frame_set, seed, frames, model, out_csv):
    """Pass 1 on one cell: its screen row (ccd-query's rows; ccd-bench's, with verdicts, under
    --check)."""
    row = {"frame_set": seed_set_name(frame_set, seed), "seed": seed, "model": model, "method": args.method,
           "status": "ok", "note": ""}
    if args.check:
        command = bench_command(args, frames, model, f"--min_time={CHECK_MIN_TIME}", f"--out={out_csv}")
    else:
        command = [os.path.join(args.build_dir, "bin", "ccd-query"), "--method", args.method, "--moving",
                   os.path.join(args.models_dir, model), "--frames", frames, "--csv", out_csv, "--quiet"]
    code, _, err = run(command)
    if code == NOT_APPLICABLE and not args.check:
        row.update(status="not applicable", note=err.splitlines()[-1] if err else "")
        return row
    if code != 0:
        fail(f"{os.path.basename(command[0])} failed on {model}, {frames}: {err}")
    with open(out_csv, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        fail(f"{frames}: no frames")
    if rows[0].get("status") == "not_applicable":  # ccd-bench's one row of a refusal
        row.update(status="not applicable", note=rows[0]["note"])
        return row
    row.update(cell_summary(rows))
    if args.check:
        wrong = [r for r in rows if r["verdict"] != "correct"]
        row["not_correct"] = len(wrong)
        row["note"] = " ".join(f"frame {r['frame']}: {r['verdict']}" for r in wrong)
    return row


def elapsed(start):
    s = int(time.time() - start)
    return f"{s // 60}m{s % 60:02d}s"


def screen(args, drawn, models, out_dir, start):
    cells = [(fs, seed, path, model) for fs, seed, path in drawn for model in models]
    rows = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = []
        for fs, seed, path, model in cells:
            query_dir = os.path.join(out_dir, "query", seed_set_name(fs, seed))
            os.makedirs(query_dir, exist_ok=True)
            out_csv = os.path.join(query_dir, os.path.splitext(model)[0] + ".csv")
            futures.append(pool.submit(query_cell, args, fs, seed, path, model, out_csv))
        for k, future in enumerate(concurrent.futures.as_completed(futures), 1):
            row = future.result()
            rows.append(row)
            said = (f"worst frame {row['worst_frame']}: {row['evaluation_ratio']:.2f} x the median's evaluations"
                    + (f", {row['not_correct']} answers not correct" if args.check else "")
                    if row["status"] == "ok" else row["status"])
            print(f"seed_sweep: [{k}/{len(cells)}] {row['frame_set']} {row['model']}: {said} ({elapsed(start)})",
                  file=sys.stderr, flush=True)
    rows.sort(key=lambda r: (-(r.get("evaluation_ratio") or 0.0), r["frame_set"], r["model"]))
    with open(os.path.join(out_dir, "screen.csv.partial"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=SCREEN_COLUMNS)
        w.writeheader()
        w.writerows(rows)
    os.replace(os.path.join(out_dir, "screen.csv.partial"), os.path.join(out_dir, "screen.csv"))
    return rows


def bench(args, rows, out_dir, start):
    """Pass 2: ccd-bench --goals on the cells of the largest ratios; [(screen row, goal rows)]."""
    bench_dir = os.path.join(out_dir, "bench")
    os.makedirs(bench_dir, exist_ok=True)
    chosen = [r for r in rows if r["status"] == "ok"][:args.bench]
    timed = []
    for k, row in enumerate(chosen, 1):
        name = f"{row['frame_set']}-{os.path.splitext(row['model'])[0]}"
        command = bench_command(args, os.path.join(out_dir, "frames", row["frame_set"] + ".json"), row["model"],
                                f"--rounds={args.rounds}", f"--min_time={args.min_time}", "--goals",
                                f"--out={os.path.join(bench_dir, name + '.csv')}")
        print(f"seed_sweep: timing [{k}/{len(chosen)}] {row['frame_set']} {row['model']} ({elapsed(start)})",
              file=sys.stderr, flush=True)
        code, out, err = run(command)
        with open(os.path.join(bench_dir, name + ".txt"), "w") as f:
            f.write(out + err)
        if code != 0:
            fail(f"ccd-bench failed on {row['model']}, {row['frame_set']}: {err}")
        timed.append((row, goal_rows(out, args.method)))
    return timed


def summary(args, seeds, models, rows, timed):
    ran = [r for r in rows if r["status"] == "ok"]
    over = [r for r in ran if r["evaluation_ratio"] > SPIKE_FACTOR]
    results = [g[3] for _, goals in timed for g in goals]
    wrong_cells = sum(1 for r in ran if r.get("not_correct"))
    checked = [] if not args.check else [
        f"- every answer checked against references: {sum(r['not_correct'] for r in ran)} of "
        f"{sum(r['frames'] for r in ran):,} not correct, in {wrong_cells} cell{'' if wrong_cells == 1 else 's'}"
        + "".join(f"\n  - {r['frame_set']} {r['model']}: {r['note']}" for r in ran if r["not_correct"])]
    lines = [
        f"# `{args.method}` on {len(args.sets.split())} shoot sets drawn again with {len(seeds)} seeds "
        f"({args.seeds}), {len(models)} models",
        "",
        "The command, commit and machine: `machine.json` beside this file.",
        "",
        f"- {len(rows)} cells, {len(rows) - len(ran)} not applicable; {len(over)} whose worst frame takes more "
        f"than {SPIKE_FACTOR} times the median frame's evaluations",
        *checked,
        f"- timed with ccd-bench --goals: the {len(timed)} cell{'' if len(timed) == 1 else 's'} of the largest "
        f"ratios, their targets "
        f"{results.count('met')} met, {results.count('MISSED')} missed"
        + ("" if results or not timed else f" (the RSS-CA issue sets no target for `{args.method}`)"),
        "",
        "| frame set | model | evaluations: worst / median | target | measured | goal | result |",
        "|---|---|---|---|---|---|---|",
    ]
    for row, goals in timed:
        ratio = f"{row['worst_evaluations']:,} / {row['median_evaluations']:,.0f} = {row['evaluation_ratio']:.2f}"
        for target, measured, goal, result in goals:
            lines.append(f"| {row['frame_set']} | {row['model']} | {ratio} | {target} | {measured} | {goal} | {result} |")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build-dir", required=True, help="the CMake build (its bin/ccd-query, bin/ccd-bench)")
    ap.add_argument("--models-dir", required=True)
    ap.add_argument("--frames-dir", required=True, help="where the public sets are (SET.json)")
    ap.add_argument("--gen-frames", required=True, help="the shared gen_frames.py")
    ap.add_argument("--sets", required=True, help="the public shoot sets drawn again, space-separated")
    ap.add_argument("--seeds", required=True, help="e.g. 200-229, or 7,11,13")
    ap.add_argument("--models", required=True, help="model files in --models-dir, comma-separated")
    ap.add_argument("--method", default="rssca-toc")
    ap.add_argument("--bench", type=int, default=10, help="cells timed with ccd-bench --goals (0: none)")
    ap.add_argument("--check", action="store_true",
                    help="pass 1 by ccd-bench against references: every cell's answers checked")
    ap.add_argument("--rounds", type=int, default=2, help="ccd-bench's --rounds")
    ap.add_argument("--min-time", type=float, default=2.0, help="ccd-bench's --min_time")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="ccd-query runs at once (pass 1)")
    ap.add_argument("--out-dir", required=True)
    ap.add_argument("--reference-dir", help="the references, read or computed into (default OUT/reference): "
                    "another method's sweep of the same seeds, sets and models can share them")
    ap.add_argument("--python", default=sys.executable, help="the interpreter that runs gen_frames.py")
    ap.add_argument("--command", help="the command recorded in OUT/machine.json (default: this one's)")
    args = ap.parse_args()
    seeds = parse_seeds(args.seeds)
    args.reference_dir = args.reference_dir or os.path.join(args.out_dir, "reference")
    models = [m for m in args.models.split(",") if m]
    if not seeds or not models or not args.sets.split():
        fail("no seeds, models or sets to run")
    if args.bench < 0 or args.jobs < 1:
        fail("--bench must be 0 or more and --jobs 1 or more")
    for model in models:
        if not os.path.isfile(os.path.join(args.models_dir, model)):
            fail(f"{os.path.join(args.models_dir, model)}: no such model file")
    start = time.time()
    os.makedirs(args.out_dir, exist_ok=True)
    # What produced the sweep: command, commit, machine (machine_info.py, as every run records).
    command = args.command or shlex.join(["seed_sweep.py", *sys.argv[1:]])
    code, _, err = run([sys.executable, os.path.join(os.path.dirname(os.path.abspath(__file__)), "machine_info.py"),
                        os.path.join(args.out_dir, "machine.json"), "--build-dir", args.build_dir, "--outputs",
                        args.out_dir, "--command", command])
    if code != 0:
        fail(f"machine_info.py failed: {err}")
    drawn = draw_frames(args, seeds, os.path.join(args.out_dir, "frames"))
    rows = screen(args, drawn, models, args.out_dir, start)
    timed = bench(args, rows, args.out_dir, start)
    text = summary(args, seeds, models, rows, timed)
    with open(os.path.join(args.out_dir, "summary.md"), "w") as f:
        f.write(text)
    print(text, end="")
    print(f"seed_sweep: {args.out_dir}/summary.md, screen.csv ({elapsed(start)})", file=sys.stderr)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""ctest bench_methods: `ccd-bench --skip_methods=LIST` runs every method of the registry but
those, `--rounds=2` times each of its cells in two rounds, and a name not in the registry is
refused, as is --skip_methods beside --methods.

    check_bench_methods.py CCD_BENCH MODELS_DIR FRAMES OUT_DIR

Exit status 0 when it holds, 1 (saying what) when not. Standard library only."""
import json
import os
import subprocess
import sys


def main():
    bench, models_dir, frames, out_dir = sys.argv[1:5]
    os.makedirs(out_dir, exist_ok=True)
    out = os.path.join(out_dir, "rounds.json")
    common = [bench, f"--models_dir={models_dir}", f"--frames={frames}", "--models=golf.obj", "--limit=2",
              f"--reference_dir={os.path.join(out_dir, 'reference')}", "--min_time=0.02"]
    done = subprocess.run(common + ["--skip_methods=fcl,fcl-oriented,fast", "--rounds=2", f"--benchmark_out={out}",
                                    "--benchmark_out_format=json"], capture_output=True, text=True, timeout=600)
    if done.returncode != 0:
        sys.exit(f"ccd-bench failed ({done.returncode}): {done.stderr[-2000:]}")
    with open(out) as f:
        runs = [b for b in json.load(f)["benchmarks"] if b.get("run_type") == "iteration"]
    rounds = {}
    for b in runs:
        rounds.setdefault(b["run_name"].split("/")[3], []).append(b["repetitions"])
    expected = {"rssca": [2, 2], "rssca-toc": [2, 2]}
    if rounds != expected:
        sys.exit(f"rounds per method {rounds}, expected {expected}")
    for flags, message in ((["--skip_methods=nosuch"], "unknown method 'nosuch'"),
                           (["--skip_methods=fcl", "--methods=rssca"], "--methods and --skip_methods")):
        refused = subprocess.run(common + flags, capture_output=True, text=True, timeout=60)
        if refused.returncode != 2 or message not in refused.stderr:
            sys.exit(f"{' '.join(flags)}: exit {refused.returncode}, {refused.stderr[:300]!r}")
    print("bench_methods: every method but the skipped ones, in 2 rounds each; bad --skip_methods refused")


if __name__ == "__main__":
    main()

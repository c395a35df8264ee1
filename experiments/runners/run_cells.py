#!/usr/bin/env python3
"""Runs what `plan_cells.py` planned in RESULTS_DIR: every line of untimed.txt, then every
line of cells.txt (README.md, "Cells"). Standard library only.

    run_cells.py RESULTS_DIR --with serial            one command at a time, in order (default)
    run_cells.py RESULTS_DIR --with parallel [--parallel-args "..."] [--untimed-jobs N] [--timed-jobs N]
        GNU parallel: the untimed commands on every core (--untimed-jobs, default all of
        each machine's), then the timed cells one at a time per machine (-j1), so no two
        timed cells share a machine; --parallel-args go to both, e.g.
        "--sshloginfile nodes.txt" for machines that share the checkout. --timed-jobs N > 1
        (one machine): N timed cells at once, each pinned to a core of its own (taskset -c,
        core = job slot - 1), so none shares a core with another
    run_cells.py RESULTS_DIR --with slurm [--slurm-args "..."]
        writes RESULTS_DIR/slurm/{lines.sbatch,submit.sh}: a job array over untimed.txt, then
        one over cells.txt after it, one line a task on one core of its own (Slurm gives a
        task's cores to it alone; --hint=nomultithread keeps a hyperthread sibling out);
        run submit.sh, then `make finish` (merge and the steps after the cells)
Stops at the first command that fails, naming it. Exit status: 0 done, 1 a command failed,
2 a file or tool is missing.
"""
import argparse
import os
import shlex
import shutil
import subprocess
import sys
import time

SLURM_LINES = """#!/bin/bash
# One line of a command list per array task (run_cells.py, README.md "Cells"), from the checkout.
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --hint=nomultithread
#SBATCH --output={log}/%A_%a.out
cd {checkout}
line=$(sed -n "${{SLURM_ARRAY_TASK_ID}}p" "$1")
echo "$line"
exec bash -c "$line"
"""
SLURM_SUBMIT = """#!/bin/bash
# Submits the untimed commands, then the timed cells once all of them succeeded; then: make finish.
set -euo pipefail
cd {checkout}
untimed=$(sbatch --parsable {args} --array=1-{n_untimed} {script} {untimed})
sbatch {args} --dependency=afterok:$untimed --array=1-{n_cells} {script} {cells}
"""


def read_lines(path):
    if not os.path.exists(path):
        sys.exit(f"run_cells: {path}: missing (make cells writes it)")
    with open(path) as f:
        return [line.rstrip("\n") for line in f if line.strip()]


def run_serial(lists):
    total = sum(len(lines) for _, lines in lists)
    start, done = time.time(), 0
    for name, lines in lists:
        for line in lines:
            done += 1
            print(f"run_cells: {name} {done}/{total}, {time.time() - start:.0f} s so far: {line}",
                  file=sys.stderr, flush=True)
            if subprocess.run(line, shell=True).returncode != 0:
                sys.exit(f"run_cells: failed: {line}")
    print(f"run_cells: {total} commands in {time.time() - start:.0f} s", file=sys.stderr)


def run_parallel(lists, args):
    if not shutil.which("parallel"):
        sys.exit("run_cells: GNU parallel is missing (make deps installs Debian's `parallel`)")
    if args.timed_jobs > (os.cpu_count() or 1):
        sys.exit(f"run_cells: --timed-jobs {args.timed_jobs}: more than this machine's {os.cpu_count()} cores")
    jobs = {"untimed": args.untimed_jobs or "100%", "cells": str(args.timed_jobs)}
    # GNU parallel quotes the line it puts for {}; {%} is the job slot, 1 to --timed-jobs.
    template = {"untimed": [], "cells": ["taskset -c $(( {%} - 1 )) bash -c {}"] if args.timed_jobs > 1 else []}
    start = time.time()
    for name, lines in lists:
        cmd = ["parallel", "--will-cite", "--halt", "soon,fail=1", "--wd", os.getcwd(), "-j", jobs[name],
               *shlex.split(args.parallel_args), *template[name]]
        print(f"run_cells: {name}: {len(lines)} commands through {' '.join(cmd)}, "
              f"{time.time() - start:.0f} s so far", file=sys.stderr, flush=True)
        if subprocess.run(cmd, input="\n".join(lines) + "\n", text=True).returncode != 0:
            sys.exit(f"run_cells: {name}: a command failed (GNU parallel's output above names it)")
    print(f"run_cells: done in {time.time() - start:.0f} s", file=sys.stderr)


def write_slurm(results_dir, lists, args):
    folder = os.path.join(results_dir, "slurm")
    os.makedirs(os.path.join(folder, "logs"), exist_ok=True)
    checkout = shlex.quote(os.getcwd())
    script = os.path.join(folder, "lines.sbatch")
    with open(script, "w") as f:
        f.write(SLURM_LINES.format(log=os.path.join(folder, "logs"), checkout=checkout))
    sizes = {name: len(lines) for name, lines in lists}
    submit = os.path.join(folder, "submit.sh")
    with open(submit, "w") as f:
        f.write(SLURM_SUBMIT.format(checkout=checkout, args=args.slurm_args, script=shlex.quote(script),
                                    n_untimed=sizes["untimed"], n_cells=sizes["cells"],
                                    untimed=shlex.quote(os.path.join(results_dir, "untimed.txt")),
                                    cells=shlex.quote(os.path.join(results_dir, "cells.txt"))))
    os.chmod(submit, 0o755)
    print(f"run_cells: wrote {script} and {submit}: run {submit}, then make finish when the jobs are done",
          file=sys.stderr)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("results_dir")
    ap.add_argument("--with", dest="engine", choices=["serial", "parallel", "slurm"], default="serial")
    ap.add_argument("--parallel-args", default="")
    ap.add_argument("--untimed-jobs", default="", help="GNU parallel -j of the untimed commands (default 100%%)")
    ap.add_argument("--timed-jobs", type=int, default=1,
                    help="timed cells at once on this machine, each pinned to its own core (default 1)")
    ap.add_argument("--slurm-args", default="", help="extra sbatch flags, e.g. '--partition=short'")
    args = ap.parse_args()
    lists = [(name, read_lines(os.path.join(args.results_dir, name + ".txt"))) for name in ("untimed", "cells")]
    if args.engine == "serial":
        run_serial(lists)
    elif args.engine == "parallel":
        run_parallel(lists, args)
    else:
        write_slurm(args.results_dir, lists, args)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Runs what `plan_cells.py` planned in RESULTS_DIR: every line of untimed.txt, then every
line of cells.txt (README.md, "Cells"). Standard library only.

    run_cells.py RESULTS_DIR --with serial [--untimed-jobs N]         (default)
        the untimed commands on N cores at once (default: os.cpu_count()), a pool of child
        processes of this script, each line started as soon as a core is free and every
        earlier line it depends on is done (untimed_dependencies below); then the timed
        cells strictly one at a time, in order. With N > 1 each untimed command's output is
        printed when it ends (progress lines ending in a carriage return: their last state);
        with N = 1 it goes straight through, as the timed cells' does
    run_cells.py RESULTS_DIR --with parallel [--parallel-args "..."] [--untimed-jobs N] [--timed-jobs N]
        GNU parallel: the untimed commands on every core (--untimed-jobs: GNU parallel's -j,
        per machine, default 100%), then the timed cells one at a time per machine (-j1), so no two
        timed cells share a machine; --parallel-args go to both, e.g.
        "--sshloginfile nodes.txt" for machines that share the checkout. --timed-jobs N > 1
        (one machine): N timed cells at once, each pinned to a core of its own (taskset -c,
        core = job slot - 1), so none shares a core with another. Untimed lines that depend
        on others (below) run in a later GNU parallel call than those (dependency waves)
    run_cells.py RESULTS_DIR --with slurm [--slurm-args "..."]
        writes RESULTS_DIR/slurm/{lines.sbatch,submit.sh}: a job array over untimed.txt, then
        one over cells.txt after it, one line a task on one core of its own (Slurm gives a
        task's cores to it alone; --hint=nomultithread keeps a hyperthread sibling out);
        run submit.sh, then `make finish` (merge and the steps after the cells); refuses
        untimed lines that depend on each other (one array has no order)

Dependencies between untimed lines: plan_cells.py writes each as a whole (the drop
simulation and its references are one line, `ccd-drop ... && ccd-reference ...`), and no two
name a file the other writes, so today they are independent. run_cells.py still checks it:
a line depends on an earlier one when either writes (`--csv`, `--out`, `--cache`,
`--models_out`, `--benchmark_out`: the tools' output flags) a path the other names (the
same path, or one inside the other; `mkdir -p` left aside), and is started only after that
one ended (serial: by the pool; parallel: in a later wave).
Progress: which command, how many are left, the time so far. Stops at the first command that
fails, naming it (the untimed commands still running are then stopped). Exit status: 0 done,
1 a command failed, 2 a file or tool is missing or the plan cannot be run as asked.
"""
import argparse
import os
import shlex
import shutil
import signal
import subprocess
import sys
import tempfile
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


def cannot_run(message):
    """A file or tool missing, or a plan or option this script cannot run: exit status 2."""
    print(f"run_cells: {message}", file=sys.stderr)
    sys.exit(2)


def read_lines(path):
    if not os.path.exists(path):
        cannot_run(f"{path}: missing (make cells writes it)")
    with open(path) as f:
        return [line.rstrip("\n") for line in f if line.strip()]


# The tools' flags whose value is a path they write (ccd-reference --csv, ccd-drop --out and
# --reference_csv, fast-decompose --cache DIR and --csv, ccd-bench --out= --models_out=
# --benchmark_out=).
WRITE_FLAGS = ("--csv", "--out", "--reference_csv", "--cache", "--models_out", "--benchmark_out")
SHELL_CONTROL = {"&&", "||", ";", "|", "&"}


def command_words(line):
    """The words of a line's commands, split at the shell's && || ; | &, without the commands
    that only make folders (`mkdir -p DIR && ...`: every line of a frame set names it)."""
    try:
        words = shlex.split(line)
    except ValueError:
        words = line.split()
    commands, current = [], []
    for w in words + [";"]:
        if w in SHELL_CONTROL:
            if current and os.path.basename(current[0]) != "mkdir":
                commands.append(current)
            current = []
        else:
            current.append(w)
    return commands


def line_paths(line):
    """(written, named): the normalised paths a line writes (its tools' output flags, as
    `--flag PATH` or `--flag=PATH`), and every word it names, the value of a `--flag=value`
    and of a `--set=key=value` included (so a line reading a cache folder names it)."""
    written, named = set(), set()
    for words in command_words(line):
        for i, w in enumerate(words):
            parts = w.split("=")
            for k in range(len(parts)):
                named.add(os.path.normpath("=".join(parts[k:])))
            if parts[0] in WRITE_FLAGS:
                value = "=".join(parts[1:]) if len(parts) > 1 else (words[i + 1] if i + 1 < len(words) else "")
                if value:
                    written.add(os.path.normpath(value))
    return written, named | written


def overlaps(a, b):
    """The same path, or one inside the other (a folder a tool writes, a file in it)."""
    return a == b or a.startswith(b.rstrip("/") + "/") or b.startswith(a.rstrip("/") + "/")


def untimed_dependencies(lines):
    """For each line, the indices of the earlier lines it must wait for: those that write a
    path it names, or that name a path it writes (two writers of one file, or a reader and
    a later writer, keep their order)."""
    paths = [line_paths(line) for line in lines]
    deps = []
    for j, (written_j, named_j) in enumerate(paths):
        deps.append([i for i in range(j) if any(overlaps(p, q) for p in paths[i][0] for q in named_j)
                     or any(overlaps(p, q) for p in written_j for q in paths[i][1])])
    return deps


def dependency_waves(lines):
    """The lines' indices in waves: each line one wave after the last of those it depends on."""
    wave = []
    for d in untimed_dependencies(lines):
        wave.append(1 + max((wave[i] for i in d), default=-1))
    return [[j for j, w in enumerate(wave) if w == k] for k in range(max(wave, default=-1) + 1)]


def last_state(text):
    """A command's captured output as a terminal would have left it: each line's last state
    after its carriage returns (progress lines), trailing blank lines dropped."""
    lines = [line.split("\r")[-1].rstrip() for line in text.replace("\r\n", "\n").split("\n")]
    while lines and not lines[-1]:
        lines.pop()
    return "\n".join(lines)


def say(text):
    print(text, file=sys.stderr, flush=True)


def run_pool(name, lines, jobs, start, prog="run_cells"):
    """Every line on up to `jobs` child processes at once, each started in order as soon as a
    slot is free and the earlier lines it depends on are done; with jobs > 1 each one's output
    is printed when it ends. Stops at the first that fails (stopping those still running)."""
    deps = untimed_dependencies(lines)
    waiting = list(range(len(lines)))
    running = {}  # index -> (process, output file or None, start time)
    done = set()
    n = len(lines)
    # The children have sessions of their own (so a line's shell and its tools stop together):
    # a SIGTERM to this script stops them too, through the `finally` below.
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(f"{prog}: {name}: terminated"))
    try:
        while waiting or running:
            for j in list(waiting):
                if len(running) >= jobs:
                    break
                if all(i in done for i in deps[j]):
                    waiting.remove(j)
                    out = tempfile.TemporaryFile("w+", errors="replace", newline="") if jobs > 1 else None
                    say(f"{prog}: {name} {j + 1}/{n} started ({len(running) + 1} running, {len(waiting)} waiting), "
                        f"{time.time() - start:.0f} s so far: {lines[j]}")
                    proc = subprocess.Popen(lines[j], shell=True, stdout=out, stderr=subprocess.STDOUT if out else None,
                                            start_new_session=jobs > 1)
                    running[j] = (proc, out, time.time())
            finished = [j for j, (proc, _, _) in running.items() if proc.poll() is not None]
            if not finished:
                time.sleep(0.1)
                continue
            for j in finished:
                proc, out, began = running.pop(j)
                if out is not None:
                    out.seek(0)
                    text = last_state(out.read())
                    out.close()
                    if text:
                        print(text, file=sys.stderr, flush=True)
                if proc.returncode != 0:
                    sys.exit(f"{prog}: failed (exit status {proc.returncode}): {lines[j]}")
                done.add(j)
                say(f"{prog}: {name} {j + 1}/{n} done in {time.time() - began:.0f} s, {n - len(done)} left, "
                    f"{time.time() - start:.0f} s so far")
    finally:
        for j, (proc, out, _) in running.items():  # after a failure or an interrupt
            if proc.poll() is None:
                say(f"{prog}: stopping {name} {j + 1}/{n}: {lines[j]}")
                try:
                    os.killpg(proc.pid, signal.SIGTERM) if jobs > 1 else proc.terminate()
                except ProcessLookupError:
                    pass
                proc.wait()
            if out is not None:
                out.close()


def run_serial(lists, untimed_jobs):
    """The untimed commands through the pool (run_pool), then the timed cells one at a time."""
    start = time.time()
    for name, lines in lists:
        if name == "untimed":
            say(f"run_cells: untimed: {len(lines)} commands on {untimed_jobs} cores at once")
            run_pool(name, lines, untimed_jobs, start)
            continue
        for k, line in enumerate(lines):
            say(f"run_cells: {name} {k + 1}/{len(lines)} ({len(lines) - k - 1} left after it), "
                f"{time.time() - start:.0f} s so far: {line}")
            if subprocess.run(line, shell=True).returncode != 0:
                sys.exit(f"run_cells: failed: {line}")
    say(f"run_cells: {sum(len(lines) for _, lines in lists)} commands in {time.time() - start:.0f} s")


def run_parallel(lists, args):
    if not shutil.which("parallel"):
        cannot_run("GNU parallel is missing (make deps installs Debian's `parallel`)")
    if args.timed_jobs > (os.cpu_count() or 1):
        cannot_run(f"--timed-jobs {args.timed_jobs}: more than this machine's {os.cpu_count()} cores")
    jobs = {"untimed": args.untimed_jobs or "100%", "cells": str(args.timed_jobs)}
    # GNU parallel quotes the line it puts for {}; {%} is the job slot, 1 to --timed-jobs.
    template = {"untimed": [], "cells": ["taskset -c $(( {%} - 1 )) bash -c {}"] if args.timed_jobs > 1 else []}
    start = time.time()
    for name, lines in lists:
        # Untimed lines that depend on others go in a later call (today there is one wave).
        waves = dependency_waves(lines) if name == "untimed" else [list(range(len(lines)))]
        for k, wave in enumerate(waves):
            cmd = ["parallel", "--will-cite", "--halt", "soon,fail=1", "--wd", os.getcwd(), "-j", jobs[name],
                   *shlex.split(args.parallel_args), *template[name]]
            of = f" (wave {k + 1} of {len(waves)})" if len(waves) > 1 else ""
            say(f"run_cells: {name}{of}: {len(wave)} commands through {' '.join(cmd)}, "
                f"{time.time() - start:.0f} s so far")
            if subprocess.run(cmd, input="\n".join(lines[j] for j in wave) + "\n", text=True).returncode != 0:
                sys.exit(f"run_cells: {name}: a command failed (GNU parallel's output above names it)")
    say(f"run_cells: done in {time.time() - start:.0f} s")


def write_slurm(results_dir, lists, args):
    untimed = dict(lists)["untimed"]
    if len(dependency_waves(untimed)) > 1:
        first = next(j for j, d in enumerate(untimed_dependencies(untimed)) if d)
        cannot_run(f"--with slurm: untimed line {first + 1} depends on an earlier one, and one job array "
                   f"has no order: {untimed[first]}")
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
    ap.add_argument("--untimed-jobs", default="",
                    help="untimed commands at once: serial, a number (default os.cpu_count()); parallel, "
                         "GNU parallel's -j per machine (default 100%%)")
    ap.add_argument("--timed-jobs", type=int, default=1,
                    help="timed cells at once on this machine, each pinned to its own core (default 1)")
    ap.add_argument("--slurm-args", default="", help="extra sbatch flags, e.g. '--partition=short'")
    args = ap.parse_args()
    lists = [(name, read_lines(os.path.join(args.results_dir, name + ".txt"))) for name in ("untimed", "cells")]
    if args.engine == "serial":
        jobs = args.untimed_jobs or str(os.cpu_count() or 1)
        if not jobs.isdigit() or int(jobs) < 1:
            cannot_run(f"--untimed-jobs {jobs}: --with serial takes a number of cores, at least 1")
        run_serial(lists, int(jobs))
    elif args.engine == "parallel":
        run_parallel(lists, args)
    else:
        write_slurm(args.results_dir, lists, args)


if __name__ == "__main__":
    main()

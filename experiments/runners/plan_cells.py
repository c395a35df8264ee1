#!/usr/bin/env python3
"""Plans the shoot and drop scenarios as independent commands (`make cells`). Writes into
RESULTS_DIR:
  untimed.txt  one shell command per line, untimed (may fill every core): each drop model's
               simulation, which writes its frames and their references, the FAST-like's
               offline decomposition, each (frame set, model)'s reference answers; no line
               reads or writes what another writes, so they may run in any order and at once
               (run_cells.py checks it);
  cells.txt    one shell command per line, timed (never two on one core): ccd-bench on one
               (scenario, frame set, model, method) cell, or on the cells of the methods
               timed together (--together) of one (scenario, frame set, model), their rounds
               interleaved (--rounds), so that the ratio of their times is measured in the
               same spells of the machine; each cell writes its own parts into
               RESULTS_DIR/parts/;
  cells.csv    the cells in their canonical order (scenario, frame_set, model, method, their
               part files and the line of cells.txt that writes them), which
               `merge_cells.py` joins in that order;
  methods.csv  the registry's methods (`ccd-query --list-methods --csv`).
Every line of cells.txt needs every line of untimed.txt done first. Commands use paths as
given (relative to the checkout), so machines that share the checkout can run them.
Standard library only.

Usage: plan_cells.py --results-dir R --build-dir B --models-dir M --frames-dir F
                     --shoot-sets "shoot-1 shoot-3" --models a.obj,b.obj --drop-models a.obj
                     [--drop-skip-methods fcl] [--drop-args "--drops 3"] [--limit N]
                     [--fcl-extra-frames N] [--min-time S] [--together rssca-toc,fast] [--rounds N]
"""
import argparse
import csv
import os
import shlex
import sys

from registry import registry_methods

# FCL's public path takes 0.1 to 4 s a query: on the frame sets after the first it runs only
# the first --fcl-extra-frames frames (README.md, "Run time").
SLOW_METHOD = "fcl"


def stem(path):
    return os.path.splitext(os.path.basename(path))[0]


def command(*words):
    return " ".join(shlex.quote(str(w)) for w in words)


def making(*folders):
    """The command's prefix that creates the folders it writes into (the tools do not)."""
    return command("mkdir", "-p", *folders) + " && "


def timed_lines(cell_methods, together):
    """The methods of one (scenario, frame set, model), a list per line of cells.txt: each
    alone, but those of `together` in one line, in the place of the first of them, when two
    or more of them run there."""
    joined = [m for m in cell_methods if m in together]
    if len(joined) < 2:
        return [[m] for m in cell_methods]
    return [joined if m == joined[0] else [m] for m in cell_methods if m not in joined[1:]]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--results-dir", required=True)
    ap.add_argument("--build-dir", required=True)
    ap.add_argument("--models-dir", required=True)
    ap.add_argument("--frames-dir", required=True)
    ap.add_argument("--shoot-sets", required=True, help="frame sets of the shoot scenario, space-separated")
    ap.add_argument("--models", required=True, help="shoot models, comma-separated")
    ap.add_argument("--drop-models", default="", help="drop models, comma-separated")
    ap.add_argument("--drop-skip-methods", default="", help="registry methods the drop leaves out, comma-separated")
    ap.add_argument("--drop-args", default="", help="ccd-drop's flags, e.g. '--drops 3'")
    ap.add_argument("--limit", type=int, help="only the first N frames of each frame set (a quick check)")
    ap.add_argument("--fcl-extra-frames", type=int, default=10,
                    help=f"frames of `{SLOW_METHOD}` on the shoot sets after the first")
    ap.add_argument("--min-time", default="1", help="ccd-bench --min_time of each cell")
    ap.add_argument("--together", default="", help="methods timed in one line, comma-separated")
    ap.add_argument("--rounds", type=int, default=5, help="ccd-bench --rounds of a line of methods timed together")
    args = ap.parse_args()

    r, b = args.results_dir, os.path.join(args.build_dir, "bin")
    os.makedirs(r, exist_ok=True)
    methods = registry_methods(b, os.path.join(r, "methods.csv"))
    sets = args.shoot_sets.split()
    models = [m for m in args.models.split(",") if m]
    drop_models = [m for m in args.drop_models.split(",") if m]
    drop_skip = {m for m in args.drop_skip_methods.split(",") if m}
    together = [m for m in args.together.split(",") if m]
    for what, named in (("drop methods to skip", drop_skip), ("methods timed together", set(together))):
        unknown = sorted(named - set(methods))
        if unknown:
            sys.exit(f"plan_cells: {what} not in the registry: {', '.join(unknown)} (known: {', '.join(methods)})")
    if SLOW_METHOD in together:
        sys.exit(f"plan_cells: `{SLOW_METHOD}` runs fewer frames than the others and cannot be timed together")
    for s in sets:
        if not os.path.exists(os.path.join(args.frames_dir, s + ".json")):
            sys.exit(f"plan_cells: {os.path.join(args.frames_dir, s + '.json')}: no such frames file")
    for m in sorted(set(models + drop_models)):
        if not os.path.exists(os.path.join(args.models_dir, m)):
            sys.exit(f"plan_cells: {os.path.join(args.models_dir, m)}: no such model")
    limit = ["--limit", args.limit] if args.limit else []
    fast_cache = os.path.join(r, "cache", "fast")

    # The drops first: each is the longest line (a simulation of thousands of steps, each
    # step's reference answer found as the simulation asks it, and written beside its frames),
    # so a pool running untimed.txt in order ends on the short lines.
    untimed, frames_of = [], {}  # frames_of: (scenario, frame set) -> frames file
    for m in drop_models:
        s = "drop-" + stem(m)
        frames_of["drop", s] = os.path.join(r, "frames", s + ".json")
        untimed.append(making(os.path.join(r, "frames"), os.path.join(r, "reference", s))
                       + command(os.path.join(b, "ccd-drop"), "--model", os.path.join(args.models_dir, m),
                                 "--out", frames_of["drop", s], "--reference_csv",
                                 os.path.join(r, "reference", s, stem(m) + ".csv"), *shlex.split(args.drop_args)))

    untimed.append(command(os.path.join(b, "fast-decompose"), "--cache", fast_cache, "--csv",
                           os.path.join(r, "fast-pieces.csv"),
                           *[os.path.join(args.models_dir, m) for m in dict.fromkeys(models + drop_models)])
                   + " || [ $? -eq 3 ]")  # 3: some model is not a closed 2-manifold (its row says why)
    for s in sets:
        frames_of["shoot", s] = os.path.join(args.frames_dir, s + ".json")
        for m in models:
            untimed.append(making(os.path.join(r, "reference", s)) + command(os.path.join(b, "ccd-reference"), "--moving", os.path.join(args.models_dir, m),
                                   "--frames", frames_of["shoot", s], "--csv",
                                   os.path.join(r, "reference", s, stem(m) + ".csv"), *limit))

    plan = [("shoot", s, m, methods) for s in sets for m in models]
    plan += [("drop", "drop-" + stem(m), m, [x for x in methods if x not in drop_skip]) for m in drop_models]
    timed, manifest = [], []  # the lines of cells.txt; a row per cell
    for scenario, frame_set, model, cell_methods in plan:
        lines = timed_lines(cell_methods, together)
        folder = os.path.join(r, "parts", scenario, frame_set)
        parts = {}  # method -> (its line's number, its part, its line's benchmark file)
        for line in lines:
            name = os.path.join(folder, f"{stem(model)}--{'+'.join(line)}")
            part = name if len(line) == 1 else os.path.join(folder, stem(model) + "--{method}")  # ccd-bench's
            frames = args.limit
            if line == [SLOW_METHOD] and scenario == "shoot" and frame_set != sets[0]:
                frames = min(args.fcl_extra_frames, args.limit or args.fcl_extra_frames)
            settings = ["--set=fast:cache=" + fast_cache] if "fast" in line else []
            rounds = [f"--rounds={args.rounds}"] if len(line) > 1 else []
            timed.append(making(folder) + command(
                os.path.join(b, "ccd-bench"), "--scenario=" + scenario, "--frames=" + frames_of[scenario, frame_set],
                "--models_dir=" + args.models_dir, "--models=" + model, "--methods=" + ",".join(line),
                "--reference_dir=" + os.path.join(r, "reference"), "--min_time=" + args.min_time, *rounds,
                *([f"--limit={frames}"] if frames else []), *settings,
                "--out=" + part + ".csv", "--models_out=" + part + "-models.csv",
                "--benchmark_out=" + name + ".json", "--benchmark_out_format=json"))
            for method in line:
                parts[method] = (len(timed), part.replace("{method}", method), name + ".json")
        for method in cell_methods:
            line, part, benchmark = parts[method]
            manifest.append({"scenario": scenario, "frame_set": frame_set, "model": model, "method": method,
                             "rows": part + ".csv", "models": part + "-models.csv", "benchmark": benchmark,
                             "line": line})

    for name, commands in [("untimed.txt", untimed), ("cells.txt", timed)]:
        with open(os.path.join(r, name), "w") as f:
            f.writelines(line + "\n" for line in commands)
    with open(os.path.join(r, "cells.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(manifest[0]), lineterminator="\n")
        w.writeheader()
        w.writerows(manifest)
    print(f"plan_cells: {len(untimed)} untimed commands ({r}/untimed.txt), {len(timed)} timed lines "
          f"for {len(manifest)} cells ({r}/cells.txt)", file=sys.stderr)


if __name__ == "__main__":
    main()

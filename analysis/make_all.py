"""The analysis' single entry point: tables, figures and paper/numbers.tex from a results folder.

    /usr/bin/python3 -m analysis --results results [--numbers paper/numbers.tex]
        [--models-dir ../shared/models] [--shoot-frames ../shared/bench/frames/shoot-1.json] [--no-figures]
Exit status: 0 done, 2 a results file missing or malformed (the message names it)."""
import argparse
import os
import sys
import time

from .load import Results, ResultsError


def remove_stale(folder, kept):
    """Delete the files of an output folder this run did not write (names of an older analysis,
    such as frames-shoot-MODEL before frame sets), so the folder holds one run's outputs only."""
    stale = sorted(set(os.listdir(folder)) - set(kept)) if os.path.isdir(folder) else []
    for name in stale:
        os.remove(os.path.join(folder, name))
    if stale:
        print(f"analysis: removed {len(stale)} files of an older analysis from {folder}: {', '.join(stale)}")


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m analysis", description=__doc__.split("\n")[0])
    ap.add_argument("--results", default="results", help="results folder (default: results)")
    ap.add_argument("--numbers", default=os.path.join("paper", "numbers.tex"), help="where numbers.tex goes")
    ap.add_argument("--models-dir", default=os.environ.get("MODELS_DIR", "../shared/models"))
    ap.add_argument("--shoot-frames", default=os.path.join(os.environ.get("FRAMES_DIR", "../shared/bench/frames"),
                                                        "shoot-1.json"), help="the shoot frames file (query picture)")
    ap.add_argument("--no-figures", action="store_true", help="tables and numbers only")
    args = ap.parse_args(argv)
    t0 = time.time()
    try:
        res = Results(args.results)
        from . import numbers, tables
        tables_dir, figures_dir = os.path.join(args.results, "tables"), os.path.join(args.results, "figures")
        made = tables.write_all(res, tables_dir)
        print(f"analysis: {len(made)} tables in {tables_dir}: {', '.join(made)}")
        remove_stale(tables_dir, [f"{name}.{ext}" for name in made for ext in ("md", "tex", "csv")])
        if not args.no_figures:
            from . import figures
            figs = figures.write_all(res, figures_dir, args.models_dir, args.shoot_frames)
            print(f"analysis: {len(figs)} figure files in {figures_dir}")
            remove_stale(figures_dir, [os.path.basename(p) for p in figs])
        M = numbers.write(res, args.numbers, args.results)
        print(f"analysis: {len(M.items)} macros in {args.numbers} ({time.time() - t0:.1f} s)")
    except ResultsError as e:
        print(f"analysis: error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())

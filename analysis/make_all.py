"""The analysis' single entry point: tables, figures and paper/numbers.tex from a results folder.

    /usr/bin/python3 -m analysis --results results [--numbers paper/numbers.tex]
        [--models-dir ../shared/models] [--shoot-frames ../shared/bench/frames/shoot-1.json] [--no-figures]
Exit status: 0 done, 2 a results file missing or malformed (the message names it)."""
import argparse
import os
import sys
import time

from .load import Results, ResultsError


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
        made = tables.write_all(res, os.path.join(args.results, "tables"))
        print(f"analysis: {len(made)} tables in {os.path.join(args.results, 'tables')}: {', '.join(made)}")
        if not args.no_figures:
            from . import figures
            figs = figures.write_all(res, os.path.join(args.results, "figures"), args.models_dir, args.shoot_frames)
            print(f"analysis: {len(figs)} figure files in {os.path.join(args.results, 'figures')}")
        M = numbers.write(res, args.numbers, args.results)
        print(f"analysis: {len(M.items)} macros in {args.numbers} ({time.time() - t0:.1f} s)")
    except ResultsError as e:
        print(f"analysis: error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())

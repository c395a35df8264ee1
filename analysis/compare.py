"""A new results folder against another, cell by cell (scenario, frame set, model, method):

    /usr/bin/python3 -m analysis.compare BASE NEW      (make compare BASE=DIR [NEW=DIR])

Writes NEW/compare.md and NEW/compare.csv: every frame whose verdict or non-timing answer
(collide, toc beyond TOC_TOLERANCE, triangle pair) changed; every cell whose status changed;
cells only in one folder (added, removed); per cell the time ratio NEW/BASE over the frames
both ran, with a seeded bootstrap 95% interval, a shift only when the interval lies beyond
SHIFT (10%) on one side of 1; not judged when the machines differ in CPU or compiler.
Exit status: 1 when an answer correct in BASE is not correct in NEW (a frame, or a cell that
no longer runs), 0 otherwise, 2 when a results file is missing or malformed."""
import argparse
import os
import sys

import numpy as np
import pandas as pd

from .load import ResultsError, read_machine, read_optional, read_runs
from .tables import formatted, to_markdown

KEY = ["scenario", "frame_set", "model", "method"]
ANSWER = ["verdict", "collide", "toc", "tri_moving", "tri_fixed"]
TOC_TOLERANCE = 1e-12
SHIFT = 1.10
BOOTSTRAP = 2000
MACHINE_FIELDS = ["cpu", "compiler"]
CSV_COLUMNS = KEY + ["kind", "frame", "changed", "base_verdict", "new_verdict", "base_collide", "new_collide",
                     "base_toc", "new_toc", "base_tri", "new_tri", "frames", "time_ratio", "ratio_low", "ratio_high",
                     "timing"]


def read_folder(results_dir):
    """Every per-frame row of a results folder (shoot.csv required, drop.csv if present)."""
    if not os.path.isdir(results_dir):
        raise ResultsError(f"{results_dir}: missing (results folder)")
    parts = [read_runs(os.path.join(results_dir, "shoot.csv")),
             read_optional(os.path.join(results_dir, "drop.csv"), read_runs)]
    return pd.concat([p for p in parts if p is not None], ignore_index=True)


def machines_differ(base, new):
    """The machine.json fields (CPU, compiler) that differ, as 'field: BASE -> NEW' texts."""
    return [f"{k}: {base.get(k, 'n/a')} -> {new.get(k, 'n/a')}" for k in MACHINE_FIELDS if base.get(k) != new.get(k)]


def time_ratio(base_us, new_us, seed=0):
    """NEW/BASE of the mean time over paired frames, and a 95% percentile bootstrap interval
    (frames resampled in pairs, so a frame's own difficulty cancels)."""
    base_us, new_us = np.asarray(base_us, float), np.asarray(new_us, float)
    r = new_us.sum() / base_us.sum()
    idx = np.random.default_rng(seed).integers(0, len(base_us), (BOOTSTRAP, len(base_us)))
    boot = new_us[idx].sum(axis=1) / base_us[idx].sum(axis=1)
    lo, hi = np.percentile(boot, [2.5, 97.5])
    return r, lo, hi


def judge(lo, hi):
    """'slower' or 'faster' only when the whole interval is beyond SHIFT on that side of 1."""
    if lo > SHIFT:
        return "slower"
    if hi < 1 / SHIFT:
        return "faster"
    return "no shift"


def answer_changes(base, new):
    """One row per paired frame whose answer changed: which columns, and both answers."""
    both = base.merge(new, on=["frame"], suffixes=("_b", "_n"))
    toc_b, toc_n = both["toc_b"], both["toc_n"]
    changed = {"verdict": both["verdict_b"] != both["verdict_n"],
               "collide": both["collide_b"] != both["collide_n"],
               "toc": ~(((toc_b - toc_n).abs() <= TOC_TOLERANCE) | (toc_b.isna() & toc_n.isna())),
               "triangles": (both["tri_moving_b"] != both["tri_moving_n"]) | (both["tri_fixed_b"] != both["tri_fixed_n"])}
    rows = []
    for i in np.flatnonzero(np.logical_or.reduce([c.to_numpy() for c in changed.values()])):
        b = both.iloc[i]
        rows.append(dict(kind="answer", frame=int(b["frame"]),
                         changed=",".join(k for k, c in changed.items() if c.iloc[i]),
                         base_verdict=b["verdict_b"], new_verdict=b["verdict_n"],
                         base_collide=int(b["collide_b"]), new_collide=int(b["collide_n"]),
                         base_toc=b["toc_b"], new_toc=b["toc_n"],
                         base_tri=f"{int(b['tri_moving_b'])},{int(b['tri_fixed_b'])}",
                         new_tri=f"{int(b['tri_moving_n'])},{int(b['tri_fixed_n'])}"))
    return rows, both


def status(cell):
    """'ok' for a cell that ran, else its verdict (not_applicable, error: one row, frame -1)."""
    ran = cell[cell["frame"] >= 0]
    return "ok" if len(ran) else cell["verdict"].iloc[0]


def compare(base, new, timing_note=None, seed=0):
    """The comparison rows (CSV_COLUMNS) and the number of answers correct in BASE and not in NEW."""
    rows, regressions = [], 0
    gb, gn = dict(list(base.groupby(KEY, sort=False))), dict(list(new.groupby(KEY, sort=False)))
    for key in list(gb) + [k for k in gn if k not in gb]:
        cell = dict(zip(KEY, key))
        if key not in gn:
            rows.append(dict(cell, kind="removed", frames=int((gb[key]["frame"] >= 0).sum())))
            continue
        if key not in gb:
            rows.append(dict(cell, kind="added", frames=int((gn[key]["frame"] >= 0).sum())))
            continue
        b, n = gb[key], gn[key]
        sb, sn = status(b), status(n)
        if sb != sn:
            lost = int((b["verdict"] == "correct").sum()) if sn != "ok" else 0
            regressions += lost
            rows.append(dict(cell, kind="status", changed="status", base_verdict=sb, new_verdict=sn,
                             frames=lost))
            continue
        if sb != "ok":
            continue
        b, n = b[b["frame"] >= 0][["frame"] + ANSWER + ["time_us"]], n[n["frame"] >= 0][["frame"] + ANSWER + ["time_us"]]
        changes, both = answer_changes(b, n)
        regressions += sum(r["base_verdict"] == "correct" and r["new_verdict"] != "correct" for r in changes)
        rows += [dict(cell, **r) for r in changes]
        r, lo, hi = time_ratio(both["time_us_b"], both["time_us_n"], seed) if len(both) else (np.nan,) * 3
        unpaired = len(b) + len(n) - 2 * len(both)
        rows.append(dict(cell, kind="time", frames=len(both), time_ratio=r, ratio_low=lo, ratio_high=hi,
                         changed=f"{unpaired} frames in one folder only" if unpaired else "",
                         timing=timing_note or (judge(lo, hi) if len(both) else "no paired frames")))
    return pd.DataFrame(rows, columns=CSV_COLUMNS), regressions


def report(df, regressions, base_dir, new_dir, differ):
    """compare.md: the verdict first, then each kind of change, then the timing."""
    kinds = lambda *k: df[df["kind"].isin(k)]
    answers, status_rows, time = kinds("answer"), kinds("status"), kinds("time")
    lost = answers[(answers["base_verdict"] == "correct") & (answers["new_verdict"] != "correct")]
    shifts = time[time["timing"].isin(["slower", "faster"])]
    out = [f"# `{new_dir}` against `{base_dir}`\n",
           f"Cells compared: {len(time) + len(status_rows)}; added {len(kinds('added'))}, removed "
           f"{len(kinds('removed'))}. Answers correct in BASE and not in NEW: **{regressions}**"
           f" (exit status {1 if regressions else 0}). Frames with a changed answer: {len(answers)}; "
           f"cells whose status changed: {len(status_rows)}; timing shifts: "
           + (f"{len(shifts)} (interval beyond {SHIFT - 1:.0%} of 1)." if not differ else "not judged."),
           ""]
    # toc in full: a change beyond 1e-12 must show
    full = lambda d: d.assign(**{c: d[c].map(lambda x: f"{x:.15g}" if x == x else "") for c in ["base_toc", "new_toc"]})
    show = lambda d, cols: to_markdown(formatted(full(d)[cols].reset_index(drop=True), na_rows=False), {})
    cell_cols = ["scenario", "frame_set", "model", "method"]
    answer_cols = cell_cols + ["frame", "changed", "base_verdict", "new_verdict", "base_collide", "new_collide",
                               "base_toc", "new_toc", "base_tri", "new_tri"]
    sections = [("Answers correct in BASE, not in NEW", lost, answer_cols),
                ("Cells whose status changed (frames: answers correct in BASE that NEW no longer gives)",
                 status_rows, cell_cols + ["base_verdict", "new_verdict", "frames"]),
                ("Every changed answer, frame by frame (toc beyond %g)" % TOC_TOLERANCE, answers, answer_cols),
                ("Cells only in NEW (added)", kinds("added"), cell_cols + ["frames"]),
                ("Cells only in BASE (removed)", kinds("removed"), cell_cols + ["frames"])]
    for title, d, cols in sections:
        out += [f"## {title}", "", show(d, cols) if len(d) else "None.\n"]
    out += ["## Time per query, NEW/BASE over the frames both ran (bootstrap 95% interval)", ""]
    if differ:
        out += ["The machines differ (" + "; ".join(differ) + "): the ratios are listed, not judged.", ""]
    t = pd.concat([shifts, time.drop(shifts.index)])
    out += [show(t, cell_cols + ["frames", "time_ratio", "ratio_low", "ratio_high", "timing", "changed"])
            if len(t) else "None.\n"]
    return "\n".join(out)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m analysis.compare", description=__doc__.split("\n")[0])
    ap.add_argument("base", help="the results folder to compare against")
    ap.add_argument("new", help="the new results folder (compare.md and compare.csv are written here)")
    args = ap.parse_args(argv)
    try:
        base, new = read_folder(args.base), read_folder(args.new)
        differ = machines_differ(read_machine(os.path.join(args.base, "machine.json")),
                                 read_machine(os.path.join(args.new, "machine.json")))
    except ResultsError as e:
        print(f"compare: error: {e}", file=sys.stderr)
        return 2
    df, regressions = compare(base, new, "not judged (machines differ)" if differ else None)
    df.to_csv(os.path.join(args.new, "compare.csv"), index=False)
    with open(os.path.join(args.new, "compare.md"), "w") as f:
        f.write(report(df, regressions, args.base, args.new, differ))
    time = df[df["kind"] == "time"]
    print(f"compare: {len(time)} cells timed, {int((df['kind'] == 'answer').sum())} changed answers, "
          f"{regressions} answers no longer correct; {os.path.join(args.new, 'compare.md')}")
    return 1 if regressions else 0


if __name__ == "__main__":
    sys.exit(main())

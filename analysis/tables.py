"""The tables: each a DataFrame of numbers (tested against hand computations), written as
Markdown and LaTeX into results/tables/ by write_all()."""
import math
import os

import numpy as np
import pandas as pd

from . import thesis
from .load import VERDICTS, frame_set_order, method_order, model_order

NA = "n/a"


# ---------------------------------------------------------------- summaries
def cell_summary(runs):
    """One row per cell (frame set, model, method) of a shoot/drop CSV: status, frames,
    colliding answers, average and worst time (ms), iterations, verdict counts, time-of-contact
    error."""
    rows = []
    for (frame_set, model, method), cell in runs.groupby(["frame_set", "model", "method"], sort=False):
        ran = cell[cell["frame"] >= 0]
        r = dict(frame_set=frame_set, model=model, method=method)
        if ran.empty:
            r.update(status=cell["verdict"].iloc[0], note=cell["note"].iloc[0], frames=0)
            rows.append(r)
            continue
        t_ms = ran["time_us"] / 1000.0
        it = ran["iterations"].where(ran["iterations"] >= 0)
        err = ran["toc_error"].abs().dropna()
        r.update(status="ok", note="", frames=len(ran), first_frames=bool((ran["frame"] < len(ran)).all()),
                 colliding=int(ran["collide"].sum()),
                 contacts=int((ran["t_thr"] >= 0).sum()),
                 avg_ms=t_ms.mean(), worst_ms=t_ms.max(), median_ms=t_ms.median(),
                 iterations=it.mean() if it.notna().any() else np.nan,
                 toc_err_median=err.median() if len(err) else np.nan,
                 toc_err_max=err.max() if len(err) else np.nan,
                 toc_err_n=len(err),
                 distance_max=ran.loc[ran["collide"] == 1, "distance"].max())
        for v in VERDICTS:
            r[v] = int((ran["verdict"] == v).sum())
        rows.append(r)
    df = pd.DataFrame(rows)
    df["coverage"] = coverage(df)
    return _ordered(df)


def coverage(summary):
    """'first N frames' (or 'N of M frames') for a cell that ran fewer frames than the other methods
    on its frame set and model (FCL's slow public path may run on part of a set), else empty."""
    if "first_frames" not in summary.columns:
        return ""
    most = summary.groupby(["frame_set", "model"])["frames"].transform("max")
    short = (summary["status"] == "ok") & (summary["frames"] < most)
    text = [(f"first {n} frames" if first else f"{n} of {m} frames") if s else ""
            for s, n, m, first in zip(short, summary["frames"], most, summary["first_frames"])]
    return text


def _ordered(df):
    """Models in the thesis' order, then frame sets by name, then methods as they appear (registry order)."""
    if df.empty:
        return df
    keys = {"model": model_order(df["model"]),
            "frame_set": frame_set_order(df["frame_set"]) if "frame_set" in df.columns else [],
            "method": method_order(df["method"])}
    keys = {c: order for c, order in keys.items() if c in df.columns}
    rank = {f"_{c}": df[c].map({v: i for i, v in enumerate(order)}) for c, order in keys.items()}
    return df.assign(**rank).sort_values(list(rank), kind="stable").drop(columns=list(rank)).reset_index(drop=True)


def get(summary, model, method, column):
    """A value of a summary (of one frame set), NaN when the cell is missing or did not run."""
    s = summary[(summary["model"] == model) & (summary["method"] == method)]
    if s.empty or column not in s.columns:
        return np.nan
    return s[column].iloc[0]


def shoot_sets(runs):
    return frame_set_order(runs["frame_set"])


def thesis_set(runs):
    """The frame set the thesis' claims are compared on: shoot-1, else (a reduced run) the first."""
    sets = shoot_sets(runs)
    return thesis.SHOOT_SET if thesis.SHOOT_SET in sets else sets[0]


def of_set(df, frame_set):
    return df[df["frame_set"] == frame_set]


def memory_of_set(models, frame_set):
    """models.csv's rows of one shoot frame set, one per model and method."""
    return models[(models["scenario"] == "shoot") & (models["frame_set"] == frame_set)]


# ---------------------------------------------------------------- the tables
def table_time(runs, claims=None):
    """Thesis Table 4.1 (a) (shoot, one frame set) or 4.2 (drop): per model and method, queries,
    colliding answers, average and worst time per query in ms, mean CA iterations, and the
    thesis' average and worst (ms) where it reports them (claims: thesis.SHOOT or thesis.DROP,
    the thesis' `rssca` and `fast` beside the suite's methods of the same names)."""
    s = cell_summary(runs)
    for c in ["colliding", "avg_ms", "worst_ms", "iterations"]:
        if c not in s.columns:
            s[c] = np.nan
    claims = claims if claims is not None else {}
    th = lambda r, k: claims.get(r["model"], {}).get(f"{r['method']}_{k}", np.nan)
    s["thesis_avg_ms"] = s.apply(lambda r: th(r, "avg"), axis=1)
    s["thesis_worst_ms"] = s.apply(lambda r: th(r, "worst"), axis=1)
    beside = ["thesis_avg_ms", "thesis_worst_ms"] if claims else []
    return s[["model", "method", "status", "frames", "colliding", "avg_ms", "worst_ms", "iterations"] + beside
             + ["coverage"]]


def table_memory(models):
    """Thesis Table 4.1 (b): memory (MB = 10^6 bytes) per model and method of one frame set
    (memory_of_set), with bytes per triangle and build time."""
    df = models.copy()
    df["memory_mb"] = df["memory_bytes"] / 1e6
    return _ordered(df[["model", "method", "triangles", "status", "memory_mb", "bytes_per_triangle", "build_ms"]])


def table_pieces(models, pieces):
    """Thesis Table 4.3: triangles and the FAST-like's convex pieces per model (pieces empty
    when results/fast-pieces.csv is absent), beside the thesis' counts."""
    tri = models.groupby("model", sort=False)["triangles"].first()
    fast = models[models["method"] == thesis.FAST_METHOD].groupby("model")["status"].first()
    rows = []
    for m in model_order(tri.index):
        th = thesis.SHOOT.get(m, {})
        r = dict(model=m, triangles=int(tri[m]), fast_applicable=fast.get(m) == "ok",
                 pieces=np.nan, decomposition_s=np.nan,
                 thesis_triangles=th.get("triangles", np.nan), thesis_hulls=th.get("hulls", np.nan))
        if pieces is not None:
            p = pieces[pieces["model"] == m]
            if len(p):
                r["pieces"] = p["pieces"].iloc[0]
                r["decomposition_s"] = p["decomposition_s"].iloc[0]
        r["triangles_per_piece"] = r["triangles"] / r["pieces"] if r["pieces"] and r["pieces"] == r["pieces"] else np.nan
        r["thesis_triangles_per_hull"] = r["thesis_triangles"] / r["thesis_hulls"]
        rows.append(r)
    return pd.DataFrame(rows)


def ratio(num, den):
    return num / den if (den and den == den and num == num) else np.nan


def table_claims(shoot, models, drop=None):
    """The thesis' claims beside this suite's ratios, on the thesis' frame set (shoot: its runs,
    models: memory_of_set) and the drop: FAST's average time, worst time and memory over RSS-CA's
    (above 1: RSS-CA is faster or smaller), the thesis' FAST against the FAST-like."""
    mem = models.set_index(["model", "method"])["memory_bytes"]
    memget = lambda m, me: mem.get((m, me), np.nan)
    fast, ours = thesis.FAST_METHOD, thesis.METHOD
    rows = []
    scenarios = [("shoot", cell_summary(shoot), thesis.SHOOT)]
    if drop is not None:
        scenarios.append(("drop", cell_summary(drop), thesis.DROP))
    for scenario, summary, claims in scenarios:
        for m in model_order(summary["model"]):
            th = claims.get(m)
            measured = lambda col: ratio(get(summary, m, fast, col), get(summary, m, ours, col))
            if th is None and not_measured(summary, m, fast):
                continue  # neither a claim nor a measurement to set beside it
            r = dict(scenario=scenario, model=m)
            r["thesis_speedup_fast"] = th["fast_avg"] / th["rssca_avg"] if th else np.nan
            r["speedup_fast"] = measured("avg_ms")
            r["thesis_worst_fast"] = th["fast_worst"] / th["rssca_worst"] if th else np.nan
            r["worst_fast"] = measured("worst_ms")
            if scenario == "shoot":  # the thesis reports memory for the shoot models only
                r["thesis_memory_fast"] = th["fast_mb"] / th["rssca_mb"] if th else np.nan
                r["memory_fast"] = ratio(memget(m, fast), memget(m, ours))
            rows.append(r)
    return pd.DataFrame(rows)


def not_measured(summary, model, method):
    return not np.isfinite(get(summary, model, method, "avg_ms"))


def table_ratios(runs, models=None):
    """Every other method against the thesis' RSS-CA, per model, on one frame set (or the drop):
    average time, worst time and (with models: memory_of_set) memory over RSS-CA's."""
    s = cell_summary(runs)
    mem = models.set_index(["model", "method"])["memory_bytes"] if models is not None else None
    rows = []
    for m in model_order(s["model"]):
        for me in method_order(s["method"]):
            if me == thesis.METHOD:
                continue
            r = dict(model=m, method=me,
                     time_ratio=ratio(get(s, m, me, "avg_ms"), get(s, m, thesis.METHOD, "avg_ms")),
                     worst_ratio=ratio(get(s, m, me, "worst_ms"), get(s, m, thesis.METHOD, "worst_ms")))
            if mem is not None:
                r["memory_ratio"] = ratio(mem.get((m, me), np.nan), mem.get((m, thesis.METHOD), np.nan))
            rows.append(r)
    return pd.DataFrame(rows)


def table_frame_sets(shoot):
    """What each shoot frame set does to each method, over the models: cells run, queries,
    answers not correct, the mean of the cells' average times, the worst query, and the largest
    slow-down against the thesis' frame set (a model's average time here over its time there)
    with the model it happens on (none on the thesis' set itself)."""
    s = cell_summary(shoot)
    s = s[s["status"] == "ok"]
    ts = thesis_set(shoot)
    base = of_set(s, ts).set_index(["model", "method"])["avg_ms"]
    rows = []
    for fs in frame_set_order(s["frame_set"]):
        for me in method_order(s["method"]):
            c = s[(s["frame_set"] == fs) & (s["method"] == me)]
            if c.empty:
                continue
            slow = c["avg_ms"].to_numpy() / np.array([base.get((m, me), np.nan) for m in c["model"]])
            judged = fs != ts and np.isfinite(slow).any()
            short = pd.Series([t for t in c["coverage"] if t], dtype=str).value_counts(sort=False)
            rows.append(dict(frame_set=fs, method=me, models=len(c), frames=int(c["frames"].sum()),
                             not_correct=int((c["frames"] - c["correct"]).sum()),
                             avg_ms=c["avg_ms"].mean(), worst_ms=c["worst_ms"].max(),
                             slowdown_max=np.nanmax(slow) if judged else np.nan,
                             slowdown_model=thesis.pretty(c["model"].iloc[int(np.nanargmax(slow))]) if judged else "",
                             coverage=", ".join(f"{t} on {n} of {len(c)} models" for t, n in short.items())))
    return pd.DataFrame(rows)


def table_accuracy(runs):
    """Per model and method: verdict counts against the reference, and the time-of-contact
    error |t_c - t_thr| (median and largest over the answers that have one)."""
    s = cell_summary(runs)
    cols = (["model", "method", "status", "frames", "contacts"] + VERDICTS[:-2] + ["toc_err_median", "toc_err_max",
                                                                                  "coverage"])
    for c in cols:
        if c not in s.columns:
            s[c] = np.nan
    return s[cols]


def table_stability(stability):
    """Cases by methods: the verdict of each method on each case."""
    if stability is None:
        return None
    m = stability.pivot_table(index="case", columns="method", values="verdict", aggfunc="first")
    return m[method_order(stability["method"])]


# ---------------------------------------------------------------- formatting
INT_COLUMNS = {"frame", "base_collide", "new_collide", "frames", "colliding", "contacts", "triangles", "pieces", "thesis_triangles", "thesis_hulls",
               "correct", "missed", "false_contact", "early", "late", "gave_up", "not_applicable", "error", "models",
               "not_correct"}


def three_significant(x):
    """|x| >= 1 to about three significant digits (no decimals from 100 up); shared by the
    tables and the paper's numbers, which differ only below 1."""
    ax = abs(x)
    if ax >= 100:
        return f"{x:.0f}"
    if ax >= 10:
        return f"{x:.1f}"
    return f"{x:.2f}"


def fmt(x, integer=False):
    """A number as a table shows it: integers plainly, others to 3 significant digits."""
    if isinstance(x, str):
        return x
    if isinstance(x, (bool, np.bool_)):
        return "yes" if x else "no"
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return ""
    if integer or isinstance(x, (int, np.integer)):
        return f"{int(round(x)):d}"
    ax = abs(x)
    if ax != 0 and (ax < 1e-3 or ax >= 1e6):
        return f"{x:.2e}"
    if ax >= 1:
        return three_significant(x)
    return f"{x:.3f}"


def tex_escape(s):
    return (str(s).replace("\\", r"\textbackslash{}").replace("_", r"\_").replace("%", r"\%")
            .replace("&", r"\&").replace("#", r"\#"))


def formatted(df, na_rows=True):
    """Strings for a table: NaN empty; a not-applicable cell 'n/a'."""
    out = pd.DataFrame(index=df.index)
    for c in df.columns:
        if c in ("model",):
            out[c] = df[c].map(thesis.pretty)
        else:
            out[c] = df[c].map(lambda x, i=(c in INT_COLUMNS): fmt(x, i))
    if na_rows and "status" in df.columns:
        na = df["status"] != "ok"
        for c in out.columns:
            if c not in ("model", "method", "status", "coverage"):
                out.loc[na, c] = out.loc[na, c].where(out.loc[na, c] != "", NA) if c != "frames" else "0"
    return out


def to_markdown(df, headers):
    h = [headers.get(c, c) for c in df.columns]
    lines = ["| " + " | ".join(h) + " |", "|" + "|".join("---" for _ in h) + "|"]
    for _, r in df.iterrows():
        lines.append("| " + " | ".join(str(v) for v in r) + " |")
    return "\n".join(lines) + "\n"


def to_latex(df, headers):
    """A booktabs tabular (no float: the paper wraps it)."""
    align = "ll" + "r" * (len(df.columns) - 2) if len(df.columns) > 2 else "l" * len(df.columns)
    h = [headers.get(c, tex_escape(c)) for c in df.columns]
    lines = [r"\begin{tabular}{%s}" % align, r"\toprule", " & ".join(h) + r" \\", r"\midrule"]
    # rows grouped by their first column (model, frame set or scenario): named once, a gap between groups
    group = df.columns[0] if len(df.columns) and df.columns[0] in ("model", "frame_set", "scenario") else None
    prev = None
    for _, r in df.iterrows():
        cells = [tex_escape(v) for v in r]
        if group is not None:
            if r[group] == prev:
                cells[0] = ""
            elif prev is not None:
                lines.append(r"\addlinespace[2pt]")
            prev = r[group]
        lines.append(" & ".join(cells) + r" \\")
    lines += [r"\bottomrule", r"\end{tabular}"]
    return "\n".join(lines) + "\n"


HEADERS = {"model": "model", "method": "method", "status": "status", "frames": "queries", "frame_set": "frame set",
           "colliding": "contacts", "avg_ms": "avg ms", "worst_ms": "worst ms", "iterations": "iterations", "thesis_avg_ms": "thesis avg", "thesis_worst_ms": "thesis worst",
           "triangles": "triangles", "memory_mb": "MB", "bytes_per_triangle": "B/tri", "build_ms": "build ms",
           "fast_applicable": "FAST-like", "pieces": "pieces", "decomposition_s": "decomp. s",
           "thesis_triangles": "thesis tri.", "thesis_hulls": "thesis hulls",
           "triangles_per_piece": "tri/piece", "thesis_triangles_per_hull": "thesis tri/hull",
           "scenario": "scenario",
           "thesis_speedup_fast": "thesis time", "speedup_fast": "time",
           "thesis_worst_fast": "thesis worst", "worst_fast": "worst",
           "thesis_memory_fast": "thesis mem.", "memory_fast": "mem.",
           "time_ratio": "time / RSS-CA", "worst_ratio": "worst / RSS-CA", "memory_ratio": "mem. / RSS-CA",
           "models": "models", "not_correct": "not correct", "slowdown_max": "largest slow-down",
           "slowdown_model": "on", "coverage": "note",
           "contacts": "ref. contacts", "correct": "correct", "missed": "missed", "false_contact": "false",
           "early": "early", "late": "late", "gave_up": "gave up", "toc_err_median": "med. err",
           "toc_err_max": "max err"}
TEX_HEADERS = {k: tex_escape(v) for k, v in HEADERS.items()}
TEX_HEADERS.update({"avg_ms": "avg (ms)", "worst_ms": "worst (ms)", "memory_mb": "MB",
                    "toc_err_median": r"median $|t_c-t_\mathrm{thr}|$", "toc_err_max": r"max $|t_c-t_\mathrm{thr}|$"})


def write_table(df, out_dir, name, drop_columns=("status",)):
    """NAME.md, NAME.tex and NAME.csv; a note column only when some row has a note."""
    os.makedirs(out_dir, exist_ok=True)
    f = formatted(df)
    if "coverage" in df.columns and not (df["coverage"].fillna("") != "").any():
        drop_columns = tuple(drop_columns) + ("coverage",)
    f = f.drop(columns=[c for c in drop_columns if c in f.columns])
    with open(os.path.join(out_dir, name + ".md"), "w") as fh:
        fh.write(to_markdown(f, HEADERS))
    with open(os.path.join(out_dir, name + ".tex"), "w") as fh:
        fh.write(to_latex(f, TEX_HEADERS))
    df.to_csv(os.path.join(out_dir, name + ".csv"), index=False)
    return [name + ".md", name + ".tex", name + ".csv"]


def write_all(res, out_dir):
    """Every table the results allow; returns {name: DataFrame}; prints a note for each one skipped.
    The thesis' tables (4.1a, 4.1b, claims) are on its frame set; time, accuracy and ratios per set."""
    made = {}
    ts = thesis_set(res.shoot)
    for fs in shoot_sets(res.shoot):
        runs = of_set(res.shoot, fs)
        name = "table4_1a_time" if fs == ts else f"time_{fs}"
        made[name] = table_time(runs, {**thesis.SHOOT, **thesis.NONMANIFOLD} if fs == ts else None)
        made[f"accuracy_{fs}"] = table_accuracy(runs)
        made[f"ratios_{fs}"] = table_ratios(runs, memory_of_set(res.models, fs))
    made["table4_1b_memory"] = table_memory(memory_of_set(res.models, ts))
    made["frame_sets"] = table_frame_sets(res.shoot)
    if res.drop is not None:
        made["table4_2_drop"] = table_time(res.drop, thesis.DROP)
        made["accuracy_drop"] = table_accuracy(res.drop)
        made["ratios_drop"] = table_ratios(res.drop)
    else:
        print("analysis: note: drop.csv absent; Table 4.2 skipped")
    made["table4_3_pieces"] = table_pieces(res.models, res.pieces)
    if res.pieces is None:
        print("analysis: note: fast-pieces.csv absent; Table 4.3's pieces column left empty")
    made["claims"] = table_claims(of_set(res.shoot, ts), memory_of_set(res.models, ts), res.drop)
    st = table_stability(res.stability)
    if st is not None:
        made["stability"] = st.reset_index()
    else:
        print("analysis: note: stability.csv absent; the stability matrix is skipped")
    for name, df in made.items():
        write_table(df, out_dir, name)
    return made

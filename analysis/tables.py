"""The tables: each a DataFrame of numbers (tested against hand computations), written as
Markdown and LaTeX into results/tables/ by write_all()."""
import math
import os

import numpy as np
import pandas as pd

from . import thesis
from .load import VERDICTS, method_order, model_order

NA = "n/a"


# ---------------------------------------------------------------- summaries
def cell_summary(runs):
    """One row per (model, method) of a shoot/drop CSV: status, frames, colliding answers,
    average and worst time (ms), iterations, verdict counts, time-of-contact error."""
    rows = []
    for (model, method), cell in runs.groupby(["model", "method"], sort=False):
        ran = cell[cell["frame"] >= 0]
        r = dict(model=model, method=method)
        if ran.empty:
            r.update(status=cell["verdict"].iloc[0], note=cell["note"].iloc[0], frames=0)
            rows.append(r)
            continue
        t_ms = ran["time_us"] / 1000.0
        it = ran["iterations"].where(ran["iterations"] >= 0)
        err = ran["toc_error"].abs().dropna()
        r.update(status="ok", note="", frames=len(ran), colliding=int(ran["collide"].sum()),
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
    return _ordered(df)


def _ordered(df):
    mo = model_order(df["model"]) if len(df) else []
    me = method_order(df["method"]) if len(df) else []
    df = df.assign(_a=df["model"].map({m: i for i, m in enumerate(mo)}),
                   _b=df["method"].map({m: i for i, m in enumerate(me)}))
    return df.sort_values(["_a", "_b"]).drop(columns=["_a", "_b"]).reset_index(drop=True)


def get(summary, model, method, column):
    """A value of a summary, NaN when the cell is missing or did not run."""
    s = summary[(summary["model"] == model) & (summary["method"] == method)]
    if s.empty or column not in s.columns:
        return np.nan
    return s[column].iloc[0]


# ---------------------------------------------------------------- the tables
def table_time(runs, claims=None):
    """Thesis Table 4.1 (a) (shoot) or 4.2 (drop): per model and method, queries, colliding
    answers, average and worst time per query in ms, mean CA iterations, and the thesis'
    average and worst (ms) where it reports them (claims: thesis.SHOOT or thesis.DROP)."""
    s = cell_summary(runs)
    for c in ["colliding", "avg_ms", "worst_ms", "iterations"]:
        if c not in s.columns:
            s[c] = np.nan
    claims = claims if claims is not None else {}
    th = lambda r, k: claims.get(r["model"], {}).get(f"{r['method']}_{k}", np.nan)
    s["thesis_avg_ms"] = s.apply(lambda r: th(r, "avg"), axis=1)
    s["thesis_worst_ms"] = s.apply(lambda r: th(r, "worst"), axis=1)
    return s[["model", "method", "status", "frames", "colliding", "avg_ms", "worst_ms", "iterations",
              "thesis_avg_ms", "thesis_worst_ms"]]


def table_memory(models):
    """Thesis Table 4.1 (b): memory (MB = 10^6 bytes) per model and method, with bytes per
    triangle and build time."""
    df = models.copy()
    df["memory_mb"] = df["memory_bytes"] / 1e6
    return _ordered(df[["model", "method", "triangles", "status", "memory_mb", "bytes_per_triangle", "build_ms"]])


def table_pieces(models, pieces):
    """Thesis Table 4.3: triangles and the FAST-like's convex pieces per model (pieces empty
    when results/fast-pieces.csv is absent), beside the thesis' counts."""
    tri = models.groupby("model", sort=False)["triangles"].first()
    fast = models[models["method"] == "fast"].set_index("model")
    rows = []
    for m in model_order(tri.index):
        th = thesis.SHOOT.get(m, {})
        r = dict(model=m, triangles=int(tri[m]),
                 fast_applicable=(m in fast.index and fast.loc[m, "status"] == "ok"),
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
    """The thesis' claims beside this suite's ratios. Speed-up X/RSS-CA = X's average time
    over RSS-CA's (above 1: RSS-CA is faster); memory ratio likewise."""
    s = cell_summary(shoot)
    mem = models.set_index(["model", "method"])["memory_bytes"]
    memget = lambda m, me: mem.get((m, me), np.nan)
    rows = []
    scenarios = [("shoot", s, thesis.SHOOT)] + ([("drop", cell_summary(drop), thesis.DROP)] if drop is not None else [])
    for scenario, summary, claims in scenarios:
        for m in model_order(summary["model"]):
            th = claims.get(m)
            measured = lambda me, col: ratio(get(summary, m, me, col), get(summary, m, "rssca", col))
            r = dict(scenario=scenario, model=m)
            r["thesis_speedup_fast"] = th["fast_avg"] / th["rssca_avg"] if th else np.nan
            r["speedup_fast"] = measured("fast", "avg_ms")
            r["thesis_worst_fast"] = th["fast_worst"] / th["rssca_worst"] if th else np.nan
            r["worst_fast"] = measured("fast", "worst_ms")
            if scenario == "shoot":  # the thesis reports memory for the shoot models only
                r["thesis_memory_fast"] = th["fast_mb"] / th["rssca_mb"] if th else np.nan
                r["memory_fast"] = ratio(memget(m, "fast"), memget(m, "rssca"))
            r["speedup_fcl"] = measured("fcl", "avg_ms")
            r["speedup_fcl_oriented"] = measured("fcl-oriented", "avg_ms")
            if scenario == "shoot":
                r["memory_fcl"] = ratio(memget(m, "fcl"), memget(m, "rssca"))
            rows.append(r)
    return pd.DataFrame(rows)


def table_accuracy(runs):
    """Per model and method: verdict counts against the reference, and the time-of-contact
    error |t_c - t_thr| (median and largest over the answers that have one)."""
    s = cell_summary(runs)
    cols = ["model", "method", "status", "frames", "contacts"] + VERDICTS[:-2] + ["toc_err_median", "toc_err_max"]
    for c in cols:
        if c not in s.columns:
            s[c] = np.nan
    return s[cols]


def table_stability(stability):
    """Cases by methods: the verdict of each method on each case."""
    if stability is None:
        return None
    return stability.pivot_table(index="case", columns="method", values="verdict", aggfunc="first")


# ---------------------------------------------------------------- formatting
INT_COLUMNS = {"frames", "colliding", "contacts", "triangles", "pieces", "thesis_triangles", "thesis_hulls",
               "correct", "missed", "false_contact", "early", "late", "gave_up", "not_applicable", "error"}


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
            if c not in ("model", "method", "status"):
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
    prev = None
    for _, r in df.iterrows():
        cells = [tex_escape(v) for v in r]
        if "model" in df.columns:
            i = list(df.columns).index("model")
            if r["model"] == prev:
                cells[i] = ""
            elif prev is not None:
                lines.append(r"\addlinespace[2pt]")
            prev = r["model"]
        lines.append(" & ".join(cells) + r" \\")
    lines += [r"\bottomrule", r"\end{tabular}"]
    return "\n".join(lines) + "\n"


HEADERS = {"model": "model", "method": "method", "status": "status", "frames": "queries",
           "colliding": "contacts", "avg_ms": "avg ms", "worst_ms": "worst ms", "iterations": "iterations", "thesis_avg_ms": "thesis avg", "thesis_worst_ms": "thesis worst",
           "triangles": "triangles", "memory_mb": "MB", "bytes_per_triangle": "B/tri", "build_ms": "build ms",
           "fast_applicable": "FAST-like", "pieces": "pieces", "decomposition_s": "decomp. s",
           "thesis_triangles": "thesis tri.", "thesis_hulls": "thesis hulls",
           "triangles_per_piece": "tri/piece", "thesis_triangles_per_hull": "thesis tri/hull",
           "scenario": "scenario",
           "thesis_speedup_fast": "thesis FAST/RSS-CA", "speedup_fast": "FAST/RSS-CA",
           "thesis_worst_fast": "thesis worst", "worst_fast": "worst",
           "thesis_memory_fast": "thesis mem.", "memory_fast": "mem.",
           "speedup_fcl": "FCL/RSS-CA", "speedup_fcl_oriented": "FCL-or./RSS-CA", "memory_fcl": "FCL mem.",
           "contacts": "ref. contacts", "correct": "correct", "missed": "missed", "false_contact": "false",
           "early": "early", "late": "late", "gave_up": "gave up", "toc_err_median": "med. err",
           "toc_err_max": "max err"}
TEX_HEADERS = {k: tex_escape(v) for k, v in HEADERS.items()}
TEX_HEADERS.update({"avg_ms": "avg (ms)", "worst_ms": "worst (ms)", "memory_mb": "MB",
                    "toc_err_median": r"median $|t_c-t_\mathrm{thr}|$", "toc_err_max": r"max $|t_c-t_\mathrm{thr}|$"})


def write_table(df, out_dir, name, drop_columns=("status",)):
    os.makedirs(out_dir, exist_ok=True)
    f = formatted(df)
    f = f.drop(columns=[c for c in drop_columns if c in f.columns])
    with open(os.path.join(out_dir, name + ".md"), "w") as fh:
        fh.write(to_markdown(f, HEADERS))
    with open(os.path.join(out_dir, name + ".tex"), "w") as fh:
        fh.write(to_latex(f, TEX_HEADERS))
    df.to_csv(os.path.join(out_dir, name + ".csv"), index=False)
    return [name + ".md", name + ".tex", name + ".csv"]


def write_all(res, out_dir):
    """Every table the results allow; returns {name: DataFrame}; prints a note for each one skipped."""
    made = {}
    made["table4_1a_time"] = table_time(res.shoot, {**thesis.SHOOT, **thesis.NONMANIFOLD})
    made["table4_1b_memory"] = table_memory(res.models)
    if res.drop is not None:
        made["table4_2_drop"] = table_time(res.drop, thesis.DROP)
    else:
        print("analysis: note: drop.csv absent; Table 4.2 skipped")
    made["table4_3_pieces"] = table_pieces(res.models, res.pieces)
    if res.pieces is None:
        print("analysis: note: fast-pieces.csv absent; Table 4.3's pieces column left empty")
    made["claims"] = table_claims(res.shoot, res.models, res.drop)
    made["accuracy_shoot"] = table_accuracy(res.shoot)
    if res.drop is not None:
        made["accuracy_drop"] = table_accuracy(res.drop)
    st = table_stability(res.stability)
    if st is not None:
        made["stability"] = st.reset_index()
    else:
        print("analysis: note: stability.csv absent; the stability matrix is skipped")
    for name, df in made.items():
        write_table(df, out_dir, name)
    return made

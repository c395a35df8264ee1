"""paper/numbers.tex: one \\newcommand per number the paper's text uses, computed from the
results (and the thesis' reported values, from thesis.py), so the text cannot drift from them."""
import math
import os
import re

import numpy as np

from . import tables, thesis

KNOWN_MODELS = ["torusknot.obj", "armadillo.obj", "bunny.ply", "bunny-closed.obj", "golf.obj", "teapot.obj",
                "dragon.ply", "car.stl"]
# The shoot frame sets of scenario.md: their macros exist (n/a) even when a run lacks the set.
KNOWN_SETS = ["shoot-1", "shoot-2", "shoot-3", "shoot-4"]
DIGITS = ["Zero", "One", "Two", "Three", "Four", "Five", "Six", "Seven", "Eight", "Nine"]


def cs(name):
    """A macro-name part (letters only): 'bunny-closed.obj' -> 'BunnyClosed', 'fcl-oriented' ->
    'FclOriented', 'shoot-3' -> 'ShootThree' (digits spelt out)."""
    name = name.rsplit(".", 1)[0] if "." in name else name
    name = re.sub(r"[0-9]", lambda d: "-" + DIGITS[int(d.group())] + "-", name)
    return "".join(p[:1].upper() + p[1:].lower() for p in re.split(r"[^A-Za-z]+", name) if p)


def num(x, kind="g"):
    """A number for the text: 'n/a' when missing; ratios and times to 3 significant digits."""
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "n/a"
    if kind == "int":
        return f"{int(round(x)):d}"
    if kind == "pct":
        return f"{100 * x:.0f}"
    if kind == "e":
        return f"{x:.1e}".replace("e-0", "e-").replace("e-", r"\times 10^{-") + "}" if x else "0"
    ax = abs(x)
    if ax >= 1:
        return tables.three_significant(x)
    if ax >= 0.01:
        return f"{x:.3f}"
    return f"{x:.2g}"


def tex_text(s):
    return tables.tex_escape(s)


class Macros:
    def __init__(self):
        self.items = {}

    def __setitem__(self, name, value):
        assert re.fullmatch(r"[A-Za-z]+", name), name
        assert name not in self.items, f"macro {name} defined twice"
        self.items[name] = value

    def tex(self):
        out = ["% Written by analysis/numbers.py from the results CSVs. Do not edit.\n"]
        for k, v in self.items.items():
            if isinstance(v, bool):
                out.append(f"\\newif\\if{k}\\{k}{'true' if v else 'false'}\n")
            else:
                out.append(f"\\newcommand{{\\{k}}}{{{v}}}\n")
        return "".join(out)


def machine_macros(M, m):
    M["MachineCPU"] = tex_text(m.get("cpu", "n/a"))
    M["MachineCores"] = num(m.get("cores", float("nan")), "int")
    M["MachineMemoryGB"] = num(m.get("memory_bytes", float("nan")) / 2 ** 30)
    M["MachineOS"] = tex_text(m.get("os", "n/a"))
    M["MachineKernel"] = tex_text(m.get("kernel", "n/a"))
    M["MachineCompiler"] = tex_text(m.get("compiler", "n/a"))
    lto = " with link-time optimisation" if m.get("link_time_optimisation") == "ON" else ""
    M["MachineFlags"] = tex_text(m.get("cxx_flags_release", "n/a") + lto)
    M["MachineDate"] = tex_text(m.get("date", "n/a"))
    changed = m.get("local_changes") or []
    modified = (" (modified: " + ", ".join(changed) + ")" if 0 < len(changed) <= 3 else " (modified)")
    M["MachineCommit"] = tex_text(str(m.get("commit", "n/a"))[:10] + (modified if m.get("commit_dirty") else ""))
    M["MachineCommand"] = tex_text(m.get("command", "n/a"))
    M["FclVersion"] = tex_text(m.get("packages", {}).get("libfcl-dev", "n/a"))
    M["ThesisMachine"] = tex_text(thesis.MACHINE)


def cell_macros(M, prefix, summary, models, methods):
    """PREFIX{AvgMs,WorstMs,Frames,Correct,Missed,Early,Late,Contacts}METHODMODEL of one frame set
    (or the drop), n/a where the cell did not run."""
    for mo in models:
        for me in methods:
            g = lambda c: tables.get(summary, mo, me, c) if summary is not None else float("nan")
            k = cs(me) + cs(mo)
            for name, col, kind in [("AvgMs", "avg_ms", "g"), ("WorstMs", "worst_ms", "g"), ("Frames", "frames", "int"),
                                    ("Correct", "correct", "int"), ("Missed", "missed", "int"),
                                    ("Early", "early", "int"), ("Late", "late", "int"), ("Contacts", "contacts", "int")]:
                M[f"{prefix}{name}{k}"] = num(g(col), kind)


def ratio_macros(M, prefix, ratios, models, methods):
    """Every method over RSS-CA on one frame set (or the drop), per model and as a range over
    the models: PREFIX{Speedup,WorstRatio,MemRatio}METHOD{MODEL,Min,Max}."""
    for me in methods:
        if me == thesis.METHOD:
            continue
        r = ratios[ratios["method"] == me].set_index("model") if ratios is not None and len(ratios) else None
        for name, col in [("Speedup", "time_ratio"), ("WorstRatio", "worst_ratio"), ("MemRatio", "memory_ratio")]:
            have = r is not None and col in r.columns
            for mo in models:
                M[f"{prefix}{name}{cs(me)}{cs(mo)}"] = num(r.loc[mo, col]) if have and mo in r.index else "n/a"
            v = r[col].dropna() if have else []
            M[f"{prefix}{name}{cs(me)}Min"] = num(v.min() if len(v) else np.nan)
            M[f"{prefix}{name}{cs(me)}Max"] = num(v.max() if len(v) else np.nan)


def over_fast_macros(M, summary, models, methods):
    """Each method's average time over the FAST-like's, per model, on one frame set:
    METHODOverFastMODEL (RSS-CA-ToC's target is at most 0.5 on every closed model); n/a where
    either did not run."""
    for me in methods:
        if me == thesis.FAST_METHOD:
            continue
        for mo in models:
            t = tables.ratio(tables.get(summary, mo, me, "avg_ms"), tables.get(summary, mo, thesis.FAST_METHOD, "avg_ms"))
            M[f"{cs(me)}OverFast{cs(mo)}"] = num(t)


def frame_set_macros(M, sets_table, sets, methods):
    """What each shoot frame set does to each method, over the models (tables.table_frame_sets):
    SET{METHOD}{Models,Frames,NotCorrect,AvgMs,WorstMs,SlowdownMax,SlowdownModel}."""
    t = sets_table.set_index(["frame_set", "method"]) if len(sets_table) else None
    for fs in sets:
        for me in methods:
            have = t is not None and (fs, me) in t.index
            g = lambda c: t.loc[(fs, me), c] if have else float("nan")
            k = cs(fs) + cs(me)
            M[f"{k}Models"] = num(g("models"), "int")
            M[f"{k}Frames"] = num(g("frames"), "int")
            M[f"{k}NotCorrect"] = num(g("not_correct"), "int")
            M[f"{k}AvgMs"] = num(g("avg_ms"))
            M[f"{k}WorstMs"] = num(g("worst_ms"))
            M[f"{k}SlowdownMax"] = num(g("slowdown_max"))
            M[f"{k}SlowdownModel"] = tex_text(thesis.pretty(g("slowdown_model"))) if have and g("slowdown_model") else "n/a"
            M[f"{k}Note"] = (tex_text(g("coverage")) or "every frame") if have else "n/a"


def total_macros(M, prefix, summary, methods):
    """PREFIXTotalMETHOD{Frames,Contacts,Correct,...}: a method's answers summed over the models."""
    for me in methods:
        r = summary[(summary["method"] == me) & (summary["status"] == "ok")] if summary is not None else None
        tot = lambda c: r[c].sum() if r is not None and c in r.columns and len(r) else float("nan")
        k = f"{prefix}Total{cs(me)}"
        M[f"{k}Frames"] = num(tot("frames"), "int")
        M[f"{k}Contacts"] = num(tot("contacts"), "int")
        M[f"{k}Correct"] = num(tot("correct"), "int")
        M[f"{k}Missed"] = num(tot("missed"), "int")
        M[f"{k}Early"] = num(tot("early"), "int")
        M[f"{k}Late"] = num(tot("late"), "int")
        M[f"{k}False"] = num(tot("false_contact"), "int")
        M[f"{k}NotCorrect"] = num(tot("frames") - tot("correct"), "int")
        M[f"{k}MissedPct"] = num(tot("missed") / tot("contacts") if tot("contacts") else float("nan"), "pct")
        M[f"{k}Models"] = num(len(r) if r is not None else float("nan"), "int")
        have = r is not None and len(r)
        M[f"{prefix}MaxTocErr{cs(me)}"] = num(r["toc_err_max"].max() if have else float("nan"), "e")
        M[f"{prefix}MedianTocErr{cs(me)}"] = num(r["toc_err_median"].median() if have else float("nan"), "e")
        M[f"{prefix}MaxDistance{cs(me)}"] = num(r["distance_max"].max() if have else float("nan"))


def thesis_macros(M):
    """The thesis' own numbers (thesis.py), which do not depend on what ran here."""
    for mo, th in list(thesis.SHOOT.items()) + list(thesis.NONMANIFOLD.items()):
        for key in ["rssca_avg", "rssca_worst", "fast_avg", "fast_worst", "rssca_mb", "fast_mb", "triangles", "hulls"]:
            if key in th:
                M[f"Thesis{cs(key)}{cs(mo)}"] = num(th[key], "int" if key in ("triangles", "hulls") else "g")
    for mo, th in thesis.DROP.items():
        for key in ["rssca_avg", "rssca_worst", "fast_avg", "fast_worst"]:
            M[f"ThesisDrop{cs(key)}{cs(mo)}"] = num(th[key])
        M[f"ThesisDropSpeedupFast{cs(mo)}"] = num(th["fast_avg"] / th["rssca_avg"])
    for mo, th in thesis.SHOOT.items():
        M[f"ThesisSpeedupFast{cs(mo)}"] = num(th["fast_avg"] / th["rssca_avg"])
        M[f"ThesisMemRatioFast{cs(mo)}"] = num(th["fast_mb"] / th["rssca_mb"])
    M["ThesisSpeedupMin"], M["ThesisSpeedupMax"] = num(thesis.SPEEDUP_RANGE[0]), num(thesis.SPEEDUP_RANGE[1])
    M["ThesisMemMin"], M["ThesisMemMax"] = num(thesis.MEMORY_RANGE[0]), num(thesis.MEMORY_RANGE[1])


def claims_macros(M, claims):
    """The FAST-like against RSS-CA where the thesis claims a range: how many closed models and
    how many fall in the thesis' ranges (the per-model ratios are ratio_macros')."""
    cl = claims[claims["scenario"] == "shoot"]
    sf = cl["speedup_fast"].dropna()
    M["NFastModels"] = num(len(sf), "int")
    M["NFastFaster"] = num(int((sf < 1).sum()), "int")
    M["FastFasterMin"] = num(1 / sf.max() if len(sf) else np.nan)
    M["FastFasterMax"] = num(1 / sf.min() if len(sf) else np.nan)
    mf = cl["memory_fast"].dropna()
    M["NMemInThesisRange"] = num(int(((mf >= thesis.MEMORY_RANGE[0]) & (mf <= thesis.MEMORY_RANGE[1])).sum()), "int")
    M["NSpeedupInThesisRange"] = num(int(((sf >= thesis.SPEEDUP_RANGE[0]) & (sf <= thesis.SPEEDUP_RANGE[1])).sum()), "int")


def stage_macros(M, prefix, runs):
    """PREFIXStage{One,Two,Three}Pct: the share of the thesis' RSS-CA queries each stage settled."""
    from .figures import settled_stage
    st = settled_stage(runs) if runs is not None else None
    for i, w in [(1, "One"), (2, "Two"), (3, "Three")]:
        M[f"{prefix}Stage{w}Pct"] = num((st["stage"] == i).mean() if st is not None and len(st) else float("nan"), "pct")


def ablation_macros(M, sweep, methods, sets):
    """Per method and frame set of the sweep's ablations (figures.ablation_table): \\ifhaveAblationMETHODSET,
    AblationMETHODSET{Models,DefaultsMs,MaxRatio,MaxSetting,MaxModel,MinRatio,MinSetting,MinModel}: the
    models, the defaults' mean time over them, and the setting and model of the largest and the
    smallest time over the defaults' (above 1: slower without the technique)."""
    from .figures import ablation_methods, ablation_table
    for fs in sets:
        of = tables.of_set(sweep, fs) if sweep is not None else None
        ablated = ablation_methods(of) if of is not None and len(of) else []
        for me in methods:
            k = f"Ablation{cs(me)}{cs(fs)}"
            g = ablation_table(of, me) if me in ablated else None
            have = g is not None and "defaults" in g.index and len(g.index) > 1
            M[f"have{k}"] = bool(have)
            ratio = g.drop(index="defaults") / g.loc["defaults"] if have else None
            stacked = ratio.stack().dropna() if have else []
            M[f"{k}Models"] = tex_text(", ".join(thesis.pretty(m) for m in g.columns)) if have else "n/a"
            M[f"{k}DefaultsMs"] = num(g.loc["defaults"].mean()) if have else "n/a"
            for name, pick in [("Max", "idxmax"), ("Min", "idxmin")]:
                at = getattr(stacked, pick)() if len(stacked) else None
                M[f"{k}{name}Ratio"] = num(stacked[at]) if at is not None else "n/a"
                M[f"{k}{name}Setting"] = tex_text(at[0]) if at is not None else "n/a"
                M[f"{k}{name}Model"] = tex_text(thesis.pretty(at[1])) if at is not None else "n/a"


def compute(res, results_dir_tex):
    """Every macro. Shoot macros without a set name are the thesis' frame set's (shoot-1);
    per-set ones carry the set (ShootThree...). Every registered method gets the same macros."""
    M = Macros()
    M["resultsdir"] = results_dir_tex
    machine_macros(M, res.machine)
    methods = res.methods.order(list(res.methods.names) + list(res.shoot["method"]))
    models_present = list(dict.fromkeys(res.models["model"]))
    all_models = KNOWN_MODELS + [x for x in models_present if x not in KNOWN_MODELS]
    sets = tables.shoot_sets(res.shoot)
    ts = tables.thesis_set(res.shoot)
    M["NModels"] = num(len(models_present), "int")
    M["ThesisSet"] = tex_text(ts)
    M["NShootSets"] = num(len(sets), "int")
    M["ShootSets"] = tex_text(", ".join(sets))

    summaries = {fs: tables.cell_summary(tables.of_set(res.shoot, fs)) for fs in sets}
    drop = tables.cell_summary(res.drop) if res.drop is not None else None
    for fs in KNOWN_SETS + [x for x in sets if x not in KNOWN_SETS]:
        cell_macros(M, cs(fs), summaries.get(fs), all_models, methods)
        ran = summaries[fs][summaries[fs]["status"] == "ok"] if fs in summaries else None
        M[f"N{cs(fs)}Frames"] = num(ran["frames"].max() if ran is not None and len(ran) else np.nan, "int")
        r = tables.table_ratios(tables.of_set(res.shoot, fs), tables.memory_of_set(res.models, fs)) if fs in sets else None
        ratio_macros(M, "" if fs == ts else cs(fs), r, all_models, methods)
    M["NShootFrames"] = M.items[f"N{cs(ts)}Frames"]
    cell_macros(M, "Drop", drop, all_models, methods)
    ratio_macros(M, "Drop", tables.table_ratios(res.drop) if res.drop is not None else None, all_models, methods)
    frame_set_macros(M, tables.table_frame_sets(res.shoot), KNOWN_SETS + [x for x in sets if x not in KNOWN_SETS],
                     methods)

    mem = tables.memory_of_set(res.models, ts).set_index(["model", "method"])
    for mo in all_models:
        for me in methods:
            k = cs(me) + cs(mo)
            ok = (mo, me) in mem.index and mem.loc[(mo, me), "status"] == "ok"
            M[f"MemMB{k}"] = num(mem.loc[(mo, me), "memory_bytes"] / 1e6) if ok else "n/a"
            M[f"BytesPerTri{k}"] = num(mem.loc[(mo, me), "bytes_per_triangle"]) if ok else "n/a"
        tri = res.models.loc[res.models["model"] == mo, "triangles"]
        M[f"Triangles{cs(mo)}"] = num(tri.iloc[0], "int") if len(tri) else "n/a"

    thesis_macros(M)
    claims_macros(M, tables.table_claims(tables.of_set(res.shoot, ts), tables.memory_of_set(res.models, ts), res.drop))
    total_macros(M, "", summaries[ts], methods)
    over_fast_macros(M, summaries[ts], all_models, methods)
    total_macros(M, "Drop", drop, methods)
    stage_macros(M, "Shoot", tables.of_set(res.shoot, ts))
    stage_macros(M, "Drop", res.drop)

    M["havedrop"] = res.drop is not None
    M["havepieces"] = res.pieces is not None
    M["havesweep"] = res.sweep is not None
    sweep_sets = tables.shoot_sets(res.sweep) if res.sweep is not None else []
    ablation_macros(M, res.sweep, methods, KNOWN_SETS + [x for x in sweep_sets if x not in KNOWN_SETS])
    M["havestability"] = res.stability is not None
    M["havescaling"] = res.scaling is not None
    for me in methods:  # \ifhaveMETHOD: the method has rows (the paper declares the ones it guards)
        M[f"have{cs(me)}"] = bool((res.shoot["method"] == me).any())
    for fs in KNOWN_SETS + [x for x in sets if x not in KNOWN_SETS]:
        M[f"have{cs(fs)}"] = fs in sets
    M["haveOtherSets"] = len(sets) > 1
    return M


def write(res, path, results_dir):
    rel = os.path.relpath(os.path.abspath(results_dir), os.path.dirname(os.path.abspath(path)))
    M = compute(res, rel)
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "w") as f:
        f.write(M.tex())
    return M

"""paper/numbers.tex: one \\newcommand per number the paper's text uses, computed from the
results (and the thesis' reported values, from thesis.py), so the text cannot drift from them."""
import math
import os
import re

import numpy as np

from . import tables, thesis
from .load import METHODS

KNOWN_MODELS = ["torusknot.obj", "armadillo.obj", "bunny.ply", "bunny-closed.obj", "golf.obj", "teapot.obj",
                "dragon.ply", "car.stl"]


def cs(name):
    """A macro-name part: 'bunny-closed.obj' -> 'BunnyClosed', 'fcl-oriented' -> 'FclOriented'."""
    name = name.rsplit(".", 1)[0] if "." in name else name
    return "".join(p.capitalize() for p in re.split(r"[^A-Za-z]+", name) if p)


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
        self.items[name] = value

    def tex(self):
        out = ["% Written by analysis/numbers.py from the results CSVs. Do not edit.\n"]
        for k, v in self.items.items():
            if isinstance(v, bool):
                out.append(f"\\newif\\if{k}\\{k}{'true' if v else 'false'}\n")
            else:
                out.append(f"\\newcommand{{\\{k}}}{{{v}}}\n")
        return "".join(out)


def compute(res, results_dir_tex):
    M = Macros()
    M["resultsdir"] = results_dir_tex
    m = res.machine
    M["MachineCPU"] = tex_text(m.get("cpu", "n/a"))
    M["MachineCores"] = num(m.get("cores", float("nan")), "int")
    M["MachineMemoryGB"] = num(m.get("memory_bytes", float("nan")) / 2 ** 30)
    M["MachineOS"] = tex_text(m.get("os", "n/a"))
    M["MachineKernel"] = tex_text(m.get("kernel", "n/a"))
    M["MachineCompiler"] = tex_text(m.get("compiler", "n/a"))
    M["MachineFlags"] = tex_text(m.get("cxx_flags_release", "n/a"))
    M["MachineDate"] = tex_text(m.get("date", "n/a"))
    M["MachineCommit"] = tex_text(str(m.get("commit", "n/a"))[:10] + (" (modified)" if m.get("commit_dirty") else ""))
    M["MachineCommand"] = tex_text(m.get("command", "n/a"))
    M["FclVersion"] = tex_text(m.get("packages", {}).get("libfcl-dev", "n/a"))
    M["ThesisMachine"] = tex_text(thesis.MACHINE)

    shoot = tables.cell_summary(res.shoot)
    drop = tables.cell_summary(res.drop) if res.drop is not None else None
    mem = res.models.set_index(["model", "method"])
    models_present = list(dict.fromkeys(res.models["model"]))
    all_models = KNOWN_MODELS + [x for x in models_present if x not in KNOWN_MODELS]
    M["NModels"] = num(len(models_present), "int")
    ran = shoot[shoot["status"] == "ok"]
    M["NShootFrames"] = num(ran["frames"].max() if len(ran) else float("nan"), "int")

    for sc, s in [("Shoot", shoot), ("Drop", drop)]:
        for mo in all_models:
            for me in METHODS:
                g = (lambda c: tables.get(s, mo, me, c)) if s is not None else (lambda c: float("nan"))
                k = cs(me) + cs(mo)
                M[f"{sc}AvgMs{k}"] = num(g("avg_ms"))
                M[f"{sc}WorstMs{k}"] = num(g("worst_ms"))
                M[f"{sc}Frames{k}"] = num(g("frames"), "int")
                M[f"{sc}Correct{k}"] = num(g("correct"), "int")
                M[f"{sc}Missed{k}"] = num(g("missed"), "int")
                M[f"{sc}Early{k}"] = num(g("early"), "int")
                M[f"{sc}Late{k}"] = num(g("late"), "int")
                M[f"{sc}Contacts{k}"] = num(g("contacts"), "int")
    for mo in all_models:
        for me in METHODS:
            k = cs(me) + cs(mo)
            ok = (mo, me) in mem.index and mem.loc[(mo, me), "status"] == "ok"
            M[f"MemMB{k}"] = num(mem.loc[(mo, me), "memory_bytes"] / 1e6) if ok else "n/a"
            M[f"BytesPerTri{k}"] = num(mem.loc[(mo, me), "bytes_per_triangle"]) if ok else "n/a"
        tri = res.models.loc[res.models["model"] == mo, "triangles"]
        M[f"Triangles{cs(mo)}"] = num(tri.iloc[0], "int") if len(tri) else "n/a"

    # the thesis' own numbers
    for mo, th in list(thesis.SHOOT.items()) + list(thesis.NONMANIFOLD.items()):
        for key in ["rssca_avg", "rssca_worst", "fast_avg", "fast_worst", "rssca_mb", "fast_mb", "triangles", "hulls"]:
            if key in th:
                M[f"Thesis{cs(key)}{cs(mo)}"] = num(th[key], "int" if key in ("triangles", "hulls") else "g")
    for mo, th in thesis.DROP.items():
        for key in ["rssca_avg", "rssca_worst", "fast_avg", "fast_worst"]:
            M[f"ThesisDrop{cs(key)}{cs(mo)}"] = num(th[key])
    M["ThesisSpeedupMin"], M["ThesisSpeedupMax"] = num(thesis.SPEEDUP_RANGE[0]), num(thesis.SPEEDUP_RANGE[1])
    M["ThesisMemMin"], M["ThesisMemMax"] = num(thesis.MEMORY_RANGE[0]), num(thesis.MEMORY_RANGE[1])

    # claims: ratios per model and their ranges
    claims = tables.table_claims(res.shoot, res.models, res.drop)
    cl = claims[claims["scenario"] == "shoot"].set_index("model")
    for mo in all_models:
        for col, name in [("speedup_fast", "SpeedupFast"), ("thesis_speedup_fast", "ThesisSpeedupFast"),
                          ("memory_fast", "MemRatioFast"), ("thesis_memory_fast", "ThesisMemRatioFast"),
                          ("speedup_fcl", "SpeedupFcl"), ("speedup_fcl_oriented", "SpeedupFclOriented"),
                          ("memory_fcl", "MemRatioFcl"), ("worst_fast", "WorstRatioFast")]:
            M[f"{name}{cs(mo)}"] = num(cl.loc[mo, col]) if mo in cl.index else "n/a"
    for mo, th in thesis.SHOOT.items():  # the thesis' ratios do not depend on what ran here
        M[f"ThesisSpeedupFast{cs(mo)}"] = num(th["fast_avg"] / th["rssca_avg"])
        M[f"ThesisMemRatioFast{cs(mo)}"] = num(th["fast_mb"] / th["rssca_mb"])
    sf = cl["speedup_fast"].dropna()
    M["NFastModels"] = num(len(sf), "int")
    M["NFastFaster"] = num(int((sf < 1).sum()), "int")
    M["SpeedupFastMin"], M["SpeedupFastMax"] = num(sf.min() if len(sf) else np.nan), num(sf.max() if len(sf) else np.nan)
    M["FastFasterMin"] = num(1 / sf.max() if len(sf) else np.nan)
    M["FastFasterMax"] = num(1 / sf.min() if len(sf) else np.nan)
    mf = cl["memory_fast"].dropna()
    M["MemRatioFastMin"], M["MemRatioFastMax"] = num(mf.min() if len(mf) else np.nan), num(mf.max() if len(mf) else np.nan)
    M["NMemInThesisRange"] = num(int(((mf >= thesis.MEMORY_RANGE[0]) & (mf <= thesis.MEMORY_RANGE[1])).sum()), "int")
    M["NSpeedupInThesisRange"] = num(int(((sf >= thesis.SPEEDUP_RANGE[0]) & (sf <= thesis.SPEEDUP_RANGE[1])).sum()), "int")
    for col, name in [("speedup_fcl", "SpeedupFcl"), ("speedup_fcl_oriented", "SpeedupFclOriented"),
                      ("memory_fcl", "MemRatioFcl")]:
        v = cl[col].dropna()
        M[f"{name}Min"] = num(v.min() if len(v) else np.nan)
        M[f"{name}Max"] = num(v.max() if len(v) else np.nan)
    if res.drop is not None:
        dc = claims[claims["scenario"] == "drop"].set_index("model")
        for mo in all_models:
            M[f"DropSpeedupFast{cs(mo)}"] = num(dc.loc[mo, "speedup_fast"]) if mo in dc.index else "n/a"
            M[f"DropSpeedupFclOriented{cs(mo)}"] = num(dc.loc[mo, "speedup_fcl_oriented"]) if mo in dc.index else "n/a"
            M[f"ThesisDropSpeedupFast{cs(mo)}"] = num(dc.loc[mo, "thesis_speedup_fast"]) if mo in dc.index else "n/a"
    else:
        for mo in all_models:
            M[f"DropSpeedupFast{cs(mo)}"] = M[f"DropSpeedupFclOriented{cs(mo)}"] = "n/a"
            M[f"ThesisDropSpeedupFast{cs(mo)}"] = "n/a"
    for mo, th in thesis.DROP.items():
        M[f"ThesisDropSpeedupFast{cs(mo)}"] = num(th["fast_avg"] / th["rssca_avg"])

    # accuracy totals per method over the shoot scenario
    for me in METHODS:
        r = shoot[(shoot["method"] == me) & (shoot["status"] == "ok")]
        tot = lambda c: r[c].sum() if c in r.columns and len(r) else float("nan")
        k = cs(me)
        M[f"Total{k}Frames"] = num(tot("frames"), "int")
        M[f"Total{k}Contacts"] = num(tot("contacts"), "int")
        M[f"Total{k}Correct"] = num(tot("correct"), "int")
        M[f"Total{k}Missed"] = num(tot("missed"), "int")
        M[f"Total{k}Early"] = num(tot("early"), "int")
        M[f"Total{k}Late"] = num(tot("late"), "int")
        M[f"Total{k}False"] = num(tot("false_contact"), "int")
        M[f"Total{k}NotCorrect"] = num(tot("frames") - tot("correct"), "int")
        M[f"Total{k}MissedPct"] = num(tot("missed") / tot("contacts") if tot("contacts") else float("nan"), "pct")
        M[f"Total{k}Models"] = num(len(r), "int")
        M[f"MaxTocErr{k}"] = num(r["toc_err_max"].max() if len(r) else float("nan"), "e")
        M[f"MedianTocErr{k}"] = num(r["toc_err_median"].median() if len(r) else float("nan"), "e")
        M[f"MaxDistance{k}"] = num(r["distance_max"].max() if len(r) else float("nan"))
    if drop is not None:
        for me in METHODS:
            r = drop[(drop["method"] == me) & (drop["status"] == "ok")]
            M[f"DropTotal{cs(me)}NotCorrect"] = num((r["frames"] - r["correct"]).sum() if len(r) else float("nan"), "int")
            M[f"DropTotal{cs(me)}Frames"] = num(r["frames"].sum() if len(r) else float("nan"), "int")

    # RSS-CA's stages
    from .figures import settled_stage
    st = settled_stage(res.shoot)
    for i, w in [(1, "One"), (2, "Two"), (3, "Three")]:
        M[f"ShootStage{w}Pct"] = num((st["stage"] == i).mean() if len(st) else float("nan"), "pct")
    if res.drop is not None:
        sd = settled_stage(res.drop)
        for i, w in [(1, "One"), (2, "Two"), (3, "Three")]:
            M[f"DropStage{w}Pct"] = num((sd["stage"] == i).mean() if len(sd) else float("nan"), "pct")

    M["havedrop"] = res.drop is not None
    M["havepieces"] = res.pieces is not None
    M["havesweep"] = res.sweep is not None
    M["havestability"] = res.stability is not None
    M["havescaling"] = res.scaling is not None
    return M


def write(res, path, results_dir):
    rel = os.path.relpath(os.path.abspath(results_dir), os.path.dirname(os.path.abspath(path)))
    M = compute(res, rel)
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "w") as f:
        f.write(M.tex())
    return M

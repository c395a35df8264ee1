"""The figures, each written as PNG and PDF into results/figures/."""
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import tables, thesis  # noqa: E402
from .load import frame_set_order, method_order, model_order  # noqa: E402



def save(fig, out_dir, name):
    os.makedirs(out_dir, exist_ok=True)
    paths = []
    for ext in ("png", "pdf"):
        p = os.path.join(out_dir, f"{name}.{ext}")
        # No creation date in the files: the same results give the same bytes.
        metadata = {"CreationDate": None} if ext == "pdf" else {"Software": None}
        fig.savefig(p, dpi=130 if ext == "png" else None, bbox_inches="tight", metadata=metadata)
        paths.append(p)
    plt.close(fig)
    return paths


def frames(runs, model, where, methods, out_dir):
    """Time per query of every frame, one line per method (thesis Figures 4.3 to 4.11); `where`
    is the shoot frame set or 'drop' (each drop model has its own steps), and names the file."""
    cell = runs[(runs["model"] == model) & (runs["frame"] >= 0)]
    fig, ax = plt.subplots(figsize=(7, 3.2))
    for me in method_order(cell["method"]):
        c = cell[cell["method"] == me].sort_values("frame")
        ax.plot(c["frame"], c["time_us"] / 1000.0, lw=0.9, color=methods.color(me), label=methods.label(me))
    na = method_order(runs[(runs["model"] == model) & (runs["frame"] < 0)]["method"])
    ax.set_yscale("log")
    ax.set_xlabel("step query (all drops in sequence)" if where == "drop" else "frame")
    ax.set_ylabel("time per query (ms)")
    title = f"{where}: {thesis.pretty(model)} vs {thesis.pretty(model)}"
    if na:
        title += "  (not applicable: " + ", ".join(methods.label(m) for m in na) + ")"
    ax.set_title(title, fontsize=9)
    ax.grid(True, which="major", alpha=0.3)
    ax.legend(fontsize=7, loc="best")
    return save(fig, out_dir, f"frames-{where}-{thesis.pretty(model)}")


def pareto(points):
    """Indices of the points not dominated in (x, y), both lower better."""
    idx = []
    for i, (x, y) in enumerate(points):
        if not any((x2 <= x and y2 <= y) and (x2 < x or y2 < y) for j, (x2, y2) in enumerate(points) if j != i):
            idx.append(i)
    return sorted(idx, key=lambda i: points[i][0])


def speed_accuracy(shoot, sweep, methods, out_dir, frame_set):
    """Mean time per query against the median time-of-contact error, per model, on one frame set;
    one point per method from shoot.csv, or one curve per method over the settings of
    sweep-frames.csv when its accuracy knobs ran on this set (sweep: its rows of the set, None
    when none).
    The Pareto front (no other point both faster and more accurate) is the dashed line."""
    # The accuracy knobs only: thresholds (RSS-CA, FAST-like) and FCL's bounding volume; the
    # other settings are the ablation's (a set with only an ablation has no curves).
    sweep = knob_sweep(sweep)
    if sweep is not None:
        data = sweep
    else:
        data = shoot.assign(settings="")
    models = model_order(data["model"])
    n = len(models)
    cols = min(4, n)
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(3.2 * cols, 2.8 * rows), squeeze=False)
    for ax, m in zip(axes.flat, models):
        pts, labels = [], []
        for me in method_order(data.loc[data["model"] == m, "method"]):
            c = data[(data["model"] == m) & (data["method"] == me) & (data["frame"] >= 0)]
            if c.empty:
                continue
            xs, ys = [], []
            for st, g in c.groupby("settings"):
                err = g["toc_error"].abs().dropna()
                if err.empty:
                    continue
                x = max(err.median(), 1e-12)
                y = g["time_us"].mean() / 1000.0
                share = (g["verdict"] == "correct").mean()
                xs.append(x)
                ys.append(y)
                pts.append((x, y))
                labels.append(f"{me} {st}")
                ax.annotate(f"{share:.0%}", (x, y), fontsize=6, xytext=(3, 3), textcoords="offset points")
            order = np.argsort(xs)
            ax.plot(np.array(xs)[order], np.array(ys)[order], marker="o", ms=4, lw=1, color=methods.color(me),
                    label=methods.label(me))
        front = pareto(pts)
        if front:
            ax.plot([pts[i][0] for i in front], [pts[i][1] for i in front], "k--", lw=0.8, alpha=0.7,
                    label="Pareto front")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_title(thesis.pretty(m), fontsize=9)
        ax.grid(True, alpha=0.3)
        ax.tick_params(labelsize=7)
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    for ax in axes[:, 0]:
        ax.set_ylabel("mean time per query (ms)", fontsize=8)
    for ax in axes[-1, :]:
        ax.set_xlabel(r"median $|t_c - t_{thr}|$", fontsize=8)
    allh = {}
    for ax in axes.flat:
        for hh, ll in zip(*ax.get_legend_handles_labels()):
            allh.setdefault(ll, hh)
    fig.legend(list(allh.values()), list(allh.keys()), loc="lower center", ncol=len(allh), fontsize=7,
               bbox_to_anchor=(0.5, -0.04))
    fig.suptitle(f"{frame_set}: speed against accuracy (labels: share of correct answers)"
                 + ("" if sweep is not None else "; one point per method: no settings sweep on this set"), fontsize=9)
    fig.tight_layout()
    return save(fig, out_dir, f"speed-accuracy-{frame_set}")


def settled_stage(runs):
    """The stage that settled each query of the thesis' RSS-CA: 1 (spheres), 2 (upper bound), 3 (exact)."""
    r = runs[(runs["method"] == thesis.METHOD) & (runs["frame"] >= 0)].copy()
    r["stage"] = np.where(r["iterations_exact"] > 0, 3, np.where(r["iterations_upper"] > 0, 2, 1))
    return r


def rssca_stages(shoot, drop, out_dir):
    """Where the work goes in RSS-CA, per model and scenario: the share of queries settled by
    each stage, the mean iterations in each stage, the mean time of the queries grouped by the
    stage that settled them (the CSVs hold no per-stage time), and BV and triangle tests."""
    parts = [settled_stage(shoot).assign(sc="shoot")]
    if drop is not None:
        parts.append(settled_stage(drop).assign(sc="drop"))
    import pandas as pd
    r = pd.concat(parts)
    keys = [(sc, m) for sc in ["shoot", "drop"] for m in model_order(r.loc[r["sc"] == sc, "model"])]
    names = [f"{thesis.pretty(m)}\n({sc})" for sc, m in keys]
    x = np.arange(len(keys))
    fig, axes = plt.subplots(2, 2, figsize=(11, 6.5))
    stc = {1: "#bcbddc", 2: "#9e9ac8", 3: "#54278f"}
    bottom = np.zeros(len(keys))
    for st in (1, 2, 3):
        share = np.array([(r[(r["sc"] == sc) & (r["model"] == m)]["stage"] == st).mean() for sc, m in keys])
        axes[0, 0].bar(x, share, bottom=bottom, color=stc[st], label=f"stage {st}")
        bottom += share
    axes[0, 0].set_ylabel("share of queries settled")
    axes[0, 0].set_title("stage that settled the query", fontsize=9)
    w = 0.27
    for k, (st, col) in enumerate([(1, "iterations_sphere"), (2, "iterations_upper"), (3, "iterations_exact")]):
        v = [r[(r["sc"] == sc) & (r["model"] == m)][col].mean() for sc, m in keys]
        axes[0, 1].bar(x + (k - 1) * w, v, w, color=stc[st], label=f"stage {st}")
    axes[0, 1].set_ylabel("mean iterations per query")
    axes[0, 1].set_title("CA iterations per stage", fontsize=9)
    for k, st in enumerate((1, 2, 3)):
        v = np.nan_to_num([r[(r["sc"] == sc) & (r["model"] == m) & (r["stage"] == st)]["time_us"].mean() / 1000.0
                           for sc, m in keys])
        axes[1, 0].bar(x + (k - 1) * w, v, w, color=stc[st], label=f"settled by stage {st}")
    axes[1, 0].set_yscale("log")
    axes[1, 0].set_ylabel("mean time per query (ms)")
    axes[1, 0].set_title("time of the queries each stage settled (no per-stage time is measured)", fontsize=9)
    for k, (col, lab, c) in enumerate([("bv_tests", "BV tests", "#fd8d3c"), ("tri_tests", "triangle tests", "#31a354")]):
        v = [r[(r["sc"] == sc) & (r["model"] == m)][col].mean() for sc, m in keys]
        axes[1, 1].bar(x + (k - 0.5) * 0.4, v, 0.4, color=c, label=lab)
    axes[1, 1].set_yscale("log")
    axes[1, 1].set_ylabel("mean tests per query")
    axes[1, 1].set_title("bounding-volume and triangle tests", fontsize=9)
    for ax in axes.flat:
        ax.set_xlim(-0.6, len(keys) - 0.4)
        ax.set_xticks(x)
        ax.set_xticklabels(names, fontsize=7)
        ax.legend(fontsize=7)
        ax.grid(True, axis="y", alpha=0.3)
    fig.tight_layout()
    return save(fig, out_dir, "rssca-stages")


KNOBS = ("threshold=", "bv=")   # the accuracy knobs of sweep-frames.csv; other settings are ablations
DEFAULTS = "threshold=1e-3"     # the defaults every ablation is measured against (run_sweep.py)


def is_knob(settings):
    return settings.str.startswith(KNOBS)


def knob_sweep(sweep):
    """The rows of an accuracy-knob sweep, None when there is none: a frame set on which only an
    ablation ran (its defaults row and the ablated settings) has no curve to draw."""
    if sweep is None or sweep.empty:
        return None
    knob = is_knob(sweep["settings"])
    return sweep[knob] if (knob & (sweep["settings"] != DEFAULTS)).any() else None


def ablation_methods(sweep):
    """The methods of sweep-frames.csv with settings beyond the accuracy knobs (threshold, bv): the ablated ones."""
    if sweep is None:
        return []
    return method_order(sweep.loc[~is_knob(sweep["settings"]), "method"])


def ablation_table(sweep, method):
    """One method's mean time per query (ms) under each of its ablation settings, per model
    (columns), on the rows given (one frame set): the defaults (threshold 1e-3) first, named
    'defaults', then the other settings by name; only the defaults of the knob rows."""
    r = sweep[(sweep["method"] == method) & (sweep["frame"] >= 0)]
    r = r[~is_knob(r["settings"]) | (r["settings"] == DEFAULTS)]
    r = r.assign(settings=r["settings"].replace({DEFAULTS: "defaults"}))
    g = r.groupby(["model", "settings"])["time_us"].mean().unstack("model") / 1000.0
    g = g[model_order(g.columns)]
    return g.loc[[i for i in ["defaults"] if i in g.index] + sorted(i for i in g.index if i != "defaults")]


def ablation(sweep, method, methods, out_dir, frame_set):
    """One method's mean time per query under each of its settings in sweep-frames.csv on one
    frame set (sweep: its rows of the set), per model, against its defaults (threshold 1e-3):
    ablation-METHOD-SET."""
    g = ablation_table(sweep, method)
    fig, ax = plt.subplots(figsize=(8, 4.5))
    g.plot.bar(ax=ax, logy=True)
    ax.set_ylabel("mean time per query (ms)")
    ax.set_xlabel(f"{methods.label(method)} with one technique off or retuned (defaults: all on, threshold 1e-3)")
    ax.set_title(f"{frame_set}: ablation of {methods.label(method)}", fontsize=9)
    ax.grid(True, axis="y", alpha=0.3)
    fig.tight_layout()
    return save(fig, out_dir, f"ablation-{method}-{frame_set}")


def scaling(shoot, models, scaling_df, methods, out_dir):
    """Mean time per query and memory against triangles, log-log, one line per method and model
    family: over scaling.csv's families when present, else over the benchmark's models
    (shoot.csv and models.csv of one frame set) as one family."""
    if scaling_df is not None:
        t = scaling_df[scaling_df["mean_ms"].notna()].copy()
        if "family" not in t.columns:
            t["family"] = ""
        t["avg_ms"] = t["mean_ms"]
        mem = t if "memory_bytes" in t.columns else None
        src = "scaling.csv"
    else:
        s = tables.cell_summary(shoot)
        s = s[s["status"] == "ok"].merge(models[["model", "method", "triangles"]], on=["model", "method"])
        t = s[["method", "triangles", "avg_ms", "model"]].assign(family="")
        mem = models[models["status"] == "ok"][["method", "triangles", "memory_bytes"]].assign(family="")
        src = "the benchmark's models (shoot.csv, models.csv)"
    families = sorted(t["family"].unique())
    styles = dict(zip(families, ["-", "--", ":", "-."]))
    markers = dict(zip(families, ["o", "s", "^", "d"]))
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8))
    for me in method_order(t["method"]):
        for fam in families:
            label = methods.label(me) + (f" ({fam})" if fam else "")
            c = t[(t["method"] == me) & (t["family"] == fam)].sort_values("triangles")
            if not c.empty:
                axes[0].plot(c["triangles"], c["avg_ms"], styles[fam], marker=markers[fam], ms=4, color=methods.color(me),
                             label=label)
            if mem is not None:
                c = mem[(mem["method"] == me) & (mem["family"] == fam)].sort_values("triangles")
                if not c.empty:
                    axes[1].plot(c["triangles"], c["memory_bytes"].astype(float) / 1e6, styles[fam], marker=markers[fam],
                                 ms=4, color=methods.color(me), label=label)
    for ax, yl in zip(axes, ["mean time per query (ms)", "memory (MB)"]):
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("triangles per model")
        ax.set_ylabel(yl)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=6)
    fig.suptitle(f"scaling over {src}", fontsize=9)
    fig.tight_layout()
    return save(fig, out_dir, "scaling")


def write_all(res, out_dir, models_dir=None, shoot_frames=None):
    """Per shoot frame set: frames-SET-MODEL and speed-accuracy-SET; frames-drop-MODEL; the
    thesis' RSS-CA stages and the scaling on the thesis' frame set; ablation-METHOD-SET for each
    method the sweep ablates on each frame set it ran on."""
    made = []
    ts = tables.thesis_set(res.shoot)
    for fs in tables.shoot_sets(res.shoot):
        runs = tables.of_set(res.shoot, fs)
        for m in model_order(runs["model"]):
            made += frames(runs, m, fs, res.methods, out_dir)
        sweep = tables.of_set(res.sweep, fs) if res.sweep is not None else None
        made += speed_accuracy(runs, sweep, res.methods, out_dir, fs)
    if res.drop is not None:
        for m in model_order(res.drop["model"]):
            made += frames(res.drop, m, "drop", res.methods, out_dir)
    else:
        print("analysis: note: drop.csv absent; drop figures skipped")
    thesis_runs = tables.of_set(res.shoot, ts)
    made += rssca_stages(thesis_runs, res.drop, out_dir)
    if res.sweep is None:
        print("analysis: note: sweep-frames.csv absent; no ablation and no speed-accuracy curves "
              "(the speed-accuracy figures show one point per method)")
    for fs in frame_set_order(res.sweep["frame_set"]) if res.sweep is not None else []:
        of = tables.of_set(res.sweep, fs)
        for me in ablation_methods(of):
            made += ablation(of, me, res.methods, out_dir, fs)
    if res.scaling is None:
        print("analysis: note: scaling.csv absent; the scaling figure uses the benchmark's models")
    made += scaling(thesis_runs, tables.memory_of_set(res.models, ts), res.scaling, res.methods, out_dir)
    if models_dir:
        from . import query_picture
        p = query_picture.draw(res, models_dir, shoot_frames, out_dir)
        made += p or []
    return made

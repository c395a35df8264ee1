"""Reading and checking the results files. Every problem raises ResultsError naming the file."""
import json
import os
import re

import numpy as np
import pandas as pd

# shoot.csv and drop.csv; results from before frame sets lack `frame_set` (see fill_frame_set).
SHOOT_COLUMNS = ["scenario", "frame_set", "model", "method", "frame", "collide", "toc", "tri_moving", "tri_fixed", "distance",
                 "iterations", "iterations_sphere", "iterations_upper", "iterations_exact", "bv_tests", "tri_tests",
                 "time_us", "time_us_min", "repeats", "status", "verdict", "toc_error", "reference_distance",
                 "t_thr", "t_touch", "note"]
# One row per cell of shoot and drop (fronts kept between queries make memory depend on the cell);
# results from before frame sets have one row per shoot model and method, without the first two.
MODEL_COLUMNS = ["scenario", "frame_set", "model", "method", "triangles", "status", "build_ms", "memory_bytes",
                 "bytes_per_triangle", "note"]
# The registered methods in registry order, written by the run; absent in older results.
METHOD_COLUMNS = ["method", "label", "summary"]
PIECES_COLUMNS = ["model", "pieces", "decomposition_s"]
# Files of other issues, read when present. Their schemas as this code expects them:
#   sweep-frames.csv: shoot.csv's columns plus `settings` (run_sweep.py: the setting's name)
#   stability.csv: at least `case`, `method`, `verdict` (one row per case and method)
#   scaling.csv:   at least `model`, `method`, `triangles`, `mean_ms`, and optionally `memory_bytes`
#                  (as experiments/runners/run_scaling.py writes it)
SWEEP_EXTRA = ["settings"]
STABILITY_COLUMNS = ["case", "method", "verdict"]
SCALING_COLUMNS = ["model", "method", "triangles", "mean_ms"]

VERDICTS = ["correct", "missed", "false_contact", "early", "late", "gave_up", "not_applicable", "error"]
# Method colours by registry position (no colour is tied to a method's name).
PALETTE = ["#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf", "#bcbd22",
           "#7f7f7f"]
NUMERIC = ["frame", "collide", "toc", "tri_moving", "tri_fixed", "distance", "iterations", "iterations_sphere",
           "iterations_upper", "iterations_exact", "bv_tests", "tri_tests", "time_us", "time_us_min", "repeats",
           "toc_error", "reference_distance", "t_thr", "t_touch"]


class ResultsError(Exception):
    """A results file is missing or malformed; the message names it."""


def _read(path, columns, exact=True, numeric=(), what="results file", legacy=()):
    """A CSV with the given columns (exact: nothing else, in that order); `legacy` columns may be
    absent all together (files from before they existed); the caller fills them."""
    if not os.path.exists(path):
        raise ResultsError(f"{path}: missing ({what})")
    try:
        df = pd.read_csv(path, keep_default_na=False, na_values=["nan", "NaN", ""], dtype={"note": str})
    except Exception as e:  # pandas' parser errors, empty files
        raise ResultsError(f"{path}: cannot be read as CSV: {e}") from None
    cols = list(df.columns)
    if exact and cols != columns and cols != [c for c in columns if c not in legacy]:
        raise ResultsError(f"{path}: columns {cols}, expected {columns}")
    missing = [c for c in columns if c not in cols]
    if missing and missing != [c for c in columns if c in legacy]:
        raise ResultsError(f"{path}: missing columns {missing}")
    for c in numeric:
        if c not in df.columns:
            continue
        conv = pd.to_numeric(df[c], errors="coerce")
        bad = conv.isna() & df[c].notna()
        if bad.any():
            i = int(np.flatnonzero(bad.to_numpy())[0])
            raise ResultsError(f"{path}: line {i + 2}: column {c}: {df[c].iloc[i]!r} is not a number")
        df[c] = conv
    if "note" in df.columns:
        df["note"] = df["note"].fillna("")
    return df


def _check_runs(df, path):
    if df.empty:
        raise ResultsError(f"{path}: no rows")
    bad = ~df["verdict"].isin(VERDICTS)
    if bad.any():
        i = int(np.flatnonzero(bad.to_numpy())[0])
        raise ResultsError(f"{path}: line {i + 2}: unknown verdict {df['verdict'].iloc[i]!r}")
    ran = df[df["frame"] >= 0]
    if (ran["time_us"].isna() | (ran["time_us"] < 0)).any():
        raise ResultsError(f"{path}: a frame without a valid time_us")
    return df


def shoot_set_of_run(results_dir, target):
    """The shoot frame set of a file without `frame_set`: the frames file named in the command of
    provenance/TARGET.json, else shoot-1 (the only set runs from before frame sets had)."""
    p = os.path.join(results_dir, "provenance", f"{target}.json")
    if os.path.exists(p):
        try:
            with open(p) as f:
                found = re.search(r"(shoot-[0-9]+)(\.json)?\b", str(json.load(f).get("command", "")))
        except json.JSONDecodeError as e:
            raise ResultsError(f"{p}: not valid JSON: {e}") from None
        if found:
            return found.group(1)
    return "shoot-1"


def fill_frame_set(df, results_dir, target="shoot"):
    """Rows without `frame_set` get the set they ran on: the shoot set of the target that wrote
    them, or for the drop the model's own steps (drop-<model stem>, as its frames files are named)."""
    if "frame_set" in df.columns:
        df["frame_set"] = df["frame_set"].astype(str)
        return df
    shoot_set = shoot_set_of_run(results_dir, target)
    sets = [shoot_set if sc == "shoot" else f"drop-{model.rsplit('.', 1)[0]}"
            for sc, model in zip(df["scenario"], df["model"])]
    df.insert(df.columns.get_loc("scenario") + 1, "frame_set", sets)
    return df


def read_runs(path):
    """shoot.csv or drop.csv, with `frame_set` (filled for older results)."""
    df = _read(path, SHOOT_COLUMNS, numeric=NUMERIC, what="per-frame CCD results", legacy=["frame_set"])
    return _check_runs(fill_frame_set(df, os.path.dirname(path)), path)


def read_models(path):
    """models.csv, one row per cell; older files (one row per shoot model and method) get the
    run's shoot set."""
    df = _read(path, MODEL_COLUMNS, numeric=["triangles", "build_ms", "memory_bytes", "bytes_per_triangle"],
               what="memory and build time per cell", legacy=["scenario", "frame_set"])
    if df.empty:
        raise ResultsError(f"{path}: no rows")
    if "scenario" not in df.columns:
        df.insert(0, "scenario", "shoot")
    return fill_frame_set(df, os.path.dirname(path))


def read_methods(path):
    df = _read(path, METHOD_COLUMNS, exact=False, what="the registered methods, in registry order")
    if df.empty:
        raise ResultsError(f"{path}: no rows")
    if df["method"].duplicated().any():
        raise ResultsError(f"{path}: method {df.loc[df['method'].duplicated(), 'method'].iloc[0]!r} listed twice")
    df["label"] = df["label"].fillna(df["method"]).astype(str)
    return df


def read_machine(path):
    if not os.path.exists(path):
        raise ResultsError(f"{path}: missing (machine description)")
    try:
        with open(path) as f:
            m = json.load(f)
    except json.JSONDecodeError as e:
        raise ResultsError(f"{path}: not valid JSON: {e}") from None
    if not isinstance(m, dict):
        raise ResultsError(f"{path}: expected a JSON object")
    return m


def read_optional(path, reader, absent="not yet measured; what needs it is skipped"):
    """None (and a printed note saying what follows) when the file does not exist; errors when it is malformed."""
    if not os.path.exists(path):
        print(f"analysis: note: {path} not present ({absent})")
        return None
    return reader(path)


def read_pieces(path):
    return _read(path, PIECES_COLUMNS, exact=False, numeric=["pieces", "decomposition_s"],
                 what="FAST-like convex pieces per model")


def read_sweep(path):
    df = _read(path, SHOOT_COLUMNS + SWEEP_EXTRA, exact=False, numeric=NUMERIC, what="settings sweep",
               legacy=["frame_set"])
    df["settings"] = df["settings"].fillna("").astype(str)
    return _check_runs(fill_frame_set(df, os.path.dirname(path), "sweep"), path)


def read_stability(path):
    return _read(path, STABILITY_COLUMNS, exact=False, what="stability cases")


def read_scaling(path):
    return _read(path, SCALING_COLUMNS, exact=False, numeric=["triangles", "mean_ms", "memory_bytes"],
                 what="scaling series")


class Methods:
    """The methods of a run in registry order, with their labels and colours (by position)."""

    def __init__(self, names, labels=None):
        self.names = list(dict.fromkeys(names))
        self.labels = dict(labels or {})

    def order(self, methods):
        """The given methods in registry order, unregistered ones after in order of appearance."""
        methods = list(dict.fromkeys(methods))
        return [m for m in self.names if m in methods] + [m for m in methods if m not in self.names]

    def label(self, method):
        return self.labels.get(method, method)

    def color(self, method):
        i = self.names.index(method) if method in self.names else len(self.names)
        return PALETTE[i % len(PALETTE)]


def registry_order(df, methods):
    """The rows of a CSV with its methods in registry order (stable: frames keep their order)."""
    rank = {m: i for i, m in enumerate(methods.order(df["method"]))}
    return df.iloc[np.argsort(df["method"].map(rank).to_numpy(), kind="stable")].reset_index(drop=True)


class Results:
    """Everything of one results folder. Required: shoot.csv, models.csv, machine.json.
    Methods, labels and their order come from methods.csv; without it (older results), the
    methods of the CSVs in order of appearance, labelled with their names. Every table of rows
    is in that order, so the tables and figures list methods as they appear."""

    def __init__(self, results_dir):
        self.dir = results_dir
        p = lambda name: os.path.join(results_dir, name)
        if not os.path.isdir(results_dir):
            raise ResultsError(f"{results_dir}: missing (results folder)")
        shoot = read_runs(p("shoot.csv"))
        models = read_models(p("models.csv"))
        self.machine = read_machine(p("machine.json"))
        drop = read_optional(p("drop.csv"), read_runs)
        registered = read_optional(p("methods.csv"), read_methods,
                                   "results from before it: the methods of the CSVs, named by themselves")
        if registered is not None:
            self.methods = Methods(registered["method"], dict(zip(registered["method"], registered["label"])))
        else:
            found = [shoot["method"], models["method"]] + ([drop["method"]] if drop is not None else [])
            self.methods = Methods(pd.concat(found))
        self.shoot = registry_order(shoot, self.methods)
        self.models = registry_order(models, self.methods)
        self.drop = registry_order(drop, self.methods) if drop is not None else None
        self.pieces = read_optional(p("fast-pieces.csv"), read_pieces)
        self.sweep = read_optional(p("sweep-frames.csv"), read_sweep)
        if self.sweep is not None:
            self.sweep = registry_order(self.sweep, self.methods)
        self.stability = read_optional(p("stability.csv"), read_stability)
        if self.stability is not None:
            self.stability = registry_order(self.stability, self.methods)
        self.scaling = read_optional(p("scaling.csv"), read_scaling)

    def runs(self, scenario):
        return self.shoot if scenario == "shoot" else self.drop

    def path(self, *parts):
        return os.path.join(self.dir, *parts)


def model_order(models):
    """Models in the thesis' order (Table 4.1, then 4.2's non-manifold ones), unknown ones after."""
    known = ["torusknot.obj", "armadillo.obj", "bunny.ply", "bunny-closed.obj", "golf.obj", "teapot.obj",
             "dragon.ply", "car.stl"]
    models = list(dict.fromkeys(models))
    return [m for m in known if m in models] + sorted(m for m in models if m not in known)


def method_order(methods):
    """Methods in order of appearance: Results puts every table of rows in registry order."""
    return list(dict.fromkeys(methods))


def frame_set_order(sets):
    """Frame sets by name, numbers compared as numbers (shoot-2 before shoot-10)."""
    key = lambda s: [int(t) if t.isdigit() else t for t in re.split(r"([0-9]+)", s)]
    return sorted(dict.fromkeys(sets), key=key)

"""Reading and checking the results files. Every problem raises ResultsError naming the file."""
import json
import os

import numpy as np
import pandas as pd

SHOOT_COLUMNS = ["scenario", "model", "method", "frame", "collide", "toc", "tri_moving", "tri_fixed", "distance",
                 "iterations", "iterations_sphere", "iterations_upper", "iterations_exact", "bv_tests", "tri_tests",
                 "time_us", "time_us_min", "repeats", "status", "verdict", "toc_error", "reference_distance",
                 "t_thr", "t_touch", "note"]
MODEL_COLUMNS = ["model", "method", "triangles", "status", "build_ms", "memory_bytes", "bytes_per_triangle", "note"]
PIECES_COLUMNS = ["model", "pieces", "decomposition_s"]
# Files of other issues, read when present. Their schemas as this code expects them:
#   sweep-frames.csv: shoot.csv's columns plus `settings` (run_sweep.py: the setting's name)
#   stability.csv: at least `case`, `method`, `verdict` (one row per case and method)
#   scaling.csv:   at least `model`, `method`, `triangles`, `mean_ms`, and optionally `memory_bytes`
#                  (as experiments/run_scaling.py writes it)
SWEEP_EXTRA = ["settings"]
STABILITY_COLUMNS = ["case", "method", "verdict"]
SCALING_COLUMNS = ["model", "method", "triangles", "mean_ms"]

VERDICTS = ["correct", "missed", "false_contact", "early", "late", "gave_up", "not_applicable", "error"]
METHODS = ["rssca", "fast", "fcl-oriented", "fcl"]
NUMERIC = ["frame", "collide", "toc", "tri_moving", "tri_fixed", "distance", "iterations", "iterations_sphere",
           "iterations_upper", "iterations_exact", "bv_tests", "tri_tests", "time_us", "time_us_min", "repeats",
           "toc_error", "reference_distance", "t_thr", "t_touch"]


class ResultsError(Exception):
    """A results file is missing or malformed; the message names it."""


def _read(path, columns, exact=True, numeric=(), what="results file"):
    if not os.path.exists(path):
        raise ResultsError(f"{path}: missing ({what})")
    try:
        df = pd.read_csv(path, keep_default_na=False, na_values=["nan", "NaN", ""], dtype={"note": str})
    except Exception as e:  # pandas' parser errors, empty files
        raise ResultsError(f"{path}: cannot be read as CSV: {e}") from None
    cols = list(df.columns)
    if exact and cols != columns:
        raise ResultsError(f"{path}: columns {cols}, expected {columns}")
    missing = [c for c in columns if c not in cols]
    if missing:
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


def read_runs(path):
    """shoot.csv or drop.csv."""
    return _check_runs(_read(path, SHOOT_COLUMNS, numeric=NUMERIC, what="per-frame CCD results"), path)


def read_models(path):
    df = _read(path, MODEL_COLUMNS, numeric=["triangles", "build_ms", "memory_bytes", "bytes_per_triangle"],
               what="per-model memory and build time")
    if df.empty:
        raise ResultsError(f"{path}: no rows")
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


def read_optional(path, reader):
    """None (and a printed note) when the file does not exist; errors when it is malformed."""
    if not os.path.exists(path):
        print(f"analysis: note: {path} not present (not yet measured); what needs it is skipped")
        return None
    return reader(path)


def read_pieces(path):
    return _read(path, PIECES_COLUMNS, exact=False, numeric=["pieces", "decomposition_s"],
                 what="FAST-like convex pieces per model")


def read_sweep(path):
    df = _read(path, SHOOT_COLUMNS + SWEEP_EXTRA, exact=False, numeric=NUMERIC, what="settings sweep")
    df["settings"] = df["settings"].fillna("").astype(str)
    return _check_runs(df, path)


def read_stability(path):
    return _read(path, STABILITY_COLUMNS, exact=False, what="stability cases")


def read_scaling(path):
    return _read(path, SCALING_COLUMNS, exact=False, numeric=["triangles", "mean_ms", "memory_bytes"],
                 what="scaling series")


class Results:
    """Everything of one results folder. Required: shoot.csv, models.csv, machine.json."""

    def __init__(self, results_dir):
        self.dir = results_dir
        p = lambda name: os.path.join(results_dir, name)
        if not os.path.isdir(results_dir):
            raise ResultsError(f"{results_dir}: missing (results folder)")
        self.shoot = read_runs(p("shoot.csv"))
        self.models = read_models(p("models.csv"))
        self.machine = read_machine(p("machine.json"))
        self.drop = read_optional(p("drop.csv"), read_runs)
        self.pieces = read_optional(p("fast-pieces.csv"), read_pieces)
        self.sweep = read_optional(p("sweep-frames.csv"), read_sweep)
        self.stability = read_optional(p("stability.csv"), read_stability)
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
    methods = list(dict.fromkeys(methods))
    return [m for m in METHODS if m in methods] + sorted(m for m in methods if m not in METHODS)

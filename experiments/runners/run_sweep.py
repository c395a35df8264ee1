#!/usr/bin/env python3
"""Speed against accuracy: every method over its accuracy settings on the shoot frames of
a few models, through ccd-bench (the same driver, reference and verdicts as the shoot
scenario). Writes sweep.csv, one row per method, setting, frame set and model, and
sweep-frames.csv, the per-frame rows behind it (shoot.csv's columns, `frame_set` among them,
and `settings`). Standard library only.

Settings swept (SWEEPS below, one entry per method: adding a method's sweep is adding its
rows there; a method without an entry is not swept): RSS-CA's distance threshold from 1e-1 to 1e-6 and each of
its techniques switched off or retuned at the default threshold (an ablation); the same
for RSS-CA-ToC (each addition over RSS-CA off, the split ratio, the margin, the leaf size); the
FAST-like's threshold and its other decomposition (the depth bound); FCL's only knob for meshes, its bounding volume
(on the first 50 frames: FRAME_LIMITS). FCL's public
continuousCollide has no setting that changes its answers and takes 0.1 to 4 s a query,
so it is not swept (its shoot rows show how it fails).

--ablation-frames FILE runs, on that second frames file and --ablation-models, the ablation
of each of --ablation-methods (default rssca-toc): its rows that are not an accuracy knob
(threshold=, bv=), after its defaults row (threshold=1e-3, what the ablation is measured
against). Their rows carry that file's frame set (`frame_set`, e.g. shoot-3).

Order: first every reference answer the runs need and the reference folder lacks
(ccd-bench's layout, DIR/<frames name>/<model name>[-threshold-X].csv, so those of the
default threshold are the ones `make run-cells` wrote) is computed by ccd-reference, --jobs at
once (untimed; default os.cpu_count()); then the timed ccd-bench runs, one at a time.

Usage: run_sweep.py --bench build/bin/ccd-bench --models-dir DIR --frames FILE --out-dir DIR
                    [--models torusknot.obj,bunny.ply,dragon.ply] [--limit N] [--jobs N]
                    [--ablation-frames FILE --ablation-models a.obj,b.stl [--ablation-methods rssca-toc]]
"""
import argparse
import csv
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

from shlex import quote as shlex_quote

from run_cells import run_pool

THRESHOLDS = ["1e-1", "1e-2", "1e-3", "1e-4", "1e-5", "1e-6"]


def thresholds():
    """The distance threshold from 1e-1 to 1e-6 (each with its own reference)."""
    return [(f"threshold={t}", [f"--threshold={t}"]) for t in THRESHOLDS]


def settings(*rows):
    """(setting name, [KEY=VALUE, ...]) rows as ccd-bench --set arguments."""
    return [(name, [f"--set={kv}" for kv in kvs]) for name, kvs in rows]


# Per method: (setting name, ccd-bench arguments), in the order they run and are written.
SWEEPS = {
    "rssca": thresholds() + settings(
        ("stage1=off", ["stage1=off"]),
        ("stage2=off", ["stage2=off"]),
        ("upper_start=0.25", ["upper_start=0.25"]),
        ("upper_stop=0.5", ["upper_stop=0.5"]),
        ("upper_stop=1", ["upper_stop=1"]),
        ("tracking=off", ["tracking=off"]),
        ("aging=off", ["aging=off"]),
        ("exact_bound=radius", ["exact_bound=radius"]),
        ("exact_bound=directional", ["exact_bound=directional"]),
        ("contact_margin=0.5", ["contact_margin=0.5"]),
        ("all_off", ["stage1=off", "stage2=off", "tracking=off", "aging=off", "exact_bound=radius"]),
    ),
    "rssca-toc": thresholds() + settings(
        ("stage1=off", ["stage1=off"]),
        ("directional=off", ["directional=off"]),
        ("center_bound=off", ["center_bound=off"]),
        ("long_axes=off", ["long_axes=off"]),
        ("origin_line=off", ["origin_line=off"]),
        ("origin_support=off", ["origin_support=off"]),
        ("exact_rss=on", ["exact_rss=on"]),
        ("plane_bound=off", ["plane_bound=off"]),
        ("leaf_vertices=off", ["leaf_vertices=off"]),
        ("hull_bound=off", ["hull_bound=off"]),
        ("hull_descent=off", ["hull_descent=off"]),
        ("hull_corners=off", ["hull_corners=off"]),
        ("hull_vertices=32", ["hull_vertices=32"]),
        ("split_by_reach=off", ["split_by_reach=off"]),
        ("breadth_ratio=0", ["breadth_ratio=0"]),
        ("step_aging=off", ["step_aging=off"]),
        ("memory_budget=100", ["memory_budget=100"]),
        ("split_ratio=0.003", ["split_ratio=0.003"]),
        ("split_ratio=0.03", ["split_ratio=0.03"]),
        ("split_ratio=0.1", ["split_ratio=0.1"]),
        ("split_by_breadth=off", ["split_by_breadth=off"]),
        ("contact_margin=0.5", ["contact_margin=0.5"]),
        ("contact_margin=0.9", ["contact_margin=0.9"]),
        ("leaf_size=2", ["leaf_size=2"]),
        ("leaf_size=4", ["leaf_size=4"]),
        ("hierarchy_split=longest_axis", ["hierarchy_split=longest_axis"]),
        ("all_off", ["stage1=off", "directional=off", "center_bound=off", "long_axes=off", "origin_line=off",
                     "origin_support=off", "plane_bound=off", "leaf_vertices=off", "hull_bound=off",
                     "split_by_reach=off", "split_by_breadth=off", "step_aging=off",
                     "hierarchy_split=longest_axis"]),
    ),
    "fast": thresholds() + settings(("decomposition=depth", ["decomposition=depth"])),
    "fcl-oriented": settings(("bv=obbrss", ["bv=obbrss"]), ("bv=rss", ["bv=rss"])),
}
SETTINGS = [(method, name, extra) for method, rows in SWEEPS.items() for name, extra in rows]
# Methods whose sweep rows run only the first N frames: FCL's oriented CA with its RSS
# volumes takes about 0.3 s a query (193 s of the 536 s sweep on 200 frames).
FRAME_LIMITS = {"fcl-oriented": 50}
# The accuracy knobs (the speed-accuracy curves); every other row is an ablation, measured
# against the defaults row (analysis/figures.py reads them so).
KNOBS = ("threshold=", "bv=")
DEFAULTS = "threshold=1e-3"
SUMMARY_COLUMNS = ["method", "settings", "frame_set", "model", "threshold", "frames", "status", "mean_ms", "worst_ms", "collide",
                   "correct", "missed", "false_contact", "early", "late", "gave_up", "non_conservative",
                   "toc_error_mean", "toc_error_worst", "note"]


def threshold_of(setting):
    return float(setting.split("=")[1]) if setting.startswith("threshold=") else 1e-3


def ablation_rows(method):
    """A method's ablation: its defaults row, then its rows that are not an accuracy knob."""
    rows = SWEEPS[method]
    return [r for r in rows if r[0] == DEFAULTS] + [r for r in rows if not r[0].startswith(KNOBS)]


def stem(path):
    return os.path.splitext(os.path.basename(path))[0]


def frames_info(path):
    """(threshold, number of frames) of a frames file (scenario.md; threshold 1e-3 when absent)."""
    with open(path) as f:
        doc = json.load(f)
    return float(doc.get("threshold", 1e-3)), len(doc["frames"])


def reference_path(reference_dir, frames, model, threshold, frames_threshold):
    """Where ccd-bench reads and stores a reference: DIR/<frames name>/<model name>.csv, or
    <model name>-threshold-X.csv for a threshold other than the frames file's (X as C++
    prints a double: %g)."""
    name = stem(model) + (f"-threshold-{threshold:g}" if threshold is not None and threshold != frames_threshold else "")
    return os.path.join(reference_dir, stem(frames), name + ".csv")


def reference_rows(path):
    """Rows of a stored reference (0 when there is none)."""
    if not os.path.exists(path):
        return 0
    with open(path) as f:
        return max(sum(1 for _ in f) - 1, 0)


def missing_references(runs, models_dir, reference_dir, limit, tool):
    """ccd-reference commands for the references the runs need (per frames file, model and
    threshold) that are not stored with enough frames; ccd-bench would compute each one
    inside a timed run, one at a time. runs: (frames, models, method, setting, extra)."""
    commands, seen = [], set()
    for frames, models, _, _, extra in runs:
        frames_threshold, count = frames_info(frames)
        threshold = next((float(a.split("=", 1)[1]) for a in extra if a.startswith("--threshold=")), None)
        for model in models:
            path = reference_path(reference_dir, frames, model, threshold, frames_threshold)
            need = min(limit, count) if limit else count
            if path in seen or reference_rows(path) >= need:
                continue
            seen.add(path)
            commands.append((path, [tool, "--moving", os.path.join(models_dir, model), "--frames", frames,
                                    "--csv", path] + (["--threshold", repr(threshold)] if threshold is not None else [])
                             + (["--limit", str(limit)] if limit else [])))
    return commands


def summarise(method, setting, model, rows, frame_set=""):
    out = {"method": method, "settings": setting, "frame_set": frame_set, "model": model,
           "threshold": threshold_of(setting)}
    if len(rows) == 1 and rows[0]["frame"] == "-1":
        out.update(frames=0, status=rows[0]["status"], note=rows[0]["note"])
        return out
    verdicts = [r["verdict"] for r in rows]
    errors = [float(r["toc_error"]) for r in rows if r["toc_error"]]
    times = [float(r["time_us"]) / 1000 for r in rows]
    out.update(frames=len(rows), status="ok", mean_ms=statistics.fmean(times), worst_ms=max(times),
               collide=sum(r["collide"] == "1" for r in rows), note="")
    for v in ["correct", "missed", "false_contact", "early", "late", "gave_up"]:
        out[v] = verdicts.count(v)
    # Not conservative: a contact missed or reported at or after touching.
    out["non_conservative"] = out["missed"] + out["late"]
    out["toc_error_mean"] = statistics.fmean(errors) if errors else ""
    out["toc_error_worst"] = max(errors, key=abs) if errors else ""
    return out


def write_atomically(path, columns, rows):
    with open(path + ".partial", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=columns, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    os.replace(path + ".partial", path)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bench", required=True)
    ap.add_argument("--reference-tool", help="ccd-reference (default: beside --bench)")
    ap.add_argument("--models-dir", required=True)
    ap.add_argument("--frames", required=True)
    ap.add_argument("--out-dir", required=True)
    ap.add_argument("--models", default="torusknot.obj,bunny.ply,dragon.ply")
    ap.add_argument("--limit", type=int)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1,
                    help="reference answers computed at once before the timed runs (default os.cpu_count())")
    ap.add_argument("--ablation-frames", help="a second frames file for the ablation rows (e.g. shoot-3.json)")
    ap.add_argument("--ablation-models", default="", help="models of the ablation on --ablation-frames")
    ap.add_argument("--ablation-methods", default="rssca-toc", help="methods whose ablation runs there")
    args = ap.parse_args()
    if args.jobs < 1:
        sys.exit(f"run_sweep: --jobs {args.jobs}: at least 1")
    models = [m for m in args.models.split(",") if m]
    runs = [(args.frames, models, method, setting, extra) for method, setting, extra in SETTINGS]
    if args.ablation_frames:
        ablation_models = [m for m in args.ablation_models.split(",") if m]
        methods = [m for m in args.ablation_methods.split(",") if m]
        unknown = [m for m in methods if m not in SWEEPS or len(ablation_rows(m)) < 2]
        if unknown or not ablation_models:
            sys.exit(f"run_sweep: --ablation-frames needs --ablation-models and methods with an ablation in SWEEPS "
                     f"(not: {', '.join(unknown) or 'none given'}; with one: "
                     f"{', '.join(m for m in SWEEPS if len(ablation_rows(m)) > 1)})")
        runs += [(args.ablation_frames, ablation_models, method, setting, extra)
                 for method in methods for setting, extra in ablation_rows(method)]
    for frames, _, _, _, _ in runs:
        if not os.path.exists(frames):
            sys.exit(f"run_sweep: {frames}: no such frames file")
    os.makedirs(args.out_dir, exist_ok=True)
    reference_dir = os.path.join(args.out_dir, "reference")
    start = time.time()

    # Untimed: the missing references on every core, before any timed run.
    tool = args.reference_tool or os.path.join(os.path.dirname(args.bench), "ccd-reference")
    missing = missing_references(runs, args.models_dir, reference_dir, args.limit, tool)
    if missing:
        for path, _ in missing:
            os.makedirs(os.path.dirname(path), exist_ok=True)
        print(f"run_sweep: {len(missing)} references to compute, {args.jobs} at once", file=sys.stderr, flush=True)
        run_pool("reference", [" ".join(shlex_quote(w) for w in cmd) for _, cmd in missing], args.jobs, start,
                 prog="run_sweep")
    references_s = time.time() - start

    # Timed: one ccd-bench run at a time.
    summaries, frames = [], []
    with tempfile.TemporaryDirectory() as tmp:
        for i, (frames_file, run_models, method, setting, extra) in enumerate(runs):
            print(f"run_sweep: {i + 1}/{len(runs)} {method} {setting} on {stem(frames_file)}, "
                  f"{time.time() - start:.0f} s so far", file=sys.stderr, flush=True)
            out = os.path.join(tmp, "rows.csv")
            cmd = [args.bench, f"--models_dir={args.models_dir}", f"--frames={frames_file}",
                   f"--models={','.join(run_models)}", f"--methods={method}", f"--out={out}",
                   f"--reference_dir={reference_dir}", "--min_time=0.01",
                   "--benchmark_format=csv"] + extra
            limits = [n for n in (args.limit, FRAME_LIMITS.get(method)) if n]
            if limits:
                cmd.append(f"--limit={min(limits)}")
            done = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
            if done.returncode != 0:
                sys.exit(f"run_sweep: {' '.join(cmd)} failed:\n{done.stderr}")
            if "computing the reference" in done.stderr:  # every one should have been computed above
                print(f"run_sweep: note: {done.stderr.strip()}", file=sys.stderr)
            with open(out, newline="") as f:
                rows = list(csv.DictReader(f))
            for model in run_models:
                name = os.path.basename(model)
                cell = [r for r in rows if r["model"] == name]
                summaries.append(summarise(method, setting, name, cell, stem(frames_file)))
                frames += [dict(r, settings=setting) for r in cell]
    write_atomically(os.path.join(args.out_dir, "sweep.csv"), SUMMARY_COLUMNS, summaries)
    if frames:
        write_atomically(os.path.join(args.out_dir, "sweep-frames.csv"), ["settings"] + list(frames[0].keys())[:-1],
                         frames)
    print(f"run_sweep: {len(summaries)} rows in {time.time() - start:.0f} s ({len(missing)} references in "
          f"{references_s:.0f} s, then {len(runs)} timed runs in {time.time() - start - references_s:.0f} s)",
          file=sys.stderr)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Speed against accuracy: every method over its accuracy settings on the shoot frames of
a few models, through ccd-bench (the same driver, reference and verdicts as the shoot
scenario). Writes sweep.csv, one row per method, setting and model, and sweep-frames.csv,
the per-frame rows behind it. Standard library only.

Settings swept (SWEEPS below, one entry per method: adding a method's sweep is adding its
rows there; a method without an entry is not swept): RSS-CA's distance threshold from 1e-1 to 1e-6 and each of
its techniques switched off or retuned at the default threshold (an ablation); the same
for RSS-CA-ToC (each addition over RSS-CA off, the split ratio, the margin, the leaf size); the
FAST-like's threshold and its other decomposition (the depth bound); FCL's only knob for meshes, its bounding volume. FCL's public
continuousCollide has no setting that changes its answers and takes 0.1 to 1 s a query,
so it is not swept (its shoot rows show how it fails).

Usage: run_sweep.py --bench build/bin/ccd-bench --models-dir DIR --frames FILE --out-dir DIR
                    [--models torusknot.obj,bunny.ply,dragon.ply] [--limit N]
"""
import argparse
import csv
import os
import statistics
import subprocess
import sys
import tempfile
import time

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
        ("exact_rss=on", ["exact_rss=on"]),
        ("plane_bound=off", ["plane_bound=off"]),
        ("split_ratio=0.01", ["split_ratio=0.01"]),
        ("split_ratio=0.1", ["split_ratio=0.1"]),
        ("split_ratio=0.3", ["split_ratio=0.3"]),
        ("contact_margin=0.5", ["contact_margin=0.5"]),
        ("contact_margin=0.99", ["contact_margin=0.99"]),
        ("leaf_size=4", ["leaf_size=4"]),
        ("all_off", ["stage1=off", "directional=off", "center_bound=off", "plane_bound=off"]),
    ),
    "fast": thresholds() + settings(("decomposition=depth", ["decomposition=depth"])),
    "fcl-oriented": settings(("bv=obbrss", ["bv=obbrss"]), ("bv=rss", ["bv=rss"])),
}
SETTINGS = [(method, name, extra) for method, rows in SWEEPS.items() for name, extra in rows]
SUMMARY_COLUMNS = ["method", "settings", "model", "threshold", "frames", "status", "mean_ms", "worst_ms", "collide",
                   "correct", "missed", "false_contact", "early", "late", "gave_up", "non_conservative",
                   "toc_error_mean", "toc_error_worst", "note"]


def threshold_of(setting):
    return float(setting.split("=")[1]) if setting.startswith("threshold=") else 1e-3


def summarise(method, setting, model, rows):
    out = {"method": method, "settings": setting, "model": model, "threshold": threshold_of(setting)}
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
    ap.add_argument("--models-dir", required=True)
    ap.add_argument("--frames", required=True)
    ap.add_argument("--out-dir", required=True)
    ap.add_argument("--models", default="torusknot.obj,bunny.ply,dragon.ply")
    ap.add_argument("--limit", type=int)
    args = ap.parse_args()
    os.makedirs(args.out_dir, exist_ok=True)
    summaries, frames = [], []
    start = time.time()
    with tempfile.TemporaryDirectory() as tmp:
        for i, (method, setting, extra) in enumerate(SETTINGS):
            print(f"run_sweep: {i + 1}/{len(SETTINGS)} {method} {setting}, {time.time() - start:.0f} s so far",
                  file=sys.stderr, flush=True)
            out = os.path.join(tmp, "rows.csv")
            cmd = [args.bench, f"--models_dir={args.models_dir}", f"--frames={args.frames}",
                   f"--models={args.models}", f"--methods={method}", f"--out={out}",
                   f"--reference_dir={os.path.join(args.out_dir, 'reference')}", "--min_time=0.01",
                   "--benchmark_format=csv"] + extra + ([f"--limit={args.limit}"] if args.limit else [])
            done = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
            if done.returncode != 0:
                sys.exit(f"run_sweep: {' '.join(cmd)} failed:\n{done.stderr}")
            with open(out, newline="") as f:
                rows = list(csv.DictReader(f))
            for model in args.models.split(","):
                name = os.path.basename(model)
                cell = [r for r in rows if r["model"] == name]
                summaries.append(summarise(method, setting, name, cell))
                frames += [dict(r, settings=setting) for r in cell]
    write_atomically(os.path.join(args.out_dir, "sweep.csv"), SUMMARY_COLUMNS, summaries)
    if frames:
        write_atomically(os.path.join(args.out_dir, "sweep-frames.csv"), ["settings"] + list(frames[0].keys())[:-1],
                         frames)
    print(f"run_sweep: {len(summaries)} rows in {time.time() - start:.0f} s", file=sys.stderr)


if __name__ == "__main__":
    main()

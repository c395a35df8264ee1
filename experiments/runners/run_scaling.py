#!/usr/bin/env python3
"""How cost grows with the model: the shoot frames on one model family at growing sizes,
through ccd-bench (same driver, reference and verdicts as the shoot scenario).

Families, written as OBJ into MODELS_OUT (generated, not committed):
- torusknot-N: the (2,3) torus knot of ../shared/bench/gen_models.py at finer
  tessellations, from 1,000 to 1,024,000 triangles;
- bunny-sN: bunny-closed.obj (closed, so the FAST-like applies) with each triangle split
  into four at its edge midpoints, N times (69,674, 278,696 and 1,114,784 triangles; the
  surface is unchanged, only finer, and stays a closed 2-manifold).

Writes scaling.csv (one row per model and method: triangles, mean and worst ms a query,
memory, build time, verdicts not correct) and scaling-frames.csv, and prints the fitted
growth, time ~ n^a and memory ~ n^b, per method (least squares on the logarithms).
Standard library only.

Usage: run_scaling.py --bench build/bin/ccd-bench --models-dir ../shared/models
                      --gen-models ../shared/bench/gen_models.py --shoot-frames ../shared/bench/frames/shoot-1.json
                      --models-out DIR --out-dir DIR [--frames N] [--sizes N] [--methods a,b | --skip-methods fcl]
"""
import argparse
import csv
import importlib.util
import math
import os
import statistics
import subprocess
import sys
import time

from registry import registry_methods

# (ring, tube): 2 * ring * tube triangles.
TORUS_SIZES = [(50, 10), (100, 20), (200, 40), (400, 80), (800, 160), (1600, 320)]
BUNNY_SUBDIVISIONS = [0, 1, 2]
COLUMNS = ["family", "model", "triangles", "method", "status", "frames", "mean_ms", "worst_ms", "memory_bytes",
           "bytes_per_triangle", "build_ms", "not_correct", "note"]


def write_obj(path, vertices, triangles):
    with open(path + ".partial", "w") as f:
        f.writelines("v %.9g %.9g %.9g\n" % v for v in vertices)
        f.writelines("f %d %d %d\n" % (a + 1, b + 1, c + 1) for a, b, c in triangles)
    os.replace(path + ".partial", path)


def read_obj(path):
    """Vertices and faces (fanned into triangles) of an OBJ file; 'v 1/2/3' indices allowed."""
    vertices, triangles = [], []
    with open(path) as f:
        for line in f:
            fields = line.split()
            if not fields:
                continue
            if fields[0] == "v":
                vertices.append(tuple(map(float, fields[1:4])))
            elif fields[0] == "f":
                ids = [int(x.split("/")[0]) - 1 for x in fields[1:]]
                triangles += [(ids[0], ids[k], ids[k + 1]) for k in range(1, len(ids) - 1)]
    return vertices, triangles


def subdivide(vertices, triangles):
    """Each triangle into four at its edge midpoints (shared midpoints, so no cracks)."""
    vertices = list(vertices)
    midpoint = {}

    def mid(a, b):
        key = (a, b) if a < b else (b, a)
        if key not in midpoint:
            midpoint[key] = len(vertices)
            vertices.append(tuple((vertices[a][k] + vertices[b][k]) / 2 for k in range(3)))
        return midpoint[key]

    out = []
    for a, b, c in triangles:
        ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
        out += [(a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca)]
    return vertices, out


def make_models(models_dir, gen_models, out, sizes=None):
    os.makedirs(out, exist_ok=True)
    spec = importlib.util.spec_from_file_location("gen_models", gen_models)
    gen = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(gen)
    models = []
    for ring, tube in TORUS_SIZES[:sizes]:
        name = f"torusknot-{2 * ring * tube}.obj"
        if not os.path.exists(os.path.join(out, name)):
            write_obj(os.path.join(out, name), *gen.torus_knot(ring=ring, tube=tube))
        models.append(("torusknot", name))
    vertices, triangles = read_obj(os.path.join(models_dir, "bunny-closed.obj"))
    for level in BUNNY_SUBDIVISIONS[:sizes]:
        name = f"bunny-s{level}.obj"
        if not os.path.exists(os.path.join(out, name)):
            write_obj(os.path.join(out, name), vertices, triangles)
        models.append(("bunny", name))
        vertices, triangles = subdivide(vertices, triangles)
    return models


def fit_exponent(points):
    xs = [math.log(n) for n, _ in points]
    ys = [math.log(y) for _, y in points]
    mx, my = statistics.fmean(xs), statistics.fmean(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx if sxx > 0 else float("nan")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bench", required=True)
    ap.add_argument("--models-dir", required=True)
    ap.add_argument("--gen-models", required=True, help="the suite's shared gen_models.py (its torus_knot)")
    ap.add_argument("--shoot-frames", required=True)
    ap.add_argument("--models-out", required=True)
    ap.add_argument("--out-dir", required=True)
    ap.add_argument("--frames", type=int, default=50, help="first N shoot-1 frames per model")
    ap.add_argument("--methods", default="", help="comma-separated (default: every method of the registry)")
    ap.add_argument("--skip-methods", default="", help="comma-separated methods to leave out")
    ap.add_argument("--sizes", type=int, help="only the N smallest models of each family (a quick check)")
    args = ap.parse_args()
    skip = set(args.skip_methods.split(","))
    methods = [m for m in (args.methods.split(",") if args.methods else
                           registry_methods(os.path.dirname(args.bench))) if m and m not in skip]
    start = time.time()
    models = make_models(args.models_dir, args.gen_models, args.models_out, args.sizes)
    print(f"run_scaling: {len(models)} models ready, {time.time() - start:.0f} s", file=sys.stderr)
    os.makedirs(args.out_dir, exist_ok=True)
    frames_out = os.path.join(args.out_dir, "scaling-frames.csv")
    models_csv = os.path.join(args.out_dir, "scaling-models.csv")
    cmd = [args.bench, f"--models_dir={args.models_out}",
           f"--frames={args.shoot_frames}",
           "--models=" + ",".join(name for _, name in models), "--methods=" + ",".join(methods),
           f"--limit={args.frames}", f"--reference_dir={os.path.join(args.out_dir, 'reference')}",
           f"--out={frames_out}", f"--models_out={models_csv}", "--min_time=0.1", "--benchmark_format=csv"]
    done = subprocess.run(cmd, stdout=subprocess.DEVNULL)
    if done.returncode != 0:
        sys.exit(f"run_scaling: {' '.join(cmd)} failed")
    with open(frames_out, newline="") as f:
        rows = list(csv.DictReader(f))
    with open(models_csv, newline="") as f:
        built = {(r["model"], r["method"]): r for r in csv.DictReader(f)}
    family = dict((name, fam) for fam, name in models)
    out = []
    for (model, method), b in built.items():
        cell = [r for r in rows if r["model"] == model and r["method"] == method]
        row = {"family": family.get(model, ""), "model": model, "triangles": b["triangles"], "method": method,
               "status": b["status"], "note": b["note"]}
        if b["status"] == "ok":
            times = [float(r["time_us"]) / 1000 for r in cell]
            row.update(frames=len(cell), mean_ms=statistics.fmean(times), worst_ms=max(times),
                       memory_bytes=b["memory_bytes"], bytes_per_triangle=b["bytes_per_triangle"],
                       build_ms=b["build_ms"], not_correct=sum(r["verdict"] != "correct" for r in cell))
        out.append(row)
    path = os.path.join(args.out_dir, "scaling.csv")
    with open(path + ".partial", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS)
        w.writeheader()
        w.writerows(out)
    os.replace(path + ".partial", path)
    for fam in sorted({f for f, _ in models}):
        for method in methods:
            ok = [r for r in out if r["family"] == fam and r["method"] == method and r["status"] == "ok"]
            if len(ok) >= 2:
                t = fit_exponent([(int(r["triangles"]), r["mean_ms"]) for r in ok])
                m = fit_exponent([(int(r["triangles"]), float(r["memory_bytes"])) for r in ok])
                print(f"run_scaling: {fam:10} {method:13} time ~ n^{t:.2f}, memory ~ n^{m:.2f} "
                      f"({len(ok)} sizes)")
    print(f"run_scaling: done in {time.time() - start:.0f} s", file=sys.stderr)


if __name__ == "__main__":
    main()

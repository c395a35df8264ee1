"""A picture of one shoot query, as the thesis draws its scenario (Figure 4.3's insets): the
fixed model (yellow), the moving one at the start (red), the end (blue) and the time of
contact RSS-CA reported (green), the contact triangle pair marked (black, edged magenta). Rendered offline
with matplotlib's 3D axes from the model file (own reader, scenario.md's normalisation) and
the frames file; the triangle indices and t_c come from shoot.csv."""
import json
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

from . import thesis  # noqa: E402
from .figures import save  # noqa: E402
from .load import ResultsError  # noqa: E402


def read_obj(path):
    """Vertices and triangles of an OBJ file (polygons fan-triangulated, negative indices allowed)."""
    verts, tris = [], []
    with open(path) as f:
        for line in f:
            if line.startswith("v "):
                verts.append([float(x) for x in line.split()[1:4]])
            elif line.startswith("f "):
                idx = []
                for tok in line.split()[1:]:
                    i = int(tok.split("/")[0])
                    idx.append(i - 1 if i > 0 else len(verts) + i)
                for k in range(1, len(idx) - 1):
                    tris.append([idx[0], idx[k], idx[k + 1]])
    if not verts or not tris:
        raise ResultsError(f"{path}: no vertices or faces")
    return np.array(verts), np.array(tris, dtype=np.int64)


def read_ply_ascii(path):
    with open(path) as f:
        header = []
        for line in f:
            header.append(line.strip())
            if line.strip() == "end_header":
                break
        if "format ascii 1.0" not in header:
            raise ResultsError(f"{path}: only ASCII PLY is read by the picture's reader")
        nv = nf = 0
        for h in header:
            if h.startswith("element vertex"):
                nv = int(h.split()[2])
            elif h.startswith("element face"):
                nf = int(h.split()[2])
        verts = [list(map(float, f.readline().split()[:3])) for _ in range(nv)]
        tris = []
        for _ in range(nf):
            p = list(map(int, f.readline().split()))
            n, idx = p[0], p[1:1 + p[0]]
            for k in range(1, n - 1):
                tris.append([idx[0], idx[k], idx[k + 1]])
    return np.array(verts), np.array(tris, dtype=np.int64)


def read_mesh(path):
    if not os.path.exists(path):
        raise ResultsError(f"{path}: missing (model for the query picture)")
    if path.endswith(".obj"):
        return read_obj(path)
    if path.endswith(".ply"):
        return read_ply_ascii(path)
    raise ResultsError(f"{path}: the picture's reader takes OBJ and ASCII PLY only")


def normalise(v):
    """scenario.md: bounding-box centre to the origin, diagonal scaled to 100."""
    lo, hi = v.min(axis=0), v.max(axis=0)
    return (v - (lo + hi) / 2) * (100.0 / np.linalg.norm(hi - lo))


def quat_matrix(q):
    w, x, y, z = np.asarray(q, float) / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def axis_angle(axis, angle):
    a = np.asarray(axis, float)
    a /= np.linalg.norm(a)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K


def pose_at(frame, t):
    """The moving model's rotation and position at time t (scenario.md's interpolation)."""
    p0, p1 = np.array(frame["start"]["p"]), np.array(frame["end"]["p"])
    R = axis_angle(frame["spin_axis"], t * frame["spin_angle"]) @ quat_matrix(frame["start"]["q"])
    return R, (1 - t) * p0 + t * p1


def place(v, R, p):
    return v @ R.T + p


def tri_distance_sampled(a, b, n=12):
    """An upper bound on the distance of two triangles (points sampled on each), for the printed check."""
    w = np.array([(i / n, j / n) for i in range(n + 1) for j in range(n + 1 - i)])
    pa = a[0] + w[:, :1] * (a[1] - a[0]) + w[:, 1:] * (a[2] - a[0])
    pb = b[0] + w[:, :1] * (b[1] - b[0]) + w[:, 1:] * (b[2] - b[0])
    return np.sqrt(((pa[:, None, :] - pb[None, :, :]) ** 2).sum(-1)).min()


def shaded(v, tris, rgb, light=(0.4, 0.3, 0.86), alpha=1.0):
    tv = v[tris]
    n = np.cross(tv[:, 1] - tv[:, 0], tv[:, 2] - tv[:, 0])
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12)
    k = 0.35 + 0.65 * np.abs(n @ (np.array(light) / np.linalg.norm(light)))
    cols = np.clip(np.array(rgb)[None, :] * k[:, None], 0, 1)
    pc = Poly3DCollection(tv, facecolors=np.c_[cols, np.full(len(cols), alpha)], linewidths=0)
    return pc


def view_perpendicular(ax, n):
    """Point the camera along a direction perpendicular to n (so n lies in the picture plane)."""
    n = np.asarray(n, float) / np.linalg.norm(n)
    up = np.array([0.0, 0.0, 1.0]) if abs(n[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    c = np.cross(n, up)
    c = 0.8 * c / np.linalg.norm(c) + 0.35 * np.cross(n, c / np.linalg.norm(c))
    c /= np.linalg.norm(c)
    ax.view_init(elev=np.degrees(np.arcsin(c[2])), azim=np.degrees(np.arctan2(c[1], c[0])))


def choose(shoot, prefer="torusknot.obj"):
    r = shoot[(shoot["method"] == thesis.METHOD) & (shoot["collide"] == 1) & (shoot["frame"] >= 0)]
    if r.empty:
        return None
    models = [prefer] if prefer in set(r["model"]) else [m for m in r["model"].unique() if m.endswith(".obj")]
    if not models:
        return None
    return r[r["model"] == models[0]].sort_values("frame").iloc[0]


def draw(res, models_dir, frames_path, out_dir, max_tris=12000):
    """The picture of one query of the frames file's set (its stem: shoot-1.json is shoot-1)."""
    frame_set = os.path.splitext(os.path.basename(frames_path))[0]
    row = choose(res.shoot[res.shoot["frame_set"] == frame_set])
    if row is None:
        print(f"analysis: note: no RSS-CA contact on an OBJ model of {frame_set} in shoot.csv; query picture skipped")
        return None
    model = row["model"]
    if not os.path.exists(frames_path):
        print(f"analysis: note: {frames_path} missing; query picture skipped")
        return None
    with open(frames_path) as f:
        frame = json.load(f)["frames"][int(row["frame"])]
    v, tris = read_mesh(os.path.join(models_dir, model))
    v = normalise(v)
    Rf, pf = quat_matrix(frame["fixed"]["q"]), np.array(frame["fixed"]["p"])
    fixed = place(v, Rf, pf)
    tc = float(row["toc"])
    poses = {"start": pose_at(frame, 0.0), "end": pose_at(frame, 1.0), "contact": pose_at(frame, tc)}
    moving = {k: place(v, *rp) for k, rp in poses.items()}
    ta, tb = int(row["tri_moving"]), int(row["tri_fixed"])
    ca, cb = moving["contact"][tris[ta]], fixed[tris[tb]]
    d = tri_distance_sampled(ca, cb)
    print(f"analysis: query picture: {model} frame {int(row['frame'])}, t_c {tc:.6f}, contact pair ({ta}, {tb}): "
          f"sampled distance {d:.4g} (reported {row['distance']:.4g})")
    stride = max(1, len(tris) // max_tris)
    sub = tris[::stride]
    fig = plt.figure(figsize=(11, 5.2))
    ax = fig.add_subplot(1, 2, 1, projection="3d")
    for verts, rgb, a in [(fixed, (0.95, 0.8, 0.1), 1.0), (moving["start"], (0.85, 0.15, 0.1), 0.6),
                          (moving["end"], (0.15, 0.3, 0.9), 0.6), (moving["contact"], (0.1, 0.7, 0.2), 1.0)]:
        ax.add_collection3d(shaded(verts, sub, rgb, alpha=a))
    allv = np.vstack([fixed] + list(moving.values()))
    lo, hi = allv.min(0), allv.max(0)
    c, r = (lo + hi) / 2, (hi - lo).max() / 2
    ax.set_xlim(c[0] - r, c[0] + r); ax.set_ylim(c[1] - r, c[1] + r); ax.set_zlim(c[2] - r, c[2] + r)
    path = np.array([poses[k][1] for k in ("start", "end")])
    ax.plot(path[:, 0], path[:, 1], path[:, 2], "k:", lw=1)
    view_perpendicular(ax, path[1] - path[0])
    ax.set_box_aspect(None, zoom=1.5)
    ax.set_title(f"{thesis.pretty(model)}, {frame_set} frame {int(row['frame'])}: fixed (yellow), moving at t=0 (red),\n"
                 f"t=1 (blue) and RSS-CA's t_c={tc:.4f} (green)" + (f"; 1 triangle in {stride} drawn" if stride > 1 else ""),
                 fontsize=8)
    ax.set_axis_off()
    # close-up: the triangles near the contact, both models at t_c
    ax2 = fig.add_subplot(1, 2, 2, projection="3d")
    p = (ca.mean(0) + cb.mean(0)) / 2
    rad = 6.0
    ax2.computed_zorder = False
    near = lambda verts: tris[np.linalg.norm(verts[tris].mean(1) - p, axis=1) < rad]
    ax2.add_collection3d(shaded(fixed, near(fixed), (0.95, 0.8, 0.1)))
    ax2.add_collection3d(shaded(moving["contact"], near(moving["contact"]), (0.1, 0.7, 0.2), alpha=0.85))
    for t3 in (ca, cb):
        ax2.add_collection3d(Poly3DCollection([t3], facecolors="k", edgecolors="m", linewidths=1.5, zorder=10))
    ax2.scatter(*p, color="m", s=30, depthshade=False, zorder=11)
    view_perpendicular(ax2, np.cross(cb[1] - cb[0], cb[2] - cb[0]))
    ax2.set_box_aspect(None, zoom=1.3)
    ax2.set_xlim(p[0] - rad, p[0] + rad); ax2.set_ylim(p[1] - rad, p[1] + rad); ax2.set_zlim(p[2] - rad, p[2] + rad)
    ax2.set_title(f"close-up at t_c: contact triangles {ta} (moving) and {tb} (fixed) in black, edged magenta,\n"
                  f"distance {row['distance']:.2e} (threshold 1e-3)", fontsize=8)
    ax2.set_axis_off()
    fig.tight_layout()
    return save(fig, out_dir, f"query-{thesis.pretty(model)}")

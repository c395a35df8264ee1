"""Each table's numbers against values computed by hand from fixtures/ (see the comments)."""
import math

import pytest

from analysis import tables


def shoot1(res):
    return tables.of_set(res.shoot, "shoot-1")


def shoot3(res):
    return tables.of_set(res.shoot, "shoot-3")


def row(df, model, method):
    r = df[(df["model"] == model) & (df["method"] == method)]
    assert len(r) == 1
    return r.iloc[0]


def test_time_table(res):
    t = tables.table_time(shoot1(res))
    g = row(t, "golf.obj", "rssca")          # 1000, 3000, 2000 us
    assert g["avg_ms"] == pytest.approx(2.0)
    assert g["worst_ms"] == pytest.approx(3.0)
    assert g["frames"] == 3 and g["colliding"] == 2
    assert g["iterations"] == pytest.approx(5.0)  # (6 + 8 + 1) / 3
    assert row(t, "golf.obj", "fast")["avg_ms"] == pytest.approx(1.0)   # 500, 1500, 1000 us
    f = row(t, "golf.obj", "fcl")             # 100, 300, 200 ms; iterations -1: unknown
    assert f["avg_ms"] == pytest.approx(200.0) and f["worst_ms"] == pytest.approx(300.0)
    assert math.isnan(f["iterations"])
    assert row(t, "teapot.obj", "rssca")["avg_ms"] == pytest.approx(5.0)
    assert row(t, "teapot.obj", "fast")["status"] == "not_applicable"
    # order: golf before teapot, rssca first
    assert list(t["method"][:3]) == ["rssca", "fast", "fcl"]


def test_time_table_with_thesis(res):
    from analysis import thesis
    t = tables.table_time(shoot1(res), thesis.SHOOT)
    assert row(t, "golf.obj", "rssca")["thesis_avg_ms"] == 4.25
    assert row(t, "golf.obj", "fast")["thesis_worst_ms"] == 300.0
    assert math.isnan(row(t, "golf.obj", "fcl")["thesis_avg_ms"])


def test_memory_table(res):
    m = tables.table_memory(tables.memory_of_set(res.models, "shoot-1"))
    assert row(m, "golf.obj", "rssca")["memory_mb"] == pytest.approx(0.1)
    assert row(m, "golf.obj", "fcl")["memory_mb"] == pytest.approx(0.5)
    assert math.isnan(row(m, "teapot.obj", "fast")["memory_mb"])


def test_drop_table(res):
    d = tables.table_time(res.drop)
    assert row(d, "golf.obj", "rssca")["avg_ms"] == pytest.approx(0.005)   # (1 + 9) / 2 us
    assert row(d, "golf.obj", "fast")["worst_ms"] == pytest.approx(0.036)


def test_pieces_table(res):
    p = tables.table_pieces(res.models, res.pieces).set_index("model")
    assert p.loc["golf.obj", "pieces"] == 250
    assert p.loc["golf.obj", "triangles_per_piece"] == pytest.approx(4.0)   # 1000 / 250
    assert p.loc["golf.obj", "thesis_hulls"] == 4117
    assert bool(p.loc["golf.obj", "fast_applicable"]) and not bool(p.loc["teapot.obj", "fast_applicable"])
    assert math.isnan(p.loc["teapot.obj", "pieces"])
    empty = tables.table_pieces(res.models, None)
    assert empty["pieces"].isna().all()


def test_claims_table(res):
    c = tables.table_claims(shoot1(res), tables.memory_of_set(res.models, "shoot-1"), res.drop)
    g = c[(c["scenario"] == "shoot") & (c["model"] == "golf.obj")].iloc[0]
    assert g["speedup_fast"] == pytest.approx(0.5)        # FAST 1.0 ms / RSS-CA 2.0 ms
    assert g["worst_fast"] == pytest.approx(0.5)          # 1.5 / 3.0
    assert g["memory_fast"] == pytest.approx(3.0)         # 300000 / 100000
    assert g["thesis_speedup_fast"] == pytest.approx(10.6 / 4.25)
    assert g["thesis_memory_fast"] == pytest.approx(19 / 3.3)
    assert "teapot.obj" not in set(c["model"])            # no claim and no FAST-like to set beside it
    d = c[(c["scenario"] == "drop") & (c["model"] == "golf.obj")].iloc[0]
    assert d["speedup_fast"] == pytest.approx(4.0)        # 20 us / 5 us
    assert d["worst_fast"] == pytest.approx(4.0)          # 36 / 9


def test_accuracy_table(res):
    a = tables.table_accuracy(shoot1(res))
    g = row(a, "golf.obj", "rssca")
    assert (g["correct"], g["missed"], g["contacts"]) == (3, 0, 2)
    assert g["toc_err_median"] == pytest.approx(2e-7)    # of 1e-7, 3e-7
    assert g["toc_err_max"] == pytest.approx(3e-7)
    f = row(a, "golf.obj", "fcl")
    assert (f["correct"], f["missed"], f["late"], f["early"]) == (1, 1, 1, 0)
    assert f["toc_err_max"] == pytest.approx(0.6)


def test_other_frame_set(res):
    t = tables.table_time(shoot3(res))
    assert "thesis_avg_ms" not in t.columns                # the thesis reports shoot-1 only
    assert row(t, "golf.obj", "rssca")["avg_ms"] == pytest.approx(6.0)   # 4000, 8000 us
    f = row(t, "golf.obj", "fcl")                          # ran on frame 0 of the set's 2
    assert f["frames"] == 1 and f["coverage"] == "first 1 frames"
    assert row(t, "golf.obj", "fast")["coverage"] == ""
    a = tables.table_accuracy(shoot3(res))
    assert row(a, "golf.obj", "fast")["false_contact"] == 1


def test_ratios(res):
    one = tables.table_ratios(shoot1(res), tables.memory_of_set(res.models, "shoot-1"))
    assert row(one, "golf.obj", "fcl")["time_ratio"] == pytest.approx(100.0)    # 200 / 2
    assert row(one, "golf.obj", "fcl")["memory_ratio"] == pytest.approx(5.0)
    r = tables.table_ratios(shoot3(res), tables.memory_of_set(res.models, "shoot-3"))
    assert "rssca" not in set(r["method"])
    assert row(r, "golf.obj", "fast")["time_ratio"] == pytest.approx(1 / 6)     # 1 ms / 6 ms
    assert row(r, "golf.obj", "fcl")["worst_ratio"] == pytest.approx(150 / 8)
    assert row(r, "golf.obj", "fast")["memory_ratio"] == pytest.approx(2.5)   # 300000 / 120000
    d = tables.table_ratios(res.drop)
    assert row(d, "golf.obj", "fast")["time_ratio"] == pytest.approx(4.0) and "memory_ratio" not in d.columns


def test_frame_sets(res):
    s = tables.table_frame_sets(res.shoot)
    g = s[(s["frame_set"] == "shoot-3") & (s["method"] == "rssca")].iloc[0]
    assert g["slowdown_max"] == pytest.approx(3.0)        # golf 6 ms here, 2 ms on shoot-1
    assert g["slowdown_model"] == "golf" and g["models"] == 1
    one = s[(s["frame_set"] == "shoot-1") & (s["method"] == "rssca")].iloc[0]
    assert (one["models"], one["frames"], one["not_correct"]) == (2, 5, 0)
    assert math.isnan(one["slowdown_max"])                # no slow-down against itself
    assert s[(s["frame_set"] == "shoot-3") & (s["method"] == "fast")].iloc[0]["not_correct"] == 1
    fcl = s[(s["frame_set"] == "shoot-3") & (s["method"] == "fcl")].iloc[0]
    assert fcl["coverage"] == "first 1 frames on 1 of 1 models"


def test_stability_matrix(tmp_path):
    import pandas as pd
    s = pd.DataFrame({"case": ["graze", "graze", "touch"], "method": ["rssca", "fcl", "rssca"],
                      "verdict": ["correct", "missed", "correct"]})
    m = tables.table_stability(s)
    assert m.loc["graze", "fcl"] == "missed" and m.loc["touch", "rssca"] == "correct"
    assert pd.isna(m.loc["touch", "fcl"])
    assert tables.table_stability(None) is None


def test_written_tables(res, tmp_path):
    made = tables.write_all(res, str(tmp_path))
    assert "stability" not in made               # no stability.csv in the fixture
    assert {"table4_1a_time", "time_shoot-3", "accuracy_shoot-1", "accuracy_shoot-3", "ratios_shoot-3",
            "frame_sets"} <= set(made) and "time_shoot-1" not in made
    for name in made:
        for ext in ("md", "tex", "csv"):
            p = tmp_path / f"{name}.{ext}"
            assert p.exists() and p.stat().st_size > 0
    md = (tmp_path / "table4_1a_time.md").read_text()
    assert "| golf | rssca | 3 | 2 | 2.00 | 3.00 | 5.00 | 4.25 | 8.00 |" in md
    assert "| teapot | fast | 0 | n/a |" in md
    assert "note" not in md.splitlines()[0]       # every cell of shoot-1 ran every frame
    md3 = (tmp_path / "time_shoot-3.md").read_text()
    assert "| golf | fcl | 1 | 0 | 150 | 150 |  | first 1 frames |" in md3
    tex = (tmp_path / "claims.tex").read_text()
    assert r"\toprule" in tex and "0.500" in tex


def test_fmt():
    assert tables.fmt(float("nan")) == ""
    assert tables.fmt(2.0) == "2.00"
    assert tables.fmt(123.4) == "123"
    assert tables.fmt(3e-7) == "3.00e-07"
    assert tables.fmt(7.0, integer=True) == "7"

"""Each table's numbers against values computed by hand from fixtures/ (see the comments)."""
import math

import pytest

from analysis import tables


def row(df, model, method):
    r = df[(df["model"] == model) & (df["method"] == method)]
    assert len(r) == 1
    return r.iloc[0]


def test_time_table(res):
    t = tables.table_time(res.shoot)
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
    t = tables.table_time(res.shoot, thesis.SHOOT)
    assert row(t, "golf.obj", "rssca")["thesis_avg_ms"] == 4.25
    assert row(t, "golf.obj", "fast")["thesis_worst_ms"] == 300.0
    assert math.isnan(row(t, "golf.obj", "fcl")["thesis_avg_ms"])


def test_memory_table(res):
    m = tables.table_memory(res.models)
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
    c = tables.table_claims(res.shoot, res.models, res.drop)
    g = c[(c["scenario"] == "shoot") & (c["model"] == "golf.obj")].iloc[0]
    assert g["speedup_fast"] == pytest.approx(0.5)        # FAST 1.0 ms / RSS-CA 2.0 ms
    assert g["worst_fast"] == pytest.approx(0.5)          # 1.5 / 3.0
    assert g["memory_fast"] == pytest.approx(3.0)         # 300000 / 100000
    assert g["speedup_fcl"] == pytest.approx(100.0)       # 200 / 2
    assert g["memory_fcl"] == pytest.approx(5.0)
    assert g["thesis_speedup_fast"] == pytest.approx(10.6 / 4.25)
    assert g["thesis_memory_fast"] == pytest.approx(19 / 3.3)
    t = c[(c["scenario"] == "shoot") & (c["model"] == "teapot.obj")].iloc[0]
    assert math.isnan(t["speedup_fast"])
    d = c[(c["scenario"] == "drop") & (c["model"] == "golf.obj")].iloc[0]
    assert d["speedup_fast"] == pytest.approx(4.0)        # 20 us / 5 us
    assert d["worst_fast"] == pytest.approx(4.0)          # 36 / 9


def test_accuracy_table(res):
    a = tables.table_accuracy(res.shoot)
    g = row(a, "golf.obj", "rssca")
    assert (g["correct"], g["missed"], g["contacts"]) == (3, 0, 2)
    assert g["toc_err_median"] == pytest.approx(2e-7)    # of 1e-7, 3e-7
    assert g["toc_err_max"] == pytest.approx(3e-7)
    f = row(a, "golf.obj", "fcl")
    assert (f["correct"], f["missed"], f["late"], f["early"]) == (1, 1, 1, 0)
    assert f["toc_err_max"] == pytest.approx(0.6)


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
    for name in made:
        for ext in ("md", "tex", "csv"):
            p = tmp_path / f"{name}.{ext}"
            assert p.exists() and p.stat().st_size > 0
    md = (tmp_path / "table4_1a_time.md").read_text()
    assert "| golf | rssca | 3 | 2 | 2.00 | 3.00 | 5.00 | 4.25 | 8.00 |" in md
    assert "| teapot | fast | 0 | n/a |" in md
    tex = (tmp_path / "claims.tex").read_text()
    assert r"\toprule" in tex and "0.500" in tex


def test_fmt():
    assert tables.fmt(float("nan")) == ""
    assert tables.fmt(2.0) == "2.00"
    assert tables.fmt(123.4) == "123"
    assert tables.fmt(3e-7) == "3.00e-07"
    assert tables.fmt(7.0, integer=True) == "7"

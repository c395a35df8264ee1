"""make compare: a copy of the fixture against the fixture, changed one way at a time."""
import json
import os
import shutil

import pandas as pd
import pytest

from analysis import compare
from analysis.tests.test_load import legacy

from .conftest import FIXTURES


@pytest.fixture
def pair(tmp_path):
    """BASE and NEW: two copies of the fixture results folder."""
    base, new = tmp_path / "base", tmp_path / "new"
    shutil.copytree(FIXTURES, base)
    shutil.copytree(FIXTURES, new)
    return str(base), str(new)


def edit(folder, name, where, **values):
    """Set columns of the rows of FOLDER/NAME matching `where` (column: value)."""
    p = os.path.join(folder, name)
    df = pd.read_csv(p, dtype={"note": str}, keep_default_na=False)
    m = pd.Series(True, index=df.index)
    for c, v in where.items():
        m &= df[c] == v
    assert m.any(), where
    for c, v in values.items():
        df.loc[m, c] = v(df.loc[m, c]) if callable(v) else v
    df.to_csv(p, index=False)


def run(base, new):
    code = compare.main([base, new])
    return code, pd.read_csv(os.path.join(new, "compare.csv")), open(os.path.join(new, "compare.md")).read()


GOLF_RSSCA = dict(frame_set="shoot-1", model="golf.obj", method="rssca")


def test_unchanged_copy(pair):
    code, df, md = run(*pair)
    assert code == 0
    assert set(df["kind"]) == {"time"}                       # no answer, status, added or removed rows
    assert (df["time_ratio"] == 1).all() and (df["timing"] == "no shift").all()
    assert len(df) == 9                                      # the fixture's cells that ran (shoot 8 - 1 n/a + drop 2)
    assert "Answers correct in BASE and not in NEW: **0** (exit status 0)" in md


def test_flipped_verdict_fails(pair):
    edit(pair[1], "shoot.csv", dict(GOLF_RSSCA, frame=0), verdict="late")
    code, df, md = run(*pair)
    assert code == 1
    a = df[df["kind"] == "answer"]
    assert len(a) == 1 and a.iloc[0]["changed"] == "verdict" and a.iloc[0]["frame"] == 0
    assert (a.iloc[0]["base_verdict"], a.iloc[0]["new_verdict"]) == ("correct", "late")
    assert "**1** (exit status 1)" in md


def test_verdict_becoming_correct_passes(pair):
    # fcl's missed frame 0 of shoot-1 turns correct: a change, not a failure
    edit(pair[1], "shoot.csv", dict(frame_set="shoot-1", model="golf.obj", method="fcl", frame=0), verdict="correct")
    code, df, _ = run(*pair)
    assert code == 0 and (df["kind"] == "answer").sum() == 1


def test_changed_toc(pair):
    edit(pair[1], "shoot.csv", dict(GOLF_RSSCA, frame=1), toc=0.3 + 1e-9)
    edit(pair[1], "shoot.csv", dict(GOLF_RSSCA, frame=0), toc=0.5 + 1e-13)   # within 1e-12: no change
    code, df, md = run(*pair)
    a = df[df["kind"] == "answer"]
    assert code == 0 and len(a) == 1
    assert a.iloc[0]["frame"] == 1 and a.iloc[0]["changed"] == "toc"
    assert "0.300000001" in md


def test_changed_triangle_pair(pair):
    edit(pair[1], "drop.csv", dict(method="fast", frame=1), tri_fixed=7)
    _, df, _ = run(*pair)
    a = df[df["kind"] == "answer"].iloc[0]
    assert a["changed"] == "triangles" and (a["base_tri"], a["new_tri"]) == ("1,1", "1,7")


def test_twice_slower_cell(pair):
    edit(pair[1], "shoot.csv", dict(frame_set="shoot-1", model="golf.obj", method="fast"), time_us=lambda t: t * 2)
    code, df, md = run(*pair)
    t = df[df["kind"] == "time"].set_index(["frame_set", "model", "method"])
    slow = t.loc[("shoot-1", "golf.obj", "fast")]
    assert code == 0
    assert slow["time_ratio"] == pytest.approx(2.0) and slow["timing"] == "slower"
    assert slow["ratio_low"] == pytest.approx(2.0)           # every frame twice as slow: no spread
    assert (t.drop(("shoot-1", "golf.obj", "fast"))["timing"] == "no shift").all()
    assert "timing shifts: 1" in md


def test_noise_is_not_a_shift(pair):
    # one of three frames 1.3x slower: ratio above 1.1 but the interval reaches below it
    edit(pair[1], "shoot.csv", dict(GOLF_RSSCA, frame=1), time_us=lambda t: t * 1.3)
    _, df, _ = run(*pair)
    t = df[(df["kind"] == "time") & (df["model"] == "golf.obj") & (df["method"] == "rssca")
           & (df["frame_set"] == "shoot-1")].iloc[0]
    assert t["time_ratio"] == pytest.approx(6900 / 6000)     # (1000 + 3900 + 2000) / 6000
    assert t["ratio_low"] < compare.SHIFT and t["timing"] == "no shift"


def test_machines_differ(pair):
    edit(pair[1], "shoot.csv", dict(frame_set="shoot-1", model="golf.obj", method="fast"), time_us=lambda t: t * 2)
    p = os.path.join(pair[1], "machine.json")
    m = json.load(open(p))
    m["cpu"] = "Other CPU"
    json.dump(m, open(p, "w"))
    code, df, md = run(*pair)
    assert code == 0
    assert (df.loc[df["kind"] == "time", "timing"] == "not judged (machines differ)").all()
    assert "cpu: Test CPU -> Other CPU" in md and "timing shifts: not judged" in md


def test_added_and_removed_cells(pair):
    base, new = pair
    p = os.path.join(new, "shoot.csv")
    df = pd.read_csv(p, dtype={"note": str}, keep_default_na=False)
    df = df[df["frame_set"] != "shoot-3"]
    extra = df[(df["frame_set"] == "shoot-1") & (df["method"] == "rssca")].assign(method="rssca-toc")
    pd.concat([df, extra]).to_csv(p, index=False)
    code, out, _ = run(base, new)
    assert code == 0        # a cell that is gone is listed, not an answer turned wrong
    assert set(out.loc[out["kind"] == "removed", "method"]) == {"rssca", "fast", "fcl"}
    assert set(out.loc[out["kind"] == "added", "model"]) == {"golf.obj", "teapot.obj"}


def test_cell_that_no_longer_runs_fails(pair):
    edit(pair[1], "shoot.csv", dict(frame_set="shoot-3", method="fast"), frame=-1, verdict="error")
    # both rows are now frame -1: the cell did not run (status error)
    code, df, _ = run(*pair)
    s = df[df["kind"] == "status"].iloc[0]
    assert code == 1 and (s["base_verdict"], s["new_verdict"], s["frames"]) == ("ok", "error", 1)


def test_legacy_base(pair):
    # BASE from before frame sets (no frame_set): its shoot rows are shoot-1, its drop rows drop-golf
    base, new = pair
    legacy(base)
    code, df, _ = run(base, new)
    assert code == 0
    assert set(df.loc[df["kind"] == "added", "frame_set"]) == {"shoot-3"}
    assert "removed" not in set(df["kind"]) and (df.loc[df["kind"] == "time", "time_ratio"] == 1).all()


def test_missing_folder(tmp_path, pair, capsys):
    assert compare.main([str(tmp_path / "nothing"), pair[1]]) == 2
    assert "nothing: missing" in capsys.readouterr().err

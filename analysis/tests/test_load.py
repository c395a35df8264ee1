"""A missing or malformed results file gives a clear error naming it."""
import os

import pytest

from analysis.load import Results, ResultsError
from analysis.make_all import main


def test_reads_fixture(res):
    assert len(res.shoot) == 17 and res.drop is not None and res.sweep is None
    assert set(res.shoot["frame_set"]) == {"shoot-1", "shoot-3"}


def test_methods_from_methods_csv(res):
    # registry order and labels from methods.csv, colours by position
    assert res.methods.names == ["rssca", "rssca-toc", "fast", "fcl-oriented", "fcl"]
    assert res.methods.label("fast") == "FAST-like"
    assert res.methods.color("rssca") != res.methods.color("rssca-toc")
    assert list(dict.fromkeys(res.shoot["method"])) == ["rssca", "fast", "fcl"]


def legacy(results_dir):
    """The fixture as results from before frame sets: no frame_set, no methods.csv, models.csv
    with shoot-1's rows only and without scenario and frame_set."""
    import pandas as pd
    for name in ["shoot.csv", "drop.csv"]:
        p = os.path.join(results_dir, name)
        df = pd.read_csv(p, dtype=str, keep_default_na=False)
        df[df["frame_set"] != "shoot-3"].drop(columns="frame_set").to_csv(p, index=False)
    p = os.path.join(results_dir, "models.csv")
    m = pd.read_csv(p, dtype=str, keep_default_na=False)
    m[m["frame_set"] == "shoot-1"].drop(columns=["scenario", "frame_set"]).to_csv(p, index=False)
    os.remove(os.path.join(results_dir, "methods.csv"))


def test_legacy_results(results_dir):
    legacy(results_dir)
    r = Results(results_dir)
    assert set(r.shoot["frame_set"]) == {"shoot-1"} and set(r.drop["frame_set"]) == {"drop-golf"}
    assert set(r.models["frame_set"]) == {"shoot-1"} and set(r.models["scenario"]) == {"shoot"}
    # no methods.csv: the methods in order of appearance, named by themselves
    assert r.methods.names == ["rssca", "fast", "fcl"] and r.methods.label("fast") == "fast"


def test_legacy_frame_set_from_provenance(results_dir):
    legacy(results_dir)
    os.makedirs(os.path.join(results_dir, "provenance"))
    with open(os.path.join(results_dir, "provenance", "shoot.json"), "w") as f:
        f.write('{"command": "make shoot SHOOT_FRAMES=../shared/bench/frames/shoot-3.json"}')
    assert set(Results(results_dir).shoot["frame_set"]) == {"shoot-3"}


@pytest.mark.parametrize("name", ["shoot.csv", "models.csv", "machine.json"])
def test_missing_file(results_dir, name):
    os.remove(os.path.join(results_dir, name))
    with pytest.raises(ResultsError, match=name + ": missing"):
        Results(results_dir)


def test_missing_optional_file_is_a_note(results_dir, capsys):
    os.remove(os.path.join(results_dir, "drop.csv"))
    r = Results(results_dir)
    assert r.drop is None
    assert "drop.csv not present" in capsys.readouterr().out


def _rewrite(path, old, new):
    with open(path) as f:
        s = f.read()
    assert old in s
    with open(path, "w") as f:
        f.write(s.replace(old, new, 1))


def test_wrong_columns(results_dir):
    p = os.path.join(results_dir, "shoot.csv")
    _rewrite(p, "time_us,", "time_ms,")
    with pytest.raises(ResultsError, match=r"shoot\.csv: columns"):
        Results(results_dir)


def test_not_a_number(results_dir):
    p = os.path.join(results_dir, "drop.csv")
    _rewrite(p, ",1,1,10,ok,correct", ",fast,1,10,ok,correct")
    with pytest.raises(ResultsError, match=r"drop\.csv: line 2: column time_us: 'fast' is not a number"):
        Results(results_dir)


def test_unknown_verdict(results_dir):
    _rewrite(os.path.join(results_dir, "shoot.csv"), "ok,late", "ok,tardy")
    with pytest.raises(ResultsError, match=r"shoot\.csv: line \d+: unknown verdict 'tardy'"):
        Results(results_dir)


def test_bad_json(results_dir):
    with open(os.path.join(results_dir, "machine.json"), "w") as f:
        f.write("{not json")
    with pytest.raises(ResultsError, match=r"machine\.json: not valid JSON"):
        Results(results_dir)


def test_empty_csv(results_dir):
    open(os.path.join(results_dir, "models.csv"), "w").close()
    with pytest.raises(ResultsError, match=r"models\.csv: cannot be read"):
        Results(results_dir)


def test_cli_exit_status(results_dir, tmp_path, capsys):
    os.remove(os.path.join(results_dir, "shoot.csv"))
    assert main(["--results", results_dir, "--numbers", str(tmp_path / "n.tex"), "--no-figures"]) == 2
    err = capsys.readouterr().err
    assert "shoot.csv: missing" in err and results_dir in err


def test_cli_removes_stale_outputs(results_dir, tmp_path):
    # a table of an older analysis (accuracy_shoot before frame sets) does not outlive it
    os.makedirs(os.path.join(results_dir, "tables"))
    stale = os.path.join(results_dir, "tables", "accuracy_shoot.md")
    open(stale, "w").close()
    assert main(["--results", results_dir, "--numbers", str(tmp_path / "n.tex"), "--no-figures"]) == 0
    assert not os.path.exists(stale)
    assert os.path.exists(os.path.join(results_dir, "tables", "accuracy_shoot-1.md"))

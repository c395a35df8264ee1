"""Every figure file is written and non-empty; numbers.tex holds the hand-computed values and
defines every macro the paper uses."""
import json
import os
import re

import pytest

from analysis import figures, numbers

HERE = os.path.dirname(__file__)
PAPER = os.path.join(HERE, "..", "..", "paper", "paper.tex")

TETRA = """v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"""


def frames_file(path, n=3):
    f = {"fixed": {"q": [1, 0, 0, 0], "p": [0, 0, 0]},
         "start": {"q": [1, 0, 0, 0], "p": [-150, 0, 0]}, "end": {"q": [1, 0, 0, 0], "p": [150, 0, 0]},
         "spin_axis": [0, 0, 1], "spin_angle": 0.785398}
    with open(path, "w") as fh:
        json.dump({"scenario": "shoot", "frames": [f] * n}, fh)


def test_every_figure_written(res, tmp_path):
    models = tmp_path / "models"
    models.mkdir()
    (models / "golf.obj").write_text(TETRA)
    frames_file(tmp_path / "shoot-1.json")
    out = tmp_path / "figures"
    made = figures.write_all(res, str(out), str(models), str(tmp_path / "shoot-1.json"))
    names = {os.path.basename(p) for p in made}
    for n in ["frames-shoot-1-golf", "frames-shoot-1-teapot", "frames-shoot-3-golf", "frames-drop-golf",
              "speed-accuracy-shoot-1", "speed-accuracy-shoot-3", "rssca-stages", "scaling", "query-golf"]:
        for ext in ("png", "pdf"):
            assert f"{n}.{ext}" in names
    assert not any(n.startswith("ablation") for n in names)   # no sweep-frames.csv: skipped
    for p in made:
        assert os.path.getsize(p) > 1000, p


def test_sweep_figures(results_dir, tmp_path):
    """A sweep of shoot-1: curves on shoot-1's speed-accuracy chart, an ablation for each
    method with settings beyond the accuracy knobs (rssca here; fast has thresholds only)."""
    import pandas as pd
    from analysis.load import Results
    shoot = pd.read_csv(os.path.join(results_dir, "shoot.csv"), dtype=str, keep_default_na=False)
    one = shoot[(shoot["frame_set"] == "shoot-1") & shoot["method"].isin(["rssca", "fast"])].drop(columns="frame_set")
    parts = [one.assign(settings=s) for s in ["threshold=1e-3", "threshold=1e-2"]]
    parts.append(one[one["method"] == "rssca"].assign(settings="stage2=off"))
    sweep = pd.concat(parts)
    sweep[["settings"] + [c for c in sweep.columns if c != "settings"]].to_csv(
        os.path.join(results_dir, "sweep-frames.csv"), index=False)
    res = Results(results_dir)
    assert set(res.sweep["frame_set"]) == {"shoot-1"}          # no provenance: the sweep ran on shoot-1
    assert figures.ablation_methods(res.sweep) == ["rssca"]
    names = {os.path.basename(p) for p in figures.write_all(res, str(tmp_path / "figures"))}
    assert "ablation-rssca-shoot-1.png" in names and not any(n.startswith("ablation-fast") for n in names)


def sweep_with_ablation(results_dir):
    """sweep-frames.csv as run_sweep.py writes it now (frame_set a column): RSS-CA's thresholds and
    one ablation row on shoot-1, and RSS-CA-ToC's ablation on shoot-3 (golf: the defaults, 4 and
    8 ms; stage1=off twice as slow; split_ratio=0.1 half the time)."""
    import pandas as pd
    shoot = pd.read_csv(os.path.join(results_dir, "shoot.csv"), dtype=str, keep_default_na=False)
    one = shoot[(shoot["frame_set"] == "shoot-1") & (shoot["method"] == "rssca")]
    three = shoot[(shoot["frame_set"] == "shoot-3") & (shoot["method"] == "rssca")].assign(method="rssca-toc")
    times = three["time_us"].astype(float)
    parts = [one.assign(settings=s) for s in ["threshold=1e-3", "threshold=1e-2", "stage2=off"]]
    parts += [three.assign(settings="threshold=1e-3"),
              three.assign(settings="stage1=off", time_us=(2 * times).astype(str)),
              three.assign(settings="split_ratio=0.1", time_us=(times / 2).astype(str))]
    sweep = pd.concat(parts)
    sweep[["settings"] + [c for c in sweep.columns if c != "settings"]].to_csv(
        os.path.join(results_dir, "sweep-frames.csv"), index=False)


def test_ablation_per_frame_set(results_dir, tmp_path):
    """One ablation figure per method and frame set it ran on, named by both; a set with only an
    ablation (its defaults row) keeps shoot.csv's one point per method in its speed-accuracy figure."""
    from analysis.load import Results
    sweep_with_ablation(results_dir)
    res = Results(results_dir)
    assert list(res.sweep.groupby("frame_set")["settings"].nunique().items()) == [("shoot-1", 3), ("shoot-3", 3)]
    names = {os.path.basename(p) for p in figures.write_all(res, str(tmp_path / "figures"))}
    ablations = sorted(n for n in names if n.startswith("ablation") and n.endswith(".png"))
    assert ablations == ["ablation-rssca-shoot-1.png", "ablation-rssca-toc-shoot-3.png"]
    three = res.sweep[res.sweep["frame_set"] == "shoot-3"]
    assert figures.knob_sweep(three) is None and figures.knob_sweep(res.sweep[res.sweep["frame_set"] == "shoot-1"]) is not None
    g = figures.ablation_table(three, "rssca-toc")
    assert list(g.index) == ["defaults", "split_ratio=0.1", "stage1=off"] and list(g.columns) == ["golf.obj"]
    assert list(g["golf.obj"]) == [6.0, 3.0, 12.0]


def test_ablation_numbers(results_dir, tmp_path):
    from analysis.load import Results
    sweep_with_ablation(results_dir)
    path = tmp_path / "numbers.tex"
    numbers.write(Results(results_dir), str(path), results_dir)
    tex = path.read_text()
    want = {"AblationRsscaTocShootThreeModels": "golf", "AblationRsscaTocShootThreeDefaultsMs": "6.00",
            "AblationRsscaTocShootThreeMaxRatio": "2.00", "AblationRsscaTocShootThreeMaxSetting": "stage1=off",
            "AblationRsscaTocShootThreeMaxModel": "golf", "AblationRsscaTocShootThreeMinRatio": "0.500",
            "AblationRsscaTocShootThreeMinSetting": "split\\_ratio=0.1",
            "AblationRsscaShootOneMaxSetting": "stage2=off", "AblationRsscaShootOneMaxRatio": "1.00",
            "AblationRsscaTocShootOneModels": "n/a", "AblationFastShootFourMaxRatio": "n/a"}
    for k, v in want.items():
        assert f"\\newcommand{{\\{k}}}{{{v}}}" in tex, k
    assert "\\haveAblationRsscaTocShootThreetrue" in tex and "\\haveAblationRsscaShootOnetrue" in tex
    assert "\\haveAblationRsscaTocShootOnefalse" in tex


def test_settled_stage(res):
    s = figures.settled_stage(res.shoot[res.shoot["frame_set"] == "shoot-1"])
    # golf: exact, exact, spheres only; teapot: exact, spheres only
    assert list(s["stage"]) == [3, 3, 1, 3, 1]


def test_pareto():
    assert figures.pareto([(1, 5), (2, 2), (3, 3), (0.5, 9)]) == [3, 0, 1]


def test_numbers(res, tmp_path):
    path = tmp_path / "paper" / "numbers.tex"
    numbers.write(res, str(path), res.dir)
    tex = path.read_text()
    want = {"SpeedupFastGolf": "0.500", "MemRatioFastGolf": "3.00", "SpeedupFclGolf": "100",
            "ShootOneAvgMsRsscaGolf": "2.00", "ShootOneWorstMsFclGolf": "300", "NFastFaster": "1", "NFastModels": "1",
            "TotalRsscaCorrect": "5", "TotalRsscaFrames": "5", "TotalFclMissed": "1", "TotalFclContacts": "2",
            "TotalFclMissedPct": "50", "ShootStageOnePct": "40", "ShootStageThreePct": "60",
            "DropSpeedupFastGolf": "4.00", "ThesisSpeedupFastGolf": "2.49", "MachineCores": "4",
            "MachineMemoryGB": "8.00", "MemMBFastTeapot": "n/a", "ShootOneAvgMsRsscaTorusknot": "n/a",
            # per frame set (shoot-3: golf only, see test_tables' hand computations)
            "ShootThreeAvgMsRsscaGolf": "6.00", "ShootThreeSpeedupFastGolf": "0.167", "ShootThreeRsscaSlowdownMax": "3.00",
            "ShootThreeRsscaSlowdownModel": "golf", "ShootThreeFastNotCorrect": "1", "ShootThreeFclFrames": "1",
            "ShootOneRsscaFrames": "5", "ShootFourRsscaAvgMs": "n/a", "NShootThreeFrames": "2", "ShootSets": "shoot-1, shoot-3",
            # a registered method without rows gets the same macros, n/a
            "TotalRsscaTocFrames": "n/a", "SpeedupRsscaTocMin": "n/a", "ShootThreeRsscaTocAvgMs": "n/a",
            # a method's time over the FAST-like's (RSS-CA-ToC's target), n/a where either is missing
            "RsscaOverFastGolf": "2.00", "RsscaTocOverFastGolf": "n/a", "RsscaOverFastTeapot": "n/a"}
    for k, v in want.items():
        assert f"\\newcommand{{\\{k}}}{{{v}}}" in tex, k
    assert "\\havepiecestrue" in tex and "\\havesweepfalse" in tex
    assert "\\haveShootThreetrue" in tex and "\\haveShootFourfalse" in tex and "\\haveRsscaTocfalse" in tex
    names = re.findall(r"\\newcommand\{\\([A-Za-z]+)\}", tex)
    assert len(names) == len(set(names))


def test_paper_uses_only_defined_macros(res, tmp_path):
    path = tmp_path / "numbers.tex"
    numbers.write(res, str(path), res.dir)
    defined = set(re.findall(r"\\newcommand\{\\([A-Za-z]+)\}", path.read_text()))
    paper = open(PAPER).read()
    defined |= {m for m in re.findall(r"\\newif\\if([A-Za-z]+)", path.read_text() + paper)}
    body = paper[paper.index(r"\begin{document}"):]
    used = set(re.findall(r"\\([A-Z][A-Za-z]+)", body))
    latex = {"IfFileExists"}  # LaTeX's own
    missing = sorted(used - defined - latex)
    assert not missing, missing


@pytest.mark.parametrize("changes, shown", [
    (["ccd/MEASUREMENTS.md"], "0123456789 (modified: ccd/MEASUREMENTS.md)"),
    (["a.md", "b.md", "c.md", "d.md"], "0123456789 (modified)"),  # more than three: not listed
])
def test_commit_names_its_local_changes(results_dir, tmp_path, changes, shown):
    from analysis.load import Results
    machine = os.path.join(results_dir, "machine.json")
    with open(machine) as f:
        m = json.load(f)
    m.update(commit_dirty=True, local_changes=changes)
    with open(machine, "w") as f:
        json.dump(m, f)
    path = tmp_path / "numbers.tex"
    numbers.write(Results(results_dir), str(path), results_dir)
    assert "\\newcommand{\\MachineCommit}{" + shown + "}" in path.read_text()

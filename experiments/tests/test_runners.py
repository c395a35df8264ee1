"""run_cells.py's pool of untimed commands (their dependencies, order, failure) and run_sweep.py's
references and ablation rows, on small made-up plans (pytest; `make test` runs it)."""
import csv
import json
import os
import subprocess
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
RUNNERS = os.path.join(HERE, "..", "runners")
sys.path.insert(0, RUNNERS)

import run_cells  # noqa: E402
import run_sweep  # noqa: E402

# A stand-in tool: sleeps, fails when its --frames file is missing, then writes its --csv/--out file.
TOOL = """import os, sys, time
a = sys.argv[1:]
get = lambda flag: a[a.index(flag) + 1] if flag in a else None
time.sleep(float(get("--sleep") or 0))
if get("--frames") and not os.path.exists(get("--frames")):
    sys.exit("tool: " + get("--frames") + ": missing")
for flag in ("--csv", "--out"):
    if get(flag):
        open(get(flag), "w").write("done\\n")
"""


def plan_lines():
    """untimed.txt as plan_cells.py writes it, for two shoot sets, two models and one drop model."""
    r, b, m, f = "R", "B/bin", "M", "F"
    lines = [f"mkdir -p {r}/frames {r}/reference/drop-golf && {b}/ccd-drop --model {m}/golf.obj "
             f"--out {r}/frames/drop-golf.json --reference_csv {r}/reference/drop-golf/golf.csv --drops 3",
             f"{b}/fast-decompose --cache {r}/cache/fast --csv {r}/fast-pieces.csv {m}/golf.obj {m}/teapot.obj "
             "|| [ $? -eq 3 ]"]
    for s in ("shoot-1", "shoot-3"):
        for model in ("golf", "teapot"):
            lines.append(f"mkdir -p {r}/reference/{s} && {b}/ccd-reference --moving {m}/{model}.obj "
                         f"--frames {f}/{s}.json --csv {r}/reference/{s}/{model}.csv --limit 20")
    return lines


def test_the_planned_untimed_lines_are_independent():
    """Each line writes its own files (the drop its frames and their references); the folders
    every line of a set makes (mkdir -p) are not a dependency."""
    lines = plan_lines()
    assert run_cells.untimed_dependencies(lines) == [[] for _ in lines]
    assert run_cells.dependency_waves(lines) == [list(range(len(lines)))]
    written, named = run_cells.line_paths(lines[0])
    assert written == {"R/frames/drop-golf.json", "R/reference/drop-golf/golf.csv"}
    assert "R/frames/drop-golf.json" in named and "R/reference/drop-golf" not in named


def test_dependent_lines_wait_for_the_lines_they_need():
    lines = ["ccd-drop --model m.obj --out F/drop.json",                      # 0
             "ccd-reference --moving m.obj --frames F/drop.json --csv R/d.csv",  # 1 reads 0's frames
             "ccd-reference --moving a.obj --frames s.json --csv R/a.csv",      # 2
             "fast-decompose --cache C --csv p.csv a.obj",                       # 3
             "ccd-bench --set=cache=C --out=o.csv",                              # 4 reads in 3's cache folder
             "other --csv R/a.csv",                                              # 5 writes 2's file again
             "reader --frames=s.json --csv ./R/x.csv",                           # 6 nothing of the others'
             "rewrite --out s.json"]                                             # 7 writes what 2 and 6 read
    assert run_cells.untimed_dependencies(lines) == [[], [0], [], [], [3], [2], [], [2, 6]]
    assert run_cells.dependency_waves(lines) == [[0, 2, 3, 6], [1, 4, 5, 7]]


def test_last_state_keeps_what_a_terminal_shows():
    assert run_cells.last_state("\rframe 20/40\rframe 40/40\ndone\r\n\n") == "frame 40/40\ndone"


def write_plan(folder, untimed, cells):
    os.makedirs(folder, exist_ok=True)
    for name, lines in (("untimed.txt", untimed), ("cells.txt", cells)):
        with open(os.path.join(folder, name), "w") as f:
            f.writelines(line + "\n" for line in lines)


def run_cells_on(folder, *args):
    return subprocess.run([sys.executable, os.path.join(RUNNERS, "run_cells.py"), str(folder), *args],
                          capture_output=True, text=True, cwd=str(folder))


def test_the_pool_runs_a_reader_after_its_writer(tmp_path):
    """On two cores the simulation-like line and an independent one start together; the line
    that reads the simulation's frames starts only when it has ended (or it would fail)."""
    (tmp_path / "tool.py").write_text(TOOL)
    tool = f"{sys.executable} tool.py"
    untimed = [f"{tool} --sleep 1 --out frames.json",
               f"{tool} --sleep 0.2 --csv other.csv",
               f"{tool} --frames frames.json --csv ref.csv"]
    write_plan(tmp_path, untimed, [f"{tool} --frames ref.csv --csv cell.csv"])
    done = run_cells_on(tmp_path, "--untimed-jobs", "2")
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "cell.csv").exists()
    log = done.stderr.splitlines()
    started = [line for line in log if " started " in line]
    assert [line.split()[2] for line in started] == ["1/3", "2/3", "3/3"]
    assert "(2 running, 1 waiting)" in started[1]                 # the independent line did not wait
    first_done = next(i for i, line in enumerate(log) if "untimed 1/3 done" in line)
    assert log.index(started[2]) > first_done                      # the reader waited for its writer
    assert any("run_cells: cells 1/1 (0 left after it)" in line for line in log)


def test_the_pool_stops_at_the_first_failure_naming_it(tmp_path):
    (tmp_path / "tool.py").write_text(TOOL)
    tool = f"{sys.executable} tool.py"
    untimed = [f"{tool} --sleep 5 --csv slow.csv", f"{tool} --frames missing.json --csv ref.csv",
               f"{tool} --csv later.csv"]
    write_plan(tmp_path, untimed, [f"{tool} --csv cell.csv"])
    done = run_cells_on(tmp_path, "--untimed-jobs", "2")
    assert done.returncode == 1
    assert f"run_cells: failed (exit status 1): {untimed[1]}" in done.stderr
    assert "tool: missing.json: missing" in done.stderr           # its output is shown
    assert f"run_cells: stopping untimed 1/3: {untimed[0]}" in done.stderr
    assert not (tmp_path / "slow.csv").exists() and not (tmp_path / "later.csv").exists()
    assert not (tmp_path / "cell.csv").exists()


def test_one_untimed_job_runs_in_order(tmp_path):
    (tmp_path / "tool.py").write_text(TOOL)
    tool = f"{sys.executable} tool.py"
    write_plan(tmp_path, [f"{tool} --csv a.csv", f"{tool} --frames a.csv --csv b.csv"], ["true"])
    done = run_cells_on(tmp_path, "--untimed-jobs", "1")
    assert done.returncode == 0, done.stderr
    assert "untimed: 2 commands on 1 cores at once" in done.stderr
    assert run_cells_on(tmp_path, "--untimed-jobs", "0").returncode == 2


def test_slurm_refuses_dependent_untimed_lines(tmp_path):
    write_plan(tmp_path, ["a --out x.json", "b --frames x.json --csv y.csv"], ["true"])
    done = run_cells_on(tmp_path, "--with", "slurm")
    assert done.returncode == 2 and "untimed line 2 depends on an earlier one" in done.stderr


# ---------------------------------------------------------------- run_sweep.py
def test_reference_names_follow_ccd_bench():
    """DIR/<frames name>/<model name>.csv, and -threshold-X for another threshold, X as C++ prints
    a double (the names of results/reference/shoot-1/ of the committed run)."""
    path = lambda t: run_sweep.reference_path("R", "F/shoot-1.json", "bunny.ply", t, 1e-3)
    assert path(None) == path(1e-3) == os.path.join("R", "shoot-1", "bunny.csv")
    assert [os.path.basename(path(float(t))) for t in run_sweep.THRESHOLDS] == [
        "bunny-threshold-0.1.csv", "bunny-threshold-0.01.csv", "bunny.csv", "bunny-threshold-0.0001.csv",
        "bunny-threshold-1e-05.csv", "bunny-threshold-1e-06.csv"]


def test_ablation_rows_are_the_defaults_then_the_techniques():
    rows = run_sweep.ablation_rows("rssca-toc")
    assert rows[0][0] == "threshold=1e-3" and len(rows) == 1 + sum(
        not name.startswith(("threshold=", "bv=")) for name, _ in run_sweep.SWEEPS["rssca-toc"])
    assert not any(name.startswith(("threshold=", "bv=")) for name, _ in rows[1:])
    assert run_sweep.ablation_rows("fcl-oriented") == []   # accuracy knobs only


def test_missing_references_skip_the_stored_ones(tmp_path):
    frames = tmp_path / "shoot-3.json"
    frames.write_text(json.dumps({"threshold": 0.001, "frames": [{}] * 4}))
    stored = tmp_path / "ref" / "shoot-3"
    stored.mkdir(parents=True)
    (stored / "golf.csv").write_text("frame,t_thr\n" + "".join(f"{k},1\n" for k in range(4)))
    (stored / "car.csv").write_text("frame,t_thr\n0,1\n")   # fewer rows than the frames: computed again
    runs = [(str(frames), ["golf.obj", "car.stl"], "rssca-toc", "threshold=1e-3", ["--threshold=1e-3"]),
            (str(frames), ["golf.obj"], "rssca-toc", "stage1=off", ["--set=stage1=off"]),
            (str(frames), ["golf.obj"], "rssca", "threshold=1e-5", ["--threshold=1e-5"])]
    got = run_sweep.missing_references(runs, "M", str(tmp_path / "ref"), None, "ccd-reference")
    assert [os.path.basename(p) for p, _ in got] == ["car.csv", "golf-threshold-1e-05.csv"]
    assert got[1][1] == ["ccd-reference", "--moving", os.path.join("M", "golf.obj"), "--frames", str(frames),
                         "--csv", got[1][0], "--threshold", "1e-05"]
    # with --limit 1 the stored car.csv is enough
    got = run_sweep.missing_references(runs, "M", str(tmp_path / "ref"), 1, "ccd-reference")
    assert [os.path.basename(p) for p, _ in got] == ["golf-threshold-1e-05.csv"] and got[0][1][-2:] == ["--limit", "1"]


def test_summary_rows_carry_the_frame_set():
    rows = [dict(frame="0", verdict="correct", toc_error="0.001", time_us="1000", collide="1"),
            dict(frame="1", verdict="late", toc_error="-0.003", time_us="3000", collide="1")]
    s = run_sweep.summarise("rssca-toc", "stage1=off", "car.stl", rows, "shoot-3")
    assert s["frame_set"] == "shoot-3" and s["threshold"] == 1e-3 and s["mean_ms"] == 2.0
    assert s["non_conservative"] == 1 and s["toc_error_worst"] == -0.003
    assert run_sweep.SUMMARY_COLUMNS[:4] == ["method", "settings", "frame_set", "model"]


def test_sweep_refuses_an_ablation_without_one(tmp_path):
    done = subprocess.run([sys.executable, os.path.join(RUNNERS, "run_sweep.py"), "--bench", "none",
                           "--models-dir", "M", "--frames", "F.json", "--out-dir", str(tmp_path),
                           "--ablation-frames", "G.json", "--ablation-models", "car.stl",
                           "--ablation-methods", "fcl-oriented"], capture_output=True, text=True)
    assert done.returncode == 1 and "not: fcl-oriented" in done.stderr


# A stand-in gen_frames.py: writes its arguments where the frames would be.
GEN_FRAMES = """import json, sys
print(json.dumps({"scenario": "shoot", "argv": sys.argv[1:]}))
"""
SHARED_BENCH = os.path.join(HERE, "..", "..", "..", "shared", "bench")


def seed_frames(frames_dir, gen_frames, sets, seed, out_dir):
    return subprocess.run([sys.executable, os.path.join(RUNNERS, "seed_frames.py"), "--gen-frames", str(gen_frames),
                           "--frames-dir", str(frames_dir), "--sets", sets, "--seed", str(seed),
                           "--out-dir", str(out_dir)], capture_output=True, text=True)


def test_seed_frames_draw_each_set_with_its_own_options(tmp_path):
    """A recorded generator field gives the flags; a file without one (shoot-1) the defaults."""
    (tmp_path / "gen.py").write_text(GEN_FRAMES)
    (tmp_path / "shoot-4.json").write_text(json.dumps(
        {"scenario": "shoot", "seed": 4, "generator": {"frames": 200, "distance": 150.0, "jitter": 25.0, "angle": 3.0}}))
    (tmp_path / "shoot-1.json").write_text(json.dumps({"scenario": "shoot", "seed": 1}))
    done = seed_frames(tmp_path, tmp_path / "gen.py", "shoot-1 shoot-4", 17, tmp_path / "out")
    assert done.returncode == 0, done.stderr
    drawn = json.loads((tmp_path / "out" / "shoot-4-seed17.json").read_text())
    assert drawn["argv"] == ["--seed", "17", "--frames", "200", "--distance", "150.0", "--jitter", "25.0",
                             "--angle", "3.0"]
    assert json.loads((tmp_path / "out" / "shoot-1-seed17.json").read_text())["argv"] == ["--seed", "17"]


def test_seed_frames_refuse_what_they_cannot_draw_again(tmp_path):
    (tmp_path / "gen.py").write_text(GEN_FRAMES)
    (tmp_path / "drop-golf.json").write_text(json.dumps({"scenario": "drop"}))
    (tmp_path / "shoot-9.json").write_text(json.dumps({"scenario": "shoot", "generator": {"frames": 200}}))
    for frame_set, says in [("drop-golf", "not a shoot frame set"), ("shoot-9", "lacks some of"),
                            ("shoot-5", "No such file")]:
        done = seed_frames(tmp_path, tmp_path / "gen.py", frame_set, 3, tmp_path / "out")
        assert done.returncode == 2 and says in done.stderr, (frame_set, done.stderr)
        assert not (tmp_path / "out" / f"{frame_set}-seed3.json").exists()


@pytest.mark.skipif(not os.path.isdir(SHARED_BENCH), reason="../shared/bench not beside the repository")
def test_seed_frames_with_the_public_seed_give_the_public_set(tmp_path):
    """The recorded options are the whole distribution: shoot-3's own seed draws shoot-3 again."""
    done = seed_frames(os.path.join(SHARED_BENCH, "frames"), os.path.join(SHARED_BENCH, "gen_frames.py"), "shoot-3", 3,
                       tmp_path)
    assert done.returncode == 0, done.stderr
    with open(os.path.join(SHARED_BENCH, "frames", "shoot-3.json")) as public:
        assert (tmp_path / "shoot-3-seed3.json").read_text() == public.read()


def test_methods_timed_together_share_one_line_of_each_model(tmp_path):
    """rssca-toc and fast in one ccd-bench line of rounds, per-method parts, the other methods a
    line each; the manifest keeps the registry's order and names each cell's line."""
    b = tmp_path / "B" / "bin"
    b.mkdir(parents=True)
    query = b / "ccd-query"
    query.write_text("#!/bin/sh\nprintf 'method,label,summary\\nrssca,,\\nrssca-toc,,\\nfcl,,\\nfast,,\\n' > \"$3\"\n")
    query.chmod(0o755)
    for folder, name in (("M", "golf.obj"), ("F", "shoot-1.json")):
        (tmp_path / folder).mkdir()
        (tmp_path / folder / name).write_text("")
    plan = [sys.executable, os.path.join(RUNNERS, "plan_cells.py"), "--results-dir", str(tmp_path / "R"),
            "--build-dir", str(tmp_path / "B"), "--models-dir", str(tmp_path / "M"), "--frames-dir",
            str(tmp_path / "F"), "--shoot-sets", "shoot-1", "--models", "golf.obj", "--rounds", "4"]
    done = subprocess.run(plan + ["--together", "rssca-toc,fast"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    lines = (tmp_path / "R" / "cells.txt").read_text().splitlines()
    assert [line.split("--methods=")[1].split()[0] for line in lines] == ["rssca", "rssca-toc,fast", "fcl"]
    assert "--rounds=4" in lines[1] and "--set=fast:cache=" in lines[1] and "--rounds" not in lines[0]
    assert "golf--{method}.csv" in lines[1] and "golf--rssca-toc+fast.json" in lines[1]
    cells = list(csv.DictReader(open(tmp_path / "R" / "cells.csv")))
    assert [(c["method"], c["line"]) for c in cells] == [("rssca", "1"), ("rssca-toc", "2"), ("fcl", "3"),
                                                         ("fast", "2")]
    assert cells[3]["rows"].endswith("golf--fast.csv") and cells[3]["benchmark"] == cells[1]["benchmark"]
    refused = subprocess.run(plan + ["--together", "rssca-toc,fcl"], capture_output=True, text=True)
    assert refused.returncode != 0 and "cannot be timed together" in refused.stderr

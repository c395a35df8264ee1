"""seed_sweep.py (`make seed-sweep`) on stand-in tools: the cells ranked by their worst frame's
evaluations over the median's, refusals kept as rows, only the cells of the largest ratios
timed, their targets in the summary; bad arguments refused (pytest; `make test` runs it)."""
import csv
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
RUNNERS = os.path.join(HERE, "..", "runners")
sys.path.insert(0, RUNNERS)

import seed_sweep  # noqa: E402

# ccd-query: refuses soup.obj as a method that does not apply does; else five frames, the
# evaluations of spiky.obj on seed 2 with one frame 25 times the others'.
QUERY = """import json, sys
a = sys.argv[1:]
get = lambda flag: a[a.index(flag) + 1]
model, frames = get("--moving"), json.load(open(get("--frames")))
if model.endswith("soup.obj"):
    sys.exit(print("ccd-query: the method does not apply: soup.obj is not closed", file=sys.stderr) or 3)
spike = model.endswith("spiky.obj") and frames["argv"][1] == "2"
work = [10, 10, 10, 10, 250 if spike else 12]
with open(get("--csv"), "w") as f:
    f.write("frame,bv_tests,tri_tests,time_us\\n")
    for k, w in enumerate(work):
        f.write(f"{k},{w - 1},1,{w * 0.1}\\n")
"""
# ccd-bench --goals: a no-spike row missed for spiky.obj, met for any other model. Without
# --goals (pass 1 under --check), rows with verdicts as ccd-bench writes them: soup.obj's one
# row a refusal, spiky.obj's frame 2 missed on seed 2.
BENCH = """import json, os, sys
a = dict(x.split("=", 1) for x in sys.argv[1:] if "=" in x)
model = a["--models"]
if "--goals" not in sys.argv:
    os.makedirs(a["--reference_dir"], exist_ok=True)
    with open(a["--out"], "w") as f:
        f.write("frame,bv_tests,tri_tests,time_us,status,verdict,note\\n")
        if model == "soup.obj":
            sys.exit(f.write("-1,,,,not_applicable,not_applicable,soup.obj is not closed\\n") and 0)
        seed2 = json.load(open(a["--frames"]))["argv"][1] == "2"
        for k in range(5):
            wrong = model == "spiky.obj" and seed2 and k == 2
            f.write(f"{k},9,1,1.0,ok,{'missed' if wrong else 'correct'},\\n")
    sys.exit(0)
result = "MISSED" if model == "spiky.obj" else "met"
open(a["--out"], "w").write("rows\\n")
print("| method | target | scenario | frame set | model | measured | goal | result |")
print("|---|---|---|---|---|---|---|---|")
print(f"| {a['--methods']} | no spikes | shoot | x | {model} | worst 25 ms | worst <= 10 x median | {result} |")
"""
GEN_FRAMES = 'import json, sys\nprint(json.dumps({"scenario": "shoot", "argv": sys.argv[1:]}))\n'


def tools(tmp_path):
    """A build folder of stand-in tools, models, the public set and gen_frames.py."""
    for name, text in (("ccd-query", QUERY), ("ccd-bench", BENCH)):
        tool = tmp_path / "B" / "bin" / name
        tool.parent.mkdir(parents=True, exist_ok=True)
        tool.write_text(f"#!{sys.executable}\n{text}")
        tool.chmod(0o755)
    (tmp_path / "M").mkdir()
    for model in ("calm.obj", "spiky.obj", "soup.obj"):
        (tmp_path / "M" / model).write_text("")
    (tmp_path / "F").mkdir()
    (tmp_path / "F" / "shoot-1.json").write_text('{"scenario": "shoot", "seed": 1}')
    (tmp_path / "gen.py").write_text(GEN_FRAMES)


def sweep(tmp_path, seeds="1-2", models="calm.obj,spiky.obj,soup.obj", bench=1, check=False, extra=()):
    return subprocess.run([sys.executable, os.path.join(RUNNERS, "seed_sweep.py"), "--build-dir", str(tmp_path / "B"),
                           "--models-dir", str(tmp_path / "M"), "--frames-dir", str(tmp_path / "F"), "--gen-frames",
                           str(tmp_path / "gen.py"), "--sets", "shoot-1", "--seeds", seeds, "--models", models,
                           "--bench", str(bench), "--jobs", "2", "--out-dir", str(tmp_path / "OUT")]
                          + (["--check"] if check else []) + list(extra), capture_output=True, text=True)


def test_the_largest_ratio_comes_first_and_alone_is_timed(tmp_path):
    tools(tmp_path)
    done = sweep(tmp_path)
    assert done.returncode == 0, done.stderr
    screen = list(csv.DictReader(open(tmp_path / "OUT" / "screen.csv")))
    assert len(screen) == 6  # two seeds, three models
    first = screen[0]
    assert (first["frame_set"], first["model"], first["worst_frame"], first["evaluation_ratio"]) == \
        ("shoot-1-seed2", "spiky.obj", "4", "25.0")
    refused = [r for r in screen if r["model"] == "soup.obj"]
    assert [r["status"] for r in refused] == ["not applicable"] * 2 and "not closed" in refused[0]["note"]
    assert sorted(os.listdir(tmp_path / "OUT" / "bench")) == ["shoot-1-seed2-spiky.csv", "shoot-1-seed2-spiky.txt"]
    summary = (tmp_path / "OUT" / "summary.md").read_text()
    assert "6 cells, 2 not applicable; 1 whose worst frame takes more than 10 times" in summary
    assert "their targets 0 met, 1 missed" in summary and "| shoot-1-seed2 | spiky.obj | 250 / 10 = 25.00 |" in summary
    assert "[6/6]" in done.stderr  # progress: cells done of all
    machine = json.loads((tmp_path / "OUT" / "machine.json").read_text())
    assert machine["command"].startswith("seed_sweep.py --build-dir") and "cores" in machine


def test_check_counts_every_cells_wrong_answers(tmp_path):
    tools(tmp_path)
    done = sweep(tmp_path, bench=0, check=True)
    assert done.returncode == 0, done.stderr
    screen = {(r["frame_set"], r["model"]): r for r in csv.DictReader(open(tmp_path / "OUT" / "screen.csv"))}
    assert screen[("shoot-1-seed2", "spiky.obj")]["not_correct"] == "1"
    assert screen[("shoot-1-seed2", "spiky.obj")]["note"] == "frame 2: missed"
    assert screen[("shoot-1-seed1", "spiky.obj")]["not_correct"] == "0"
    assert screen[("shoot-1-seed1", "soup.obj")]["status"] == "not applicable"
    assert "not closed" in screen[("shoot-1-seed1", "soup.obj")]["note"]
    summary = (tmp_path / "OUT" / "summary.md").read_text()
    assert "every answer checked against references: 1 of 20 not correct, in 1 cell" in summary
    assert "shoot-1-seed2 spiky.obj: frame 2: missed" in summary
    assert os.path.isdir(tmp_path / "OUT" / "reference")


def test_references_can_be_shared_with_another_sweep(tmp_path):
    tools(tmp_path)
    done = sweep(tmp_path, bench=0, check=True, extra=["--reference-dir", str(tmp_path / "SHARED")])
    assert done.returncode == 0, done.stderr
    assert os.path.isdir(tmp_path / "SHARED") and not os.path.exists(tmp_path / "OUT" / "reference")


def test_seeds_are_ranges_or_lists_each_once():
    assert seed_sweep.parse_seeds("3-5,1,4") == [3, 4, 5, 1]


def test_a_cell_is_its_worst_frame_by_evaluations():
    rows = [{"frame": str(k), "bv_tests": str(b), "tri_tests": "0", "time_us": str(t)}
            for k, (b, t) in enumerate([(10, 5.0), (40, 9.0), (20, 30.0)])]
    cell = seed_sweep.cell_summary(rows)
    assert (cell["worst_frame"], cell["median_evaluations"], cell["evaluation_ratio"], cell["worst_us"]) == \
        ("1", 20, 2.0, 9.0)


def test_bad_arguments_are_refused(tmp_path):
    tools(tmp_path)
    for kwargs, says in [({"seeds": "5-3"}, "neither a seed nor a range"), ({"models": "none.obj"}, "no such model"),
                         ({"bench": -1}, "--bench must be")]:
        done = sweep(tmp_path, **kwargs)
        assert done.returncode == 2 and says in done.stderr, (kwargs, done.stderr)

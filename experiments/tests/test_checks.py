"""The results checks and the merge on small made-up folders (pytest; `make test` runs it)."""
import csv
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
CHECKS = os.path.join(HERE, "..", "checks")
RUNNERS = os.path.join(HERE, "..", "runners")
ROW_COLUMNS = ["scenario", "frame_set", "model", "method", "frame", "collide", "toc", "time_us", "time_us_min",
               "repeats", "verdict", "note"]
MODEL_COLUMNS = ["scenario", "frame_set", "model", "method", "triangles", "status", "build_ms", "memory_bytes",
                 "bytes_per_triangle", "note"]


def write_csv(path, columns, rows):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=columns, lineterminator="\n")
        w.writeheader()
        w.writerows(rows)


def frames(method, times_us, verdict="correct", frame_set="shoot-1", model="golf.obj"):
    return [dict(scenario="shoot", frame_set=frame_set, model=model, method=method, frame=k, collide=1, toc=0.5,
                 time_us=t, time_us_min=t, repeats=3, verdict=verdict, note="") for k, t in enumerate(times_us)]


def model_row(method, per_triangle, frame_set="shoot-1", model="golf.obj"):
    return dict(scenario="shoot", frame_set=frame_set, model=model, method=method, triangles=100, status="ok",
                build_ms=1.5, memory_bytes=100 * per_triangle, bytes_per_triangle=per_triangle, note="")


def run(script, *args):
    return subprocess.run([sys.executable, script, *map(str, args)], capture_output=True, text=True)


def results(folder, rows, models, columns=ROW_COLUMNS):
    os.makedirs(folder, exist_ok=True)
    write_csv(os.path.join(folder, "shoot.csv"), columns, rows)
    write_csv(os.path.join(folder, "models.csv"), MODEL_COLUMNS, models)
    return folder


def test_goals_skip_the_improved_method_when_it_did_not_run(tmp_path):
    folder = results(tmp_path, frames("rssca", [100, 200]) + frames("fast", [50, 50]),
                     [model_row("rssca", 130), model_row("fast", 300)])
    done = run(os.path.join(CHECKS, "check_goals.py"), folder)
    assert done.returncode == 0, done.stderr
    text = (tmp_path / "goals.md").read_text()
    assert "skipped: rssca-toc" in text
    assert "| rssca | <= 120 bytes a triangle | shoot | shoot-1 | golf.obj | 130.0 B/tri | <= 120 | MISSED |" in text
    assert "| rssca | every answer correct | shoot | shoot-1 | golf.obj |" in text and "1 met, 1 missed" in text


def test_goals_of_the_improved_method(tmp_path):
    rows = (frames("rssca-toc", [100, 100, 100, 5000]) + frames("fast", [400] * 4)
            + frames("fcl-oriented", [1000] * 4, frame_set="shoot-3") + frames("rssca-toc", [10] * 4, frame_set="shoot-3"))
    models = [model_row("rssca-toc", 90), model_row("fast", 300), model_row("rssca-toc", 90, "shoot-3"),
              model_row("fcl-oriented", 500, "shoot-3")]
    done = run(os.path.join(CHECKS, "check_goals.py"), results(tmp_path, rows, models))
    assert done.returncode == 0, done.stderr
    text = done.stdout
    # average 1.325 ms against the FAST-like's 0.4; worst 5 ms is 50 x the median 0.1 ms
    assert "| rssca-toc | average <= 0.5 x fast (closed models) | shoot | shoot-1 | golf.obj |" in text
    assert text.count("MISSED") == 3  # the ratio to fast, the spike, the golf ball's 0.2 ms
    assert "| rssca-toc | average <= 0.2 x fcl-oriented | shoot | shoot-3 | golf.obj | 0.01 / 1 ms = 0.01 |" in text


def test_a_spike_is_shown_with_its_frame_and_its_work(tmp_path):
    """The worst frame's evaluations beside the median's: 1,000 against 115 is work, 115 against 115
    would be the machine."""
    rows = frames("rssca-toc", [100, 100, 100, 5000])
    for r, tests in zip(rows, [90, 100, 110, 990]):
        r.update(bv_tests=tests, tri_tests=10)
    folder = results(tmp_path, rows, [model_row("rssca-toc", 90)], ROW_COLUMNS + ["bv_tests", "tri_tests"])
    done = run(os.path.join(CHECKS, "check_goals.py"), folder)
    assert done.returncode == 0, done.stderr
    assert ("| rssca-toc | no spikes | shoot | shoot-1 | golf.obj | worst 5.000 ms (frame 3: 1,000 evaluations, "
            "8.7 x the median's), median 0.100 ms | worst <= 10 x median | MISSED |") in done.stdout


def test_the_shoot_1_targets_hold_on_its_distribution_only(tmp_path):
    """shoot-1 drawn again with seed 7 (by the name seed_frames.py gives it) and shoot-2 (scenario.md:
    the same distribution, another seed) are shoot-1's distribution; shoot-11 and shoot-3 are not."""
    sys.path.insert(0, RUNNERS)
    import seed_frames  # noqa: E402
    redrawn = seed_frames.seed_set_name("shoot-1", 7)
    sets = (redrawn, "shoot-2", "shoot-11", "shoot-3")
    rows = [r for s in sets for r in frames("rssca-toc", [300] * 4, frame_set=s)]
    models = [model_row("rssca-toc", 90, s) for s in sets]
    done = run(os.path.join(CHECKS, "check_goals.py"), results(tmp_path, rows, models))
    assert done.returncode == 0, done.stderr
    for s in (redrawn, "shoot-2"):
        assert f"| rssca-toc | golf ball shoot-1 average | shoot | {s} | golf.obj | 0.300 ms | <= 0.2 ms | MISSED |" \
            in done.stdout
    for s in ("shoot-11", "shoot-3"):
        assert f"golf ball shoot-1 average | shoot | {s}" not in done.stdout


def test_same_answers_sees_a_changed_toc_but_not_a_changed_time(tmp_path):
    rows = frames("rssca", [100, 200])
    a = results(tmp_path / "a", rows, [model_row("rssca", 100)])
    slower = [dict(r, time_us=r["time_us"] * 2, repeats=1) for r in rows]
    b = results(tmp_path / "b", slower, [dict(model_row("rssca", 100), build_ms=9)])
    for folder in (a, b):
        write_csv(os.path.join(folder, "drop.csv"), ROW_COLUMNS, [])
    assert run(os.path.join(CHECKS, "check_same_answers.py"), a, b).returncode == 0
    slower[1]["toc"] = 0.25
    results(tmp_path / "b", slower, [model_row("rssca", 100)])
    done = run(os.path.join(CHECKS, "check_same_answers.py"), a, b)
    assert done.returncode == 1 and "toc '0.5' / '0.25'" in done.stdout


def test_merge_follows_the_plan_and_names_a_missing_cell(tmp_path):
    """rssca-toc and fast are timed in one line (one benchmark file), fcl between them in a
    line of its own; the rows keep the plan's order of methods."""
    cells = []
    for method, line in (("rssca-toc", 1), ("fcl", 2), ("fast", 1)):
        part = tmp_path / f"golf--{method}"
        benchmark = tmp_path / ("golf--rssca-toc+fast.json" if line == 1 else f"golf--{method}.json")
        write_csv(f"{part}.csv", ROW_COLUMNS, frames(method, [1, 2]))
        write_csv(f"{part}-models.csv", MODEL_COLUMNS, [model_row(method, 10)])
        benchmark.write_text('{"context": {}, "benchmarks": [{"name": "%s"}]}' % benchmark.stem)
        cells.append(dict(scenario="shoot", frame_set="shoot-1", model="golf.obj", method=method, rows=f"{part}.csv",
                          models=f"{part}-models.csv", benchmark=str(benchmark), line=line))
    write_csv(tmp_path / "cells.csv", list(cells[0]), cells)
    (tmp_path / "cells.txt").write_text("run rssca-toc,fast\nrun fcl\n")
    done = run(os.path.join(RUNNERS, "merge_cells.py"), tmp_path)
    assert done.returncode == 0, done.stderr
    merged = list(csv.DictReader(open(tmp_path / "shoot.csv")))
    assert [r["method"] for r in merged] == ["rssca-toc", "rssca-toc", "fcl", "fcl", "fast", "fast"]
    assert len(list(csv.DictReader(open(tmp_path / "models.csv")))) == 3
    names = [b["name"] for b in json.load(open(tmp_path / "shoot-benchmark.json"))["benchmarks"]]
    assert names == ["golf--rssca-toc+fast", "golf--fcl"]
    os.remove(tmp_path / "golf--fast.csv")
    done = run(os.path.join(RUNNERS, "merge_cells.py"), tmp_path)
    assert done.returncode != 0 and "shoot/shoot-1/golf.obj/fast: no parts; its command: run rssca-toc,fast" in done.stderr

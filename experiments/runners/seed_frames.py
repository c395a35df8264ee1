#!/usr/bin/env python3
"""Frame sets the suite was not developed on (`make seed-check`): each public shoot set drawn
again from its own distribution with another seed. The options come from the set's file (its
`generator` field, as gen_frames.py records them), so a new set differs from the public one in
its seed alone; gen_frames.py itself writes it. A file without the field (shoot-1, shoot-2) was
drawn with gen_frames.py's defaults (scenario.md's table), and so is its new set.

    seed_frames.py --gen-frames GEN_FRAMES.py --frames-dir DIR --sets "shoot-1 shoot-3" --seed 101
                   --out-dir OUT

writes OUT/shoot-1-seed101.json, OUT/shoot-3-seed101.json (the set's name, `-seed`, the seed:
the rows of a run name the seed). Exit status 0; 2 when a set's file is missing, is not a shoot
set, records incomplete generator options, or gen_frames.py fails. Standard library only.
"""
import argparse
import json
import os
import subprocess
import sys

# gen_frames.py's options, as its files record them in `generator`.
OPTIONS = ("frames", "distance", "jitter", "angle")


def fail(message):
    print(f"seed_frames: {message}", file=sys.stderr)
    sys.exit(2)


def generator_options(path):
    """The gen_frames.py flags that drew the set at `path`, its seed left out (none: the defaults)."""
    try:
        with open(path) as f:
            recorded = json.load(f)
    except (OSError, ValueError) as e:
        fail(f"{path}: {e}")
    if recorded.get("scenario") != "shoot":
        fail(f"{path}: not a shoot frame set (scenario {recorded.get('scenario')!r})")
    if "generator" not in recorded:
        return []
    generator = recorded["generator"]
    if not isinstance(generator, dict) or any(k not in generator for k in OPTIONS):
        fail(f"{path}: its generator field lacks some of {', '.join(OPTIONS)}: cannot draw the set again")
    # repr: a float's shortest form that reads back to the same value.
    return [arg for k in OPTIONS for arg in (f"--{k}", repr(generator[k]))]


def seed_set_name(frame_set, seed):
    return f"{frame_set}-seed{seed}"


def draw_set(python, gen_frames, frames_dir, frame_set, seed, out_dir):
    """`frame_set` drawn again with `seed` by gen_frames.py, the options its file records, into
    OUT_DIR/SET-seedN.json (whole or not at all); returns the path and the options used."""
    flags = generator_options(os.path.join(frames_dir, frame_set + ".json"))
    out = os.path.join(out_dir, seed_set_name(frame_set, seed) + ".json")
    drawn = subprocess.run([python, gen_frames, "--seed", str(seed), *flags], capture_output=True, text=True)
    if drawn.returncode != 0:
        fail(f"{gen_frames} failed for {frame_set}, seed {seed}: {drawn.stderr.strip()}")
    with open(out + ".partial", "w") as f:
        f.write(drawn.stdout)
    os.replace(out + ".partial", out)
    return out, flags


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--gen-frames", required=True, help="the shared gen_frames.py")
    ap.add_argument("--frames-dir", required=True, help="where the public sets are (SET.json)")
    ap.add_argument("--sets", required=True, help="the public shoot sets, space-separated")
    ap.add_argument("--seed", type=int, required=True)
    ap.add_argument("--out-dir", required=True)
    ap.add_argument("--python", default=sys.executable, help="the interpreter that runs gen_frames.py")
    args = ap.parse_args()
    os.makedirs(args.out_dir, exist_ok=True)
    for frame_set in args.sets.split():
        out, flags = draw_set(args.python, args.gen_frames, args.frames_dir, frame_set, args.seed, args.out_dir)
        print(f"seed_frames: {out} ({frame_set}'s {'options' if flags else 'default options'}, seed {args.seed})")


if __name__ == "__main__":
    main()

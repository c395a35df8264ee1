#!/usr/bin/env python3
"""Writes machine.json: what produced the results beside it (machine, compiler, flags,
library versions, commit, date, command). Standard library only.

Usage: machine_info.py OUT.json --build-dir BUILD --command "make reproduce" [--outputs PATH]...

`commit_dirty` says whether tracked files differ from the commit, leaving out the --outputs
paths (the run's own results and paper, which it rewrites as it goes).
"""
import argparse
import datetime
import json
import os
import platform
import re
import subprocess


def run(*args):
    try:
        return subprocess.run(args, capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return ""


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor()


def memory_bytes():
    try:
        with open("/proc/meminfo") as f:
            kb = int(re.search(r"MemTotal:\s+(\d+)", f.read()).group(1))
            return kb * 1024
    except (OSError, AttributeError):
        return None


def cmake_cache(build_dir, key):
    try:
        with open(os.path.join(build_dir, "CMakeCache.txt")) as f:
            for line in f:
                if line.startswith(key + ":"):
                    return line.split("=", 1)[1].strip()
    except OSError:
        pass
    return ""


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--build-dir", default="build")
    ap.add_argument("--command", default="")
    ap.add_argument("--outputs", action="append", default=[],
                    help="a path the run writes (RESULTS_DIR, PAPER_DIR): not counted as a local change")
    args = ap.parse_args()
    packages = ["libfcl-dev", "libassimp-dev", "libeigen3-dev", "libbenchmark-dev", "libgtest-dev",
                "libqhull-dev", "nlohmann-json3-dev", "g++", "cmake"]
    versions = {p: run("dpkg-query", "-W", "-f=${Version}", p) or None for p in packages}
    # Tracked files that differ from the commit, the run's own outputs left out.
    dirty = run("git", "diff", "--name-only", "HEAD", "--", ".", *[f":(exclude){path}" for path in args.outputs])
    info = {
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "command": args.command,
        "commit": run("git", "rev-parse", "HEAD"),
        "commit_dirty": bool(dirty),
        "local_changes": dirty.splitlines(),  # the paths that differed when the run began
        "host": platform.node(),
        "os": run("sh", "-c", ". /etc/os-release && echo $PRETTY_NAME") or platform.platform(),
        "kernel": platform.release(),
        "cpu": cpu_model(),
        "cores": os.cpu_count(),
        "memory_bytes": memory_bytes(),
        "compiler": (run(cmake_cache(args.build_dir, "CMAKE_CXX_COMPILER") or "c++", "--version").splitlines()
                     or [""])[0],
        "build_type": cmake_cache(args.build_dir, "CMAKE_BUILD_TYPE"),
        "cxx_flags_release": cmake_cache(args.build_dir, "CCD_CXX_FLAGS_RELEASE_IN_USE"),
        "link_time_optimisation": cmake_cache(args.build_dir, "CCD_LTO_IN_USE"),
        "packages": versions,
    }
    with open(args.out + ".partial", "w") as f:
        json.dump(info, f, indent=2)
        f.write("\n")
    os.replace(args.out + ".partial", args.out)


if __name__ == "__main__":
    main()

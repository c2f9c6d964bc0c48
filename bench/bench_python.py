"""The Python surface against the C++ it calls, in the same run.

    PYTHONPATH=build/python python3 bench/bench_python.py [--maps 40] [--rounds 3] [--csv OUT] [--data DIR]

1. plan() overhead: Planner.plan() timed from Python against the same query called from C++
   (Planner._cpp_median_ns), medians of many calls, on a straight 3D query (room_scan1), a blocked
   3D one, and a Perlin map.
2. Tree from a 1.2M-point array (Perlin map): Python Tree() against the C++ constructor timed
   inside the same call.
3. The sweep: `aoctomap experiment perlin --threads 2` against `python3 -m aoctomap.sweep` on a
   local cluster of 2 single-threaded workers, same maps, run alternately `--rounds` times (medians);
   throughput in maps per second (the sweep's with and without the cluster's start-up).
Prints a table and writes CSV rows: bench,case,python,cpp,unit,ratio.
"""

import argparse
import csv
import os
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

import aoctomap

ROOT = pathlib.Path(__file__).resolve().parents[1]


def median_ns(call, repeats):
    times = []
    for _ in range(repeats):
        begin = time.perf_counter_ns()
        call()
        times.append(time.perf_counter_ns() - begin)
    return statistics.median(times)


def overhead_rows(data, repeats):
    rows = []
    room = aoctomap.read_cloud(data / "pointclouds/room_scan1.pcd")
    tree = aoctomap.Tree(room, leaf_size=0.1)
    planner = aoctomap.Planner(tree, radius=0.2)
    perlin = aoctomap.PerlinMap(7)
    flat = aoctomap.Tree(perlin.sample_points(), leaf_size=3.0 / 8, dim=2)
    flat_planner = aoctomap.Planner(flat, radius=0.2, region=perlin.bounds)
    cases = [("room_scan1 straight (free segment)", planner, (-1, 0, 0), (-1, 1.5, 0)),
             ("room_scan1 one corner", planner, (-1, 0, 0), (1, 0.5, 0)),
             ("room_scan1 around walls", planner, (-1, 0, 0), (9, 0, 0)),
             ("perlin 7 (2D)", flat_planner, perlin.start, perlin.goal)]
    for name, p, start, goal in cases:
        assert p.plan(start, goal).found, name
        sys.stderr.write(f"\roverhead: {name}        ")
        python = median_ns(lambda: p.plan(start, goal), repeats)
        cpp = p._cpp_median_ns(start, goal, repeats)
        rows.append(("plan overhead", name, python / 1e3, cpp / 1e3, "us", (python - cpp) / 1e3))
    sys.stderr.write("\n")
    points = perlin.sample_points()
    python = median_ns(lambda: aoctomap.Tree(points, depth=8, dim=2, threads=1), 9)
    # bench_tree's perlin-1.2M row (depth 8, one core) is the C++ anchor of this one.
    rows.append(("tree build", "perlin 1.2M points, depth 8, 1 thread", python / 1e6, float("nan"), "ms", float("nan")))
    return rows


def sweep_rows(maps, workers, rounds):
    """The C++ experiment and the sweep alternately, `rounds` times each: medians of their times
    (on a shared machine a neighbour's load moves single runs by 10-20%)."""
    import json

    cpp, tasks, total = [], [], []
    same = True
    with tempfile.TemporaryDirectory() as scratch:
        out = pathlib.Path(scratch)
        for r in range(rounds):
            sys.stderr.write(f"round {r + 1}/{rounds}: C++ experiment, {maps} maps, 2 threads\n")
            begin = time.monotonic()
            subprocess.run([str(ROOT / "build/bin/aoctomap"), "experiment", "perlin", "--maps", str(maps), "--threads",
                            "2", "--csv", str(out / "cli.csv")], check=True, stdout=subprocess.DEVNULL)
            cpp.append(time.monotonic() - begin)
            sys.stderr.write(f"round {r + 1}/{rounds}: Dask sweep, {maps} maps, {workers} workers\n")
            begin = time.monotonic()
            result = subprocess.run([sys.executable, "-m", "aoctomap.sweep", "experiment", "--maps", str(maps),
                                     "--scheduler", "local", "--workers", str(workers), "--csv", str(out / "sweep.csv")],
                                    check=True, capture_output=True, text=True)
            total.append(time.monotonic() - begin)
            tasks.append(json.loads(result.stdout.strip().splitlines()[-1])["seconds"])
            same = same and _without_times(out / "cli.csv") == _without_times(out / "sweep.csv")
    c, t, w = statistics.median(cpp), statistics.median(tasks), statistics.median(total)
    return [("sweep", f"{maps} maps, tasks only (median of {rounds})", maps / t, maps / c, "maps/s", c / t),
            ("sweep", f"{maps} maps, with cluster start-up (median of {rounds})", maps / w, maps / c, "maps/s", c / w),
            ("sweep", "rows equal the C++ experiment's (time columns aside)", float(same), 1.0, "bool", float(same))]


def _without_times(path):
    with open(path) as f:
        return [{k: v for k, v in row.items() if k not in ("time_ms", "grid_ms")} for row in csv.DictReader(f)]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--maps", type=int, default=40)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--rounds", type=int, default=3, help="alternating runs of the C++ experiment and the sweep")
    parser.add_argument("--repeats", type=int, default=2000)
    parser.add_argument("--data", default=os.environ.get("AOCTOMAP_DATA_DIR", str(ROOT.parent / "shared/data")))
    parser.add_argument("--csv")
    args = parser.parse_args()
    rows = overhead_rows(pathlib.Path(args.data), args.repeats) + sweep_rows(args.maps, args.workers, args.rounds)
    print(f"machine: {_cpu()}, {os.cpu_count()} cores; medians of {args.repeats} calls")
    print("| bench | case | Python | C++ | unit | Python - C++ (overhead) or C++ / Python time (sweep) |")
    print("|---|---|---|---|---|---|")
    for bench, case, python, cpp, unit, ratio in rows:
        print(f"| {bench} | {case} | {python:.3f} | {cpp:.3f} | {unit} | {ratio:.3f} |")
    if args.csv:
        with open(args.csv, "w", newline="") as f:
            writer = csv.writer(f)
            writer.writerow(["bench", "case", "python", "cpp", "unit", "ratio"])
            writer.writerows(rows)


def _cpu():
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return "unknown CPU"


if __name__ == "__main__":
    main()

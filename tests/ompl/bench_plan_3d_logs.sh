#!/usr/bin/env bash
# bench_plan_3d's two harnesses on a small race (a shapes scene and a Perlin map, 2 queries, JPS and
# RRTConnect): the direct race's CSV has a solved row per planner and query, and harness (a)'s logs
# load into OMPL's ompl_benchmark_statistics with a run per planner and query.
# Usage: bench_plan_3d_logs.sh BENCH_BINARY SCRATCH_DIR
set -euo pipefail
bench="$1"
dir="$2"
rm -rf "$dir"
mkdir -p "$dir"
# Bad scene names: exit 2, naming the flag, and no run.
for scene in perlin perlinX shapes2a; do
  status=0
  "$bench" --scenes "$scene" > /dev/null 2> "$dir/bad.txt" || status=$?
  if [ "$status" != 2 ] || ! grep -q -- "--scenes $scene" "$dir/bad.txt"; then
    echo "bench_plan_3d --scenes $scene: exit $status, expected 2 naming the scene" >&2
    exit 1
  fi
done
"$bench" --scenes shapes1,perlin3 --queries 2 --planners JPS,RRTConnect --csv "$dir/race.csv" --logs "$dir/logs" \
  > "$dir/table.txt" 2> "$dir/stderr.txt"
/usr/bin/python3 /usr/bin/ompl_benchmark_statistics "$dir"/logs/*.log -d "$dir/benchmark.db" > /dev/null
/usr/bin/python3 - "$dir/race.csv" "$dir/benchmark.db" "$dir/logs/harness.csv" <<'PY'
import csv
import sqlite3
import sys

race = list(csv.DictReader(open(sys.argv[1])))
# shapes1: 2 queries, perlin3: its own start and goal (solvable), per planner
solved = {(r["planner"], r["scene"]) : 0 for r in race}
for r in race:
    if r["solved"] == "1":
        solved[(r["planner"], r["scene"])] += 1
expected = {(p, s): n for p in ["JPS", "RRTConnect"] for s, n in [("shapes1", 2), ("perlin3", 1)]}
if solved != expected:
    sys.exit(f"direct race, solved per planner and scene: {solved}, expected {expected}")
db = sqlite3.connect(sys.argv[2])
rows = dict(db.execute("select p.name, count(*) from runs r join plannerConfigs p on r.plannerid = p.id group by p.name"))
if rows != {"geometric_JPS": 3, "geometric_RRTConnect": 3}:
    sys.exit(f"Benchmark runs per planner: {rows}, expected 3 each")
harness = list(csv.DictReader(open(sys.argv[3])))
if len(harness) != 6 or not all(r["solved"] == "1" and float(r["time_ms"]) > 0 for r in harness):
    sys.exit(f"harness.csv: {len(harness)} rows, expected 6 solved with times")
print("direct race and Benchmark logs:", rows)
PY
grep -q "direct race, medians per family" "$dir/table.txt"
grep -q "ompl::tools::Benchmark" "$dir/table.txt"

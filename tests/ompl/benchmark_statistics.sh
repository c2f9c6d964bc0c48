#!/usr/bin/env bash
# A small ompl::tools::Benchmark (ompl_benchmark_perlin: 2 Perlin maps and the 3D shapes scene, 0.2 s
# per planner) whose logs must load into OMPL's ompl_benchmark_statistics with a row per planner and
# run, and with JpsPlanner's own columns. Usage: benchmark_statistics.sh BENCHMARK_BINARY SCRATCH_DIR
set -euo pipefail
bench="$1"
dir="$2"
rm -rf "$dir"
mkdir -p "$dir"
# Bad flags: exit 2, naming the flag, and no run.
for args in "--maps x" "--maps 0" "--time 1s" "--corridor -1" "--runs 1.5"; do
  status=0
  "$bench" $args --out "$dir" > /dev/null 2> "$dir/bad.txt" || status=$?
  if [ "$status" != 2 ] || ! grep -q -- "--help" "$dir/bad.txt"; then
    echo "ompl_benchmark_perlin $args: exit $status, expected 2 with the --help hint" >&2
    exit 1
  fi
done
"$bench" --maps x --out "$dir" > /dev/null 2> "$dir/bad.txt" || true
if ! grep -q -- "('x') for option '--maps' is invalid" "$dir/bad.txt"; then
  echo "ompl_benchmark_perlin --maps x: the message does not name the flag and value" >&2
  exit 1
fi
"$bench" --maps 2 --shapes 1 --time 0.2 --out "$dir" > "$dir/table.txt" 2> "$dir/stderr.txt"
/usr/bin/python3 /usr/bin/ompl_benchmark_statistics "$dir"/perlin_*.log "$dir"/shapes_*.log -d "$dir/benchmark.db" > /dev/null
/usr/bin/python3 - "$dir/benchmark.db" <<'PY'
import sqlite3
import sys

db = sqlite3.connect(sys.argv[1])
rows = dict(db.execute("select p.name, count(*) from runs r join plannerConfigs p on r.plannerid = p.id group by p.name"))
expected = {"geometric_" + name: 3 for name in ["JPS", "RRTConnect", "RRTstar", "PRM", "kBITstar", "KPIECE1"]}
if rows != expected:
    sys.exit(f"runs per planner: {rows}, expected {expected}")
columns = {row[1] for row in db.execute("pragma table_info(runs)")}
missing = {"expanded", "refinements", "cells", "grid_length"} - columns
if missing:
    sys.exit(f"JpsPlanner's columns missing from the database: {sorted(missing)}")
print("runs per planner:", rows)
PY

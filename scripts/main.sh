#!/usr/bin/env bash
# The main job: builds aoctomap and plans on the built-in Perlin maps (the paper's first scenario):
# a short run of the paper's planning experiment (50 maps, five cell sizes; table on stdout, CSV
# and pictures in out/), and one planned path with its picture.
set -euo pipefail
cd "$(dirname "$0")/.."

"$(pwd)/scripts/build.sh"
mkdir -p out
./build/bin/aoctomap experiment perlin --maps 50 --cells 2.6,2.8,3.0,3.2,3.4 --csv out/experiment.csv \
  --plot out/experiment_plot.png --figure out/experiment_jps.png
./build/bin/aoctomap plan --scene perlin:4 --cell 3 --path out/plan_perlin4.csv --image out/plan_perlin4.png
echo "pictures: out/experiment_plot.png out/experiment_jps.png out/plan_perlin4.png" >&2

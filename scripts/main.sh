#!/usr/bin/env bash
# The main job: builds aoctomap, generates a built-in Perlin map (the paper's first scenario),
# writes its point cloud and picture to out/, and prints `aoctomap info` of it.
set -euo pipefail
cd "$(dirname "$0")/.."

"$(pwd)/scripts/build.sh"
mkdir -p out
./build/bin/aoctomap perlin --seed 1 --out out/perlin1.pcd --image out/perlin1.png
./build/bin/aoctomap info out/perlin1.pcd
echo "picture: out/perlin1.png" >&2

#!/usr/bin/env bash
# Installs the build tree BUILD into a fresh prefix, builds this outside project against it and
# runs its app. Usage: run.sh BUILD SCRATCH
set -euo pipefail
build=$1
scratch=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$scratch"
cmake --install "$build" --prefix "$scratch/prefix" >/dev/null
cmake -S "$here" -B "$scratch/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$scratch/prefix" >/dev/null
cmake --build "$scratch/build"
"$scratch/build/outside_app"
# The version file refuses another minor version.
if cmake -S "$here" -B "$scratch/build-wrong" -G Ninja -DCMAKE_PREFIX_PATH="$scratch/prefix" \
     -DAOCTOMAP_WANTED_VERSION=0.2 >/dev/null 2>&1; then
  echo "find_package(aoctomap 0.2) should have failed against 0.1" >&2
  exit 1
fi

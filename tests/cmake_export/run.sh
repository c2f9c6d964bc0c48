#!/usr/bin/env bash
# Installs the build tree BUILD into a fresh prefix, builds this outside project against it as
# C++17 and C++20 with CMake and as C++17 with pkg-config, and runs each app. Usage: run.sh BUILD SCRATCH
set -euo pipefail
build=$1
scratch=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$scratch"
cmake --install "$build" --prefix "$scratch/prefix" >/dev/null
for standard in 17 20; do
  cmake -S "$here" -B "$scratch/build-$standard" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_PREFIX_PATH="$scratch/prefix" -DCMAKE_CXX_STANDARD=$standard >/dev/null
  cmake --build "$scratch/build-$standard"
  echo "C++$standard, CMake:"
  "$scratch/build-$standard/outside_app"
done
# The same app without CMake, through the pkg-config files. OMPL's own .pc says -std=c++14, so the
# standard goes after the --cflags.
libdir=$(dirname "$(find "$scratch/prefix" -name aoctomap-core.pc)")
export PKG_CONFIG_PATH="$libdir${PKG_CONFIG_PATH:+:$PKG_CONFIG_PATH}"
# shellcheck disable=SC2046 # pkg-config's output is a list of flags
g++ $(pkg-config --cflags aoctomap-ompl aoctomap-cgal aoctomap-scenes aoctomap-online) -std=c++17 -O2 "$here/outside_app.cpp" \
  -o "$scratch/outside_app_pkgconfig" $(pkg-config --libs aoctomap-ompl aoctomap-cgal aoctomap-scenes aoctomap-online)
echo "C++17, pkg-config:"
"$scratch/outside_app_pkgconfig"
# Every installed header, not just the ones the app includes, compiles as C++17 with no warning.
include=$(find "$scratch/prefix" -type d -name include | head -1)
find "$include/aoctomap" -name '*.h' | sort | sed 's|.*/include/\(.*\)|#include <\1>|' >"$scratch/all_headers.cpp"
# The dependencies' folders as -isystem (their warnings are not ours); ours stays -I.
system_flags=$(pkg-config --cflags-only-I aoctomap-ompl aoctomap-cgal aoctomap-scenes aoctomap-online | tr ' ' '\n' | grep -v "^-I$scratch" |
  sed 's|^-I|-isystem |' | tr '\n' ' ')
# shellcheck disable=SC2086 # word splitting wanted
g++ -I"$include" $system_flags -std=c++17 -Wall -Wextra -Wpedantic -Werror -fsyntax-only "$scratch/all_headers.cpp"
echo "C++17: all $(wc -l <"$scratch/all_headers.cpp") installed headers compile"
# The Python package as installed (when the build has it): imported from the prefix alone, and a plan on a scan.
python=$(sed -n 's/^Python3_EXECUTABLE:FILEPATH=//p' "$build/CMakeCache.txt")
site=$(find "$scratch/prefix" -type d -path '*-packages/aoctomap' | head -1)
if [ -n "$site" ]; then
  env -u PYTHONPATH PYTHONPATH="$(dirname "$site")" "$python" - "$here/../data/pointclouds/room_scan1.pcd" "$scratch/prefix" <<'PY'
import sys
import aoctomap
assert aoctomap.__file__.startswith(sys.argv[2]), aoctomap.__file__
tree = aoctomap.Tree(aoctomap.read_cloud(sys.argv[1]), leaf_size=0.1)
result = aoctomap.plan(tree, start=(-1, 0, 0), goal=(9, 0, 0), radius=0.2)
assert result.found, result
print("Python, installed:", result.status, round(result.length, 3), "m from", aoctomap.__file__)
PY
fi
# The version file refuses another minor version.
if cmake -S "$here" -B "$scratch/build-wrong" -G Ninja -DCMAKE_PREFIX_PATH="$scratch/prefix" \
     -DAOCTOMAP_WANTED_VERSION=0.2 >/dev/null 2>&1; then
  echo "find_package(aoctomap 0.2) should have failed against 0.1" >&2
  exit 1
fi

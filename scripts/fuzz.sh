#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) in build-fuzz/ and runs each for SECONDS
# (default 30) on a corpus seeded from ../shared/data (when present) and from small clouds the
# library writes in every encoding. A finding fails the run; its input is left in
# build-fuzz/findings/. Usage: scripts/fuzz.sh [SECONDS] [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/.."

"$(pwd)/scripts/install-deps.sh" --fuzz

seconds="${1:-30}"
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(fuzz_xyz fuzz_ply fuzz_pcd fuzz_octomapbt fuzz_movingai fuzz_tree_plan)
fi

dir=build-fuzz
CC=clang CXX=clang++ cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DAOCTOMAP_FUZZ=ON \
  -DAOCTOMAP_BUILD_TESTS=OFF -DAOCTOMAP_BUILD_BENCH=OFF -DAOCTOMAP_BUILD_DEMOS=OFF >/dev/null
cmake --build "$dir" -j "$(nproc)" --target aoctomap "${targets[@]}"

# Seeds: the shared data (heads of large files: libFuzzer mutates within -max_len) and clouds of
# 40 points written by the library in each format and encoding.
data="${AOCTOMAP_DATA_DIR:-$(pwd)/../shared/data}"
seeds="$dir/seeds"
rm -rf "$seeds"
mkdir -p "$seeds"/{fuzz_xyz,fuzz_ply,fuzz_pcd,fuzz_octomapbt,fuzz_movingai,fuzz_tree_plan}
head_of() { head -c 65536 "$1" > "$2"; }
if [ -d "$data" ]; then
  for f in "$data"/pointclouds/*.pcd; do head_of "$f" "$seeds/fuzz_pcd/$(basename "$f")"; done
  for f in "$data"/pointclouds/*.ply; do head_of "$f" "$seeds/fuzz_ply/$(basename "$f")"; done
  for f in "$data"/pointclouds/*.dat; do head_of "$f" "$seeds/fuzz_xyz/$(basename "$f")"; done
  for f in "$data"/pointclouds/*.bt; do head_of "$f" "$seeds/fuzz_octomapbt/$(basename "$f")"; done
  # Moving AI: the first byte picks the parser (0 .map, 1 .scen, 2 .3dmap, 3 .3dscen).
  i=0
  for f in $(find "$data/movingai2d" -name '*.map' | sort | head -4); do
    { printf '\x00'; head -c 65535 "$f"; } > "$seeds/fuzz_movingai/map$i"
    { printf '\x01'; head -c 65535 "$f.scen"; } > "$seeds/fuzz_movingai/scen$i"
    i=$((i + 1))
  done
  for f in "$data"/movingai3d/Simple.3dmap "$data"/movingai3d/A1.3dmap; do
    [ -f "$f" ] || continue
    { printf '\x02'; head -c 65535 "$f"; } > "$seeds/fuzz_movingai/$(basename "$f")"
    { printf '\x03'; head -c 65535 "$f.3dscen"; } > "$seeds/fuzz_movingai/$(basename "$f").3dscen"
  done
fi
tool="$dir/bin/aoctomap"
"$tool" shapes --seed 1 --out "$seeds/shapes.xyz" >/dev/null
head -n 40 "$seeds/shapes.xyz" > "$seeds/fuzz_xyz/small.xyz"
for encoding in ascii binary binary_big_endian; do
  "$tool" convert "$seeds/fuzz_xyz/small.xyz" "$seeds/fuzz_ply/small_$encoding.ply" --encoding "$encoding" >/dev/null
done
for encoding in ascii binary binary_compressed; do
  "$tool" convert "$seeds/fuzz_xyz/small.xyz" "$seeds/fuzz_pcd/small_$encoding.pcd" --encoding "$encoding" --double >/dev/null
done
rm "$seeds/shapes.xyz"
# Every input a run has found (tests/fuzz/regressions, named after their target) runs first.
for f in tests/fuzz/regressions/*; do
  case "$(basename "$f")" in
    octomapbt-*) cp "$f" "$seeds/fuzz_octomapbt/" ;;
    ply-*) cp "$f" "$seeds/fuzz_ply/" ;;
    pcd-*) cp "$f" "$seeds/fuzz_pcd/" ;;
    xyz-*) cp "$f" "$seeds/fuzz_xyz/" ;;
    movingai-*) cp "$f" "$seeds/fuzz_movingai/" ;;
    tree-plan-*) cp "$f" "$seeds/fuzz_tree_plan/" ;;
  esac
done
# Tree and plan: a few byte patterns (2D and 3D, several depths).
for b in 02 05 0c 13; do { printf "\x$b\x10"; head -c 1200 "$seeds/fuzz_ply/small_binary.ply"; } > "$seeds/fuzz_tree_plan/seed_$b"; done

mkdir -p "$dir/findings" "$dir/corpus"
status=0
for target in "${targets[@]}"; do
  corpus="$dir/corpus/$target"
  mkdir -p "$corpus"
  echo "fuzzing $target for ${seconds}s" >&2
  if ! "$dir/bin/$target" "$corpus" "$seeds/$target" -max_total_time="$seconds" -max_len=65536 -timeout=20 \
    -rss_limit_mb=4096 -artifact_prefix="$dir/findings/$target-" -print_final_stats=1 2>"$dir/$target.log"; then
    echo "FINDING in $target: see $dir/$target.log and $dir/findings/" >&2
    tail -n 40 "$dir/$target.log" >&2
    status=1
  else
    grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$dir/$target.log" | sed "s/^/$target: /" >&2
  fi
done
exit $status

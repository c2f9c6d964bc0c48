#!/usr/bin/env bash
# Configures and builds aoctomap. Usage: scripts/build.sh [--sanitize | --tsan]
#   default     Release build in build/
#   --sanitize  AddressSanitizer + UndefinedBehaviorSanitizer build in build-asan/
#   --tsan      ThreadSanitizer build of the thread-safety test only, in build-tsan/
set -euo pipefail
cd "$(dirname "$0")/.."

"$(pwd)/scripts/install-deps.sh"

targets=()
if [ "${1:-}" = "--sanitize" ]; then
  dir=build-asan
  flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DAOCTOMAP_SANITIZE=ON -DAOCTOMAP_BUILD_BENCH=OFF -DAOCTOMAP_BUILD_DEMOS=OFF)
elif [ "${1:-}" = "--tsan" ]; then
  dir=build-tsan
  flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DAOCTOMAP_TSAN=ON -DAOCTOMAP_BUILD_BENCH=OFF -DAOCTOMAP_BUILD_DEMOS=OFF)
  targets=(--target test_threads)
else
  dir=build
  flags=(-DCMAKE_BUILD_TYPE=Release)
fi
cmake -S . -B "$dir" -G Ninja "${flags[@]}" >/dev/null
cmake --build "$dir" -j "$(nproc)" "${targets[@]}"

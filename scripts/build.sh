#!/usr/bin/env bash
# Configures and builds aoctomap. Usage: scripts/build.sh [--sanitize]
#   default     Release build in build/
#   --sanitize  AddressSanitizer + UndefinedBehaviorSanitizer build in build-asan/
set -euo pipefail
cd "$(dirname "$0")/.."

"$(pwd)/scripts/install-deps.sh"

if [ "${1:-}" = "--sanitize" ]; then
  dir=build-asan
  flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DAOCTOMAP_SANITIZE=ON -DAOCTOMAP_BUILD_BENCH=OFF -DAOCTOMAP_BUILD_DEMOS=OFF)
else
  dir=build
  flags=(-DCMAKE_BUILD_TYPE=Release)
fi
cmake -S . -B "$dir" -G Ninja "${flags[@]}" >/dev/null
cmake --build "$dir" -j "$(nproc)"

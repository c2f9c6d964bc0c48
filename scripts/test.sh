#!/usr/bin/env bash
# Builds aoctomap and runs its test suite with ctest. Usage: scripts/test.sh [--sanitize]
# With --sanitize the suite runs under AddressSanitizer + UndefinedBehaviorSanitizer and any
# report fails the run.
set -euo pipefail
cd "$(dirname "$0")/.."

"$(pwd)/scripts/build.sh" "$@"
dir=build
if [ "${1:-}" = "--sanitize" ]; then
  dir=build-asan
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
fi
ctest --test-dir "$dir" --output-on-failure -j "$(nproc)" --timeout 900

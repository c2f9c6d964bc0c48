#!/usr/bin/env bash
# Builds aoctomap and runs its test suite with ctest. Usage: scripts/test.sh [--sanitize | --tsan]
# With --sanitize the suite runs under AddressSanitizer + UndefinedBehaviorSanitizer, with --tsan
# the thread-safety test runs under ThreadSanitizer; any report fails the run.
set -euo pipefail
cd "$(dirname "$0")/.."

"$(pwd)/scripts/build.sh" "$@"
dir=build
if [ "${1:-}" = "--sanitize" ]; then
  dir=build-asan
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
fi
if [ "${1:-}" = "--tsan" ]; then
  export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1
  ctest --test-dir build-tsan --output-on-failure -R '^ThreadSafety\.' --timeout 900
  exit 0
fi
ctest --test-dir "$dir" --output-on-failure -j "$(nproc)" --timeout 900

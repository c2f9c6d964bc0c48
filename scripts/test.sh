#!/usr/bin/env bash
# Builds aoctomap and runs its test suite with ctest. Usage: scripts/test.sh [--sanitize | --tsan | --long]
#   default     the suite (every test but the long ones) on the Release build; it reads only the
#               repository's tests/data, so nothing may skip: a skipped test fails the run
#   --sanitize  the same suite under AddressSanitizer + UndefinedBehaviorSanitizer; any report fails
#   --tsan      the thread-safety test under ThreadSanitizer
#   --long      the long suite (ctest label `long`) on the full data set at AOCTOMAP_DATA_DIR
#               (default ../shared/data): it skips when that folder is absent, and a test that skips
#               while the folder is there fails the run
set -euo pipefail
cd "$(dirname "$0")/.."

"$(pwd)/scripts/build.sh" "$@"
dir=build
labels=(-LE long)
case "${1:-}" in
  --sanitize)
    dir=build-asan
    export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
    export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
    ;;
  --tsan)
    export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1
    ctest --test-dir build-tsan --output-on-failure -R '^ThreadSafety\.' --timeout 900
    exit 0
    ;;
  --long)
    labels=(-L long)
    ;;
esac

log=$(mktemp)
trap 'rm -f "$log"' EXIT
status=0
ctest --test-dir "$dir" --output-on-failure -j "$(nproc)" --timeout 1800 "${labels[@]}" | tee "$log" || status=$?

# Skipped tests and why (GoogleTest prints the reason on the line after "Skipped").
skipped=$(grep -c '\*\*\*Skipped' "$log" || true)
echo "skipped: $skipped test(s)"
if [ "$skipped" -gt 0 ]; then
  grep -A1 ': Skipped$' "$dir/Testing/Temporary/LastTest.log" | grep -v -e ': Skipped$' -e '^--$' | sort | uniq -c || true
  data=$(sed -n 's/^AOCTOMAP_DATA_DIR:PATH=//p' "$dir/CMakeCache.txt")
  if [ "${1:-}" != "--long" ]; then
    echo "error: outside the long suite every test's data is in tests/data, so none may skip" >&2
    status=1
  elif [ -d "$data" ]; then
    echo "error: tests skipped although the full data set is at $data" >&2
    status=1
  fi
fi
exit "$status"

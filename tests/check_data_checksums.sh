#!/usr/bin/env bash
# Every file under tests/data is listed in its SOURCES.md, and matches the sha256 listed there.
# Usage: check_data_checksums.sh DATA_DIR
set -euo pipefail
cd "$1"
listed=$(sed -n 's/^| `\([^`]*\)` | [0-9]* | `\([0-9a-f]*\)` |.*/\2  \1/p' SOURCES.md)
[ -n "$listed" ] || { echo "SOURCES.md lists no files" >&2; exit 1; }
sha256sum --check --quiet <<<"$listed"
present=$(find . -type f ! -name SOURCES.md | sed 's|^\./||' | sort)
if [ "$present" != "$(cut -c67- <<<"$listed" | sort)" ]; then
  echo "files under $1 and the files SOURCES.md lists differ:" >&2
  diff <(cut -c67- <<<"$listed" | sort) <(echo "$present") >&2 || true
  exit 1
fi
echo "$(wc -l <<<"$listed") files match SOURCES.md"

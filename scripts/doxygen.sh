#!/usr/bin/env bash
# Builds the API docs of the public headers (docs/Doxyfile) into build/docs/html and fails on any
# doxygen warning. Installs doxygen with apt if it is missing. Usage: scripts/doxygen.sh
set -euo pipefail
cd "$(dirname "$0")/.."

if ! command -v doxygen >/dev/null 2>&1; then
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    sudo="sudo"
  fi
  echo "installing: doxygen" >&2
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends doxygen >&2
fi

log=build/docs/warnings.log
mkdir -p build/docs
rm -f "$log"
doxygen docs/Doxyfile

if [ -s "$log" ]; then
  cat "$log" >&2
  echo "doxygen: $(grep -c 'warning:' "$log" || true) warning(s), see $log" >&2
  exit 1
fi
echo "API docs: build/docs/html/index.html"

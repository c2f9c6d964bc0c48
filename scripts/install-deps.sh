#!/usr/bin/env bash
# Installs the Debian 12 packages aoctomap builds against, skipping those already present.
# Usage: scripts/install-deps.sh [--fuzz]   (--fuzz adds clang and its libFuzzer runtime)
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libboost-dev libboost-program-options-dev libboost-serialization-dev
  libboost-filesystem-dev libboost-system-dev
  libompl-dev ompl-demos libfcl-dev libccd-dev liboctomap-dev libcgal-dev libtbb-dev
  liblzf-dev libpng-dev libfreetype-dev fonts-dejavu-core libgtest-dev libgmock-dev libbenchmark-dev
  # The online loop's animation (aoctomap online --out writes animation.gif through ffmpeg).
  ffmpeg
  # The Python module (import aoctomap), its tests, the Open3D example and the Dask sweep.
  pybind11-dev python3-dev python3-numpy python3-pytest python3-open3d python3-distributed python3-matplotlib
)
if [ "${1:-}" = "--fuzz" ]; then
  packages+=(clang libclang-rt-14-dev)
fi

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then
  sudo="sudo"
fi
echo "installing: ${missing[*]}" >&2
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2

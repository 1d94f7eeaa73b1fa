#!/usr/bin/env bash
# Sets up a Debian 12 machine for swish and builds it, idempotently:
# installs the Debian packages the build needs when they are missing, then
# configures and builds into build/ (override with SWISH_BUILD_DIR).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${SWISH_BUILD_DIR:-$here/build}

packages=(
  cmake g++ make pkg-config
  libeigen3-dev libsuitesparse-dev libtomlplusplus-dev libcli11-dev
  libgtest-dev libbenchmark-dev nlohmann-json3-dev
  libosmesa6 libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri
  libassimp-dev libmeshoptimizer-dev libpng-dev libdeflate-dev libfreetype-dev ffmpeg gnuplot-nox parallel fonts-dejavu-core
  dpkg-dev file
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "swish setup: installing ${missing[*]}" >&2
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  # The package lists may be absent on a fresh machine: refresh them once.
  if ! $sudo apt-get install -y -q "${missing[@]}" >/dev/null 2>&1; then
    $sudo apt-get update -q >/dev/null
    $sudo apt-get install -y -q "${missing[@]}" >/dev/null
  fi
fi

jobs=$(nproc 2>/dev/null || echo 2)
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j "$jobs"

#!/usr/bin/env bash
# Installs the Debian packages boomsim needs to build, test and plot; a no-op when all are present.
# Every dependency comes from Debian: nothing is downloaded from anywhere else.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config git python3
  libbullet-dev          # Bullet 3.24; we link the double-precision build (pkg-config bullet-float64)
  libeigen3-dev
  libassimp-dev
  libyaml-cpp-dev
  libcli11-dev
  nlohmann-json3-dev
  libgtest-dev libgmock-dev
  libbenchmark-dev
  gnuplot-nox            # boomsim plot
  clang-format
  clang libclang-rt-14-dev  # the fuzz build: libFuzzer with ASan + UBSan (scripts/build.sh fuzz)
  # The Python module and the tuning workbench (sweeps and fits on Dask), for Debian's python3.
  python3-dev pybind11-dev python3-pybind11
  python3-numpy python3-scipy python3-pandas python3-matplotlib python3-yaml
  python3-dask python3-distributed python3-pytest
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  SUDO="sudo"
fi
echo "install-deps: installing ${missing[*]}" >&2
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"

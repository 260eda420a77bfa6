#!/usr/bin/env bash
# Installs drogue's build and test dependencies from Debian packages, only those missing.
# Idempotent; needs root (or sudo). A fresh machine gets one `apt-get update` first.
# Usage: scripts/install-deps.sh [EXTRA_PACKAGE ...]  (extras: e.g. scripts/install-fuzz-deps.sh)
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev          # linear algebra, fixed-size state types
  libceres-dev           # ceres::Jet for exact autodiff Jacobians
  libgtest-dev libgmock-dev googletest
  libbenchmark-dev       # Google Benchmark (speed is measured there, not in tests)
  libcli11-dev           # the drogue command line
  libtomlplusplus-dev    # TOML case files
  nlohmann-json3-dev     # JSON reports of `drogue compare`
  python3 python3-matplotlib  # plots of `drogue compare` / `drogue study`
  pybind11-dev python3-dev    # the Python module `import drogue` (python/)
  python3-numpy python3-pandas python3-distributed  # its arrays, frames, Dask sweeps
  python3-pytest              # its tests
  "$@"
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all dependencies present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
# The package lists may be absent on a fresh machine; refresh them once.
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"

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
  libsundials-dev        # CVODE/ARKODE beside DP5(4) in tests/benchmarks/riser_benchmark (optional)
  libcli11-dev           # the drogue command line
  libtomlplusplus-dev    # TOML case files
  nlohmann-json3-dev     # JSON reports of `drogue compare`
  libboost-dev           # Boost.Math (header-only): Brent's method for the exact peak loads
  python3 python3-matplotlib  # plots of `drogue compare` / `drogue study`
  pybind11-dev python3-dev    # the Python module `import drogue` (python/)
  python3-numpy python3-pandas python3-distributed  # its arrays, frames, Dask sweeps
  python3-pytest              # its tests
  python3-venv                # pip install . into a virtual environment (docs/python.md)
  "$@"
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

# The browser viewer: node and npm (npm ci below), chromium (its headless test). By command,
# not by package: a machine's own Node.js build may ship npm inside its nodejs package.
command -v node >/dev/null 2>&1 || missing+=(nodejs)
command -v npm >/dev/null 2>&1 || missing+=(npm)
[ -x /usr/bin/chromium ] || missing+=(chromium)

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all Debian packages present"
else
  echo "install-deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  # The package lists may be absent on a fresh machine; refresh them once.
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The viewer's npm packages (three, inlined into view.html; puppeteer-core for its test),
# exactly as tools/viewer/package-lock.json pins them; again only when that lock changed.
viewer="$(cd "$(dirname "$0")/.." && pwd)/tools/viewer"
stamp="$viewer/node_modules/.drogue-installed-lock"
if [ -f "$stamp" ] && cmp -s "$stamp" "$viewer/package-lock.json"; then
  echo "install-deps: viewer node modules present"
else
  echo "install-deps: npm ci in tools/viewer"
  (cd "$viewer" && npm ci --no-audit --no-fund --loglevel=error)
  cp "$viewer/package-lock.json" "$stamp"
fi

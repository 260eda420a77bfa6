#!/usr/bin/env bash
# Builds drogue and runs the whole test suite (GoogleTest through CTest).
# Usage: scripts/test.sh            (installs missing Debian packages first)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
shared_dir="$(cd .. && pwd)/shared"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DDROGUE_SHARED_DIR="${shared_dir}"
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure -j"$(nproc)"

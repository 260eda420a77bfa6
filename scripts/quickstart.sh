#!/usr/bin/env bash
# One command from a fresh Debian machine: install what is missing, build, and run the main
# job — the report's sample case. (`drogue compare` will take over here once it exists.)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)" --target drogue
mkdir -p out
./build/tools/drogue/drogue run data/sample/sample_54ft_drogue.deck \
  -o out/sample_legacy.csv --report out/sample_legacy.txt

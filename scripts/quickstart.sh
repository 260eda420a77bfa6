#!/usr/bin/env bash
# One command from a fresh Debian machine: install what is missing, build, and run the main
# job — the report's sample case through `drogue compare` (both formulations, divergence and
# freeze-window report, plots) into out/sample_compare/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)" --target drogue
./build/tools/drogue/drogue compare data/sample/sample_54ft_drogue.deck -o out/sample_compare

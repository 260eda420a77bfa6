#!/usr/bin/env bash
# One command from a fresh Debian machine: install what is missing, build, and run the main
# job — the report's sample case through `drogue compare` (both formulations, divergence and
# freeze-window report, plots) into out/sample_compare/. Also builds the Python module
# (build/python/drogue): afterwards `PYTHONPATH=build/python python3 -c "import drogue"`.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)" --target drogue
if grep -q "^DROGUE_BUILD_PYTHON:BOOL=ON" build/CMakeCache.txt; then
  cmake --build build -j"$(nproc)" --target drogue_python
fi
./build/tools/drogue/drogue compare data/sample/sample_54ft_drogue.deck -o out/sample_compare
if [ -d build/python/drogue ]; then
  PYTHONPATH=build/python python3 -c "import drogue; print('python: import drogue works (' + drogue.__file__ + ')')"
  echo "python: use it with  export PYTHONPATH=$PWD/build/python  (docs/python.md)"
fi

#!/usr/bin/env bash
# One command from a fresh Debian machine: install what is missing, build, and run the main
# job — the report's sample case through `drogue compare` (both formulations, divergence and
# freeze-window report, plots) into out/sample_compare/. Also builds the Python module
# (build/python/drogue) and says which interpreter it is built for, and how to pip-install it.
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
  # The interpreter CMake built the module for (build/python/drogue/_build_info.py), not
  # whichever python3 is first on PATH: the extension loads in that one only.
  py=$(sed -n 's/^python_executable = "\(.*\)"$/\1/p' build/python/drogue/_build_info.py)
  PYTHONPATH=build/python "$py" -c "import drogue; print('python: import drogue works with $py (' + drogue.__file__ + ')')"
  echo "python: the module is built for $py (another: cmake -S . -B build -DPython3_EXECUTABLE=...)"
  echo "python: install it into a virtual environment (docs/python.md):"
  echo "  $py -m venv --system-site-packages ENV && DROGUE_CMAKE_BUILD_DIR=$PWD/build ENV/bin/pip install --no-build-isolation --no-deps ."
fi

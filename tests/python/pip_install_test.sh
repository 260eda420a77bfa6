#!/usr/bin/env bash
# `pip install .` as a Python user does it (docs/python.md), offline with Debian's packages:
# a fresh virtual environment of PYTHON (with its system site packages: numpy, pandas,
# distributed), `pip install --no-build-isolation --no-deps .` of SOURCE reusing the CMake
# build directory BUILD (so nothing is recompiled when BUILD is up to date), then from a
# folder outside the repository, with no PYTHONPATH: installed_package_check.py, `python -m
# drogue.dask_sweep --help` and the env's `drogue --help`. Then `pip wheel` and the wheel
# installed into a second environment. Skipped (77) only where PYTHON has no venv/ensurepip.
#
# Usage: pip_install_test.sh PYTHON SOURCE BUILD EXPECTED_VERSION
set -euo pipefail
python=$1 source=$2 build=$3 version=$4
if ! "$python" -c "import venv, ensurepip" 2>/dev/null; then
  echo "SKIP: $python has no venv/ensurepip (Debian: apt-get install python3-venv)"
  exit 77
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
unset PYTHONPATH
export PIP_NO_INDEX=1 PIP_DISABLE_PIP_VERSION_CHECK=1 DROGUE_CMAKE_BUILD_DIR=$build
pip_install=(install --no-build-isolation --no-deps --quiet)

"$python" -m venv --system-site-packages "$tmp/env"
"$tmp/env/bin/pip" "${pip_install[@]}" "$source"
mkdir "$tmp/elsewhere"
cd "$tmp/elsewhere"
"$tmp/env/bin/python" "$source/tests/python/installed_package_check.py" "$source" "$version" "$tmp/env"
"$tmp/env/bin/python" -m drogue.dask_sweep --help | grep -q "scheduler"
"$tmp/env/bin/drogue" --help | grep -q "run"
echo "env/bin/drogue --help and python -m drogue.dask_sweep --help work"

# The wheel, installed into another environment of the same interpreter.
"$tmp/env/bin/pip" wheel --no-build-isolation --no-deps --quiet -w "$tmp/wheels" "$source"
"$python" -m venv --system-site-packages "$tmp/env2"
"$tmp/env2/bin/pip" "${pip_install[@]}" "$tmp"/wheels/drogue-"$version"-*.whl
"$tmp/env2/bin/python" -c "import drogue, sys; assert drogue.__version__ == sys.argv[1]; \
print('wheel:', drogue.__file__)" "$version"
"$tmp/env2/bin/drogue" --help >/dev/null
echo "pip_install_test: pip install ., pip wheel and the wheel's install work"

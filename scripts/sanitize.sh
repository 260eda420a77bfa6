#!/usr/bin/env bash
# The whole test suite built with ASan and UBSan (clang, toml++ compiled in with its
# assertions on), run once. Any report fails the run (-fno-sanitize-recover=all).
# Usage: scripts/sanitize.sh        (build in build-sanitize/)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-fuzz-deps.sh >/dev/null
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B build-sanitize -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Debug \
  -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" -DDROGUE_TOML_HEADER_ONLY=ON \
  -DDROGUE_SANITIZE=address,undefined -DDROGUE_BUILD_BENCHMARKS=OFF \
  "${launcher[@]}"
cmake --build build-sanitize -j"$(nproc)"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# The Python module (loaded by an unsanitized interpreter: __ubsan_vptr_type_cache undefined)
# and the package consumer (links the sanitized libraries without -fsanitize) cannot run
# in this build; they run in the normal suite.
ctest --test-dir build-sanitize --output-on-failure -j"$(nproc)" -LE "python|package"

#!/usr/bin/env bash
# Long libFuzzer runs of the case, sweep-spec and run-CSV readers under ASan/UBSan (clang), toml++
# compiled in with its assertions on.
# Usage: scripts/fuzz.sh [deck|toml|sequence|sequence-run|sweep|run_csv|all] [LIBFUZZER OPTIONS…]
#   e.g. scripts/fuzz.sh all -runs=1000000      scripts/fuzz.sh toml -max_total_time=600
# Corpora grow in build-fuzz/corpus/<harness>/ (seeded from data/, python/tests/data/ and
# tests/fuzz/corpus/);
# a finding is written as build-fuzz/crash-* and the script exits non-zero.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-fuzz-deps.sh >/dev/null
which="${1:-all}"
shift || true
options=("$@")
[ ${#options[@]} -eq 0 ] && options=(-max_total_time=60)
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Debug \
  -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" -DDROGUE_FUZZ=ON -DDROGUE_TOML_HEADER_ONLY=ON \
  -DDROGUE_SANITIZE=address,undefined -DDROGUE_BUILD_BENCHMARKS=OFF \
  "${launcher[@]}" >/dev/null
harnesses=()
case "$which" in
  deck) harnesses=(deck_fuzzer) ;;
  toml) harnesses=(toml_case_fuzzer) ;;
  sequence) harnesses=(sequence_case_fuzzer) ;;
  sequence-run) harnesses=(sequence_run_fuzzer) ;;
  sweep) harnesses=(sweep_spec_fuzzer) ;;
  run_csv) harnesses=(run_csv_fuzzer) ;;
  all) harnesses=(deck_fuzzer toml_case_fuzzer sequence_case_fuzzer sequence_run_fuzzer sweep_spec_fuzzer run_csv_fuzzer) ;;
  *) echo "usage: $0 [deck|toml|sequence|sequence-run|sweep|run_csv|all] [libFuzzer options]" >&2; exit 2 ;;
esac
cmake --build build-fuzz -j"$(nproc)" --target "${harnesses[@]}"
for h in "${harnesses[@]}"; do
  case "$h" in
    deck_fuzzer) seed_dirs=(data); ext=.deck; seeds=tests/fuzz/corpus/deck ;;
    toml_case_fuzzer) seed_dirs=(data); ext=.toml; seeds=tests/fuzz/corpus/toml ;;
    sequence_case_fuzzer) seed_dirs=(data/sequences); ext=.toml; seeds=tests/fuzz/corpus/toml ;;
    sequence_run_fuzzer) seed_dirs=(data/sequences); ext=.toml; seeds=tests/fuzz/corpus/sequence_run ;;
    sweep_spec_fuzzer) seed_dirs=(data/sweeps python/tests/data); ext=.toml
                       seeds=tests/fuzz/corpus/sweep ;;
    run_csv_fuzzer) seed_dirs=(tests/fuzz/corpus/run_csv); ext=.run; seeds=tests/fuzz/corpus/run_csv ;;
  esac
  corpus="build-fuzz/corpus/$h"
  mkdir -p "$corpus"
  find "${seed_dirs[@]}" -name "*$ext" -exec cp -n {} "$corpus/" \;
  cp -n "$seeds"/* "$corpus/" 2>/dev/null || true
  echo "== $h ${options[*]}"
  (cd build-fuzz && "./tests/fuzz/$h" "${options[@]}" "corpus/$h")
done

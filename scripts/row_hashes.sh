#!/usr/bin/env bash
# Prints one SHA-256 per (case, formulation, integrator) of every case in data/ (a sequence
# case: its one multibody run): the hash of the output CSV `drogue run` writes, "none" when
# the run wrote none. Run before and after a refactor that must not change results, and diff
# the two listings (docs/architecture.md, "Bit-identical refactors").
# Usage: scripts/row_hashes.sh [path/to/drogue]   (default build/tools/drogue/drogue)
set -uo pipefail
cd "$(dirname "$0")/.."
drogue="${1:-build/tools/drogue/drogue}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
modes=("legacy" "quaternion --integrator rk4" "quaternion --integrator dopri5"
       "quaternion --integrator dopri5 --apparent-mass-rates kirchhoff")
find data -name '*.deck' -o -name '*.toml' | grep -v '^data/sweeps/' | sort | while read -r c; do
  # A sequence case runs in the multibody formulation alone and refuses the pair's options.
  case_modes=("${modes[@]}")
  [[ "$c" == data/sequences/* ]] && case_modes=("multibody")
  for m in "${case_modes[@]}"; do
    if [[ "$m" == multibody ]]; then
      "$drogue" run "$c" -o "$tmp/out.csv" > /dev/null 2> "$tmp/err"
    else
      # shellcheck disable=SC2086
      "$drogue" run "$c" --model $m -o "$tmp/out.csv" > /dev/null 2> "$tmp/err"
    fi
    rc=$?
    h=""
    [[ -f "$tmp/out.csv" ]] && h="$(sha256sum < "$tmp/out.csv" | cut -c1-16)"
    printf '%-60s %-62s rc=%d %s\n' "$c" "$m" "$rc" "${h:-none}"
    rm -f "$tmp/out.csv"
  done
done

#!/bin/bash
# Whole-process timing of a command, or of two side by side (docs/performance.md):
#   scripts/paired_time.sh [-n RUNS] 'COMMAND_A' ['COMMAND_B']
# One warm-up run of each, then RUNS (default 5) counted runs, A B A B … so that a drift of
# the machine's speed hits both alike. Each run's wall, user and sys seconds are the kernel's
# accounting of the finished process (/usr/bin/time); prints the median (min–max) of wall and
# CPU (user + sys) for each command and, with B, of the ratio A/B pair by pair. The commands
# run through `sh -c`; their output is discarded.
set -euo pipefail
runs=5
if [[ "${1:-}" == "-n" ]]; then runs="$2"; shift 2; fi
if [[ $# -lt 1 || $# -gt 2 ]]; then
  echo "usage: $0 [-n RUNS] 'COMMAND_A' ['COMMAND_B']" >&2
  exit 2
fi
[[ -x /usr/bin/time ]] || { echo "$0: /usr/bin/time is missing (Debian package time)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

one() {  # one run of command $1, its "wall cpu" line appended to file $2
  /usr/bin/time -f "%e %U %S" -o "$tmp/t" sh -c "$1" >/dev/null 2>&1 || true
  awk '{printf "%.4f %.4f\n", $1, $2 + $3}' "$tmp/t" >> "$2"
}

for ((i = 0; i <= runs; ++i)); do
  [[ $i -eq 0 ]] && a="$tmp/warm" || a="$tmp/a"
  one "$1" "$a"
  if [[ $# -eq 2 ]]; then
    [[ $i -eq 0 ]] && b="$tmp/warm" || b="$tmp/b"
    one "$2" "$b"
  fi
done

stats() {  # column $2 of file $1: median (min–max)
  sort -g -k"$2","$2" "$1" | awk -v c="$2" '{v[NR] = $c} END {
    m = (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2
    printf "%.4g (%.4g–%.4g)", m, v[1], v[NR]}'
}
echo "runs: $runs counted after 1 warm-up each$([[ $# -eq 2 ]] && echo ', A B A B …')"
echo "A: $1"
echo "   wall $(stats "$tmp/a" 1) s, cpu $(stats "$tmp/a" 2) s"
if [[ $# -eq 2 ]]; then
  echo "B: $2"
  echo "   wall $(stats "$tmp/b" 1) s, cpu $(stats "$tmp/b" 2) s"
  paste "$tmp/a" "$tmp/b" | awk '{printf "%.6f %.6f\n", ($3 > 0 ? $1 / $3 : 0), ($4 > 0 ? $2 / $4 : 0)}' > "$tmp/r"
  echo "A/B: wall $(stats "$tmp/r" 1), cpu $(stats "$tmp/r" 2)"
fi

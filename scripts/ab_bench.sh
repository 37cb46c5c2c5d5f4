#!/usr/bin/env bash
# A/B timing of two or more shaker binaries on the same bench, in alternating rounds (A B A B ...):
# this machine switches between speed states (and one core can run slower than the other for
# minutes), so only binaries timed in turn are compared. Prints each binary's minimum and median
# ns per particle-step over the rounds. How the README's per-change numbers were measured (the
# binaries of the two commits built by hand, e.g. in a `git worktree`).
#
# Usage: scripts/ab_bench.sh [--rounds R (5)] BIN_A BIN_B [...] [-- BENCH ARGS]
#   e.g. scripts/ab_bench.sh --rounds 10 /tmp/old/shaker ./build/shaker -- --threads 2 \
#          --set container.width_over_d=800 --set particles.bed_depth_over_d=20
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=5 bins=() args=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --rounds) rounds="$2"; shift 2 ;;
    -h|--help) sed -n '2,10p' "$0"; exit 0 ;;
    --) shift; args=("$@"); break ;;
    *) [[ -x "$1" ]] || { echo "ab_bench.sh: '$1' is not an executable" >&2; exit 2; }; bins+=("$1"); shift ;;
  esac
done
[[ "$rounds" =~ ^[1-9][0-9]*$ ]] || { echo "ab_bench.sh: --rounds takes a positive integer" >&2; exit 2; }
[[ ${#bins[@]} -ge 2 ]] || { echo "ab_bench.sh: give at least two binaries (try --help)" >&2; exit 2; }
declare -A vals
for r in $(seq 1 "$rounds"); do
  for b in "${bins[@]}"; do
    v=$("$b" bench experiments/baseline.json --cycles 1 --repeat 1 "${args[@]}" | awk '/ns per particle-step/ {print $5; exit}')
    vals[$b]="${vals[$b]:-} $v"
  done
done
for b in "${bins[@]}"; do
  python3 -c "import statistics as s, sys; v=[float(x) for x in sys.argv[2].split()]; print(f'{sys.argv[1]}: min {min(v):.2f}  median {s.median(v):.2f}  ({len(v)} rounds)')" "$b" "${vals[$b]}"
done
echo "(ns per particle-step; load $(cut -d' ' -f1-3 /proc/loadavg))"

#!/usr/bin/env bash
# The speed of each core of this machine for the same work: `shaker bench` of the baseline
# (1 000 particles, one thread) pinned to each CPU in turn (taskset), in alternating rounds, so a
# machine-wide speed change hits every core alike. On the 2-vCPU VMs of this project one core has
# run 25-33 % slower than the other for minutes at a time; a two-thread run then goes at the pace
# of the slower one. Run it next to a thread-scaling measurement to read that measurement.
#
# Usage: scripts/core_speeds.sh [--rounds R (3)]
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=3
while [[ $# -gt 0 ]]; do
  case "$1" in
    --rounds) rounds="$2"; shift 2 ;;
    -h|--help) sed -n '2,8p' "$0"; exit 0 ;;
    *) echo "core_speeds.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
done
[[ "$rounds" =~ ^[1-9][0-9]*$ ]] || { echo "core_speeds.sh: --rounds takes a positive integer" >&2; exit 2; }
[[ -x ./build/shaker ]] || { echo "core_speeds.sh: ./build/shaker not found; build first: bash scripts/build.sh" >&2; exit 1; }
command -v taskset >/dev/null || { echo "core_speeds.sh: taskset (util-linux) not found" >&2; exit 1; }
cpus=$(taskset -pc $$ | sed 's/.*: //' | tr ',' ' ')
list=()
for part in $cpus; do
  if [[ "$part" == *-* ]]; then for c in $(seq "${part%-*}" "${part#*-}"); do list+=("$c"); done; else list+=("$part"); fi
done
printf "%-6s %s\n" round "$(for c in "${list[@]}"; do printf "cpu%-7s" "$c"; done)"
for r in $(seq 1 "$rounds"); do
  row=""
  for c in "${list[@]}"; do
    v=$(taskset -c "$c" ./build/shaker bench experiments/baseline.json --cycles 1 --repeat 2 --threads 1 |
        awk '/ns per particle-step/ {print $5; exit}')
    row+=$(printf "%-10s" "$v")
  done
  printf "%-6s %s\n" "$r" "$row"
done
echo "(ns per particle-step, min of 2 repeats; load $(cut -d' ' -f1-3 /proc/loadavg))"

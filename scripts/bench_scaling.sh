#!/usr/bin/env bash
# Cost per particle-step of the native backend from 1k to 64k particles (the baseline scene widened
# at H/d = 20: W/d = 50, 200, 800, 3200), on 1 thread and on 2 threads, with `shaker bench` (whole
# shaken cycles after a settle + 2 cycles warm-up). Prints a table and writes
# runs/bench/scaling.json. Run it on an idle machine: the load average is recorded per row.
#
# With --rounds R > 1 the sizes and thread counts are run in alternating rounds (this machine
# switches between two speed states) and a last table gives each row's minimum and the speed-up
# of each thread count over one thread.
#
# Usage: scripts/bench_scaling.sh [--cycles C (1)] [--repeat K (2)] [--sizes "50 200 800 3200"] [--threads "1 2"] [--rounds R (1)]
set -euo pipefail
cd "$(dirname "$0")/.."
cycles=1 repeat=2 widths="50 200 800 3200" threads="1 2" rounds=1
while [[ $# -gt 0 ]]; do
  case "$1" in
    --cycles) cycles="$2"; shift 2 ;;
    --repeat) repeat="$2"; shift 2 ;;
    --sizes) widths="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    --rounds) rounds="$2"; shift 2 ;;
    -h|--help) sed -n '2,11p' "$0"; exit 0 ;;
    *) echo "bench_scaling.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
done
[[ -x ./build/shaker ]] || { echo "bench_scaling.sh: ./build/shaker not found; build first: bash scripts/build.sh" >&2; exit 1; }
mkdir -p runs/bench
out=runs/bench/scaling.json
echo "[" >"$out.tmp"
first=1
printf "%-9s %-7s %-22s %-22s %-10s %s\n" particles threads "ns/(p*step) min" "with observers min" contacts "load  memory"
[[ "$rounds" =~ ^[1-9][0-9]*$ ]] || { echo "bench_scaling.sh: --rounds takes a positive integer" >&2; exit 2; }
for round in $(seq 1 "$rounds"); do
for w in $widths; do
  for t in $threads; do
    j=$(./build/shaker bench experiments/baseline.json --cycles "$cycles" --repeat "$repeat" --threads "$t" \
          --set container.width_over_d="$w" --set particles.bed_depth_over_d=20 --json)
    [[ $first == 1 ]] || echo "," >>"$out.tmp"
    first=0
    echo "$j" >>"$out.tmp"
    python3 - "$j" <<'PY'
import json, sys
j = json.loads(sys.argv[1])
print(f"{j['particles']:<9} {j['threads']:<7} {j['ns_per_particle_step']['min']:<22.2f} "
      f"{j['ns_per_particle_step_with_observers']['min']:<22.2f} {j['contacts_per_particle_step']:<10.4f} {j['host']['load_average'][0]:.2f}   {j.get('memory_bytes_per_particle', float('nan')):.0f} B/particle")
PY
  done
done
done
echo "]" >>"$out.tmp"
if [[ $rounds -gt 1 ]]; then
  python3 - "$out.tmp" <<'PY'
import json, sys
rows = {}
for j in json.load(open(sys.argv[1])):
    key = (j['particles'], j['threads'])
    best = rows.setdefault(key, [float('inf'), float('inf')])
    best[0] = min(best[0], j['ns_per_particle_step']['min'])
    best[1] = min(best[1], j['ns_per_particle_step_with_observers']['min'])
print("minimum over the rounds:")
print(f"{'particles':<9} {'threads':<7} {'ns/(p*step)':<12} {'with observers':<15} speed-up over 1 thread")
for (n, t), (v, o) in sorted(rows.items()):
    one = rows.get((n, 1))
    up = f"{one[0] / v:.2f} ({one[1] / o:.2f})" if one and t != 1 else ""
    print(f"{n:<9} {t:<7} {v:<12.2f} {o:<15.2f} {up}")
PY
fi
mv "$out.tmp" "$out"
echo "written: $out"

#!/usr/bin/env bash
# Speed of the native backend against LAMMPS on the same scene (experiments/baseline.json; LAMMPS
# input experiments/lammps/, see docs/lammps.md), in alternating rounds A B A B ...:
#   A: ./build/shaker bench experiments/baseline.json --cycles C --repeat 1 --json
#   B: lmp -in experiments/lammps/bench.in -var cycles C   (single-threaded, no accelerator)
# Both time C whole shaken cycles of a settled, warmed bed and report ns per particle-step (LAMMPS:
# from its "Loop time of X on 1 procs for N steps with M atoms" line, X*1e9/(N*M)); shaker also
# with the spec's observers (the baseline's whole run measures them), and both ratios are given.
#
# Usage: scripts/bench_lammps.sh [--rounds R (3)] [--cycles C (2)] [--prepare]
#   --prepare  rebuild the LAMMPS restart (experiments/lammps/prepare.in) even if it is up to date.
# Builds nothing. Needs ./build/shaker (exit 1 if missing); exits 0 with a message if `lmp` is not
# installed. The restart and the LAMMPS screen output go to runs/lammps/ (git-ignored); a summary
# is written to runs/lammps/bench_summary.json.
set -euo pipefail
cd "$(dirname "$0")/.."

rounds=3 cycles=2 force_prepare=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    --rounds) rounds="$2"; shift 2 ;;
    --cycles) cycles="$2"; shift 2 ;;
    --prepare) force_prepare=1; shift ;;
    -h|--help) sed -n '2,15p' "$0"; exit 0 ;;
    *) echo "bench_lammps.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
done
[[ "$rounds" =~ ^[1-9][0-9]*$ && "$cycles" =~ ^[1-9][0-9]*$ ]] || { echo "bench_lammps.sh: --rounds and --cycles take positive integers" >&2; exit 2; }

if [[ ! -x ./build/shaker ]]; then
  echo "bench_lammps.sh: ./build/shaker not found. Build it first:  bash scripts/build.sh" >&2
  exit 1
fi
if ! command -v lmp >/dev/null 2>&1; then
  echo "bench_lammps.sh: SKIPPED: LAMMPS (lmp) is not installed (Debian/Ubuntu: apt-get install lammps)."
  exit 0
fi

export OMP_NUM_THREADS=1   # LAMMPS single-threaded; no -suffix / -package: no accelerator styles
out=runs/lammps
restart=$out/baseline.restart
mkdir -p "$out"

# The restart: a settled bed after 5 shaken cycles. Rebuilt when missing or older than an input of prepare.in.
stale=$force_prepare
[[ -f "$restart" ]] || stale=1
for f in experiments/lammps/{prepare,params,create,model,walls_still,walls_shake,diag,settle}.in; do
  [[ "$f" -nt "$restart" ]] && stale=1
done
if [[ $stale == 1 ]]; then
  echo "preparing the LAMMPS restart (settle + 5 cycles; once) ..."
  lmp -in experiments/lammps/prepare.in -var restart "$restart" -log "$out/prepare.log" -screen none \
    || { echo "bench_lammps.sh: prepare.in failed, see $out/prepare.log" >&2; exit 1; }
  grep '^SETTLED' "$out/prepare.log" || true
fi

# ns per particle-step from `shaker bench --json` (nlohmann dump(2): "min" inside the object
# named $2: ns_per_particle_step, or ns_per_particle_step_with_observers).
shaker_ns() {
  awk -v key="\"$2\"" '$1 == key":" && /\{/ {inside=1; next}
       inside && /"min"/ {gsub(/[",]/, "", $2); print $2; exit}
       inside && /\}/ {inside=0}' "$1"
}
lammps_ns() {
  awk '/^Loop time of .* on 1 procs for .* steps with .* atoms/ {printf "%.3f\n", $4*1e9/($9*$12); found=1}
       END {if (!found) exit 1}' "$1"
}

cpu=$(awk -F': ' '/^model name/ {print $2; exit}' /proc/cpuinfo 2>/dev/null || echo unknown)
load0=$(cut -d' ' -f1-3 /proc/loadavg)
mtime0=$(date -r ./build/shaker '+%F %T')
echo "CPU: $cpu, $(getconf _NPROCESSORS_ONLN) cores; load average at start: $load0"
echo "LAMMPS: $(lmp -h 2>/dev/null | awk 'NF {print; exit}' | sed 's/^ *//'); $rounds rounds of $cycles cycles each"
printf '%-6s %-22s %-26s %-22s %s\n' round "shaker ns/(p*step)" "shaker with observers" "LAMMPS ns/(p*step)" "load (1 min)"

A=() O=() B=()
for ((r = 1; r <= rounds; ++r)); do
  sj="$out/shaker_bench_round$r.json"
  rc=0
  ./build/shaker bench experiments/baseline.json --cycles "$cycles" --repeat 1 --json > "$sj" 2> "$sj.err" || rc=$?
  if [[ $rc != 0 ]]; then
    echo "bench_lammps.sh: 'shaker bench' failed (exit $rc); its output: $sj, $sj.err" >&2
    cat "$sj.err" >&2; exit 1
  fi
  a=$(shaker_ns "$sj" ns_per_particle_step)
  o=$(shaker_ns "$sj" ns_per_particle_step_with_observers)
  [[ -n "$a" && -n "$o" ]] || { echo "bench_lammps.sh: no ns_per_particle_step(_with_observers).min in $sj" >&2; exit 1; }

  ls="$out/lammps_bench_round$r.screen"
  lmp -in experiments/lammps/bench.in -var cycles "$cycles" -var restart "$restart" -log none -screen "$ls" \
    || { echo "bench_lammps.sh: LAMMPS failed, see $ls" >&2; exit 1; }
  b=$(lammps_ns "$ls") || { echo "bench_lammps.sh: no 'Loop time' line in $ls" >&2; exit 1; }
  A+=("$a") O+=("$o") B+=("$b")
  [[ $r == 1 ]] && sver=$(awk -F'"' '/"version":/ {print $4; exit}' "$sj")
  printf '%-6s %-22.2f %-26.2f %-22.2f %s\n' "$r" "$a" "$o" "$b" "$(cut -d' ' -f1 /proc/loadavg)"
done

amin=$(printf '%s\n' "${A[@]}" | sort -g | head -1)
omin=$(printf '%s\n' "${O[@]}" | sort -g | head -1)
bmin=$(printf '%s\n' "${B[@]}" | sort -g | head -1)
ratio=$(awk -v a="$amin" -v b="$bmin" 'BEGIN {printf "%.2f", b / a}')
ratio_obs=$(awk -v a="$omin" -v b="$bmin" 'BEGIN {printf "%.2f", b / a}')
load1=$(cut -d' ' -f1-3 /proc/loadavg)
echo "min: shaker $(printf '%.2f' "$amin") ns ($(printf '%.2f' "$omin") with observers), LAMMPS $(printf '%.2f' "$bmin") ns per particle-step;" \
  "ratio LAMMPS/shaker = $ratio ($ratio_obs with observers)"
echo "load average at end: $load1 (at start: $load0); CPU: $cpu"
mtime1=$(date -r ./build/shaker '+%F %T')
echo "shaker: version ${sver:-?}, binary of $mtime0"
rebuilt=false
if [[ "$mtime1" != "$mtime0" ]]; then
  rebuilt=true
  echo "WARNING: ./build/shaker was rebuilt during the rounds (now $mtime1): the rounds mix binaries"
fi

cat > "$out/bench_summary.json" <<EOF
{
  "rounds": $rounds, "cycles_per_round": $cycles,
  "shaker_ns_per_particle_step": [$(IFS=,; echo "${A[*]}")],
  "shaker_ns_per_particle_step_with_observers": [$(IFS=,; echo "${O[*]}")],
  "lammps_ns_per_particle_step": [$(IFS=,; echo "${B[*]}")],
  "shaker_min": $amin, "shaker_with_observers_min": $omin, "lammps_min": $bmin,
  "ratio_lammps_over_shaker": $ratio, "ratio_lammps_over_shaker_with_observers": $ratio_obs,
  "load_average_start": "$load0", "load_average_end": "$load1", "cpu": "$cpu", "cores": $(getconf _NPROCESSORS_ONLN),
  "shaker_version": "${sver:-}", "shaker_binary_mtime": "$mtime0", "shaker_rebuilt_during": $rebuilt
}
EOF
echo "summary: $out/bench_summary.json"

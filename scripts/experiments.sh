#!/usr/bin/env bash
# Runs the paper's experiments (experiments/*.json) into results/experiments/<name>/ and regenerates
# the committed report (results/report/) from them and results/baseline/.
#
# Usage: scripts/experiments.sh [--tier full|quick] [--jobs N] [--backend B] [--only NAME[,NAME...]] [--out DIR] [--no-report]
#   full   (default) every experiment at its stated cycles and seeds (README: measured times).
#          work_precision runs with --allow-unstable (its coarse Box2D points are past the step guard);
#          its bench times come from scripts/work_precision_times.sh. The stability map is separate:
#          shaker stability experiments/stability.json --out results/stability (docs/stability.md).
#   quick  every point of every experiment at 1 warm-up and 2 measured cycles (settled for 0.02-0.1 s),
#          into runs/quick/ (not committed). A smoke test of the whole chain, run by ctest (label slow):
#          the report gives no verdict below 200 measured cycles per seed.
# Finished points are skipped, so an interrupted run resumes where it stopped. Each experiment's
# wall time is appended to <out>/timings.tsv. SHAKER=path selects the binary (default ./build/shaker);
# a copy of it is taken first, so rebuilding while experiments run does not change them.
set -euo pipefail
cd "$(dirname "$0")/.."

tier=full jobs=$(nproc) backend="" only="" report=1 out_override=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --tier) tier="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --backend) backend="$2"; shift 2 ;;
    --only) only="$2"; shift 2 ;;
    --out) out_override="$2"; shift 2 ;;
    --no-report) report=0; shift ;;
    -h|--help) sed -n '2,18p' "$0"; exit 0 ;;
    *) echo "experiments.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
done
case "$tier" in
  full) out=results/experiments; report_out=results/report; extra=() ;;
  quick) out=runs/quick; report_out=runs/quick/report;
         extra=(--set run.warmup_cycles=1 --set run.measure_cycles=2 --set run.settle.min_time=0.02
                --set run.settle.max_time=0.1 --quiet) ;;
  *) echo "experiments.sh: --tier must be full or quick, not '$tier'" >&2; exit 2 ;;
esac

if [[ -n "$out_override" ]]; then out=$out_override; report_out=$out_override/report; fi

src=${SHAKER:-./build/shaker}
[[ -x "$src" ]] || { echo "experiments.sh: $src not found; build first: bash scripts/build.sh" >&2; exit 1; }
mkdir -p "$out"
bin_dir=$(mktemp -d)
trap 'rm -rf "$bin_dir"' EXIT
bin=$bin_dir/shaker
cp "$src" "$bin"

names=(contact_models restitution friction fig1_aspect fig2_width fig2_depth fig3_amplitude box2d_length_unit work_precision)
[[ -n "$only" ]] && IFS=, read -r -a names <<<"$only"
for name in "${names[@]}"; do
  spec=experiments/$name.json
  [[ -f "$spec" ]] || { echo "experiments.sh: no experiment $spec" >&2; exit 2; }
  args=(run "$spec" --out "$out/$name" --jobs "$jobs" "${extra[@]}")
  if [[ $name == work_precision ]]; then
    # The study runs Box2D deliberately past its step guard (250-1000 steps per cycle) to show the
    # error there (docs/work_precision.md). Its quick tier runs the native points only: the finest
    # Box2D settings cost minutes even at 2 cycles, and Box2D's chain is smoke-tested by the others.
    args+=(--allow-unstable)
    [[ $tier == quick && -z "$backend" ]] && args+=(--backend native)
  fi
  if [[ -n "$backend" ]]; then
    # An experiment without a point on that backend is skipped, not an error.
    "$bin" run "$spec" --backend "$backend" --dry-run >/dev/null 2>&1 || { echo "$name: no $backend point, skipped"; continue; }
    args+=(--backend "$backend")
  fi
  echo "== $name ($spec) -> $out/$name" >&2
  t0=$(date +%s)
  "$bin" "${args[@]}"
  printf '%s\t%s\t%s\t%s s\t%s\n' "$(date -u +%FT%TZ)" "$name" "${backend:-all}" "$(( $(date +%s) - t0 ))" \
    "$(cut -d' ' -f1-3 /proc/loadavg)" >>"$out/timings.tsv"
done

if [[ $report == 1 ]]; then
  inputs=("$out")
  [[ $tier == full ]] && inputs+=(results/baseline)
  [[ $tier == full && -f results/stability/stability.json ]] && inputs+=(results/stability)
  "$bin" report "${inputs[@]}" --out "$report_out"
fi

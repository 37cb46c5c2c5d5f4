#!/usr/bin/env bash
# The work axis of the report's bed-level work-precision section (docs/work_precision.md): times every
# work-precision point with `shaker bench` and writes DIR/bench_times.json. For each point directory
# under DIR, the run's spec.source is extracted to a temporary spec and benched on the run's own
# backend, one point at a time (parallel benches would slow each other): whole shaken cycles after a
# settle and 2 warm-up cycles, the fastest of the repeats (bench's s_per_simulated_cycle), and the
# load average. The file is rewritten atomically (tmp + mv) after every point, so an interrupted run
# keeps what it measured and a rerun resumes.
#
# Usage: scripts/work_precision_times.sh [--dir DIR] [--cycles C] [--repeat K] [--force]
#   --dir     the experiment's output (default results/experiments/work_precision)
#   --cycles  measured cycles per repeat (default 2); --repeat  repeats (default 3)
#   --force   re-time points already in bench_times.json (default: keep them)
# SHAKER=path selects the binary (default ./build/shaker). Run it on an idle machine: the report shows
# the load average of each point. Cost: about 16 simulated cycles per point (settle, warm-up, and bench
# times each repeat with and without observers), i.e. tens of minutes for the whole ladder.
set -euo pipefail
cd "$(dirname "$0")/.."

dir=results/experiments/work_precision cycles=2 repeat=3 force=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    --dir) dir="$2"; shift 2 ;;
    --cycles) cycles="$2"; shift 2 ;;
    --repeat) repeat="$2"; shift 2 ;;
    --force) force=1; shift ;;
    -h|--help) sed -n '2,17p' "$0"; exit 0 ;;
    *) echo "work_precision_times.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
done
bin=${SHAKER:-./build/shaker}
[[ -x "$bin" ]] || { echo "work_precision_times.sh: $bin not found; build first: bash scripts/build.sh" >&2; exit 1; }
[[ -d "$dir" ]] || { echo "work_precision_times.sh: no directory $dir (run: bash scripts/experiments.sh --only work_precision)" >&2; exit 2; }
dir=${dir%/}
out=$dir/bench_times.json
spec=$(mktemp --suffix=.json)
trap 'rm -f "$spec" "$out.tmp"' EXIT

# Writes the point's spec.source (without sweep/seeds keys, which describe a family, not a run) to
# $spec and prints "backend status steps_per_cycle"; exit 3 when the point is already timed.
extract() {
  python3 - "$1" "$spec" "$out" "$2" "$force" <<'PY'
import json, os, sys
rec_path, spec_path, out_path, rel, force = sys.argv[1:6]
r = json.load(open(rec_path))
src = dict(r.get("spec", {}).get("source", {}))
for k in ("sweep", "seeds"):
    src.pop(k, None)
json.dump(src, open(spec_path, "w"), indent=1)
spc = r.get("steps_per_cycle")
if force != "1" and os.path.exists(out_path):
    old = json.load(open(out_path)).get("points", {}).get(rel)
    if old and old.get("s_per_simulated_cycle") and old.get("steps_per_cycle") == spc:
        sys.exit(3)
print(r.get("backend", "native"), r.get("status", ""), spc)
PY
}

# Merges one bench result into bench_times.json (tmp + mv).
merge() {
  python3 - "$out" "$1" "$2" "$cycles" "$repeat" <<'PY'
import json, os, sys, time
out_path, rel, bench_text, cycles, repeat = sys.argv[1:6]
b = json.loads(bench_text)
doc = json.load(open(out_path)) if os.path.exists(out_path) else {}
doc.setdefault("points", {})
doc["generator"] = "scripts/work_precision_times.sh"
doc["definition"] = "docs/work_precision.md, Bed-level work-precision (work axis)"
entry = {
    "backend": b["backend"], "s_per_simulated_cycle": b["s_per_simulated_cycle"],
    "steps_per_cycle": b["steps_per_cycle"], "dt_s": b["dt_s"], "particles": b["particles"],
    "cycles_per_repeat": int(cycles), "repeats": int(repeat),
    "load_average": b.get("host", {}).get("load_average"),
    "measured_at": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()), "bench": b}
# A bed under gravity always has contacts: none means the backend stopped stepping (bench exits 3
# when a guard stops it; this is a second line of defence). The report then uses the run's wall time.
if not (b.get("contacts_per_particle_step", 0) > 0 and b.get("s_per_simulated_cycle", 0) > 0):
    del entry["s_per_simulated_cycle"]
    entry["failed"] = "bench measured no contacts (the backend stopped stepping?)"
    print(f"{rel}: {entry['failed']}; not used", file=sys.stderr)
doc["points"][rel] = entry
with open(out_path + ".tmp", "w") as f:
    json.dump(doc, f, indent=1)
os.replace(out_path + ".tmp", out_path)
PY
}

n=0
while IFS= read -r rec; do
  point=$(dirname "$rec")
  rel=${point#"$dir"/}
  set +e
  info=$(extract "$rec" "$rel")
  rc=$?
  set -e
  if [[ $rc == 3 ]]; then echo "$rel: already timed (--force to redo)"; continue; fi
  [[ $rc == 0 ]] || { echo "work_precision_times.sh: cannot read $rec" >&2; exit 1; }
  read -r backend status spc <<<"$info"
  case "$status" in ok|suspect|unsettled) ;; *) echo "$rel: status '$status', skipped"; continue ;; esac
  echo "== $rel ($backend, $spc steps/cycle, load $(cut -d' ' -f1-3 /proc/loadavg))" >&2
  # --allow-unstable: the study times Box2D past its step guard on purpose (its coarse points).
  set +e
  j=$("$bin" bench "$spec" --backend "$backend" --cycles "$cycles" --repeat "$repeat" --json --allow-unstable </dev/null)
  rc=$?
  set -e
  if [[ $rc != 0 ]]; then echo "$rel: bench exited $rc (a guard stopped the backend?), not timed" >&2; continue; fi
  merge "$rel" "$j"
  n=$((n + 1))
done < <(find "$dir" -name result.json -not -path '*/report/*' | sort)
echo "benched $n point(s): $out"

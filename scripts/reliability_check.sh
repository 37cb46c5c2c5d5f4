#!/usr/bin/env bash
# The reliability check: bad specs, --set, sweep ids, --out, a full disk, a read-only directory,
# kill / TERM / INT, resume, concurrent shards, determinism and restart, each against the built
# binary (build/shaker). A case passes when the exit status is the one expected, the message names
# what it must, and nothing partial or outside --out is left. Prints one line per case and a tally;
# exit status 1 when a case fails.
# Usage: scripts/reliability_check.sh [--private-copy] [SHAKER]
#   --private-copy: run every attack on a copy of SHAKER placed in a directory of mode 0700 (as a
#   checkout under /root is), so that no attack can depend on where the checkout lies or on the
#   permissions of the directories above it. The test suite runs the check this way.
set -uo pipefail
cd "$(dirname "$0")/.."
umask 022  # the other-user attacks read the check's files: they must be readable by others
private_copy=0
if [ "${1:-}" = "--private-copy" ]; then private_copy=1; shift; fi
SHAKER=$(realpath "${1:-build/shaker}")
[ -x "$SHAKER" ] || { echo "reliability_check: no binary at $SHAKER (build first)" >&2; exit 2; }
W=$(mktemp -d /tmp/shaker-reliability.XXXXXX)
chmod 755 "$W"
P=""
trap 'umount "$W/full" 2>/dev/null; rm -rf "$W" ${P:+"$P"}' EXIT
if [ $private_copy = 1 ]; then
  P=$(mktemp -d /tmp/shaker-private.XXXXXX)  # mode 0700, like /root
  install -m 0755 "$SHAKER" "$P/shaker"
  SHAKER="$P/shaker"
fi
# Attacks run as another user start a copy of the binary that every user can execute, in the check's
# own work directory (mode 0755 under /tmp), never the built binary itself: the directories above a
# checkout (/root is mode 0700 on Debian) need not be reachable by that user.
mkdir -p "$W/bin" && install -m 0755 "$SHAKER" "$W/bin/shaker"
OTHER_SHAKER="$W/bin/shaker"
# other_user_skip: empty when `nobody` can run the copy, else why not (the attack is then skipped).
other_user_skip() {
  command -v runuser > /dev/null || { echo "no runuser"; return; }
  id nobody > /dev/null 2>&1 || { echo "no user nobody"; return; }
  local out
  out=$(runuser -u nobody -- "$OTHER_SHAKER" --version 2>&1) ||
    echo "user nobody cannot execute a copy of the binary in $W/bin ($(echo "$out" | tail -1 | cut -c1-120))"
}
as_other_user() { runuser -u nobody -- "$OTHER_SHAKER" "$@"; }
pass=0 fail=0 skip=0
ok() { pass=$((pass + 1)); printf 'pass  %s\n' "$1"; }
ko() { fail=$((fail + 1)); printf 'FAIL  %s: %s\n' "$1" "$2"; }
sk() { skip=$((skip + 1)); printf 'skip  %s: %s\n' "$1" "$2"; }

# A small bed that runs in about a second.
cat > "$W/small.json" <<'EOF'
{"seed": 1, "backend": "native", "contact_model": "paper_linear",
 "particles": {"count": 40, "diameter": {"min": 0.0009, "max": 0.0011}, "density": 2500},
 "container": {"width_over_d": 8, "wall_height_over_d": 40},
 "vibration": {"frequency": 20, "amplitude_over_d": 1.0, "ramp_cycles": 1},
 "materials": {"particle_particle": {"k_n": 5289, "nu_n": 8.337e-3, "k_t": 5289, "mu": 1.0},
               "particle_wall": {"k_n": 10580, "nu_n": 1.667e-2, "k_t": 10580, "mu": 1.0}},
 "time_step": {"dt": 3.504e-6},
 "run": {"settle": {"min_time": 0.02, "max_time": 0.2}, "warmup_cycles": 1, "measure_cycles": 3},
 "observables": ["wall_shear", "convection"]}
EOF
# A longer one, to be killed midway.
sed 's/"count": 40/"count": 300/; s/"width_over_d": 8/"width_over_d": 20/; s/"measure_cycles": 3/"measure_cycles": 60/' "$W/small.json" > "$W/long.json"
# One that no build finishes within the signals' 2 s (it is never run to the end).
sed 's/"measure_cycles": 60/"measure_cycles": 100000/' "$W/long.json" > "$W/endless.json"

# expect NAME STATUS WORDS -- ARGS...: exit STATUS, output containing WORDS (a grep -E pattern), and
# no file under the case's --out ($O, made fresh) unless STATUS is 0.
expect() {
  local name=$1 want=$2 words=$3
  shift 4
  O="$W/out-$pass-$fail"
  rm -rf "$O"
  local out rc
  out=$(timeout 120 "$SHAKER" "$@" 2>&1)
  rc=$?
  if [ "$rc" != "$want" ]; then ko "$name" "exit $rc, expected $want: $(echo "$out" | tail -1 | cut -c1-200)"; return; fi
  if [ -n "$words" ] && ! echo "$out" | grep -Eq -- "$words"; then ko "$name" "no '$words' in: $(echo "$out" | tail -1 | cut -c1-200)"; return; fi
  if [ "$want" != 0 ] && [ -d "$O" ] && [ -n "$(find "$O" -type f 2>/dev/null)" ]; then ko "$name" "left files in --out"; return; fi
  ok "$name"
}
spec() { printf '%s' "$2" > "$W/$1.json"; echo "$W/$1.json"; }
run_set() { echo run "$W/small.json" --quiet --out "$W/o" "$@"; }

echo "== bad specs and --set"
expect "number beyond double range"       2 "/seed"             -- run "$(spec big '{"seed":1e400}')" --out "$W/o1"
expect "--set number beyond double range" 2 "seed"              -- run "$W/small.json" --set seed=1e400 --out "$W/o2"
expect "overdamped pair"                  2 "nu_n|critical|overdamped" -- run "$W/small.json" --out "$W/o3" --set time_step.fraction_of_contact_time=0.1 --set materials.particle_particle.nu_n=5
expect "dt = 1e-300"                      2 "/time_step/dt"     -- run "$W/small.json" --out "$W/o4" --set time_step.dt=1e-300
expect "width 3e9 d"                      2 "/container"        -- run "$W/small.json" --out "$W/o5" --set container.width_over_d=3e9
expect "sweep step 1e-300"                2 "/sweep"            -- run "$(spec s1 "$(sed 's/}$/,"sweep":{"seed":{"from":1,"to":2,"step":1e-300}}}/' "$W/small.json")")" --out "$W/o6"
expect "sweep from -1e308 to 1e308"       2 "/sweep"            -- run "$(spec s2 "$(sed 's/}$/,"sweep":{"vibration.amplitude_over_d":{"from":-1e308,"to":1e308,"step":1}}}/' "$W/small.json")")" --out "$W/o7"
expect "200 000 nested ["                 2 "depth|nest"        -- run "$(spec deep "$(printf '[%.0s' $(seq 1 200000))")" --out "$W/o8"
expect "50 000 nested objects"            2 "depth|nest"        -- run "$(spec deepo "$(printf '{"a":%.0s' $(seq 1 50000))1$(printf '}%.0s' $(seq 1 50000))")" --out "$W/o9"
expect "invalid UTF-8 in --set"           2 "UTF-8"             -- run "$W/small.json" --out "$W/o10" --set "description=caf$(printf '\xe9')"
expect "duplicate key"                    2 "duplicate|twice"   -- run "$(spec dup '{"seed": 1, "seed": 2}')" --out "$W/o11"
expect "--shard 0/2x"                     2 "--shard"           -- run "$W/small.json" --out "$W/o12" --shard 0/2x
expect "--shard 1/2/3"                    2 "--shard"           -- run "$W/small.json" --out "$W/o13" --shard 1/2/3
expect "--seed -1"                        2 "seed"              -- run "$W/small.json" --out "$W/o14" --seed -1
expect "spec is a directory"              2 "is a directory"    -- run "$W" --out "$W/o15"
expect "malformed JSON"                   2 "line 1"            -- run "$(spec bad '{"seed": }')" --out "$W/o16"
expect "empty spec"                       2 ""                  -- run "$(spec empty '')" --out "$W/o17"
expect "spec is an array"                 2 ""                  -- run "$(spec arr '[1,2]')" --out "$W/o18"
expect "unknown key with did-you-mean"    2 "did you mean"      -- run "$W/small.json" --out "$W/o19" --set particles.densty=2500
expect "negative density"                 2 "/particles/density" -- run "$W/small.json" --out "$W/o20" --set particles.density=-1
expect "unknown backend"                  2 "backend"           -- run "$W/small.json" --out "$W/o21" --set backend=lammps
expect "unknown observable"               2 "observable"        -- run "$W/small.json" --out "$W/o22" --set 'observables=["wall_shearr"]'
expect "unstable time step"               2 "stable bound"      -- run "$W/small.json" --out "$W/o23" --set time_step.dt=2e-5
expect "bed taller than its walls"        2 "taller than the walls" -- validate experiments/baseline.json --set particles.count=10000000
expect "--threads 0"                      2 ""                  -- run "$W/small.json" --out "$W/o24" --threads 0
expect "--jobs 0"                         2 ""                  -- run "$W/small.json" --out "$W/o25" --jobs 0
big_key=$(head -c 10000000 /dev/zero | tr '\0' a)
printf '{"%s": 1}' "$big_key" > "$W/bigkey.json"
out=$("$SHAKER" validate "$W/bigkey.json" 2>&1); rc=$?
if [ $rc = 2 ] && [ ${#out} -lt 2000 ]; then ok "10 MB unknown key (message cut)"; else ko "10 MB unknown key (message cut)" "exit $rc, ${#out} characters"; fi
expect "a committed native-only sweep validates" 0 "" -- validate experiments/fig3_amplitude.json
expect "chain between two walls refused"  2 "/time_step" -- validate "$(spec chain '{"gravity": 0, "particles": {"density": 2500, "list": [{"x": 0.0005, "y": 0.0005, "d": 0.001}, {"x": 0.001494, "y": 0.0005, "d": 0.001}]}, "container": {"width": 0.001994, "wall_height": 0.01, "walls": ["left", "right"]}, "materials": {"particle_particle": {"k_n": 5289, "nu_n": 0, "k_t": 1511, "mu": 0.5}, "particle_wall": {"k_n": 10580, "nu_n": 0, "k_t": 3023, "mu": 0.5}}, "time_step": {"dt": 1.9e-5}, "run": {"duration": 0.01}}')"
a=$("$SHAKER" validate experiments/baseline.json --json --set materials.particle_particle.mu=0 --set materials.particle_wall.mu=0 2>&1 | grep -o '"dt_stable_s": *[0-9.e+-]*' | head -1)
b=$("$SHAKER" validate experiments/baseline.json --json --set contact_model=frictionless 2>&1 | grep -o '"dt_stable_s": *[0-9.e+-]*' | head -1)
if [ -n "$a" ] && [ "$a" = "$b" ]; then ok "paper_linear with mu = 0 has the frictionless bound"; else ko "paper_linear with mu = 0 has the frictionless bound" "$a vs $b"; fi
expect "from_state: no such file"         2 "/particles/from_state" -- run "$(spec fs1 '{"particles": {"from_state": "/nonexistent.state"}, "container": {"width_over_d": 8}, "run": {"measure_cycles": 1}, "vibration": {"frequency": 20, "amplitude_over_d": 1}}')" --out "$W/o26"
expect "from_state: a device"             2 "not a regular file" -- run "$(spec fs2 '{"particles": {"from_state": "/dev/zero"}, "container": {"width_over_d": 8}, "run": {"measure_cycles": 1}, "vibration": {"frequency": 20, "amplitude_over_d": 1}}')" --out "$W/o27"
expect "from_state: not a state file"     2 "not a shaker state" -- run "$(spec fs3 "{\"particles\": {\"from_state\": \"$W/small.json\"}, \"container\": {\"width_over_d\": 8}, \"run\": {\"measure_cycles\": 1}, \"vibration\": {\"frequency\": 20, \"amplitude_over_d\": 1}}")" --out "$W/o28"

echo "== sweep ids and --out"
sed 's/}$/,"sweep":{"description":["..\/..\/escape","'"$(head -c 300 /dev/zero | tr '\0' x)"'"]}}/' "$W/small.json" > "$W/ids.json"
"$SHAKER" run "$W/ids.json" --quiet --out "$W/ids" > /dev/null 2>&1; rc=$?
longest=$(find "$W/ids" -mindepth 1 -maxdepth 1 -printf '%f\n' | awk '{ if (length($0) > m) m = length($0) } END { print m + 0 }')
if [ $rc = 0 ] && [ ! -e "$W/escape" ] && [ "$(find "$W/ids" -name result.json | wc -l)" = 2 ] && [ "$longest" -le 128 ]; then
  ok "swept strings with ../ and 300 characters stay in --out, ids bounded"
else ko "swept strings with ../ and 300 characters stay in --out, ids bounded" "exit $rc"; fi
touch "$W/a_file"
expect "--out is a file"                  2 "--out" -- run "$W/small.json" --out "$W/a_file"
mkdir -p "$W/readonly" && chmod 555 "$W/readonly"
why_not=$(other_user_skip)
if [ -z "$why_not" ]; then
  out=$(as_other_user run "$W/small.json" --quiet --out "$W/readonly/out" 2>&1); rc=$?
  if [ $rc = 2 ] && echo "$out" | grep -q -- "--out"; then ok "read-only --out (as nobody)"; else ko "read-only --out (as nobody)" "exit $rc: $out"; fi
else sk "read-only --out (as nobody)" "$why_not"; fi
mkdir -p "$W/full"
if mount -t tmpfs -o size=8k tmpfs "$W/full" 2> /dev/null; then
  out=$("$SHAKER" run "$W/small.json" --quiet --out "$W/full/out" 2>&1); rc=$?
  debris=$(find "$W/full" -name '*.tmp*' | wc -l)
  if [ $rc != 0 ] && [ "$debris" = 0 ] && [ ! -e "$W/full/out/result.json" ] && echo "$out" | grep -q "$W/full"; then ok "disk full: error names the path, no debris"
  else ko "disk full: error names the path, no debris" "exit $rc, $debris temporary file(s): $(echo "$out" | tail -1)"; fi
  umount "$W/full"
else sk "disk full" "cannot mount a tmpfs here"; fi

echo "== signals, resume, shards"
for sig in KILL TERM INT; do
  rm -rf "$W/sig"
  set -m  # with job control a background job keeps SIGINT (without, the shell ignores it there)
  "$SHAKER" run "$W/endless.json" --quiet --out "$W/sig" > /dev/null 2>&1 &
  pid=$!
  set +m
  sleep 2
  kill -s $sig $pid 2> /dev/null
  wait $pid 2> /dev/null; rc=$?
  debris=$(find "$W/sig" -name '*.tmp*' 2> /dev/null | wc -l)
  if [ $rc != 0 ] && [ ! -e "$W/sig/result.json" ] && [ "$debris" = 0 ]; then ok "SIG$sig mid-run: no record, no debris"
  else ko "SIG$sig mid-run: no record, no debris" "exit $rc, $debris temporary file(s)"; fi
done
"$SHAKER" run "$W/long.json" --quiet --out "$W/whole" > /dev/null 2>&1
rm -rf "$W/ck"
"$SHAKER" run "$W/long.json" --quiet --out "$W/ck" --checkpoint-every 5 > /dev/null 2>&1 &
pid=$!
for _ in $(seq 1 600); do grep -qs measuring "$W/ck/checkpoint.state" && break; sleep 0.05; done
sleep 0.3; kill -9 $pid 2> /dev/null; wait $pid 2> /dev/null
"$SHAKER" run "$W/long.json" --quiet --out "$W/ck" --checkpoint-every 5 > /dev/null 2>&1
h1=$(grep -o '"final_state_hash": *"[0-9a-f]*"' "$W/whole/result.json"); h2=$(grep -o '"final_state_hash": *"[0-9a-f]*"' "$W/ck/result.json" 2> /dev/null)
if [ -n "$h1" ] && [ "$h1" = "$h2" ] && grep -q '"checkpoint"' "$W/ck/result.json"; then ok "killed with a checkpoint, continued: the same bits"
else ko "killed with a checkpoint, continued: the same bits" "$h1 vs $h2"; fi
sed 's/}$/,"seeds":[1,2,3,4]}/' "$W/small.json" > "$W/sweep.json"
"$SHAKER" run "$W/sweep.json" --quiet --out "$W/sw" --jobs 1 > /dev/null 2>&1 &
pid=$!
for _ in $(seq 1 600); do [ "$(find "$W/sw" -name result.json 2> /dev/null | wc -l)" -ge 1 ] && break; sleep 0.05; done
kill -9 $pid 2> /dev/null; wait $pid 2> /dev/null
out=$("$SHAKER" run "$W/sweep.json" --out "$W/sw" --jobs 1 2>&1); rc=$?
if [ $rc = 0 ] && echo "$out" | grep -q "skip .* (finished)" && [ "$(find "$W/sw" -name result.json | wc -l)" = 4 ]; then ok "sweep killed midway resumes, finished points skipped"
else ko "sweep killed midway resumes, finished points skipped" "exit $rc"; fi
rm -rf "$W/two"
"$SHAKER" run "$W/sweep.json" --quiet --out "$W/two" --jobs 1 > "$W/two-a.log" 2>&1 &
a=$!
"$SHAKER" run "$W/sweep.json" --quiet --out "$W/two" --jobs 1 > "$W/two-b.log" 2>&1 &
b=$!
wait $a; wait $b
if [ "$(find "$W/two" -name result.json | wc -l)" = 4 ] && [ "$(cat "$W/two-a.log" "$W/two-b.log" | grep -Ec '^[^ ]+ +(ok|unsettled|suspect)')" -le 4 ]; then ok "two processes on one sweep: every point once"
else ko "two processes on one sweep: every point once" "$(find "$W/two" -name result.json | wc -l) records"; fi

echo "== determinism"
"$SHAKER" run "$W/small.json" --quiet --out "$W/d1" > /dev/null 2>&1
"$SHAKER" run "$W/small.json" --quiet --out "$W/d2" > /dev/null 2>&1
"$SHAKER" run "$W/small.json" --quiet --out "$W/d3" --threads 2 > /dev/null 2>&1
hash() { grep -o '"final_state_hash": *"[0-9a-f]*"' "$1/result.json"; }
if [ "$(hash "$W/d1")" = "$(hash "$W/d2")" ]; then ok "same spec and seed: the same bits"; else ko "same spec and seed: the same bits" "hashes differ"; fi
if [ "$(hash "$W/d1")" = "$(hash "$W/d3")" ]; then ok "one thread and two: the same bits"; else ko "one thread and two: the same bits" "hashes differ"; fi

echo
echo "reliability check: $pass passed, $fail failed, $skip skipped"
[ "$fail" = 0 ]

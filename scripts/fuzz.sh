#!/usr/bin/env bash
# Fuzz the spec path (load -> sweep expansion -> scene -> backend checks) for SECONDS (default 60)
# with clang's libFuzzer under ASan + UBSan (float-cast-overflow included), seeded with
# experiments/*.json and the spec's keys. Exit status non-zero on a crash, a sanitizer report, an
# unexpected exception, a hang (-timeout) or runaway memory; the input is left in build-fuzz/.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
command -v clang++ >/dev/null || { echo "fuzz: clang++ is not installed (scripts/setup.sh installs it)" >&2; exit 2; }
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DSHAKER_FUZZ=ON \
      -DSHAKER_OPENMP=OFF -DBUILD_TESTING=OFF > build-fuzz.log 2>&1 || { cat build-fuzz.log; exit 1; }
cmake --build build-fuzz --target shaker_spec_fuzz -j"$(nproc)" >> build-fuzz.log 2>&1 || { tail -50 build-fuzz.log; exit 1; }
corpus=build-fuzz/corpus
mkdir -p "$corpus"
cp experiments/*.json "$corpus"/
cd build-fuzz
./tests/fuzz/shaker_spec_fuzz corpus -dict=../tests/fuzz/spec.dict -max_total_time="$seconds" -timeout=120 \
    -rss_limit_mb=3000 -max_len=65536 -print_final_stats=1 2>&1 | tail -25
echo "fuzz: ${seconds} s without a crash, hang or sanitizer report"

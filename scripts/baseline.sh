#!/usr/bin/env bash
# Set up, build and run the main job: the paper's baseline (experiments/baseline.json) on the
# native backend. Results go to runs/baseline/ (result.json + displacement_field.csv).
# Extra arguments go to `shaker run` (e.g. --backend box2d --out runs/baseline-box2d).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
./build/shaker run experiments/baseline.json --out runs/baseline "$@"

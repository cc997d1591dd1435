#!/usr/bin/env bash
# The main job, from a bare Debian 12 machine: installs what is needed, builds,
# then trims the B747 at the paper's flight point (alpha 2.29 deg, 203 m/s,
# 7000 m), applies a -0.5 deg elevator step at 2 s, simulates 60 s and writes
# out/elevator_step.csv and out/elevator_step.png.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
OUT=${1:-out}
mkdir -p "$OUT"
./build/aerolpv trim --alpha 2.29 --speed 203 --altitude 7000
./build/aerolpv simulate --alpha 2.29 --speed 203 --altitude 7000 \
  --input elevator=step:2:-0.5 --duration 60 --rate 10 --out "$OUT/elevator_step.csv" --json
/usr/bin/python3 scripts/plot_states.py "$OUT/elevator_step.csv" --out "$OUT/elevator_step.png" \
  --title "B747 nonlinear model: -0.5 deg elevator step at 2 s (alpha 2.29 deg, 203 m/s, 7000 m)"
echo "wrote $OUT/elevator_step.csv and $OUT/elevator_step.png"

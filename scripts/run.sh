#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The main job, from a bare Debian 12 machine: installs what is needed, builds,
# then reproduces Marcos & Balas (2001) end to end -- Figs. 1-8, Tables 3-4 and
# a verdict on each of the paper's claims -- into out/paper/ (report.md,
# report.html, results.json, timing.json, figures/, tables/, data/).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
OUT=${1:-out/paper}
./build/aerolpv reproduce --out "$OUT"

#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Runs the aerolpv CLI on one example of each bad-input class and prints a
# Markdown table (class, command, what the CLI prints, exit code, files left)
# for docs/reliability.md. Usage: tests/reliability/bad_input_table.sh [path/to/aerolpv]
set -uo pipefail
CLI=${1:-build/aerolpv}
CLI=$(readlink -f "$CLI")
REPO=$(cd "$(dirname "$0")/../.." && pwd)
W=$(mktemp -d /tmp/aerolpv_badinput_XXXXXX)
trap 'rm -rf "$W"' EXIT
cd "$W"
P="--alpha 2.29 --speed 203 --altitude 7000"

# A data directory whose aircraft.json or one table is broken.
mkdata() {  # mkdata NAME: copy of data/ with b747/aircraft.json editable
  mkdir -p "$W/$1/b747"
  for s in tables engine corrections; do ln -s "$REPO/data/b747/$s" "$W/$1/b747/$s"; done
  cp "$REPO/data/b747/aircraft.json" "$W/$1/b747/aircraft.json"
}
mkdata syntax; printf '{"name": "x",\n  "geometry": {\n' >"$W/syntax/b747/aircraft.json"
mkdata field; sed -i 's/"wing_area_ft2": 5500.0/"wing_area_ft2": -5500.0/' "$W/field/b747/aircraft.json"
mkdata table; mkdir -p "$W/table/b747/t2"
sed -e 's/^0.30,/0.00,/' "$REPO/data/b747/tables/CL_alphadot_mach.csv" >"$W/table/b747/t2/bad.csv"
sed -i 's#"tables/CL_alphadot_mach.csv"#"t2/bad.csv"#' "$W/table/b747/aircraft.json"
mkdata overflow; sed -i 's/"wing_area_ft2": 5500.0/"wing_area_ft2": 1e400/' "$W/overflow/b747/aircraft.json"
mkdata fifo; mkfifo "$W/fifo/b747/fifo.csv"; sed -i 's#"tables/CL_q_mach_alt.csv"#"fifo.csv"#' "$W/fifo/b747/aircraft.json"
mkdata zero; ln -s /dev/zero "$W/zero/b747/zero.csv"; sed -i 's#"tables/CL_q_mach_alt.csv"#"zero.csv"#' "$W/zero/b747/aircraft.json"
mkfifo "$W/series_fifo.csv"
mkdata unit; sed -i 's#"tables/CL_alphadot_mach.csv"#"tables/CL_q_cg_factor.csv"#' "$W/unit/b747/aircraft.json"
printf 'time_s,value\n0,0\n2,1\n1,0\n' >"$W/series_bad.csv"
printf 'time_s,value\n0,0\n2,x\n' >"$W/series_nan.csv"
mkdir -p "$W/outdir"

row() {  # row CLASS EXPECT_FILE ARGS...   (ENV=... before the class: row_env)
  local class=$1 target=$2; shift 2
  local out err code
  out=$(env ${ROW_ENV:-} "$CLI" "$@" 2>"$W/.err" | head -c 300 | tr '\n' ' ')
  code=${PIPESTATUS[0]}
  err=$(head -c 400 "$W/.err" | tr '\n' ' ' | sed 's/|/\\|/g; s/ *$//')
  local left="-"
  if [ "$target" != "-" ]; then
    left=$( { ls -d "$target" "$target".tmp-* 2>/dev/null || true; } | tr '\n' ' ')
    [ -n "$left" ] || left="none"
    rm -f "$target" "$target".tmp-*
  fi
  local cmd="${ROW_ENV:+$ROW_ENV }aerolpv $*"
  cmd=${cmd//$W/\$TMP}; err=${err//$W/\$TMP}; out=${out//$W/\$TMP}
  if [ -z "$err" ]; then err="(stdout) ${out:0:200}"; fi
  printf '| %s | `%s` | %s | %s | %s |\n' "$class" "${cmd//|/\\|}" "$err" "$code" "$left" | LC_ALL=C sed 's/\xff/\\xff/g'  # the non-UTF-8 name, readable
}

echo '| input class | example | what the CLI prints (stderr) | exit | output file left |'
echo '|---|---|---|---|---|'
row "unknown option" - trim $P --bogus
row "missing required option" - simulate --alpha 2.29 --speed 203 --out x.csv
row "not a number" - trim --alpha 2.29 --speed fast --altitude 7000
row "NaN" - trim --alpha 2.29 --speed nan --altitude 7000
row "negative speed" - trim --alpha 2.29 --speed -5 --altitude 7000
row "altitude outside the data" - trim --alpha 2.29 --speed 203 --altitude 30000
row "Mach outside the data" - trim --alpha 2.29 --speed 400 --altitude 7000
row "alpha outside the data" - trim --alpha 40 --speed 203 --altitude 7000
row "trim outside the control limits" - trim --alpha 12 --speed 250 --altitude 7000 --json
row "simulate from an unacceptable trim" x.csv simulate --alpha 12 --speed 250 --altitude 7000 --duration 1 --out x.csv
row "unknown input channel" x.csv simulate $P --input aileron=step:2:1 --out x.csv
row "unknown signal kind" x.csv simulate $P --input elevator=stp:2:1 --out x.csv
row "non-finite amplitude" x.csv simulate $P --input elevator=step:2:nan --out x.csv
row "wrong argument count" x.csv simulate $P --input elevator=step:2 --out x.csv
row "pulse that ends before it starts" x.csv simulate $P --input stabilizer=pulses:5-2:1 --out x.csv
row "doublet width <= 0" x.csv simulate $P --input stabilizer=doublet:2:0:1 --out x.csv
row "missing input CSV" x.csv simulate $P --input elevator=csv:nope.csv --out x.csv
row "input CSV times not increasing" x.csv simulate $P --input elevator=csv:series_bad.csv --out x.csv
row "input CSV value not a number" x.csv simulate $P --input elevator=csv:series_nan.csv --out x.csv
row "output directory missing" - simulate $P --out /nonexistent_dir/x.csv
row "output path is a directory" - simulate $P --out outdir
row "duration <= 0" x.csv simulate $P --duration -1 --out x.csv
row "duration too long" x.csv simulate $P --duration 1e7 --out x.csv
row "too many samples" x.csv simulate $P --duration 1e6 --rate 1000 --out x.csv
row "RK4 step too small" x.csv simulate $P --integrator rk4 --step 1e-9 --out x.csv
row "rtol out of range" x.csv simulate $P --rtol 0 --out x.csv
row "unknown integrator" x.csv simulate $P --integrator euler --out x.csv
row "mass override out of range" - trim $P --mass-kg 1
row "data dir missing" - trim $P --data-dir /nonexistent
ROW_ENV=AEROLPV_DATA_DIR=/nonexistent row "AEROLPV_DATA_DIR wrong" - trim $P
row "aircraft.json syntax error" - trim $P --data-dir "$W/syntax"
row "aircraft.json field out of range" - trim $P --data-dir "$W/field"
row "table breakpoints not increasing" - trim $P --data-dir "$W/table"
row "table in the wrong unit (header)" - trim $P --data-dir "$W/unit"
row "aircraft.json number overflows a double" - trim $P --data-dir "$W/overflow"
row "a table that is a FIFO" - trim $P --data-dir "$W/fifo"
row "a table that is /dev/zero (symlink)" - trim $P --data-dir "$W/zero"
row "input CSV that is a FIFO" x.csv simulate $P --input elevator=csv:series_fifo.csv --out x.csv
row "absurd input (DOPRI5)" x.csv simulate $P --input thrust=step:1:1e300 --duration 10 --out x.csv
row "absurd input (RK4)" x.csv simulate $P --input thrust=step:1:1e300 --integrator rk4 --duration 10 --out x.csv
row "lookups outside the data" x.csv simulate $P --input elevator=step:1:-20 --duration 60 --out x.csv
row "the state leaves the data (issue 23)" x.csv simulate $P --input stabilizer=step:1:-20 --duration 600 --out x.csv
row "the state leaves the data, --stop-on-leaving-data" x.csv simulate $P --input stabilizer=step:1:-20 --duration 600 --stop-on-leaving-data --out x.csv
row "re-trim fails along the run (default: continue)" x.csv simulate $P --model jacobian --input elevator=step:1:-20 --duration 60 --out x.csv
row "re-trim fails along the run, --on-trim-failure stop" x.csv simulate $P --model jacobian --on-trim-failure stop --input elevator=step:1:-20 --duration 60 --out x.csv
row "unknown model" x.csv simulate $P --model lpv --out x.csv
row "grid range step <= 0" x.csv trim-map --alpha 0:8:0 --out x.csv --no-progress
row "grid range start > stop" x.csv trim-map --alpha 8:0:1 --out x.csv --no-progress
row "grid range too many points" x.csv trim-map --alpha 0:8:1e-6 --out x.csv --no-progress
row "grid list not increasing" x.csv trim-map --speed 200,180 --out x.csv --no-progress
row "altitude list (documented form)" x.csv trim-map --alpha 2:3:1 --speed 200:210:10 --altitude 6000,9000 --out x.csv --no-progress
row "non-UTF-8 output name with --json" "bad$(printf '\xff').csv" simulate $P --duration 1 --out "bad$(printf '\xff').csv" --json
row "quote and ; in the output name, with --plot" "x';touch INJECTED;'.csv" trim-map --alpha 2:3:1 --speed 200:210:10 --out "x';touch INJECTED;'.csv" --plot p.png --no-progress
if [ -e INJECTED ]; then echo "bad_input_table: a file name was run as a shell command" >&2; exit 1; fi

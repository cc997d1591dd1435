#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Long fuzzing run (docs/reliability.md, "Fuzzing"): builds the libFuzzer
# targets (clang, ASan + UBSan) in build-fuzz/ and runs each one in turn for
# AEROLPV_FUZZ_SECONDS (default 600) at low priority, one at a time.
# Results: build-fuzz/fuzz-long/<target>.log (libFuzzer's output and final
# stats), crash inputs as build-fuzz/fuzz-long/<target>-crash-*, and a
# summary table build-fuzz/fuzz-long/summary.tsv (target, seconds, runs,
# corpus size, result). Exit code 1 if any target crashed.
#
#   nohup bash scripts/fuzz_long.sh > /tmp/fuzz_long.out 2>&1 &
#   AEROLPV_FUZZ_SECONDS=60 bash scripts/fuzz_long.sh table1d_csv grid_range   # appends to summary.tsv
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${AEROLPV_FUZZ_BUILD_DIR:-build-fuzz}
SECONDS_PER_TARGET=${AEROLPV_FUZZ_SECONDS:-600}
JOBS=${AEROLPV_JOBS:-2}
OUT="$BUILD_DIR/fuzz-long"

CC=clang CXX=clang++ cmake -S . -B "$BUILD_DIR" -G Ninja \
  -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" \
  -DAEROLPV_SANITIZE=ON -DAEROLPV_FUZZ=ON \
  -DAEROLPV_BUILD_TESTS=OFF -DAEROLPV_BUILD_BENCH=OFF -DAEROLPV_BUILD_PYTHON=OFF >/dev/null
nice -n 10 cmake --build "$BUILD_DIR" -j "$JOBS" --target aerolpv_fuzz

mkdir -p "$OUT"
if [ $# -gt 0 ]; then
  targets=("$@")
else
  mapfile -t targets <"$BUILD_DIR/fuzz_targets.txt"
fi
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export ASAN_OPTIONS=detect_leaks=1
[ -f "$OUT/summary.tsv" ] && [ $# -gt 0 ] || printf 'target\tseconds\truns\tcorpus\tresult\n' >"$OUT/summary.tsv"
failed=0
for target in "${targets[@]}"; do
  [ -n "$target" ] || continue
  corpus="$BUILD_DIR/fuzz-corpus-long/$target"
  mkdir -p "$corpus"
  log="$OUT/$target.log"
  t0=$(date +%s)
  set +e
  nice -n 10 "$BUILD_DIR/tests/fuzz/fuzz_$target" -max_total_time="$SECONDS_PER_TARGET" -timeout=5 \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$OUT/$target-" \
    "$corpus" "tests/fuzz/corpus/$target" >"$log" 2>&1
  rc=$?
  set -e
  t1=$(date +%s)
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  size=$(find "$corpus" -type f | wc -l)
  if [ $rc -eq 0 ]; then result="no crash"; else result="CRASH (exit $rc, see $log)"; failed=1; fi
  printf '%s\t%s\t%s\t%s\t%s\n' "$target" "$((t1 - t0))" "${runs:-?}" "$size" "$result" >>"$OUT/summary.tsv"
  echo "fuzz_long: $target: $((t1 - t0)) s, ${runs:-?} runs, corpus $size, $result"
done
column -t -s $'\t' "$OUT/summary.tsv" || cat "$OUT/summary.tsv"
exit $failed

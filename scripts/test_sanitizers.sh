#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Hardening build (docs/reliability.md): ONE clang build in build-asan/ with
# AddressSanitizer + UndefinedBehaviorSanitizer (-O1 -gline-tables-only, asserts and Eigen's
# index checks on) of the library, the CLI, the C++ tests and the libFuzzer
# targets; then the tests (two gtest shards in parallel) and a short smoke
# run of every fuzz target. Any sanitizer report, failed test or fuzz crash
# fails the script. Called by .ci/run after scripts/test.sh.
#
# Tests left out (they run in the normal build): those whose time in the
# normal build's last ctest run (build/Testing/Temporary/CTestCostData.txt)
# exceeds AEROLPV_ASAN_MAX_TEST_S seconds (default 1.5; ~10-20x that under
# the sanitizers), or without that file a fixed list of known slow ones. The
# list is printed.
#
# Environment: AEROLPV_ASAN_BUILD_DIR (default build-asan), AEROLPV_ASAN_CXX_FLAGS,
# AEROLPV_BUILD_DIR (the normal build, default build), AEROLPV_ASAN_MAX_TEST_S,
# AEROLPV_ASAN_ALL_TESTS=1 (run every test), AEROLPV_FUZZ_SMOKE_SECONDS
# (default 10 per target; 0 skips), AEROLPV_JOBS (default nproc),
# AEROLPV_CI_DEADLINE (epoch seconds, set by .ci/run: each step runs only if
# it fits before it, and a step that does not fit is reported as left out,
# so that CI stays within its time budget on a slow machine). Without
# clang it falls back to GCC (-DAEROLPV_SANITIZE=ON) and skips the fuzz targets.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${AEROLPV_ASAN_BUILD_DIR:-build-asan}
NORMAL_BUILD_DIR=${AEROLPV_BUILD_DIR:-build}
FUZZ_SECONDS=${AEROLPV_FUZZ_SMOKE_SECONDS:-10}
MAX_TEST_S=${AEROLPV_ASAN_MAX_TEST_S:-1.5}
JOBS=${AEROLPV_JOBS:-$(nproc)}
start=$(date +%s)
DEADLINE=${AEROLPV_CI_DEADLINE:-0}
# Seconds left before the CI deadline (a large number without one).
remaining() { if [ "$DEADLINE" -gt 0 ]; then echo $(( DEADLINE - $(date +%s) )); else echo 1000000; fi; }

fuzz=ON
if command -v clang++ >/dev/null 2>&1 && command -v clang >/dev/null 2>&1; then
  export CC=clang CXX=clang++
else
  echo "test_sanitizers: clang not found; GCC sanitizer build without fuzz targets"
  fuzz=OFF
fi
default_flags="-O1 -gline-tables-only"
[ "$fuzz" = ON ] || default_flags="-O1 -g1"  # GCC's line-tables-only

# Debug keeps assert() and Eigen's index checks; -O1 keeps the tests fast
# enough. AEROLPV_SANITIZE adds -fsanitize=address,undefined
# -fno-sanitize-recover=undefined -fno-omit-frame-pointer everywhere.
# -gline-tables-only gives the same file:line stack traces as -g for about
# 15 % less compile time (no variable info, which only a debugger needs);
# AEROLPV_ASAN_CXX_FLAGS replaces "-O1 -gline-tables-only" (e.g. "-O1 -g").
cmake -S . -B "$BUILD_DIR" -G Ninja \
  -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="${AEROLPV_ASAN_CXX_FLAGS:-$default_flags}" \
  -DAEROLPV_SANITIZE=ON -DAEROLPV_FUZZ=$fuzz \
  -DAEROLPV_BUILD_TESTS=ON -DAEROLPV_BUILD_BENCH=OFF -DAEROLPV_BUILD_PYTHON=OFF >/dev/null
# The build gets what is left but ~100 s for the tests and the fuzz smoke.
budget=$(( $(remaining) - 100 ))
if [ "$budget" -le 0 ]; then
  echo "test_sanitizers: LEFT OUT: no CI time left for the sanitizer build (deadline AEROLPV_CI_DEADLINE)"
  exit 0
fi
rc=0
timeout "$budget" cmake --build "$BUILD_DIR" -j "$JOBS" || rc=$?
if [ "$rc" = 124 ]; then
  echo "test_sanitizers: LEFT OUT: the sanitizer build did not finish within the CI time left (${budget} s);" \
       "run scripts/test_sanitizers.sh without AEROLPV_CI_DEADLINE for the full check"
  exit 0
fi
[ "$rc" = 0 ] || exit "$rc"
built=$(date +%s)

# Zero tolerance: the first UB report aborts the process (a failed test);
# leaks are reported at exit. Child processes (the CLI run by the tests)
# inherit these settings.
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
# allocator_may_return_null=1: an impossible allocation returns null as libc
# does (matio's on a crafted .mat, a test of bug 10) instead of aborting.
export ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1:check_initialization_order=1:detect_stack_use_after_return=1:allocator_may_return_null=1

# ------------------------------------------------------------------ tests
slow=()
if [ "${AEROLPV_ASAN_ALL_TESTS:-0}" != 1 ]; then
  cost="$NORMAL_BUILD_DIR/Testing/Temporary/CTestCostData.txt"
  if [ -f "$cost" ]; then
    mapfile -t slow < <(awk -v t="$MAX_TEST_S" '/^---/ {exit} NF >= 3 && $3 + 0 > t + 0 && $1 ~ /^[A-Za-z0-9_]+\.[A-Za-z0-9_\/]+$/ {print $1}' "$cost" | sort)
    echo "test_sanitizers: ${#slow[@]} test(s) slower than ${MAX_TEST_S} s in $NORMAL_BUILD_DIR left out: ${slow[*]:-none}"
  else
    slow=(DecompositionGlobal.ThousandsOfPoints 'QlpvTracking.*' 'QlpvFunction.*' TrimMap.DefaultGridAtThePapersAltitudes)
    echo "test_sanitizers: no $cost; known slow tests left out: ${slow[*]}"
  fi
fi
filter="*"
if [ ${#slow[@]} -gt 0 ]; then
  filter="*-$(IFS=:; echo "${slow[*]}")"
fi
# Shards of one process each: fixtures cached by a test binary (the B747,
# grids) are built once per shard, not once per test as under ctest.
shards=$JOBS
[ "$shards" -ge 1 ] || shards=1
mkdir -p "$BUILD_DIR/sanitizer-logs"
pids=()
for ((i = 0; i < shards; i++)); do
  GTEST_TOTAL_SHARDS=$shards GTEST_SHARD_INDEX=$i \
    "$BUILD_DIR/tests/aerolpv_tests" --gtest_filter="$filter" --gtest_brief=1 \
    >"$BUILD_DIR/sanitizer-logs/shard$i.log" 2>&1 &
  pids+=($!)
done
failed=0
for ((i = 0; i < shards; i++)); do
  if ! wait "${pids[$i]}"; then
    failed=1
    echo "test_sanitizers: test shard $i FAILED ($BUILD_DIR/sanitizer-logs/shard$i.log):"
    tail -n 80 "$BUILD_DIR/sanitizer-logs/shard$i.log"
  fi
done
if grep -l -E "ERROR: (AddressSanitizer|LeakSanitizer)|runtime error:" "$BUILD_DIR"/sanitizer-logs/shard*.log; then
  echo "test_sanitizers: sanitizer report in the logs above"
  failed=1
fi
[ $failed -eq 0 ] || exit 1
ran=$(cat "$BUILD_DIR"/sanitizer-logs/shard*.log | sed -n 's/^\[==========\] \([0-9]*\) tests\? from .* ran\..*/\1/p' | awk '{s += $1} END {print s + 0}')
echo "test_sanitizers: $ran tests passed in $shards shard(s), no sanitizer report"
tested=$(date +%s)

# ------------------------------------------------------------------ fuzz smoke
if [ "$fuzz" = ON ] && [ "$FUZZ_SECONDS" != 0 ]; then
  # Rounds of $JOBS targets; shortened (to at least 2 s) or left out to fit the deadline.
  ntargets=$(grep -c . "$BUILD_DIR/fuzz_targets.txt" || true)
  rounds=$(( (ntargets + JOBS - 1) / JOBS ))
  [ "$rounds" -ge 1 ] || rounds=1
  fit=$(( ($(remaining) - 20) / rounds - 3 ))
  if [ "$fit" -lt "$FUZZ_SECONDS" ]; then
    if [ "$fit" -ge 2 ]; then
      echo "test_sanitizers: fuzz smoke shortened to ${fit} s per target to fit the CI time left"
      FUZZ_SECONDS=$fit
    else
      echo "test_sanitizers: LEFT OUT: the fuzz smoke (no CI time left)"
      FUZZ_SECONDS=0
    fi
  fi
fi
if [ "$fuzz" = ON ] && [ "$FUZZ_SECONDS" != 0 ]; then
  # New inputs go to a scratch corpus in the build dir; the seeds in
  # tests/fuzz/corpus/ are only read. Up to $JOBS targets at a time.
  mkdir -p "$BUILD_DIR/fuzz-artifacts"
  run_target() {
    local target=$1 scratch="$BUILD_DIR/fuzz-corpus/$1" log="$BUILD_DIR/fuzz-artifacts/$1.log"
    mkdir -p "$scratch"
    local rc=0
    # A fixed seed: every machine runs a prefix of the same input sequence,
    # so the smoke gives the same verdict everywhere (random exploration is
    # scripts/fuzz_long.sh's job).
    "$BUILD_DIR/tests/fuzz/fuzz_$target" -seed="${FUZZ_SEED:-1}" -max_total_time="$FUZZ_SECONDS" \
      -timeout=5 -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$BUILD_DIR/fuzz-artifacts/$target-" \
      "$scratch" "tests/fuzz/corpus/$target" >"$log" 2>&1 || rc=$?
    echo "$rc" >"$BUILD_DIR/fuzz-artifacts/$target.rc"
  }
  mapfile -t targets <"$BUILD_DIR/fuzz_targets.txt"
  for target in "${targets[@]}"; do
    [ -n "$target" ] || continue
    rm -f "$BUILD_DIR/fuzz-artifacts/$target.rc"
    while [ "$(jobs -rp | wc -l)" -ge "$JOBS" ]; do sleep 0.2; done
    run_target "$target" &
  done
  wait
  fuzz_failed=0
  for target in "${targets[@]}"; do
    [ -n "$target" ] || continue
    log="$BUILD_DIR/fuzz-artifacts/$target.log"
    if [ "$(cat "$BUILD_DIR/fuzz-artifacts/$target.rc" 2>/dev/null)" = 0 ]; then
      runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
      echo "test_sanitizers: fuzz $target: ${FUZZ_SECONDS} s, ${runs:-?} runs, no crash"
    else
      tail -n 60 "$log"
      echo "test_sanitizers: fuzz target $target FAILED (input in $BUILD_DIR/fuzz-artifacts/)"
      fuzz_failed=1
    fi
  done
  [ $fuzz_failed -eq 0 ] || exit 1
fi
end=$(date +%s)
echo "test_sanitizers: build $((built - start)) s, tests $((tested - built)) s, fuzz smoke $((end - tested)) s, total $((end - start)) s"

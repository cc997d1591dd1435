#!/usr/bin/env bash
# Hardening build (docs/reliability.md): ONE clang build in build-asan/ with
# AddressSanitizer + UndefinedBehaviorSanitizer (-O1 -g, asserts on) of the
# library, the CLI, the tests and the libFuzzer targets; then every C++ test
# through ctest and a short smoke run of each fuzz target. Any sanitizer
# report, failed test or fuzz crash fails the script. Called by .ci/run after
# scripts/test.sh.
#
# Environment: AEROLPV_ASAN_BUILD_DIR (default build-asan),
# AEROLPV_FUZZ_SMOKE_SECONDS (default 10 per target; 0 skips the smoke run),
# AEROLPV_JOBS (default nproc). Without clang it falls back to GCC
# (-DAEROLPV_SANITIZE=ON) and skips the fuzz targets.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${AEROLPV_ASAN_BUILD_DIR:-build-asan}
FUZZ_SECONDS=${AEROLPV_FUZZ_SMOKE_SECONDS:-10}
JOBS=${AEROLPV_JOBS:-$(nproc)}
start=$(date +%s)

fuzz=ON
if command -v clang++ >/dev/null 2>&1 && command -v clang >/dev/null 2>&1; then
  export CC=clang CXX=clang++
else
  echo "test_sanitizers: clang not found; GCC sanitizer build without fuzz targets"
  fuzz=OFF
fi

# Debug keeps assert() and Eigen's index checks; -O1 keeps the tests fast
# enough. AEROLPV_SANITIZE adds -fsanitize=address,undefined
# -fno-sanitize-recover=undefined -fno-omit-frame-pointer everywhere.
cmake -S . -B "$BUILD_DIR" -G Ninja \
  -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" \
  -DAEROLPV_SANITIZE=ON -DAEROLPV_FUZZ=$fuzz \
  -DAEROLPV_BUILD_TESTS=ON -DAEROLPV_BUILD_BENCH=OFF -DAEROLPV_BUILD_PYTHON=OFF >/dev/null
cmake --build "$BUILD_DIR" -j "$JOBS"
built=$(date +%s)

# Zero tolerance: the first UB report aborts the process (a failed test).
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1
ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$JOBS" --timeout 600
tested=$(date +%s)

if [ "$fuzz" = ON ] && [ "$FUZZ_SECONDS" != 0 ]; then
  # New inputs go to a scratch corpus in the build dir; the seeds in
  # tests/fuzz/corpus/ are only read.
  while read -r target; do
    [ -n "$target" ] || continue
    scratch="$BUILD_DIR/fuzz-corpus/$target"
    mkdir -p "$scratch" "$BUILD_DIR/fuzz-artifacts"
    log="$BUILD_DIR/fuzz-artifacts/$target.log"
    if ! "$BUILD_DIR/tests/fuzz/fuzz_$target" -max_total_time="$FUZZ_SECONDS" -timeout=5 \
        -rss_limit_mb=2048 -print_final_stats=1 \
        -artifact_prefix="$BUILD_DIR/fuzz-artifacts/$target-" \
        "$scratch" "tests/fuzz/corpus/$target" >"$log" 2>&1; then
      tail -n 60 "$log"
      echo "test_sanitizers: fuzz target $target FAILED (artifact in $BUILD_DIR/fuzz-artifacts/)"
      exit 1
    fi
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
    echo "test_sanitizers: fuzz $target: ${FUZZ_SECONDS} s, ${runs:-?} runs, no crash"
  done <"$BUILD_DIR/fuzz_targets.txt"
fi
end=$(date +%s)
echo "test_sanitizers: build $((built - start)) s, tests $((tested - built)) s, fuzz smoke $((end - tested)) s, total $((end - start)) s"

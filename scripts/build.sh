#!/usr/bin/env bash
# Configures and builds aerolpv (library, CLI, tests, benchmarks, Python
# module) in build/. Extra arguments are passed to the CMake configure step.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${AEROLPV_BUILD_DIR:-build}
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$BUILD_DIR" -j "$(nproc)"

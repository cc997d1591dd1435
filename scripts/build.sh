#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Configures and builds aerolpv (library, CLI, tests, benchmarks, Python
# module) in build/. Extra arguments are passed to the CMake configure step.
#
# One configuration for everything that builds in build/: warnings are always
# errors here (-DAEROLPV_WERROR=ON; the code is warning-free with Debian 12's
# GCC), so scripts/run.sh and scripts/test.sh configure build/ identically and
# whichever runs second compiles nothing. A caller's -DAEROLPV_WERROR=OFF,
# which comes later on the command line, still wins.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${AEROLPV_BUILD_DIR:-build}
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release -DAEROLPV_WERROR=ON "$@" >/dev/null
cmake --build "$BUILD_DIR" -j "$(nproc)"

# Install the Python package (component `python`) so that
# `/usr/bin/python3 -c "import aerolpv"` works from any directory; the tests
# use the in-tree build (build/python) instead. Skipped, with a message, when
# the destination is not writable (not root) or the module is not built.
PY_DEST=$(sed -n 's/^AEROLPV_PYTHON_INSTALL_DIR:PATH=//p' "$BUILD_DIR/CMakeCache.txt" 2>/dev/null || true)
if [ -n "$PY_DEST" ]; then
  probe=$PY_DEST
  while [ ! -e "$probe" ]; do probe=$(dirname "$probe"); done
  if [ -w "$probe" ]; then
    cmake --install "$BUILD_DIR" --component python >/dev/null
    echo "build: installed the aerolpv Python package into $PY_DEST/aerolpv"
  else
    echo "build: not installing the Python package: $PY_DEST is not writable" \
         "(run as root, or use PYTHONPATH=$BUILD_DIR/python)" >&2
  fi
fi

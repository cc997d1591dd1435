#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Every test, from a bare Debian 12 machine: installs what is needed, builds
# with warnings as errors, runs the C++ and Python tests through ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh    # -Werror, the same configuration as scripts/run.sh
ctest --test-dir "${AEROLPV_BUILD_DIR:-build}" --output-on-failure -j "$(nproc)"

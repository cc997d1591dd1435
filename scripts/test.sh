#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Every test, from a bare Debian 12 machine: installs what is needed, builds
# with warnings as errors, runs the C++ and Python tests through ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh    # -Werror, the same configuration as scripts/run.sh
# Testing/ctest-junit.xml (every entry's status and the tail of its output,
# pytest's summary line included) is what scripts/test_summary.py reads for
# the skip counts that .ci/run prints at the end.
ctest --test-dir "${AEROLPV_BUILD_DIR:-build}" --output-on-failure -j "$(nproc)" \
  --output-junit Testing/ctest-junit.xml --test-output-size-passed 65536 --test-output-truncation tail

#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Installs every Debian package aerolpv needs to build, test and plot.
# Idempotent: packages already installed are skipped; nothing is downloaded
# from anywhere but Debian's archive.
set -euo pipefail

PACKAGES=(
  # toolchain
  build-essential g++ cmake ninja-build pkg-config git
  # numerics
  libeigen3-dev libboost-dev coinor-libclp-dev libceres-dev libomp-dev
  # CLI, formatting, I/O
  libcli11-dev libfmt-dev nlohmann-json3-dev libmatio-dev
  # XML parser of the JSBSim aircraft importer (src/aircraft/jsbsim)
  libpugixml-dev
  # SDP solver (LPV analysis and synthesis) and the second solvers tests check it against
  libdsdp-dev coinor-csdp python3-cvxopt
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev librapidcheck-dev
  # Python package, cross-checks and plots
  python3 python3-dev pybind11-dev python3-numpy python3-scipy
  python3-matplotlib python3-pytest
  # sanitizers and fuzzing (hardening build)
  clang libclang-rt-14-dev
  # headless browser for the reproduction report check (scripts/check_report_html.py)
  chromium
  # the MATLAB-side client of the .mat export, tested in Octave (tests/python/test_octave.py)
  octave octave-control
  # the Debian package: cpack's DEB generator runs file and dpkg-shlibdeps (tests/packaging/test_deb.py)
  dpkg-dev file
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} packages already installed"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"

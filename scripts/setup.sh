#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Installs every Debian package aerolpv needs to build, test and plot.
# Idempotent: packages already installed are skipped; nothing is downloaded
# from anywhere but Debian's archive.
set -euo pipefail

# One package per line, each with what uses it. tests/packaging/test_setup_packages.py
# compares this list with the CMake find_package/pkg_check_modules/find_library
# calls, the Python imports and the programs the build and tests run: an
# unused entry, or a dependency missing here, fails it.
PACKAGES=(
  # toolchain
  g++                 # the C++20 compiler (GCC 12; brings gcc and libc6-dev)
  cmake               # the build (CMakeLists.txt), ctest, and cpack for the .deb
  ninja-build         # the generator of every build (scripts/build.sh, -G Ninja)
  pkg-config          # find_package(PkgConfig): pkg_check_modules for CLP and matio
  git                 # the SPDX check lists the tracked files (tests/packaging/test_spdx.py)
  # numerics
  libeigen3-dev       # find_package(Eigen3): matrices, decompositions, AutoDiff
  libboost-dev        # find_package(Boost): Boost.Odeint, the second integrator in tests/sim
  coinor-libclp-dev   # pkg_check_modules(CLP): the LPs of Function Substitution
  libomp-dev          # find_package(OpenMP) under clang (the sanitizer build, scripts/test_sanitizers.sh); GCC uses its libgomp
  # CLI, formatting, I/O
  libcli11-dev        # find_package(CLI11): the command line
  libfmt-dev          # find_package(fmt): formatting
  nlohmann-json3-dev  # find_package(nlohmann_json): aircraft files, JSON output
  libmatio-dev        # pkg_check_modules(MATIO): the MATLAB .mat export
  libpugixml-dev      # find_package(pugixml): the XML parser of the JSBSim aircraft importer (src/aircraft/jsbsim)
  zlib1g-dev          # find_package(ZLIB): inflating a .mat file's variables to check their structure (src/io/mat_v5_structure.cc)
  # SDP solver (LPV analysis and synthesis) and the second solvers the tests check it against
  libdsdp-dev         # find_library(dsdp): the SDP solver behind sdp/
  libopenblas0-pthread  # the BLAS/LAPACK of DSDP and csdp: with the reference BLAS LpvSynthesis.ClosedLoopAlongRhoEqualsSinT fails, with ATLAS csdp exits 3 (docs/dependencies.md)
  coinor-csdp         # the csdp program: second SDP solver in tests/sdp
  python3-cvxopt      # import cvxopt: third SDP solver in tests/sdp (cvxopt_solve_sdpa.py)
  # tests and benchmarks
  libgtest-dev        # find_package(GTest): the C++ tests
  libgmock-dev        # GTest::gmock: matchers in the C++ tests
  libbenchmark-dev    # find_package(benchmark): bench/
  librapidcheck-dev   # find_package(rapidcheck): property tests in tests/property
  # Python package, cross-checks and plots
  python3             # /usr/bin/python3: the Python package, pytest, build-time generators (tools/)
  python3-dev         # find_package(Python3 ... Development): the module aerolpv._core
  pybind11-dev        # find_package(pybind11): the module aerolpv._core
  python3-numpy       # import numpy: the Python package and its tests
  python3-scipy       # import scipy: cross-checks in the Python tests, .mat checks
  python3-matplotlib  # import matplotlib: aerolpv.plot (the CLI's figures)
  python3-pytest      # import pytest: the Python and packaging tests
  # sanitizers and fuzzing (hardening build)
  clang               # the clang++ of scripts/test_sanitizers.sh and the libFuzzer targets
  libclang-rt-14-dev  # clang's ASan/UBSan/libFuzzer runtimes (-fsanitize=...)
  # headless browser for the reproduction report check
  chromium            # the chromium program of scripts/check_report_html.py
  # the MATLAB-side client of the .mat export
  octave              # the octave program of tests/python/test_octave.py
  octave-control      # `pkg load control` (ss, pole) in tests/python/test_octave.py
  # the Debian package (cmake/AerolpvPackaging.cmake, tests/packaging/test_deb.py)
  dpkg-dev            # dpkg-shlibdeps, run by cpack for Depends; dpkg-architecture
  file                # the file program, run by cpack to find the ELF files to strip and scan
  lintian             # the lintian program: the .deb must pass with no error or warning
  help2man            # the help2man program: man pages from the CLI's --help (cmake/AerolpvCliDocs.cmake)
  bash-completion     # /usr/share/bash-completion/bash_completion: the test loads the .deb's completion with it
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

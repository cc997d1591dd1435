# SPDX-License-Identifier: Apache-2.0
"""scripts/setup.sh installs exactly what the build and the tests use.

- Each entry of its PACKAGES list is one package with its reason (`name  # why`).
- Each entry has a use in the tree: EVIDENCE names the file and the text that
  uses it. When that use goes, the entry is unused and this fails.
- Each dependency the tree declares is installed: every find_package,
  pkg_check_modules, find_library, find_path and find_program of the CMake
  files, and every third-party module the Python files import, maps to a
  package of the list (CMAKE_PACKAGES, PYTHON_PACKAGES). A new dependency
  fails until setup.sh (and this table) has it.
"""
import ast
import re
import subprocess
import sys
from pathlib import Path

import pytest

from packaging_env import SOURCE_DIR

SETUP = SOURCE_DIR / "scripts" / "setup.sh"

#: package -> (file, regular expression): where the tree uses it.
EVIDENCE = {
    "g++": ("CMakeLists.txt", r"project\(aerolpv .*LANGUAGES CXX\)"),
    "cmake": ("CMakeLists.txt", r"cmake_minimum_required"),
    "ninja-build": ("scripts/build.sh", r"-G Ninja"),
    "pkg-config": ("CMakeLists.txt", r"find_package\(PkgConfig REQUIRED\)"),
    "git": ("tests/packaging/test_spdx.py", r'"git", .*"ls-files"'),
    "libeigen3-dev": ("CMakeLists.txt", r"find_package\(Eigen3 "),
    "libboost-dev": ("tests/sim/dopri5_odeint_test.cc", r"#include <boost/numeric/odeint"),
    "coinor-libclp-dev": ("CMakeLists.txt", r"pkg_check_modules\(CLP .* clp\)"),
    "libomp-dev": ("scripts/test_sanitizers.sh", r"export CC=clang CXX=clang\+\+"),
    "libcli11-dev": ("CMakeLists.txt", r"find_package\(CLI11 "),
    "libfmt-dev": ("CMakeLists.txt", r"find_package\(fmt "),
    "nlohmann-json3-dev": ("CMakeLists.txt", r"find_package\(nlohmann_json "),
    "libmatio-dev": ("CMakeLists.txt", r"pkg_check_modules\(MATIO .* matio\)"),
    "libpugixml-dev": ("CMakeLists.txt", r"find_package\(pugixml "),
    "zlib1g-dev": ("CMakeLists.txt", r"find_package\(ZLIB REQUIRED\)"),
    "libdsdp-dev": ("CMakeLists.txt", r"find_library\(DSDP_LIBRARY dsdp "),
    # The BLAS/LAPACK that DSDP and csdp load: the SDP tests were checked with it (docs/dependencies.md).
    "libopenblas0-pthread": ("tests/lpv/lpv_synthesis_test.cc", r"TEST\(LpvSynthesis, ClosedLoopAlongRhoEqualsSinT\)"),
    "coinor-csdp": ("tests/sdp/sdp_solver_test.cc", r"command -v csdp"),
    "python3-cvxopt": ("tests/sdp/cvxopt_solve_sdpa.py", r"^import cvxopt"),
    "libgtest-dev": ("tests/CMakeLists.txt", r"find_package\(GTest REQUIRED\)"),
    "libgmock-dev": ("tests/CMakeLists.txt", r"GTest::gmock"),
    "libbenchmark-dev": ("bench/CMakeLists.txt", r"find_package\(benchmark REQUIRED\)"),
    "librapidcheck-dev": ("tests/CMakeLists.txt", r"find_package\(rapidcheck REQUIRED\)"),
    "python3": ("tests/CMakeLists.txt", r"/usr/bin/python3 -m pytest"),
    "python3-dev": ("python/CMakeLists.txt", r"find_package\(Python3 REQUIRED COMPONENTS Interpreter Development\)"),
    "pybind11-dev": ("python/CMakeLists.txt", r"find_package\(pybind11 "),
    "python3-numpy": ("python/aerolpv/plot/_common.py", r"^import numpy"),
    "python3-scipy": ("tests/packaging/test_version.py", r"^import scipy"),
    "python3-matplotlib": ("python/aerolpv/plot/_common.py", r"^import matplotlib|^from matplotlib"),
    "python3-pytest": ("tests/CMakeLists.txt", r"-m pytest"),
    "clang": ("scripts/test_sanitizers.sh", r"command -v clang\+\+"),
    "libclang-rt-14-dev": ("tests/fuzz/CMakeLists.txt", r"-fsanitize=fuzzer"),
    "chromium": ("scripts/check_report_html.py", r'"chromium"'),
    "octave": ("tests/python/test_octave.py", r'"octave"'),
    "octave-control": ("tests/python/test_octave.py", r"pkg load control"),
    # cpack's DEB generator runs dpkg-shlibdeps (Depends) and file (which files are ELF).
    "dpkg-dev": ("cmake/AerolpvPackaging.cmake", r"set\(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON\)"),
    "file": ("cmake/AerolpvPackaging.cmake", r"set\(CPACK_GENERATOR DEB\)"),
    "lintian": ("tests/packaging/test_deb.py", r'"lintian"'),
    "help2man": ("cmake/AerolpvCliDocs.cmake", r"find_program\(AEROLPV_HELP2MAN help2man"),
    "bash-completion": ("tests/packaging/test_deb.py", r"/usr/share/bash-completion/bash_completion"),
}

#: Name in a CMake find_* call -> the packages that provide it (one must be in setup.sh).
#: None: not an external dependency (aerolpv's own package).
CMAKE_PACKAGES = {
    "Eigen3": ["libeigen3-dev"],
    "Boost": ["libboost-dev"],
    "fmt": ["libfmt-dev"],
    "nlohmann_json": ["nlohmann-json3-dev"],
    "CLI11": ["libcli11-dev"],
    "OpenMP": ["g++", "libomp-dev"],  # GCC's libgomp; libomp for clang
    "PkgConfig": ["pkg-config"],
    "clp": ["coinor-libclp-dev"],
    "matio": ["libmatio-dev"],
    "dsdp": ["libdsdp-dev"],
    "dsdp/dsdp5.h": ["libdsdp-dev"],
    "GTest": ["libgtest-dev"],
    "rapidcheck": ["librapidcheck-dev"],
    "benchmark": ["libbenchmark-dev"],
    "Python3": ["python3-dev"],
    "pybind11": ["pybind11-dev"],
    "python3": ["python3"],
    "help2man": ["help2man"],
    "pugixml": ["libpugixml-dev"],  # MIT; the JSBSim aircraft importer (docs/licences.md)
    "ZLIB": ["zlib1g-dev"],  # Zlib licence; the .mat structure check (docs/licences.md)
    "aerolpv": None,
}

#: Top-level module a Python file imports -> its Debian package.
PYTHON_PACKAGES = {
    "numpy": "python3-numpy",
    "scipy": "python3-scipy",
    "matplotlib": "python3-matplotlib",
    "pytest": "python3-pytest",
    "cvxopt": "python3-cvxopt",
}


def parse_setup(text):
    """[(package, reason)] of the PACKAGES=( ... ) list; ValueError for an
    entry without a reason or a line with more than one package."""
    m = re.search(r"^PACKAGES=\(\n(.*?)^\)", text, re.MULTILINE | re.DOTALL)
    if not m:
        raise ValueError("no PACKAGES=( ... ) list")
    entries = []
    for line in m.group(1).splitlines():
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        words, _, reason = line.partition("#")
        words = words.split()
        if len(words) != 1 or not reason.strip():
            raise ValueError(f"not 'package  # reason': {line!r}")
        entries.append((words[0], reason.strip()))
    return entries


def tracked(pattern):
    out = subprocess.run(["git", "-C", str(SOURCE_DIR), "ls-files", "-z", "--cached", "--others", "--exclude-standard", pattern], capture_output=True, text=True)
    if out.returncode == 0 and out.stdout:
        return [SOURCE_DIR / f for f in out.stdout.split("\0") if f and (SOURCE_DIR / f).is_file()]
    # Not a git checkout: the files on disk, outside build trees.
    return [p for p in SOURCE_DIR.rglob(pattern)
            if not any(part.startswith(("build", ".")) for part in p.relative_to(SOURCE_DIR).parts[:-1])]


CMAKE_CALL = re.compile(
    r"^\s*(find_package|find_dependency|pkg_check_modules|find_library|find_path|find_program)\(([^)]*)\)",
    re.MULTILINE)
FIND_KEYWORDS = {"REQUIRED", "QUIET", "IMPORTED_TARGET", "NAMES", "HINTS", "PATHS", "DOC", "CONFIG", "NO_MODULE",
                 "COMPONENTS", "NO_DEFAULT_PATH", "GLOBAL"}


def cmake_dependencies(text):
    """The names a CMake text looks for: find_package(NAME ...),
    pkg_check_modules(PREFIX ... module), find_library/find_path/find_program(VAR name)."""
    names = set()
    for call, args in CMAKE_CALL.findall(text):
        words = args.replace("\n", " ").split()
        if not words or "${" in words[0]:
            continue
        if call in ("find_package", "find_dependency"):
            names.add(words[0])
        elif call == "pkg_check_modules":
            names.update(w for w in words[1:] if w not in FIND_KEYWORDS and not w.startswith("$"))
        else:
            rest = [w for w in words[1:] if w not in FIND_KEYWORDS]
            if rest:
                names.add(rest[0].strip('"'))
    return names


def python_imports(text):
    modules = set()
    for node in ast.walk(ast.parse(text)):
        if isinstance(node, ast.Import):
            modules.update(a.name.split(".")[0] for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            modules.add(node.module.split(".")[0])
    return modules


@pytest.fixture(scope="module")
def setup_packages():
    return dict(parse_setup(SETUP.read_text()))


def test_each_entry_is_one_package_with_its_reason(setup_packages):
    assert len(setup_packages) > 20, sorted(setup_packages)
    assert "libceres-dev" not in setup_packages  # nothing uses Ceres (docs/dependencies.md)


def test_each_entry_is_used(setup_packages):
    unexplained = sorted(set(setup_packages) - set(EVIDENCE))
    assert unexplained == [], f"setup.sh installs packages with no known use: {unexplained}"
    unused = []
    for package in setup_packages:
        path, pattern = EVIDENCE[package]
        f = SOURCE_DIR / path
        if not f.is_file() or not re.search(pattern, f.read_text(), re.MULTILINE):
            unused.append(f"{package} (no /{pattern}/ in {path})")
    assert unused == [], "setup.sh installs packages whose use is gone: " + "; ".join(unused)
    stale = sorted(set(EVIDENCE) - set(setup_packages))
    assert stale == [], f"EVIDENCE lists packages setup.sh no longer installs: {stale}"


def test_each_cmake_dependency_is_installed(setup_packages):
    # The project's build: every CMake file except tools/, whose helpers are
    # standalone projects that the build and the tests never configure.
    files = [f for f in tracked("*CMakeLists.txt") + tracked("*.cmake") + tracked("*.cmake.in")
             if f.relative_to(SOURCE_DIR).parts[0] != "tools"]
    assert any(f.name == "AerolpvCliDocs.cmake" for f in files)
    found = {}
    for f in files:
        for name in cmake_dependencies(f.read_text()):
            found.setdefault(name, f.relative_to(SOURCE_DIR))
    assert {"Eigen3", "clp", "dsdp", "GTest", "pybind11", "help2man"} <= set(found), sorted(found)
    unknown = sorted(f"{n} ({where})" for n, where in found.items() if n not in CMAKE_PACKAGES)
    assert unknown == [], f"CMake looks for dependencies this test does not know: {unknown}"
    missing = sorted(f"{n} ({where}): one of {CMAKE_PACKAGES[n]}" for n, where in found.items()
                     if CMAKE_PACKAGES[n] is not None and not set(CMAKE_PACKAGES[n]) & set(setup_packages))
    assert missing == [], f"setup.sh does not install: {missing}"


def test_each_python_import_is_installed(setup_packages):
    files = tracked("*.py")
    assert len(files) > 30
    local = {f.stem for f in files} | {"aerolpv"}
    found = {}
    for f in files:
        for module in python_imports(f.read_text()):
            if module not in sys.stdlib_module_names and module not in local:
                found.setdefault(module, f.relative_to(SOURCE_DIR))
    assert {"numpy", "scipy", "matplotlib", "pytest", "cvxopt"} <= set(found), sorted(found)
    unknown = sorted(f"{m} ({where})" for m, where in found.items() if m not in PYTHON_PACKAGES)
    assert unknown == [], f"Python files import modules this test does not know: {unknown}"
    missing = sorted(f"{m} ({where}): {PYTHON_PACKAGES[m]}" for m, where in found.items()
                     if PYTHON_PACKAGES[m] not in setup_packages)
    assert missing == [], f"setup.sh does not install: {missing}"


def test_the_parsers_themselves():
    good = "x\nPACKAGES=(\n  # group\n  g++   # compiler\n\n  cmake # build\n)\n"
    assert parse_setup(good) == [("g++", "compiler"), ("cmake", "build")]
    for bad in ("PACKAGES=(\n  g++\n)\n", "PACKAGES=(\n  g++ cmake  # two\n)\n", "nothing\n"):
        with pytest.raises(ValueError):
            parse_setup(bad)
    text = ("find_package(Eigen3 3.4 REQUIRED NO_MODULE)\npkg_check_modules(CLP REQUIRED IMPORTED_TARGET clp)\n"
            "find_library(DSDP_LIBRARY dsdp REQUIRED)\nfind_program(X NAMES python3 HINTS /usr/bin REQUIRED)\n")
    assert cmake_dependencies(text) == {"Eigen3", "clp", "dsdp", "python3"}
    assert python_imports("import numpy as np\nfrom scipy.io import loadmat\nfrom . import x\n") == {"numpy", "scipy"}

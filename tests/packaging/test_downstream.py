# SPDX-License-Identifier: Apache-2.0
"""find_package(aerolpv): install the build tree into a temporary prefix,
configure and build examples/cmake_downstream against it, and run it; it must
find the installed data and give the same modes as `aerolpv linearize`."""
import json
import os
import shutil
import subprocess

import pytest

from packaging_env import BUILD_DIR, CLI, PAPER_POINT_ARGS, SOURCE_DIR, eigenvalues, project_version, run

VERSION = project_version()
MULTIARCH = subprocess.run(["dpkg-architecture", "-qDEB_HOST_MULTIARCH"], capture_output=True, text=True,
                           check=True).stdout.strip()


@pytest.fixture(scope="module")
def prefix(tmp_path_factory):
    p = tmp_path_factory.mktemp("prefix")
    run(["cmake", "--install", BUILD_DIR, "--prefix", p])
    return p


def configure(source, build, prefix):
    return subprocess.run(["cmake", "-S", str(source), "-B", str(build), "-G", "Ninja",
                           "-DCMAKE_BUILD_TYPE=Release", f"-DCMAKE_PREFIX_PATH={prefix}"],
                          capture_output=True, text=True)


@pytest.fixture(scope="module")
def trim_modes(prefix, tmp_path_factory):
    build = tmp_path_factory.mktemp("downstream")
    out = configure(SOURCE_DIR / "examples" / "cmake_downstream", build, prefix)
    assert out.returncode == 0, out.stdout + out.stderr
    run(["cmake", "--build", build])
    return build / "trim_modes"


def test_install_has_the_cmake_package(prefix):
    # The library and the CMake package in Debian's multiarch directory
    # (lib/x86_64-linux-gnu), whatever the prefix; the licence in share/doc.
    libdir = prefix / "lib" / MULTIARCH
    assert (libdir / "libaerolpv.a").is_file() and not (prefix / "lib" / "libaerolpv.a").exists()
    for name in ("LICENSE", "NOTICE"):
        assert (prefix / "share" / "doc" / "aerolpv" / name).read_text() == (SOURCE_DIR / name).read_text()
    # Man pages and completion (generated from the CLI's --help); never the JSBSim files.
    if shutil.which("help2man") or os.environ.get("CI"):  # no man pages are built without help2man
        assert (prefix / "share" / "man" / "man1" / "aerolpv.1.gz").is_file()
    assert (prefix / "share" / "bash-completion" / "completions" / "aerolpv").is_file()
    assert not (prefix / "share" / "aerolpv" / "data" / "jsbsim").exists()
    cmake_dir = libdir / "cmake" / "aerolpv"
    for name in ("aerolpvConfig.cmake", "aerolpvConfigVersion.cmake", "aerolpvTargets.cmake"):
        assert (cmake_dir / name).is_file(), name
    targets = (cmake_dir / "aerolpvTargets.cmake").read_text()
    assert "add_library(aerolpv::aerolpv STATIC IMPORTED)" in targets
    assert "cxx_std_20" in targets
    for dep in ("Eigen3::Eigen", "Boost::headers", "fmt::fmt", "nlohmann_json::nlohmann_json",
                "$<LINK_ONLY:OpenMP::OpenMP_CXX>", "$<LINK_ONLY:PkgConfig::CLP>", "$<LINK_ONLY:PkgConfig::MATIO>"):
        assert dep in targets, dep
    assert str(SOURCE_DIR) not in targets and str(BUILD_DIR) not in targets
    assert f'"{VERSION}"' in (prefix / "include" / "aerolpv" / "version.h").read_text()
    assert (prefix / "share" / "aerolpv" / "data" / "b747" / "aircraft.json").is_file()


def test_downstream_program_gives_the_cli_modes(prefix, trim_modes):
    got = json.loads(run([trim_modes, "--json"]).stdout)
    assert got["aerolpv_version"] == VERSION
    assert got["data_dir"].startswith(str(prefix / "share" / "aerolpv" / "data"))
    assert got["trim"]["acceptable"] is True
    cli = json.loads(run([CLI, "linearize", *PAPER_POINT_ARGS, "--json"]).stdout)
    ours, theirs = eigenvalues(got["modes"]), eigenvalues(cli)
    assert len(ours) == 5 and ours == theirs
    assert got["modes"]["short_period"]["found"] and got["modes"]["phugoid"]["found"]
    report = run([trim_modes]).stdout
    assert "short_period:" in report and "phugoid:" in report and f"aerolpv {VERSION}" in report


def test_version_check_of_the_package(prefix, tmp_path):
    """aerolpvConfigVersion.cmake: 0.x accepts the same minor version only."""
    (tmp_path / "src").mkdir()
    major, minor, _ = VERSION.split(".")
    for request, ok in ((f"{major}.{minor}", True), (f"{int(major) + 1}.0", False),
                        (f"{major}.{int(minor) + 1}", False)):
        (tmp_path / "src" / "CMakeLists.txt").write_text(
            "cmake_minimum_required(VERSION 3.25)\nproject(v LANGUAGES CXX)\n"
            f"find_package(aerolpv {request} REQUIRED)\n")
        out = configure(tmp_path / "src", tmp_path / f"build-{request}", prefix)
        assert (out.returncode == 0) == ok, f"find_package(aerolpv {request}):\n{out.stdout}{out.stderr}"


def test_every_install_of_the_data_leaves_out_jsbsim():
    # data/jsbsim (third-party files under LGPL-2.1 or GPL) is read from the
    # source tree only: each install rule that copies data/ excludes it
    # (docs/licences.md). The generated install scripts show the rules as
    # CMake will run them, also before any data/jsbsim exists.
    rules = []
    for script in BUILD_DIR.rglob("cmake_install.cmake"):
        rules += [line for line in script.read_text().splitlines()
                  if line.strip().startswith("file(INSTALL") and f'FILES "{SOURCE_DIR}/data/"' in line]
    assert len(rules) >= 2, rules  # share/aerolpv/data and the Python package's copy
    assert all('REGEX "/jsbsim$" EXCLUDE' in rule for rule in rules), rules

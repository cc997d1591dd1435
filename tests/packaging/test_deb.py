# SPDX-License-Identifier: Apache-2.0
"""The Debian package: cpack from the existing build tree (nothing is
recompiled), then its metadata (dpkg-deb -I), its file list (dpkg-deb -c), and
the programs unpacked into a temporary root (dpkg-deb -x) must run there with
their own data."""
import json
import os
import subprocess

import pytest

from packaging_env import BUILD_DIR, PAPER_POINT_ARGS, SOURCE_DIR, project_version, run

VERSION = project_version()
ARCH = subprocess.run(["dpkg", "--print-architecture"], capture_output=True, text=True, check=True).stdout.strip()
PY = "usr/lib/python3/dist-packages/aerolpv"


@pytest.fixture(scope="module")
def deb(tmp_path_factory):
    out = tmp_path_factory.mktemp("deb")
    # cpack packs the existing build: its 'preinstall' step finds nothing to
    # rebuild (the build's outputs keep their time stamps).
    built = sorted(BUILD_DIR.glob("aerolpv")) + sorted(BUILD_DIR.glob("libaerolpv.a"))
    stamps = [p.stat().st_mtime_ns for p in built]
    run(["cpack", "--config", BUILD_DIR / "CPackConfig.cmake", "-B", out])
    assert len(built) == 2 and [p.stat().st_mtime_ns for p in built] == stamps
    debs = sorted(out.glob("*.deb"))
    assert [d.name for d in debs] == [f"aerolpv_{VERSION}_{ARCH}.deb"]
    return debs[0]


@pytest.fixture(scope="module")
def root(deb, tmp_path_factory):
    r = tmp_path_factory.mktemp("root")
    run(["dpkg-deb", "-x", deb, r])
    return r


def field(deb, name):
    return run(["dpkg-deb", "-f", deb, name]).stdout.strip()


def test_metadata(deb):
    info = run(["dpkg-deb", "-I", deb]).stdout
    assert "Package: aerolpv" in info
    assert field(deb, "Version") == VERSION
    assert field(deb, "Architecture") == ARCH
    depends = [d.strip().split()[0] for d in field(deb, "Depends").split(",")]
    # dpkg-shlibdeps: the C and C++ runtimes, OpenMP, CLP, matio, fmt ...
    for lib in ("libc6", "libstdc++6", "libgomp1", "libfmt9"):
        assert lib in depends, (lib, depends)
    assert any(d.startswith("coinor-libclp") for d in depends), depends
    assert any(d.startswith("libmatio") for d in depends), depends
    # ... and the Python modules.
    for mod in ("python3", "python3-numpy", "python3-matplotlib"):
        assert mod in depends, (mod, depends)
    assert "libeigen3-dev" in field(deb, "Recommends")


def test_file_list(deb):
    listing = run(["dpkg-deb", "-c", deb]).stdout
    paths = {line.split()[-1].lstrip(".") for line in listing.splitlines() if not line.startswith("d")}
    for p in ("/usr/bin/aerolpv", "/usr/lib/libaerolpv.a", "/usr/include/aerolpv/version.h",
              "/usr/include/aerolpv/linear/modes.h", "/usr/lib/cmake/aerolpv/aerolpvConfig.cmake",
              "/usr/lib/cmake/aerolpv/aerolpvConfigVersion.cmake", "/usr/lib/cmake/aerolpv/aerolpvTargets.cmake",
              "/usr/share/aerolpv/data/b747/aircraft.json", f"/{PY}/__init__.py", f"/{PY}/plot/__init__.py",
              f"/{PY}/plot/__main__.py", f"/{PY}/plot/_common.py", f"/{PY}/plot/report.py"):
        assert p in paths, p
    # The figures come from aerolpv.plot (`python3 -m aerolpv.plot`); no plotting scripts are shipped.
    assert not [p for p in paths if p.startswith("/usr/share/aerolpv/scripts/")]
    assert any(p.startswith(f"/{PY}/_core.") and p.endswith(".so") for p in paths), sorted(paths)
    assert all(p.startswith("/usr/") for p in paths), sorted(p for p in paths if not p.startswith("/usr/"))


def clean_env(**extra):
    env = {k: v for k, v in os.environ.items() if k not in ("AEROLPV_DATA_DIR", "PYTHONPATH")}
    env.update(extra)
    return env


def test_unpacked_cli_runs_with_its_own_data(root):
    aerolpv = root / "usr" / "bin" / "aerolpv"
    assert run([aerolpv, "--version"], env=clean_env()).stdout.strip() == f"aerolpv {VERSION}"
    # Mark the unpacked data with a lighter aircraft: only a trim on this copy
    # of the data needs the stabilizer setting it gives.
    data_dir = root / "usr" / "share" / "aerolpv" / "data"
    aircraft = data_dir / "b747" / "aircraft.json"
    original = aircraft.read_text()
    data = json.loads(original)
    data["mass"]["weight_lb"] = 600000.0
    aircraft.write_text(json.dumps(data))

    def stabilizer_deg(*args):
        trim = json.loads(run([aerolpv, "trim", *PAPER_POINT_ARGS, "--json", *args], env=clean_env()).stdout)
        assert trim["converged"] is True, trim
        return trim["stabilizer_deg"]

    try:
        found = stabilizer_deg()
        assert found == stabilizer_deg("--data-dir", data_dir)
        assert abs(found - stabilizer_deg("--data-dir", SOURCE_DIR / "data")) > 0.1
    finally:
        aircraft.write_text(original)


def test_unpacked_python_package(root):
    code = ("import aerolpv, json; tr = aerolpv.trim_level_flight(aerolpv.load_b747(), 2.29, 203, 7000); "
            "print(json.dumps([aerolpv.__version__, aerolpv.__file__, tr.acceptable]))")
    env = clean_env(PYTHONPATH=str(root / PY.rsplit("/", 1)[0]),
                    AEROLPV_DATA_DIR=str(root / "usr" / "share" / "aerolpv" / "data"), MPLBACKEND="Agg")
    version, path, acceptable = json.loads(run(["/usr/bin/python3", "-c", code], env=env, cwd=root).stdout)
    assert version == VERSION and path.startswith(str(root / PY)) and acceptable is True


def test_unpacked_cli_plots_with_the_unpacked_package(root, tmp_path):
    # `trim-map --plot` runs `python3 -m aerolpv.plot trim-map`, which imports the package it finds.
    env = clean_env(PYTHONPATH=str(root / PY.rsplit("/", 1)[0]), MPLBACKEND="Agg")
    assert "trim-map" in run(["/usr/bin/python3", "-m", "aerolpv.plot", "--help"], env=env, cwd=tmp_path).stdout
    run([root / "usr" / "bin" / "aerolpv", "trim-map", "--alpha", "2:3:1", "--speed", "200:210:10",
         "--altitude", "7000", "--out", "map.csv", "--plot", "map.png", "--no-progress"], env=env, cwd=tmp_path)
    assert (tmp_path / "map.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"

# SPDX-License-Identifier: Apache-2.0
"""`python3 -m aerolpv.plot SUBCOMMAND`: each subcommand the CLI and users run
draws its figure(s) from a small input written here (trim-map, states,
decomposition, control-study; report is in test_plot_report.py), at the
pixel size of its figure size and dpi, and a bad input fails with one line."""
import csv
import os
import shutil
import struct
import subprocess
import sys

import numpy as np
import pytest

from conftest import missing_tool


def plot(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "aerolpv.plot", *map(str, args)], capture_output=True, text=True,
                          timeout=300, cwd=cwd)


def png_size(path):
    """(width, height) of a PNG, from its IHDR chunk."""
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path
    return struct.unpack(">II", data[16:24])


def write_csv(path, header, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
    return path


def test_help_lists_every_subcommand():
    done = plot("--help")
    assert done.returncode == 0, done.stderr
    for name in ("report", "trim-map", "states", "decomposition", "control-study"):
        assert name in done.stdout


def test_trim_map(tmp_path):
    rows = [(a, v, h, "acceptable" if a > 1.0 else "thrust_max")
            for h in (7000.0, 9000.0) for a in (0.0, 1.0, 2.0, 3.0) for v in (180.0, 190.0, 200.0)]
    src = write_csv(tmp_path / "map.csv", ["alpha_deg", "speed_m_s", "altitude_m", "reason"], rows)
    done = plot("trim-map", src, "--out", tmp_path / "map.png", "--altitude", 9000, "--label", "test")
    assert done.returncode == 0, done.stderr
    assert "h = 9000 m, 4 x 3 points, 50.00 % acceptable" in done.stdout
    assert png_size(tmp_path / "map.png") == (1500, 975)  # 10 x 6.5 in at 150 dpi
    assert plot("trim-map", src, "--out", tmp_path / "a.png", "--dpi", 50).returncode == 0
    assert png_size(tmp_path / "a.png") == (500, 325)
    bad = plot("trim-map", write_csv(tmp_path / "bad.csv", ["x"], [[1]]), "--out", tmp_path / "b.png")
    assert bad.returncode == 1 and "missing column" in bad.stderr and not (tmp_path / "b.png").exists()


def test_states(tmp_path):
    t = np.linspace(0.0, 10.0, 51)
    header = ["time_s", "alpha_deg", "q_deg_s", "speed_m_s", "theta_deg", "altitude_m"]
    runs = [write_csv(tmp_path / f"run{k}.csv", header,
                      [(x, 2.0 + k * np.sin(x), np.cos(x), 200.0 + x, 2.0, 7000.0 + x) for x in t]) for k in (1, 2)]
    done = plot("states", *runs, "--out", tmp_path / "states.png", "--labels", "one,two", "--title", "T")
    assert done.returncode == 0, done.stderr
    assert png_size(tmp_path / "states.png") == (880, 1100)  # 8 x 10 in at 110 dpi
    assert not [p for p in tmp_path.iterdir() if ".tmp" in p.name]
    bad = plot("states", *runs, "--out", tmp_path / "x.png", "--labels", "one")
    assert bad.returncode == 1 and "2 files" in bad.stderr


def test_decomposition(function_model, tmp_path):
    src = tmp_path / "decomposition.csv"
    function_model.decomposition.write_csv(str(src))
    done = plot("decomposition", src, "--rows", "alpha,q", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert png_size(tmp_path / "decomposition.png") == (1620, 612)  # 18 x 3.4 per row in at 90 dpi
    bad = plot("decomposition", src, "-o", tmp_path / "x.png", "--rows", "pitch")
    assert bad.returncode == 1 and "row 'pitch' not in the file" in bad.stderr


DESIGNS = ("lti", "pointwise", "lpv_unbounded", "lpv_bounded")
RUN_COLUMNS = ["t_s", "speed_m_s", "altitude_m", "gamma_deg", "gamma_cmd_deg", "speed_cmd_m_s", "elevator_deg",
               "thrust_kn"]


def control_study_dir(d):
    data = d / "data"
    data.mkdir(parents=True)
    nodes = [(190.0, 6000.0), (230.0, 6000.0), (190.0, 9000.0), (230.0, 9000.0)]
    write_csv(data / "grid.csv", ["speed_m_s", "altitude_m", "active"], [(v, h, int(v < 200)) for v, h in nodes])
    write_csv(data / "trim_region.csv", ["speed_m_s", "altitude_m", "acceptable"],
              [(v, h, int(v < 240)) for v in range(150, 281, 10) for h in range(4000, 12001, 1000)])
    write_csv(data / "nodes.csv", ["design", "speed_m_s", "altitude_m", "hinf_norm", "pm_elevator_deg"],
              [(des, v, h, 1.0 + k, 40.0 + k) for k, des in enumerate(DESIGNS) for v, h in nodes])
    t = np.linspace(0.0, 20.0, 41)
    for scenario in ("climb", "descent", "regulation_1", "regulation_2", "regulation_3"):
        for k, des in enumerate(DESIGNS):
            write_csv(data / f"run_{scenario}_{des}.csv", RUN_COLUMNS,
                      [(x, 200.0 + k + x, 7000.0 + 10 * x, 0.1 * k, 0.0, 200.0, -1.0, 40.0) for x in t])
    return d


def test_control_study(tmp_path):
    d = control_study_dir(tmp_path / "study")
    done = plot("control-study", d)
    assert done.returncode == 0, done.stderr
    sizes = {"envelope.png": (770, 550), "nodal_margins.png": (1300, 600), "climb.png": (800, 1000),
             "descent.png": (800, 1000), "regulation.png": (1000, 800)}
    assert sorted(p.name for p in (d / "figures").iterdir()) == sorted(sizes)
    for name, size in sizes.items():
        assert png_size(d / "figures" / name) == size, name


@pytest.mark.parametrize("args", [[], ["nosuch"], ["trim-map", "x.csv"]])
def test_bad_arguments_exit_2(args):
    assert plot(*args).returncode == 2


# The CLI runs these subcommands (apps/aerolpv/cli_common.h, plot_command).
CLI = os.environ.get("AEROLPV_CLI")


@pytest.fixture
def require_cli():
    if not CLI:
        missing_tool("the aerolpv CLI (AEROLPV_CLI)", "ctest sets AEROLPV_CLI to the built binary")


needs_cli = pytest.mark.usefixtures("require_cli")
TINY_MAP = ["--alpha", "2:3:1", "--speed", "200:210:10", "--altitude", "7000", "--no-progress"]


def without_pythonpath():
    return {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}


@needs_cli
def test_cli_trim_map_plot_finds_the_build_trees_package(tmp_path):
    # No PYTHONPATH: the build tree's binary puts <its directory>/python first itself.
    done = subprocess.run([CLI, "trim-map", *TINY_MAP, "--out", "map.csv", "--plot", "map.png"], cwd=tmp_path,
                          env=without_pythonpath(), capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert png_size(tmp_path / "map.png") == (1500, 975)


@needs_cli
def test_cli_without_the_package(tmp_path):
    # A copy of the binary has no python/ beside it, and the interpreter no PYTHONPATH: no aerolpv.plot.
    cli = tmp_path / "aerolpv"
    shutil.copy(CLI, cli)
    env = without_pythonpath()
    run = subprocess.run([cli, "trim-map", *TINY_MAP, "--out", "map.csv", "--plot", "map.png"], cwd=tmp_path,
                         env=env, capture_output=True, text=True, timeout=300)
    if run.returncode == 0:  # an installed aerolpv (e.g. the .deb) provides the package
        pytest.skip("aerolpv.plot is importable without PYTHONPATH (installed)")
    assert run.returncode == 2 and "aerolpv.plot was not found" in run.stderr, run.stderr
    assert not (tmp_path / "map.csv").exists()  # checked before the sweep
    repro = subprocess.run([cli, "reproduce", "--experiments", "fig3", "--duration", "5", "--out", "r"], cwd=tmp_path,
                           env=env, capture_output=True, text=True, timeout=300)
    assert repro.returncode == 0, repro.stderr
    assert "warning: plotting skipped: the Python package aerolpv.plot was not found" in repro.stderr
    report = (tmp_path / "r" / "report.md").read_text()
    assert "plotting skipped: the Python package aerolpv.plot was not found" in report

# SPDX-License-Identifier: Apache-2.0
"""Shared fixtures of the Python tests.

The tests import the in-tree build (ctest sets PYTHONPATH=<build>/python and
AEROLPV_DATA_DIR=<source>/data); they never depend on an installed copy.
"""
import os

import matplotlib

matplotlib.use("Agg")

import pytest  # noqa: E402

import aerolpv  # noqa: E402

def in_ci():
    """The one rule for skips (the C++ side is tests/test_utilities/tool_guard.h):
    under CI -- the environment variable CI set, to any value -- a missing tool
    is a failure; elsewhere the test skips, saying why."""
    return os.environ.get("CI") is not None


def missing_tool(what, install):
    """Fails (under CI) or skips (elsewhere) a test because `what` is missing;
    `install` says where it comes from (e.g. "scripts/setup.sh installs octave")."""
    if in_ci():
        pytest.fail(f"{what} is not installed, and CI (CI={os.environ['CI']!r}) must run this test ({install})")
    pytest.skip(f"{what} is not installed ({install}); outside CI this test skips")


#: The paper's flight point and deflections (Marcos & Balas 2001, Table 1).
PAPER_POINT = dict(alpha_deg=2.29, speed_m_s=203.0, altitude_m=7000.0)


@pytest.fixture(scope="session")
def aircraft():
    return aerolpv.load_b747()


@pytest.fixture(scope="session")
def paper_trim(aircraft):
    trim = aerolpv.trim_level_flight(aircraft, **PAPER_POINT)
    assert trim.acceptable, repr(trim)
    return trim


@pytest.fixture(scope="session")
def function_model(aircraft):
    """A Function Substitution model at the paper's point on a coarse grid (fast)."""
    import numpy as np

    return aerolpv.function_substitution_model(
        aircraft, alpha_deg=np.arange(-4.0, 12.01, 2.0), speed_m_s=np.arange(150.0, 270.1, 20.0),
        altitude_m=np.arange(5000.0, 10000.1, 1000.0))


def pytest_report_header(config):
    return f"aerolpv {aerolpv.__version__} from {os.path.dirname(aerolpv.__file__)}"


#: A small grid around the paper's point (export tests).
SMALL_GRID = dict(alpha_deg=[0.0, 2.29, 5.0], speed_m_s=[180.0, 203.0, 230.0, 250.0], altitude_m=[6000.0, 7000.0])


@pytest.fixture(scope="session")
def exports(aircraft, function_model):
    """The three exportable models on small grids, as aerolpv.LpvExport."""
    grid, _ = aerolpv.build_gridded_lpv_model(aircraft, **SMALL_GRID)
    state = aerolpv.state_transformation_model(aircraft)
    return {
        "jacobian-grid": aerolpv.lpv_export(grid, aircraft=aircraft),
        "state": aerolpv.lpv_export(state, aircraft=aircraft, **SMALL_GRID),
        "function": aerolpv.lpv_export(function_model, aircraft=aircraft),
    }

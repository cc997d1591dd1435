# SPDX-License-Identifier: Apache-2.0
"""The three example scripts a new user runs first, each in a temporary directory:
each runs, and what it writes or prints, loaded back, is what the library (or an
independent computation: numpy's eigenvalues, scipy's .mat reader) gives."""
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import scipy.io

import aerolpv

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
PNG = b"\x89PNG\r\n\x1a\n"


def run_example(script, cwd, *args):
    out = subprocess.run([sys.executable, str(EXAMPLES / script), *args], cwd=cwd, capture_output=True, text=True,
                         timeout=600, env=dict(os.environ, MPLBACKEND="Agg"))
    assert out.returncode == 0, out.stdout + out.stderr
    return out.stdout


def check_trim_and_linearize(tmp_path, stdout, aircraft):
    with open(tmp_path / "linear_model.json") as f:
        j = json.load(f)
    lin = aerolpv.linearize_at_trim(aircraft, 2.29, 203.0, 7000.0)
    np.testing.assert_allclose(np.array(j["A"]), lin.A, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(np.array(j["B"]), lin.B, rtol=1e-12, atol=1e-15)
    # The modes it wrote are those of A's eigenvalues (numpy, independently).
    ev = np.linalg.eigvals(np.array(j["A"]))
    sp = max(ev, key=lambda z: abs(z))
    assert j["modes"]["short_period"]["natural_frequency_rad_s"] == pytest.approx(abs(sp), rel=1e-9)
    assert (tmp_path / "trim_map_7000m.png").read_bytes()[:8] == PNG
    assert "equilibrium: True" in stdout


def check_compare_qlpv_models(tmp_path, stdout, aircraft):
    # The printed error index sums (4 significant digits) against the library's.
    point = aerolpv.paper_point()
    inputs = aerolpv.PAPER_DEFLECTIONS[1]
    ref = aerolpv.simulate("nonlinear", **point, inputs=inputs, duration_s=60.0)
    printed = {}
    for line in stdout.splitlines():
        m = re.match(r"^(jacobian-grid|jacobian|state|function)\s+((?:\S+\s+){5})(\S+)", line)
        if m and "e" in m.group(3):
            printed[m.group(1)] = float(m.group(3))
    assert set(printed) == {"jacobian", "state", "function", "jacobian-grid"}, stdout
    for name, value in printed.items():
        j = aerolpv.error_index(ref, aerolpv.simulate(name, **point, inputs=inputs, duration_s=60.0))
        assert value == pytest.approx(j.sum, rel=1e-4), name
    assert (tmp_path / "compare_deflection_1.png").read_bytes()[:8] == PNG


def check_build_export_function_substitution(tmp_path, stdout, aircraft):
    from_json = aerolpv.read_lpv_export(str(tmp_path / "function_substitution.json"))
    from_mat = aerolpv.read_lpv_export(str(tmp_path / "function_substitution.mat"))
    assert from_json.model == from_mat.model == "function"
    assert from_json.shape == from_mat.shape == (11, 9, 7)  # the example's grid with the trim point inserted
    np.testing.assert_array_equal(from_json.mask, from_mat.mask)
    m = from_json.mask
    np.testing.assert_allclose(from_json.A[m], from_mat.A[m], rtol=1e-15, atol=0)
    raw = scipy.io.loadmat(str(tmp_path / "function_substitution.mat"))
    np.testing.assert_array_equal(np.moveaxis(raw["A"], (0, 1), (-2, -1))[m], from_mat.A[m])
    # A at a node equals the library's model built with the example's settings.
    model = aerolpv.function_substitution_model(
        aircraft, trim_alpha_deg=2.29, trim_speed_m_s=203.0, trim_altitude_m=7000.0, gamma=0.1,
        alpha_deg=np.arange(-4.0, 14.01, 2.0), speed_m_s=np.arange(140.0, 280.1, 20.0),
        altitude_m=np.arange(5000.0, 11000.1, 1000.0))
    i, j, k = np.argwhere(m)[len(np.argwhere(m)) // 2]
    a, b, _ = model.matrices(from_json.alpha_deg[i], from_json.speed_m_s[j], from_json.altitude_m[k])
    np.testing.assert_allclose(from_json.A[i, j, k], a, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(from_json.B[i, j, k], b, rtol=1e-12, atol=1e-15)
    assert f"mask {int(m.sum())} of {m.size} usable" in stdout
    assert (tmp_path / "decomposition.png").read_bytes()[:8] == PNG


@pytest.mark.parametrize("script, check", [
    ("trim_and_linearize.py", check_trim_and_linearize),
    ("compare_qlpv_models.py", check_compare_qlpv_models),
    ("build_export_function_substitution.py", check_build_export_function_substitution),
])
def test_example_runs(script, check, tmp_path, aircraft):
    check(tmp_path, run_example(script, tmp_path), aircraft)


def test_example_help(tmp_path):
    out = subprocess.run([sys.executable, str(EXAMPLES / "compare_qlpv_models.py"), "--help"], cwd=tmp_path,
                         capture_output=True, text=True, timeout=60)
    assert out.returncode == 0 and "--deflection" in out.stdout

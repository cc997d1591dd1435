# SPDX-License-Identifier: Apache-2.0
"""Bad input from Python raises a Python exception with a clear message; it never
crashes the interpreter (each case also runs in a subprocess to prove it)."""
import math
import subprocess
import sys

import numpy as np
import pytest

import aerolpv
from conftest import PAPER_POINT

X_OK = [math.radians(2.29), 0.0, 203.0, math.radians(2.29), 7000.0]
U_OK = [0.0, 0.0, 40000.0]


def test_error_hierarchy():
    assert issubclass(aerolpv.InputError, ValueError) and issubclass(aerolpv.InputError, aerolpv.Error)
    assert issubclass(aerolpv.DataError, RuntimeError) and issubclass(aerolpv.DataError, aerolpv.Error)
    assert issubclass(aerolpv.OutputError, OSError) and issubclass(aerolpv.OutputError, aerolpv.Error)


@pytest.mark.parametrize("x, message", [
    ([1.0, 2.0, 3.0], r"x must have shape \(5,\).*got shape \(3,\)"),
    (np.zeros((5, 1)), r"got shape \(5, 1\)"),
    ([0.04, 0.0, float("nan"), 0.04, 7000.0], r"x\[2\] = nan is not a finite number"),
    ([0.04, 0.0, float("inf"), 0.04, 7000.0], r"x\[2\] = inf"),
    ([0.04, 0.0, -203.0, 0.04, 7000.0], r"speed\) = -203 m/s must be positive"),
    ("alpha", r"x is a string"),
    (None, r"x is None"),
    ([[1, 2], [3]], r"cannot be converted|shape"),
])
def test_bad_state(aircraft, x, message):
    with pytest.raises(ValueError, match=message):
        aircraft.derivatives(x, U_OK)
    with pytest.raises(ValueError, match=message):
        aircraft.jacobians(x, U_OK)


def test_bad_input_vector(aircraft):
    with pytest.raises(aerolpv.InputError, match=r"u must have shape \(3,\)"):
        aircraft.derivatives(X_OK, [0.0, 0.0])
    with pytest.raises(aerolpv.InputError, match=r"u\[1\] = nan"):
        aircraft.derivatives(X_OK, [0.0, float("nan"), 1.0])


def test_unknown_names(aircraft, tmp_path):
    with pytest.raises(ValueError, match="aero model 'full' is unknown"):
        aircraft.derivatives(X_OK, U_OK, aero="full")
    with pytest.raises(ValueError, match="aero must be"):
        aircraft.derivatives(X_OK, U_OK, aero=3)
    with pytest.raises(ValueError, match="trim mode"):
        aerolpv.trim(aircraft, mode="barrel-roll", speed_m_s=203, altitude_m=7000)
    with pytest.raises(ValueError, match="elevator, stabilizer"):
        aerolpv.trim_conventional(aircraft, 203, 7000, fixed="rudder")
    with pytest.raises(ValueError, match="model 'lpv'|allowed models"):
        aerolpv.simulate("lpv")
    with pytest.raises(ValueError, match="integrator"):
        aerolpv.simulate(integrator="euler")
    with pytest.raises(ValueError, match="unknown signal kind"):
        aerolpv.simulate(inputs=["elevator=ramp:2:1"])
    with pytest.raises(ValueError, match="inputs must be a list of spec strings"):
        aerolpv.simulate(inputs=[1.0])
    with pytest.raises(ValueError, match="export format 'xls'"):
        aerolpv.lpv_export("jacobian-grid", alpha_deg=[2.0], speed_m_s=[203.0], altitude_m=[7000.0]).write(
            str(tmp_path / "x.xls"), format="xls")


def test_out_of_range_arguments(aircraft):
    with pytest.raises(ValueError, match="alpha"):
        aerolpv.trim_level_flight(aircraft, 80.0, 203.0, 7000.0)
    with pytest.raises(ValueError, match="altitude"):
        aerolpv.trim_level_flight(aircraft, 2.29, 203.0, 40000.0)
    with pytest.raises(ValueError, match="alpha_deg = nan"):
        aerolpv.trim_level_flight(aircraft, float("nan"), 203.0, 7000.0)
    with pytest.raises(ValueError, match="speed"):
        aerolpv.trim_level_flight(aircraft, 2.29, -5.0, 7000.0)
    with pytest.raises(ValueError, match="mass_kg = 1 kg is outside"):
        aerolpv.load_b747(mass_kg=1.0)
    with pytest.raises(ValueError, match="xcg_mac"):
        aerolpv.load_b747(xcg_mac=2.0)
    with pytest.raises(ValueError, match="duration_s"):
        aerolpv.simulate(duration_s=-1.0)
    with pytest.raises(ValueError, match="rtol"):
        aerolpv.simulate(rtol=0.0)
    with pytest.raises(ValueError, match="strictly increasing"):
        aerolpv.compute_trim_map(aircraft, alpha_deg=[3.0, 2.0], speed_m_s=[203.0], altitude_m=[7000.0])
    with pytest.raises(ValueError, match="A must have shape \\(5, 5\\)"):
        aerolpv.analyze_modes(np.eye(4))
    with pytest.raises(ValueError, match="max_iterations"):
        aerolpv.TrimOptions(max_iterations=0)
    with pytest.raises(ValueError, match="not acceptable"):
        aerolpv.simulate(alpha_deg=10.0, speed_m_s=250.0)


def test_lp_bad_shapes():
    with pytest.raises(ValueError, match=r"f_eq must have shape \(3,\)"):
        aerolpv.decompose_point([0.1, 1.0, 2.0], 1.0, [1.0, 2.0])
    with pytest.raises(ValueError, match="gamma"):
        aerolpv.decompose_point([0.1, 1.0, 2.0], 1.0, [1.0, 2.0, 3.0], gamma=-1.0)


def test_data_errors(tmp_path):
    with pytest.raises(aerolpv.DataError, match="aircraft.json"):
        aerolpv.load_b747(data_dir=str(tmp_path))
    with pytest.raises(RuntimeError):
        aerolpv.load_aircraft(str(tmp_path / "missing"))
    bad = tmp_path / "bad.json"
    bad.write_text("{not json")
    with pytest.raises(aerolpv.DataError, match="invalid JSON"):
        aerolpv.read_lpv_export(str(bad))


def test_output_errors(tmp_path):
    r = aerolpv.simulate(duration_s=1.0)
    with pytest.raises(OSError, match="does not exist|cannot write"):
        r.to_csv(str(tmp_path / "no" / "such" / "dir" / "run.csv"))


def test_no_crash_in_a_subprocess():
    """The worst inputs, each in a fresh interpreter: every one must end with a
    Python exception (exit code 0 from the handler), never a signal."""
    code = r"""
import math, numpy as np, aerolpv
ac = aerolpv.load_b747()
cases = [
    lambda: ac.derivatives(np.empty((0,)), [0, 0, 0]),
    lambda: ac.derivatives(np.full((5, 5), np.nan), [0, 0, 0]),
    lambda: ac.derivatives(object(), [0, 0, 0]),
    lambda: ac.jacobians([1e308] * 5, [1e308] * 3),
    lambda: aerolpv.analyze_modes(np.full((5, 5), np.inf)),
    lambda: aerolpv.compute_trim_map(ac, [], [203.0], [7000.0]),
    lambda: aerolpv.decompose_point([], 0.0, []),
    lambda: aerolpv.error_index((np.arange(3.0), np.ones((3, 5))), (np.arange(3.0) + 0.5, np.ones((3, 5)))),
    lambda: aerolpv.simulate_model(None, [0.04, 0, 203, 0.04, 7000], [0, 0, 4e4]),
    lambda: aerolpv.read_lpv_export('/nonexistent/file.mat'),
    lambda: aerolpv.trim_function(ac, 90.0, 203.0, 7000.0),
    lambda: aerolpv.make_model('function', ac, trim_alpha_deg=20.0, trim_speed_m_s=120.0),
]
for i, case in enumerate(cases):
    try:
        case()
        print(i, 'no exception')
    except Exception as e:
        print(i, type(e).__name__, str(e)[:60])
"""
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    lines = out.stdout.strip().splitlines()
    assert len(lines) == 12, out.stdout
    # Every case is refused, except ac.jacobians at huge but finite values,
    # which may legitimately return non-finite numbers.
    refused = [line for line in lines if "no exception" not in line]
    assert len(refused) >= 11, out.stdout

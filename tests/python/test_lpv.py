# SPDX-License-Identifier: Apache-2.0
"""The LPV bindings against the published reference cases (LPVTools' grid
analysis and grid synthesis tutorials) and the LTI H-infinity norm against a
frequency sweep computed here with numpy."""
import importlib.util
import math
from pathlib import Path

import numpy as np
import pytest

import aerolpv as a
from conftest import missing_tool

ROOT = Path(__file__).resolve().parents[2]


def delta_commutator():
    p = a.SchedulingParameter("delta", list(np.linspace(-1, 1, 10)))

    def at(r):
        return a.StateSpace(-np.eye(2), np.array([[1.0], [r[0]]]), np.array([[r[0], -1.0]]), np.zeros((1, 1)))

    return a.GriddedLpvSystem.from_function([p], at)


def test_lpv_norm_matches_the_grid_analysis_tutorial():
    r = a.lpv_norm(delta_commutator())
    assert r.ok(), r.full_report()
    assert abs(r.upper_bound - 1.0024) < 0.005
    assert r.lower_bound < 1e-9


def test_hinf_norm_against_a_numpy_frequency_sweep():
    rng = np.random.default_rng(4)
    A = rng.normal(size=(6, 6))
    A -= (1 + np.abs(A).sum(axis=1).max()) * np.eye(6)
    B, C, D = rng.normal(size=(6, 2)), rng.normal(size=(2, 6)), 0.1 * rng.normal(size=(2, 2))
    res = a.hinf_norm(a.StateSpace(A, B, C, D))
    w = np.logspace(-3, 3, 4000)
    sweep = max(np.linalg.svd(C @ np.linalg.solve(1j * x * np.eye(6) - A, B) + D, compute_uv=False)[0] for x in w)
    assert res.stable
    assert sweep <= res.norm * (1 + 1e-9)
    assert res.norm <= sweep * (1 + 1e-3)


def test_rotation_example_design_from_python():
    spec = importlib.util.spec_from_file_location("lpv_rotation_design", ROOT / "examples" / "lpv_rotation_design.py")
    ex = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(ex)
    G, H, channels, result = ex.design()
    assert result.ok(), result.full_report()
    assert abs(result.gamma - 0.9250) < 0.02
    assert result.controller_depends_on_rate
    sim = ex.closed_loop_step(H, channels, result, duration_s=5.0)
    assert sim.status == "completed"
    assert sim.samples_outside_grid == 0 and sim.samples_rate_violation == 0
    assert np.isfinite(np.asarray(sim.outputs)).all()


def test_bad_input_raises_input_error_naming_the_field():
    p = a.SchedulingParameter("q", [0.0, 1.0], "", 2.0, 1.0)
    s = a.StateSpace(np.zeros((1, 1)), np.ones((1, 1)), np.ones((1, 1)), np.zeros((1, 1)))
    with pytest.raises(a.InputError, match="rate_min <= rate_max"):
        a.GriddedLpvSystem([p], [s, s])


def test_lti_connect_matches_a_hand_built_loop():
    # e = r - y, u = 2 e, y = 1/(s+1) u: closed loop 2/(s+3) from r to y.
    G = a.first_order(0.0, 1.0, 1.0, "u", "y")
    K = a.static_gain(np.array([[2.0]]), ["e"], ["u"])
    T = a.connect([G, K], [("e", [("r", 1.0), ("y", -1.0)])], ["r"], ["y"])
    assert np.allclose(T.A, [[-3.0]]) and np.allclose(T.B * T.C, [[2.0]]) and np.allclose(T.D, 0.0)
    W = a.second_order(0.0, 0.0, 4.0, 0.8, 4.0, "a", "b")
    assert abs(a.hinf_norm(W).norm - 1.0 / (2 * 0.2 * math.sqrt(1 - 0.2 ** 2))) < 1e-6


def test_exported_jacobian_grid_as_an_lpv_system(exports, tmp_path):
    e = exports["jacobian-grid"]
    path = tmp_path / "jg.json"
    e.write(str(path))
    rates = [(-0.01, 0.01), (-1.0, 1.0), (-10.0, 10.0)]
    for s in (a.lpv_system_from_export(e, rates), a.read_lpv_system(str(path), rates)):
        na, nv, nh = e.A.shape[:3]
        assert s.num_nodes == na * nv * nh
        assert [p.name for p in s.parameters] == ["alpha", "speed", "altitude"]
        assert s.parameters[1].rate_max == 1.0
        for k in range(s.num_nodes):
            i, j, l = k % na, (k // na) % nv, k // (na * nv)  # alpha fastest
            assert s.active(k) == bool(e.mask[i, j, l])
            if s.active(k):
                assert np.allclose(s.node(k).A, e.A[i, j, l], rtol=0, atol=1e-12)
                assert np.allclose(s.node(k).B, e.B[i, j, l], rtol=0, atol=1e-12)
    # The 747's Jacobian has its altitude mode at (nearly) zero: the analysis
    # reports that, it does not crash or return a NaN.
    r = a.lpv_norm(s)
    assert r.status in ("unstable_node", "bounded", "infeasible")
    assert not math.isnan(r.upper_bound)


def test_options_classes_come_from_the_schema():
    o = a.SynthesisOptions(backoff=0.05, sdp=a.SdpOptions(gap_tolerance=1e-6))
    assert o.backoff == 0.05 and o.sdp.gap_tolerance == 1e-6
    o.sdp.max_iterations = 50  # nested options are edited in place
    assert o.to_dict()["sdp"]["max_iterations"] == 50
    back = a.SynthesisOptions.from_dict(o.to_dict())
    assert back.to_dict() == o.to_dict()
    assert "backoff=0.05" in repr(o)
    for field in ("backoff", "lyapunov_bound", "strictness", "same_basis_for_y", "sdp"):
        assert field in a.SynthesisOptions.__doc__
    with pytest.raises(TypeError, match="unknown option 'bogus'"):
        a.SynthesisOptions(bogus=1)
    with pytest.raises(ValueError, match=r"backoff = -1 is outside \[0, 10\]"):
        o.backoff = -1
    with pytest.raises(ValueError, match=r"sdp.gap_tolerance = 2 must be a number in \(0, 0.5\]"):
        a.SynthesisOptions.from_dict({"sdp": {"gap_tolerance": 2}})
    with pytest.raises(ValueError, match="unknown option"):
        a.LpvNormOptions.from_dict({"strict": 1e-7})


def test_lpv_system_files_read_by_scipy_and_back(tmp_path):
    try:
        import scipy.io as scipy_io
    except ImportError:
        missing_tool("scipy (python3-scipy)", "scripts/setup.sh installs python3-scipy")
    s = delta_commutator()
    a.write_lpv_system(s, str(tmp_path / "d.mat"))
    a.write_lpv_system(s, str(tmp_path / "d.json"))
    m = scipy_io.loadmat(str(tmp_path / "d.mat"))
    assert m["A"].shape == (2, 2, 10) and m["B"].shape == (2, 1, 10)
    for k in range(s.num_nodes):
        np.testing.assert_array_equal(m["A"][:, :, k], s.node(k).A)
        np.testing.assert_array_equal(m["C"][:, :, k], s.node(k).C)
    np.testing.assert_array_equal(m["grid_1"].ravel(), np.linspace(-1, 1, 10))
    assert [str(x[0]) for x in m["parameter_names"].ravel()] == ["delta"]
    assert np.isinf(m["rate_max"]).all()
    for name in ("d.mat", "d.json"):
        back = a.load_lpv_system(str(tmp_path / name))
        assert back.num_nodes == 10
        np.testing.assert_array_equal(back.node(3).B, s.node(3).B)


def test_synthesis_problem_file_from_python():
    p = a.read_synthesis_problem(str(ROOT / "examples" / "lpv" / "rotation_problem.json"))
    assert p.controller == "output_feedback"
    assert p.x_basis == ["1", "cos(rho)", "sin(rho)"]
    assert p.options.backoff == 0.02
    assert p.plant.num_states == 8
    assert [b.name for b in a.parse_basis(["1", "rho^2"], p.plant)] == ["1", "rho^2"]

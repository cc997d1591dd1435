# SPDX-License-Identifier: Apache-2.0
"""The Python API: loading, the model, trim modes, trim map, linearisation, modes,
simulation results and reports."""
import math

import numpy as np
import pytest

import aerolpv
from conftest import PAPER_POINT


def test_package_metadata():
    assert aerolpv.__version__
    assert aerolpv.STATE_NAMES == ("alpha", "q", "speed", "theta", "altitude")
    assert aerolpv.STATE_UNITS == ("rad", "rad/s", "m/s", "rad", "m")
    assert aerolpv.INPUT_NAMES == ("elevator", "stabilizer", "thrust")
    assert set(aerolpv.model_names()) == {"nonlinear", "qlpv-form", "jacobian", "jacobian-grid", "state",
                                          "function"}
    # Every public callable has a docstring.
    for name in dir(aerolpv):
        obj = getattr(aerolpv, name)
        if callable(obj) and not name.startswith("_"):
            assert obj.__doc__, name


def test_aircraft_params_are_read_only(aircraft):
    p = aircraft.params
    assert 3e5 < p.mass_kg < 3.2e5 and p.engines == 4
    with pytest.raises(AttributeError):
        p.mass_kg = 1.0
    with pytest.raises(AttributeError):
        aircraft.limits.elevator_max_rad = 0.0
    assert aircraft.limits.stabilizer_max_deg == pytest.approx(3.0)
    assert "mass_kg" in p.to_dict() and "elevator_max_deg" in aircraft.limits.to_dict()


def test_load_overrides():
    heavy = aerolpv.load_b747(mass_kg=3.3e5, iyy_kg_m2=5e7, xcg_mac=0.3)
    assert heavy.params.mass_kg == 3.3e5 and heavy.params.iyy_kg_m2 == 5e7 and heavy.params.xcg_mac == 0.3
    base = aerolpv.load_b747()
    t1 = aerolpv.trim_level_flight(base, **PAPER_POINT)
    t2 = aerolpv.trim_level_flight(heavy, **PAPER_POINT)
    assert t2.thrust_n != t1.thrust_n


def test_derivatives_zero_at_trim_and_jacobian_matches_differences(aircraft, paper_trim):
    x, u = paper_trim.x, paper_trim.u
    xdot = aircraft.derivatives(x, u)
    assert xdot.shape == (5,)
    assert np.max(np.abs(xdot)) < 1e-12
    xd, A, B = aircraft.jacobians(x, u)
    assert A.shape == (5, 5) and B.shape == (5, 3)
    np.testing.assert_allclose(xd, xdot, atol=1e-15)
    # Central differences, step relative to each component's size.
    for j in range(5):
        h = 1e-6 * max(1.0, abs(x[j]))
        e = np.zeros(5)
        e[j] = h
        fd = (aircraft.derivatives(x + e, u) - aircraft.derivatives(x - e, u)) / (2 * h)
        np.testing.assert_allclose(A[:, j], fd, rtol=1e-5, atol=1e-7 * max(1.0, np.abs(A[:, j]).max()))
    for j in range(3):
        h = 1e-6 * max(1.0, abs(u[j]))
        e = np.zeros(3)
        e[j] = h
        fd = (aircraft.derivatives(x, u + e) - aircraft.derivatives(x, u - e)) / (2 * h)
        np.testing.assert_allclose(B[:, j], fd, rtol=1e-5, atol=1e-7 * max(1e-9, np.abs(B[:, j]).max()))


def test_aero_choice(aircraft, paper_trim):
    x, u = paper_trim.x, paper_trim.u
    reduced = aircraft.derivatives(x, u, aero="reduced")
    complete = aircraft.derivatives(x, u, aero="complete")
    assert not np.allclose(reduced, complete)
    opts = aerolpv.AeroOptions("complete", cruise_drag_correction=True)
    assert opts.model == "complete" and opts.to_dict()["cruise_drag_correction"]
    np.testing.assert_array_equal(aircraft.derivatives(x, u, aero=aerolpv.AeroOptions("complete")), complete)
    assert np.all(np.isfinite(aircraft.derivatives(x, u, aero=opts)))
    q = aircraft.flight_quantities(x, u)
    # n_z = L / (m g): just below 1 in level flight (the thrust carries a little weight).
    assert 0.6 < q["mach"] < 0.7 and q["load_factor"] == pytest.approx(1.0, abs=0.01)


def test_trim_result_object(paper_trim):
    t = paper_trim
    assert t.mode == "paper" and t.converged and t.acceptable
    assert t.alpha_deg == pytest.approx(2.29) and t.theta_deg == pytest.approx(2.29)
    assert t.x.shape == (5,) and t.u.shape == (3,)
    assert t.elevator_deg == pytest.approx(math.degrees(t.u[0]))
    assert t.residual_norm < 1e-10 and t.violations == []
    d = t.to_dict()
    assert d["acceptable"] is True and d["thrust_n"] == pytest.approx(t.thrust_n)
    assert "paper trim" in str(t) and "\n" not in str(t)
    assert "Trim report" in repr(t) and repr(t).count("\n") > 5
    assert t.brief_report() == str(t) and t.full_report() == repr(t)


def test_every_trim_mode(aircraft):
    infos = aerolpv.trim_mode_infos()
    assert [i["name"] for i in infos] == ["paper", "conventional", "climb", "pull-up", "at-alpha"]
    conv = aerolpv.trim_conventional(aircraft, 203.0, 7000.0)
    assert conv.mode == "conventional" and conv.converged and conv.fixed_effector == "elevator"
    assert abs(conv.elevator_deg) < 1e-12
    climb = aerolpv.trim_climb(aircraft, 203.0, 7000.0, gamma_deg=2.0, fixed="stabilizer", fixed_value_deg=1.0)
    assert climb.mode == "climb" and climb.converged
    assert climb.climb_rate_m_s == pytest.approx(203.0 * math.sin(math.radians(2.0)), rel=1e-9)
    assert climb.stabilizer_deg == pytest.approx(1.0)
    pull = aerolpv.trim_pull_up(aircraft, 203.0, 7000.0, load_factor=1.3)
    assert pull.mode == "pull-up" and pull.converged and pull.load_factor == pytest.approx(1.3)
    assert pull.q_deg_s > 0
    via = aerolpv.trim(aircraft, mode="pull-up", speed_m_s=203.0, altitude_m=7000.0, load_factor=1.3)
    assert via.q_deg_s == pytest.approx(pull.q_deg_s, rel=1e-9)
    via_q = aerolpv.trim(aircraft, mode="pushover", speed_m_s=203.0, altitude_m=7000.0,
                         pitch_rate_deg_s=-0.5)
    assert via_q.q_deg_s == pytest.approx(-0.5, rel=1e-9)
    warm = aerolpv.trim_level_flight(aircraft, 2.4, 203.0, 7000.0,
                                     options=aerolpv.TrimOptions(initial_guess=conv.u, max_iterations=30))
    assert warm.converged


def test_unacceptable_trim_is_reported_not_raised(aircraft):
    t = aerolpv.trim_level_flight(aircraft, 10.0, 250.0, 7000.0)
    assert not t.acceptable
    assert t.violations and t.violations[0].limit
    assert "above" in str(t.violations[0]) or "below" in str(t.violations[0])


def test_trim_function(aircraft):
    v = aerolpv.trim_function(aircraft, **PAPER_POINT)
    assert v.trim.acceptable and v.derivatives_valid
    np.testing.assert_allclose(v.dw_dz, [[0, 0, 0], [1, 0, 0]], atol=1e-15)  # eq. (32)
    assert v.du_dz.shape == (3, 3) and v.u_eq.shape == (3,)


def test_trim_map(aircraft):
    m = aerolpv.compute_trim_map(aircraft, alpha_deg=np.arange(0.0, 6.01, 1.0),
                                 speed_m_s=np.arange(180.0, 230.1, 10.0), altitude_m=[7000.0, 9000.0])
    assert m.shape == (7, 6, 2)
    for arr in (m.reason, m.acceptable, m.elevator_deg, m.thrust_n):
        assert arr.shape == (7, 6, 2)
    assert m.acceptable.sum() == m.acceptable_count > 0
    assert set(m.reason_counts) == set(aerolpv.TRIM_MAP_REASONS)
    assert sum(m.reason_counts.values()) == 7 * 6 * 2
    names = np.array(aerolpv.TRIM_MAP_REASONS)
    np.testing.assert_array_equal(names[m.reason] == "acceptable", m.acceptable)
    # One point against a direct trim.
    ia, iv = 2, 2
    direct = aerolpv.trim_level_flight(aircraft, m.alpha_deg[ia], m.speed_m_s[iv], 7000.0)
    assert m.acceptable[ia, iv, 0] == direct.acceptable
    assert m.elevator_deg[ia, iv, 0] == pytest.approx(direct.elevator_deg, abs=1e-8)
    assert 0.0 < m.acceptable_fraction() <= 1.0 and m.acceptable_fraction(altitude_index=1) >= 0.0
    assert "trim map" in str(m) and m.to_dict(with_points=True)


def test_linearisation_and_modes(aircraft, paper_trim):
    lin = aerolpv.linearize_at_trim(aircraft, **PAPER_POINT)
    assert lin.trim.acceptable and lin.is_equilibrium(aircraft)
    _, A, B = aircraft.jacobians(paper_trim.x, paper_trim.u)
    np.testing.assert_allclose(lin.A, A, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(lin.B, B, rtol=1e-12, atol=1e-15)
    assert lin.state_names == aerolpv.STATE_NAMES
    modes = lin.modes()
    sp, ph, hm = modes.short_period, modes.phugoid, modes.height
    assert sp.oscillatory and ph.oscillatory and not hm.oscillatory
    assert sp.natural_frequency_rad_s > 5 * ph.natural_frequency_rad_s
    assert sp.eigenvalues.dtype == np.complex128 and modes.eigenvalues.shape == (5,)
    np.testing.assert_allclose(np.sort_complex(modes.eigenvalues), np.sort_complex(np.linalg.eigvals(lin.A)),
                               rtol=1e-8, atol=1e-12)
    np.testing.assert_allclose(modes.participation.sum(axis=0), 1.0, atol=1e-12)
    assert set(modes.to_dict()) >= {"short_period", "phugoid", "height"}
    free = aerolpv.linearize(aircraft, paper_trim.x + np.array([0.01, 0, 0, 0, 0]), paper_trim.u)
    assert np.linalg.norm(free.xdot0) > 1e-4  # not an equilibrium: the affine term is kept
    direct = aerolpv.analyze_modes(lin.A)
    assert direct.short_period.damping_ratio == pytest.approx(sp.damping_ratio)


def test_simulation_result(paper_trim):
    r = aerolpv.simulate("nonlinear", **PAPER_POINT, inputs=["elevator=step:2:-0.5"], duration_s=20, rate_hz=10)
    assert r.completed and r.summary.status == "completed"
    assert r.t.shape == (201,) and r.x.shape == (201, 5) and r.u.shape == (201, 3)
    assert not r.x.flags.writeable  # a read-only view of the C++ result
    np.testing.assert_allclose(r.alpha_deg, np.degrees(r.x[:, 0]))
    np.testing.assert_allclose(r.q_deg_s, np.degrees(r.x[:, 1]))
    np.testing.assert_allclose(r.speed_m_s, r.x[:, 2])
    np.testing.assert_allclose(r.theta_deg, np.degrees(r.x[:, 3]))
    np.testing.assert_allclose(r.altitude_m, r.x[:, 4])
    assert r.elevator_deg[0] == pytest.approx(paper_trim.elevator_deg)
    assert r.elevator_deg[-1] == pytest.approx(paper_trim.elevator_deg - 0.5)
    assert r.thrust_n[-1] == pytest.approx(paper_trim.thrust_n)
    np.testing.assert_allclose(r.x[0], paper_trim.x)
    assert r.summary.rhs_evaluations > 0 and r.summary.segments == 2
    assert r.trim.acceptable and len(r) == 201
    d = r.to_dict()
    assert d["summary"]["status"] == "completed" and d["x"].shape == (201, 5)
    assert "completed" in str(r.summary) and "\n" in repr(r.summary)


def test_simulation_csv(tmp_path):
    r = aerolpv.simulate(duration_s=5, inputs="thrust=step:1:10000")
    path = tmp_path / "run.csv"
    r.to_csv(str(path))
    data = np.genfromtxt(path, delimiter=",", names=True)
    np.testing.assert_allclose(data["alpha_deg"], r.alpha_deg, rtol=1e-15)
    np.testing.assert_allclose(data["thrust_n"], r.thrust_n, rtol=1e-15)


def test_input_signals():
    s = aerolpv.parse_input_specs(["stabilizer=pulses:2-5:+0.5,12-15:-0.5", "thrust=step:2:40000"])
    assert s.discontinuities(0, 60) == [2.0, 5.0, 12.0, 15.0]
    np.testing.assert_allclose(s.increment_at(3.0), [0.0, math.radians(0.5), 40000.0])
    np.testing.assert_allclose(s.increment_left_of(2.0), [0.0, 0.0, 0.0])
    inc = s.increments(np.array([0.0, 2.0, 13.0]))
    assert inc.shape == (3, 3) and inc[2, 1] == pytest.approx(math.radians(-0.5))
    r = aerolpv.simulate(inputs=s, duration_s=3)
    assert r.completed


def test_simulate_model_from_any_state(aircraft, paper_trim):
    model = aerolpv.nonlinear_model(aircraft)
    assert isinstance(model, aerolpv.DynamicModel) and model.name == "nonlinear"
    np.testing.assert_allclose(model.derivatives(0.0, paper_trim.x, paper_trim.u),
                               aircraft.derivatives(paper_trim.x, paper_trim.u))
    x0 = paper_trim.x.copy()
    x0[1] = math.radians(0.5)
    r = aerolpv.simulate_model(model, x0, paper_trim.u, duration_s=5, aircraft=aircraft)
    assert r.completed and r.q_deg_s[0] == pytest.approx(0.5)
    assert r.trim is None


def test_error_index_of_identical_runs_is_zero():
    a = aerolpv.simulate(duration_s=10, inputs=["elevator=step:2:-0.5"])
    j = aerolpv.error_index(a, a)
    assert j.sum == 0.0 and j.coverage == 1.0 and j.J.shape == (5,)
    assert aerolpv.ErrorIndex.names == ("alpha", "speed", "altitude", "theta", "q")
    j2 = aerolpv.error_index((a.t, a.x), (a.t, a.x + 1e-3))
    assert j2.sum > 0


def test_docs_cover_the_public_api():
    """docs/python.md names every public function, class and constant."""
    from pathlib import Path

    text = (Path(__file__).resolve().parents[2] / "docs" / "python.md").read_text()
    missing = [name for name in dir(aerolpv) if not name.startswith("_") and name not in ("plot",)
               and f"{name}" not in text]
    assert not missing, missing


def test_bundled_data_fallback(monkeypatch):
    """Without $AEROLPV_DATA_DIR and with no data found by the library (an
    installed package whose source tree is gone), load_b747 uses the copy of
    the data installed inside the package."""
    from pathlib import Path

    source_data = Path(__file__).resolve().parents[2] / "data"

    def nothing_found():
        raise aerolpv.DataError("no data (simulated)")

    monkeypatch.delenv("AEROLPV_DATA_DIR", raising=False)
    monkeypatch.setattr(aerolpv, "default_data_dir", nothing_found)
    monkeypatch.setattr(aerolpv, "_BUNDLED_DATA_DIR", source_data)
    ac = aerolpv.load_b747()
    assert Path(ac.data_dir).resolve() == (source_data / "b747").resolve()
    monkeypatch.setattr(aerolpv, "_BUNDLED_DATA_DIR", Path("/nonexistent"))
    with pytest.raises(aerolpv.DataError, match="simulated"):
        aerolpv.load_b747()


def test_stability_derivatives_dict_and_switches(aircraft):
    d = aerolpv.stability_derivatives(aircraft, mode="conventional", mach=0.65, altitude_m=6096.0,
                                      aero="complete")
    assert d["point"]["mach"] == pytest.approx(0.65)
    assert d["nondimensional"]["Cm"]["alpha"] < 0.0
    assert set(d["dimensional"]["body"]) >= {"Xu", "Xw", "Zu", "Zw", "Zwdot", "Zq", "Mu", "Mw", "Mwdot", "Mq"}
    assert d["four_state"]["short_period"]["oscillatory"]
    opts = aerolpv.AeroOptions("complete")
    opts.load_factor_terms = False
    assert opts.to_dict()["load_factor_terms"] is False
    lin = aerolpv.linearize_at_trim(aircraft, mode="conventional", mach=0.65, altitude_m=6096.0, aero="complete")
    assert lin.trim.mode == "conventional"
    with pytest.raises(aerolpv.InputError):
        aerolpv.stability_derivatives(aircraft, mode="pull-up", speed_m_s=203.0, altitude_m=7000.0)
    with pytest.raises(aerolpv.InputError):
        aerolpv.stability_derivatives(aircraft, alpha_deg=2.29, speed_m_s=203.0, mach=0.6)


def test_aero_options_schema_class_interpolation_and_breakpoints(aircraft):
    # The class comes from AeroOptions::Serialize: every field, keyword or
    # positional model, validation naming the allowed values.
    o = aerolpv.AeroOptions(model="complete", interpolation="monotone-cubic", load_factor_terms=False)
    assert o.to_dict()["interpolation"] == "monotone-cubic"
    assert "interpolation='monotone-cubic'" in repr(o)
    assert aerolpv.AeroOptions.from_dict(o.to_dict()).to_dict() == o.to_dict()
    with pytest.raises(ValueError, match="monotone-cubic"):
        aerolpv.AeroOptions(interpolation="spline")
    with pytest.raises(TypeError, match="unknown option"):
        aerolpv.AeroOptions("complete", interpolatoin="linear")
    c = aerolpv.AeroOptions.cr2144_configuration()
    assert (c.model, c.cruise_drag_correction, c.cm_mach_correction, c.cm_mach_slope_correction,
            c.load_factor_terms) == ("complete", True, True, True, False)

    # On the Mach 0.80 breakpoint (40,000 ft): linear names the Mach tables,
    # the cubic does not, and its A is continuous across the breakpoint.
    lin = aerolpv.linearize_at_trim(aircraft, mode="conventional", mach=0.8, altitude_m=12192.0,
                                    aero=aerolpv.AeroOptions("complete"))
    assert ("cl_basic", "mach") in [(t, a) for t, a, _ in lin.on_breakpoints]
    cub = aerolpv.linearize_at_trim(aircraft, mode="conventional", mach=0.8, altitude_m=12192.0,
                                    aero=aerolpv.AeroOptions("complete", interpolation="monotone-cubic"))
    assert "mach" not in [a for _, a, _ in cub.on_breakpoints]
    d = aerolpv.stability_derivatives(aircraft, mode="conventional", mach=0.8, altitude_m=12192.0, aero="complete")
    assert any(h["axis"] == "mach" for h in d["on_breakpoints"])

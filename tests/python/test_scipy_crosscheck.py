# SPDX-License-Identifier: Apache-2.0
"""Independent cross-checks against scipy.

1. The package's right-hand side `Aircraft.derivatives`, integrated by
   scipy.integrate.solve_ivp (DOP853, rtol 1e-11, atol 1e-12) with the paper's
   piecewise inputs rebuilt here from Table 1 (integration restarted at every
   input discontinuity), against the C++ simulator (DOPRI5 at rtol 1e-12) at
   the paper's deflections 1, 2 and 3. Agreement achieved over 60 s at the 10 Hz
   samples (worst of the three deflections, see docs/python.md): alpha 5e-9 deg,
   q 1.1e-8 deg/s, theta 5.4e-8 deg, V 1.5e-7 m/s, h 5.1e-6 m; the test allows
   2e-7 deg (alpha, theta), 2e-7 deg/s, 1e-6 m/s and 2e-5 m.
2. One Function Substitution LP (the paper's eq. 13/33 per-point problem)
   solved by scipy.optimize.linprog(method="highs") against decompose_point
   (COIN-OR CLP) and the closed form: eps and f agree to 1e-8.
"""
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import linprog

import aerolpv
from conftest import PAPER_POINT

DEG = math.pi / 180.0

# The paper's Table 1, written independently of the spec parser: increments
# (elevator rad, stabilizer rad, thrust N) as functions of time, and their
# discontinuities.
DEFLECTIONS = {
    1: (["elevator=step:2:-0.5"], lambda t: np.array([-0.5 * DEG if t >= 2 else 0.0, 0.0, 0.0]), [2.0]),
    2: (["stabilizer=pulses:2-5:+0.5,12-15:-0.5"],
        lambda t: np.array([0.0, 0.5 * DEG if 2 <= t < 5 else (-0.5 * DEG if 12 <= t < 15 else 0.0), 0.0]),
        [2.0, 5.0, 12.0, 15.0]),
    3: (["thrust=step:2:40000"], lambda t: np.array([0.0, 0.0, 40000.0 if t >= 2 else 0.0]), [2.0]),
}

# Tolerances asserted (what is achieved is 4x to 40x smaller; docs/python.md).
TOL = {"alpha_deg": 2e-7, "q_deg_s": 2e-7, "speed_m_s": 1e-6, "theta_deg": 2e-7, "altitude_m": 2e-5}


def scipy_run(aircraft, x0, u_trim, increment, breaks, t_eval, duration):
    edges = [0.0] + list(breaks) + [duration]
    xs, ts = [], []
    y = np.array(x0, dtype=float)
    for t0, t1 in zip(edges[:-1], edges[1:]):
        u = u_trim + increment(0.5 * (t0 + t1))  # constant on [t0, t1)
        sel = t_eval[(t_eval >= t0) & (t_eval <= t1)]
        sol = solve_ivp(lambda t, x: aircraft.derivatives(x, u), (t0, t1), y, method="DOP853",
                        rtol=1e-11, atol=1e-12, t_eval=sel)
        assert sol.success, sol.message
        keep = sol.t < t1 if t1 < duration else np.ones_like(sol.t, dtype=bool)
        ts.append(sol.t[keep])
        xs.append(sol.y.T[keep])
        y = sol.y[:, -1] if sol.t.size and sol.t[-1] == t1 else solve_ivp(
            lambda t, x: aircraft.derivatives(x, u), (t0, t1), y, method="DOP853", rtol=1e-11, atol=1e-12).y[:, -1]
    return np.concatenate(ts), np.vstack(xs)


@pytest.mark.parametrize("deflection", [1, 2, 3])
def test_simulator_matches_scipy_dop853(aircraft, deflection):
    specs, increment, breaks = DEFLECTIONS[deflection]
    duration = 60.0
    run = aerolpv.simulate("nonlinear", **PAPER_POINT, inputs=specs, duration_s=duration, rate_hz=10,
                           rtol=1e-12, atol=1e-12, aircraft=aircraft)
    assert run.completed
    t, x = scipy_run(aircraft, run.trim.x, run.trim.u, increment, breaks, run.t, duration)
    np.testing.assert_array_equal(t, run.t)
    # The simulator applied the same inputs (right-continuous at the edges).
    expected_u = np.array([run.trim.u + increment(tk) for tk in run.t])
    np.testing.assert_allclose(run.u, expected_u, rtol=0, atol=1e-9)
    errors = {
        "alpha_deg": np.abs(run.alpha_deg - np.degrees(x[:, 0])).max(),
        "q_deg_s": np.abs(run.q_deg_s - np.degrees(x[:, 1])).max(),
        "speed_m_s": np.abs(run.speed_m_s - x[:, 2]).max(),
        "theta_deg": np.abs(run.theta_deg - np.degrees(x[:, 3])).max(),
        "altitude_m": np.abs(run.altitude_m - x[:, 4]).max(),
    }
    print(f"deflection {deflection}: max |C++ - scipy| over 60 s:",
          ", ".join(f"{k} {v:.2e}" for k, v in errors.items()))
    for k, v in errors.items():
        assert v < TOL[k], (k, v)
    # The response is not trivial (so the agreement means something).
    assert np.ptp(run.alpha_deg) > 0.05 or np.ptp(run.speed_m_s) > 0.5


def _scipy_point_lp(eta, F, f_eq, gamma, scales):
    """min eps s.t. sum f_i eta_i = F, |f_i - f_eq_i| <= gamma |f_eq_i| + eps, eps >= 0,
    solved in the scaled variables x_i = f_i s_i (the same problem)."""
    n = len(eta)
    w = gamma * np.abs(f_eq)
    A_ub, b_ub = [], []
    for i in range(n):
        row = np.zeros(n + 1)
        row[i], row[n] = 1.0, -1.0
        A_ub.append(row)
        b_ub.append(f_eq[i] + w[i])
        row = np.zeros(n + 1)
        row[i], row[n] = -1.0, -1.0
        A_ub.append(row)
        b_ub.append(-(f_eq[i] - w[i]))
    D = np.diag(np.r_[1.0 / np.asarray(scales), 1.0])
    sol = linprog(np.r_[np.zeros(n), 1.0], A_ub=np.array(A_ub) @ D, b_ub=b_ub,
                  A_eq=np.array([np.r_[eta, 0.0]]) @ D, b_eq=[F],
                  bounds=[(None, None)] * n + [(0.0, None)], method="highs",
                  options={"primal_feasibility_tolerance": 1e-10, "dual_feasibility_tolerance": 1e-10})
    assert sol.status == 0, sol.message
    return sol.x[:n] / np.asarray(scales), sol.x[n]


def test_function_substitution_lp_matches_scipy_highs(function_model):
    """One LP of the decomposition: the q' row of F at (alpha 5 deg, 180 m/s, 8000 m)."""
    fm = function_model
    z = (5.0, 180.0, 8000.0)
    eta = np.array([math.radians(z[0]), z[1], z[2]]) - fm.z_eq
    row = aerolpv.STATE_NAMES.index("q")
    F = fm.nonlinear_part(*z)[row]
    f_eq = fm.nonlinear_part_jacobian(2.29, 203.0, 7000.0)[row]
    gamma, scales = 0.1, [0.1, 50.0, 3000.0]
    ours = aerolpv.decompose_point(eta, F, f_eq, gamma=gamma, scales=scales)
    closed = aerolpv.decompose_point_closed_form(eta, F, f_eq, gamma=gamma, scales=scales)
    f_sp, eps_sp = _scipy_point_lp(eta, F, f_eq, gamma, scales)
    assert ours.status == "Optimal" and ours.is_solution
    assert ours.eps > 0  # the band alone cannot meet F: the optimum is unique
    tol = 1e-8 * max(1.0, abs(eps_sp))
    assert abs(ours.eps - eps_sp) <= tol, (ours.eps, eps_sp)
    assert abs(closed.eps - eps_sp) <= tol
    np.testing.assert_allclose(ours.f, f_sp, rtol=1e-8, atol=1e-8 * np.abs(f_sp).max())
    assert abs(ours.f @ eta - F) <= 1e-9 * (1 + abs(F)) and abs(f_sp @ eta - F) <= 1e-9 * (1 + abs(F))
    print(f"LP: eps CLP {ours.eps:.17g}, HiGHS {eps_sp:.17g}, closed form {closed.eps:.17g}; "
          f"max |f_CLP - f_HiGHS| = {np.abs(ours.f - f_sp).max():.2e}")


def test_decomposition_grid_lps_match_scipy(function_model):
    """Every row of a few stored grid points: the LP slack equals scipy's optimum."""
    d = function_model.decomposition
    rng = np.random.default_rng(1)
    alpha = np.radians(d.alpha_deg)
    # The LP was solved in eta_i / s_i when `normalized` (eps in the units of F).
    s = np.asarray(d.scales) if d.normalized else np.ones(3)
    lp_scales = np.ones(3) if d.normalized else np.array([0.1, 50.0, 3000.0])
    checked = 0
    for _ in range(8):
        i, j, k = (rng.integers(n) for n in d.shape)
        eta = np.array([alpha[i], d.speed_m_s[j], d.altitude_m[k]]) - d.z_eq
        if np.any(np.abs(eta / [0.1, 50, 3000]) <= 1e-12):
            continue  # held components: the stored LP is over the others only
        for r in (0, 1, 2):
            f_sp, eps_sp = _scipy_point_lp(eta / s, d.F[i, j, k, r], d.f_eq[r] * s, d.gamma, lp_scales)
            assert abs(d.eps[i, j, k, r] - eps_sp) <= 1e-8 * max(1.0, eps_sp), (i, j, k, r)
            if eps_sp > 1e-12:  # unique optimum: the coefficients agree too
                np.testing.assert_allclose(d.f[i, j, k, r], f_sp / s, rtol=1e-8, atol=1e-10 * np.abs(f_sp / s).max())
            checked += 1
    assert checked >= 3

# SPDX-License-Identifier: Apache-2.0
"""The three quasi-LPV builders from Python, and the paper's claims they reproduce."""
import functools
import math

import numpy as np
import pytest

import aerolpv
from conftest import PAPER_POINT


def test_jacobian_model_linearises_at_the_trim(aircraft, paper_trim):
    model = aerolpv.jacobian_model(aircraft)
    assert isinstance(model, aerolpv.JacobianModel) and model.name == "jacobian"
    lin = model.linearization_at(**PAPER_POINT)
    ref = aerolpv.linearize_at_trim(aircraft, **PAPER_POINT)
    np.testing.assert_allclose(lin.A, ref.A, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(lin.B, ref.B, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(lin.u_eq, paper_trim.u, rtol=1e-9)
    # At the trim the model equals the nonlinear model.
    np.testing.assert_allclose(model.derivatives(0.0, paper_trim.x, paper_trim.u),
                               aircraft.derivatives(paper_trim.x, paper_trim.u), atol=1e-10)


def test_gridded_jacobian(aircraft):
    grid, summary = aerolpv.build_gridded_lpv_model(aircraft, alpha_deg=[1.0, 2.29, 4.0],
                                                    speed_m_s=[190.0, 203.0, 215.0], altitude_m=[7000.0])
    assert grid.shape == (3, 3, 1) and grid.A.shape == (3, 3, 1, 5, 5) and summary.points == 9
    ref = aerolpv.linearize_at_trim(aircraft, **PAPER_POINT)
    np.testing.assert_allclose(grid.A[1, 1, 0], ref.A, rtol=1e-9, atol=1e-12)
    assert grid.acceptable[1, 1, 0]
    model = aerolpv.jacobian_grid_model(grid)
    assert model.name == "jacobian-grid"


def test_state_transformation_blocks(aircraft):
    model = aerolpv.state_transformation_model(aircraft)
    m = model.matrices_at(**PAPER_POINT)
    np.testing.assert_allclose(m.trim.dw_dz, [[0, 0, 0], [1, 0, 0]], atol=1e-15)  # eq. (32)
    assert m.a12.shape == (3, 2) and m.a22.shape == (2, 2) and m.b1.shape == (3, 3) and m.b2.shape == (2, 3)
    np.testing.assert_allclose(m.a22_transformed, m.a22 - m.trim.dw_dz @ m.a12)
    ref = aerolpv.linearize_at_trim(aircraft, **PAPER_POINT)
    z, w = [0, 2, 4], [1, 3]
    np.testing.assert_allclose(m.a12, ref.A[np.ix_(z, w)], rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(m.b2, ref.B[w, :], rtol=1e-9, atol=1e-12)


def test_function_substitution(function_model):
    fm = function_model
    assert isinstance(fm, aerolpv.FunctionSubstitutionModel) and fm.summary.ok
    d = fm.decomposition
    assert d.f.shape == d.shape + (5, 3) and d.F.shape == d.shape + (5,)
    assert np.nanmax(d.equality_residual) < 1e-9 * (1 + np.abs(d.F).max())
    # The decomposition reproduces F at every grid point: sum_i f_i eta_i = F.
    alpha = np.radians(d.alpha_deg)
    eta = np.stack(np.meshgrid(alpha - d.z_eq[0], d.speed_m_s - d.z_eq[1], d.altitude_m - d.z_eq[2],
                               indexing="ij"), axis=-1)
    np.testing.assert_allclose(np.einsum("ijkrc,ijkc->ijkr", d.f, eta), d.F, atol=1e-9 * (1 + np.abs(d.F).max()))
    names = np.array(aerolpv.LP_STATUS_NAMES)
    assert set(names[d.status].ravel()) <= {"Optimal", "Degenerate"}
    assert d.degenerate.sum() == 1  # the trim point
    # A(z) at the trim point: the columns alpha, V, h are f_eq (the linearisation).
    A, B, clamped = fm.matrices(**PAPER_POINT)
    assert not clamped
    np.testing.assert_allclose(A[:, [0, 2, 4]], d.f_eq, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(fm.nonlinear_part(**PAPER_POINT), 0.0, atol=1e-10)
    np.testing.assert_allclose(fm.nonlinear_part_jacobian(**PAPER_POINT), d.f_eq, rtol=1e-12, atol=1e-15)
    f, _ = d.interpolate(**PAPER_POINT)
    np.testing.assert_allclose(f, d.f_eq, rtol=1e-12, atol=1e-15)


def test_make_model_options_and_errors(aircraft):
    m = aerolpv.make_model("function", aircraft, gamma=0.2, trim_alpha_deg=2.29,
                           function_grid=dict(alpha_deg=[0.0, 2.0, 4.0], speed_m_s=[190.0, 210.0],
                                              altitude_m=[6000.0, 8000.0]))
    assert m.decomposition.gamma == 0.2 and m.decomposition.shape == (4, 3, 3)  # trim point inserted
    # An unknown keyword is a TypeError listing the ModelFactoryOptions fields.
    with pytest.raises(TypeError, match="unknown option 'gama' .*known: trim_alpha_deg"):
        aerolpv.make_model("function", aircraft, gama=0.2)
    with pytest.raises(ValueError, match="allowed models are"):
        aerolpv.make_model("lpv", aircraft)
    with pytest.raises(ValueError, match="stop"):
        aerolpv.make_model("jacobian", aircraft, trim_failure_policy="halt")


@functools.lru_cache(maxsize=None)
def paper_error_sums(deflection):
    """Sum J of the Jacobian, State and Function models against the nonlinear
    run for one of the paper's deflections (shared by the two tests below)."""
    inputs = aerolpv.PAPER_DEFLECTIONS[deflection]
    runs = {name: aerolpv.simulate(name, **PAPER_POINT, inputs=inputs, duration_s=60)
            for name in ("nonlinear", "jacobian", "state", "function")}
    assert all(r.completed for r in runs.values())
    return {name: aerolpv.error_index(runs["nonlinear"], runs[name]).sum for name in ("jacobian", "state", "function")}


@pytest.mark.parametrize("deflection, ratio", [(1, 10.0), (3, 2.0)])
def test_paper_claims_inside_the_trim_map(deflection, ratio):
    """State and Jacobian models are nearly equal and closer to the nonlinear model
    than Function Substitution (the paper's Table 3, deflections 1 and 3; the
    paper's ratio is about 100, ours is about 170 for deflection 1 and 3 for
    deflection 3: see docs/python.md). Regression floors; the paper's claim
    itself is the next test."""
    j = paper_error_sums(deflection)
    assert j["jacobian"] == pytest.approx(j["state"], rel=1e-3)
    assert j["function"] > ratio * j["state"]


@pytest.mark.parametrize("deflection", [
    1,
    pytest.param(3, marks=pytest.mark.xfail(
        strict=True, reason="KNOWN FAILURE of the paper's claim for deflection 3 (thrust step): Function "
        "Substitution is only ~0.5 decades worse than State/Jacobian here (J 1.05e-3 vs 3.15e-4), not the "
        "paper's ~2 (docs/reproduction.md, claim 2: partly holds)")),
])
def test_paper_claim_state_two_decades_closer_than_function(deflection):
    """The paper's claim 2 (Section 6, Table 3): State Transformation and Jacobian
    are about two orders of magnitude closer to the nonlinear model than
    Function Substitution for deflections 1 and 3 -- with the reproduction's
    criterion (docs/reproduction.md): a gap of 1 to 3 decades in sum J."""
    j = paper_error_sums(deflection)
    gap = math.log10(j["function"] / j["state"])
    assert 1.0 <= gap <= 3.0, f"gap {gap:.2f} decades"

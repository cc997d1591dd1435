// SPDX-License-Identifier: Apache-2.0
// Property tests of the nonlinear model and its trim (rapidcheck):
//  * the exact AD Jacobians equal central finite differences at random
//    points of the flight envelope (both aero models);
//  * every trim that trim_level_flight calls acceptable (or just converged)
//    is an equilibrium: the scaled residual at the returned (x, u) is below
//    1e-9 g, and it is level flight (q = 0, theta = alpha).
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "aerolpv/atmosphere/isa.h"
#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/linear/jacobian.h"
#include "aerolpv/model/longitudinal_dynamics.h"
#include "aerolpv/trim/trim.h"
#include "property/property_generators.h"
#include "test_utilities/b747.h"
#include "test_utilities/central_difference.h"

namespace aerolpv {
namespace {

using property::uniform;
using units::kDegToRad;

/// A random state and input inside the data (alpha, Mach, altitude) and
/// the control limits; q and theta of a manoeuvre.
rc::Gen<std::pair<StateVectord, InputVectord>> envelope_point() {
  return rc::gen::apply(
      [](double alpha_deg, double q_deg_s, double mach_frac, double theta_deg, double h, double de,
         double sig, double thrust) {
        const double a = isa(h).speed_of_sound_m_s;
        StateVectord x;
        x << alpha_deg * kDegToRad, q_deg_s * kDegToRad, (0.2 + 0.7 * mach_frac) * a,
            theta_deg * kDegToRad, h;
        InputVectord u;
        u << de * kDegToRad, sig * kDegToRad, thrust;
        return std::pair{x, u};
      },
      uniform(-4, 14), uniform(-5, 5), uniform(0, 1), uniform(-10, 20), uniform(500, 11500),
      uniform(-20, 12), uniform(-11, 2.5), uniform(5000, 190000));
}

/// f(x + s e_k) for a state (k < 5) or input (k >= 5) direction.
StateVectord shifted(const Aircraft& ac, const AeroOptions& o, const StateVectord& x, const InputVectord& u,
                     int k, double s) {
  StateVectord xs = x;
  InputVectord us = u;
  if (k < kNumStates) {
    xs(k) += s;
  } else {
    us(k - kNumStates) += s;
  }
  return longitudinal_derivatives<double>(ac, o, xs, us);
}

/// Second-order one-sided difference (-3 f(0) + 4 f(h) - f(2 h)) / (2 h);
/// backward for h < 0. Error O(h^2).
StateVectord one_sided(const Aircraft& ac, const AeroOptions& o, const StateVectord& x,
                       const InputVectord& u, int k, double h) {
  return (-3.0 * shifted(ac, o, x, u, k, 0.0) + 4.0 * shifted(ac, o, x, u, k, h) - shifted(ac, o, x, u, k, 2 * h)) /
         (2 * h);
}

/// Richardson extrapolation of the central differences at h and h/2:
/// (4 D(h/2) - D(h)) / 3, error O(h^4).
StateVectord richardson(const Aircraft& ac, const AeroOptions& o, const StateVectord& x, const InputVectord& u,
                        int k, double h) {
  return (4.0 * test::central_difference(ac, o, x, u, k, h / 2) - test::central_difference(ac, o, x, u, k, h)) / 3.0;
}

void check_ad_against_fd(AeroModelKind kind) {
  const Aircraft& ac = *test::b747();
  AeroOptions o;
  o.model = kind;
  const auto [x, u] = *envelope_point();
  const ModelJacobians jac = model_jacobians(ac, o, x, u);
  RC_ASSERT((jac.xdot - longitudinal_derivatives<double>(ac, o, x, u)).cwiseAbs().maxCoeff() <=
            1e-14 * (1.0 + jac.xdot.cwiseAbs().maxCoeff()));
  // Steps per variable: alpha, q, V, theta, h, elevator, stabilizer, thrust.
  const double steps[8] = {1e-6, 1e-6, 1e-4, 1e-6, 1e-2, 1e-6, 1e-6, 1e-1};
  int compared = 0;
  for (int k = 0; k < kNumStates + kNumInputs; ++k) {
    const double h = steps[k];
    const StateVectord ad = k < kNumStates ? StateVectord(jac.a.col(k)) : StateVectord(jac.b.col(k - kNumStates));
    // Per component: the tolerance of the comparison, relative to the
    // component (or 1e-3 of the largest one), plus the rounding of f over the
    // smallest step used (h/4 for the Richardson pair, about 1e-14 |f|).
    const auto tolerance = [&](int i, double rel) {
      const double scale = std::max(std::abs(ad(i)), 1e-3 * ad.cwiseAbs().maxCoeff());
      return rel * scale + 1e-14 * (std::abs(jac.xdot(i)) + 1.0) / (h / 4);
    };
    const auto agree = [&](const StateVectord& a, const StateVectord& b, double rel) {
      for (int i = 0; i < kNumStates; ++i) {
        if (std::abs(a(i) - b(i)) > tolerance(i, rel)) return false;
      }
      return true;
    };
    // A table breakpoint inside the stencil (the derivative is not defined
    // there) shows as two Richardson estimates, from steps h and h/2, that
    // disagree; a breakpoint exactly at the point (where the central
    // estimates agree on the mean of the two slopes) shows as forward and
    // backward differences that disagree. Either way the direction is
    // skipped. Both checks are per component and stricter than the
    // comparison below, so a kink cannot pass them and then fail it.
    const StateVectord fd = richardson(ac, o, x, u, k, h / 2);
    if (!agree(richardson(ac, o, x, u, k, h), fd, 2.5e-7)) continue;
    if (!agree(one_sided(ac, o, x, u, k, h / 4), one_sided(ac, o, x, u, k, -h / 4), 2.5e-7)) continue;
    ++compared;
    for (int i = 0; i < kNumStates; ++i) RC_ASSERT(std::abs(ad(i) - fd(i)) <= tolerance(i, 1e-6));
  }
  RC_TAG(compared == kNumStates + kNumInputs ? "all 8 directions compared" : "a direction skipped (kink)");
  // A bound on the skipped share (issue 28): one table breakpoint inside the
  // stencil skips the directions that move its argument, at most two (V and
  // h both move Mach); two breakpoints inside one point's tiny stencils at
  // once would be a coincidence of order 1e-8. So at most 2 of 8 skipped.
  RC_ASSERT(compared >= kNumStates + kNumInputs - 2);
}

AEROLPV_PROP(PropertyModel, ReducedAdJacobianEqualsCentralDifferences, 1000, ()) {
  check_ad_against_fd(AeroModelKind::kReduced);
}

AEROLPV_PROP(PropertyModel, CompleteAdJacobianEqualsCentralDifferences, 1000, ()) {
  check_ad_against_fd(AeroModelKind::kComplete);
}

void check_acceptable_trim_is_equilibrium(AeroModelKind kind) {
  const Aircraft& ac = *test::b747();
  AeroOptions o;
  o.model = kind;
  // Half the cases anywhere in the envelope of the data; half in the cruise
  // envelope within 0.25 deg of the alpha that trims with the elevator at zero
  // (most of those are acceptable).
  const bool near_trim = *rc::gen::arbitrary<bool>();
  const double h = near_trim ? *uniform(3000, 11000) : *uniform(0, 12000);
  const double mach = near_trim ? *uniform(0.45, 0.85) : *uniform(0.25, 0.92);
  const double v = mach * isa(h).speed_of_sound_m_s;
  double alpha_deg = *uniform(-2, 12);
  if (near_trim) {
    const TrimResult c = trim_conventional(ac, o, v, h, 0.0, FixedEffector::kElevator, 0.0);
    if (c.converged) alpha_deg = std::clamp(c.state.alpha_rad / kDegToRad + *uniform(-0.25, 0.25), -2.0, 12.0);
  }
  TrimResult r;
  try {
    r = trim_level_flight(ac, o, alpha_deg * kDegToRad, v, h);
  } catch (const InputError& e) {
    RC_FAIL(std::string("a point inside the envelope was rejected: ") + e.what());
  }
  RC_TAG(r.acceptable ? "acceptable" : (r.converged ? "converged, outside limits" : "not converged"));
  if (!r.converged) return;  // acceptable implies converged
  const Eigen::Vector3d res = scaled_trim_residual(ac, o, r.state.to_vector(), r.controls.to_vector());
  RC_ASSERT(res.norm() < 1e-9);
  RC_ASSERT(std::abs(res.norm() - r.residual_norm) <= 1e-12);
  RC_ASSERT(r.state.q_rad_s == 0.0);
  RC_ASSERT(r.state.theta_rad == r.state.alpha_rad);  // level flight
}

AEROLPV_PROP(PropertyTrim, ReducedAcceptableTrimIsAnEquilibrium, 500, ()) {
  check_acceptable_trim_is_equilibrium(AeroModelKind::kReduced);
}

AEROLPV_PROP(PropertyTrim, CompleteAcceptableTrimIsAnEquilibrium, 500, ()) {
  check_acceptable_trim_is_equilibrium(AeroModelKind::kComplete);
}

}  // namespace
}  // namespace aerolpv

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

StateVectord central(const Aircraft& ac, const AeroOptions& o, const StateVectord& x,
                     const InputVectord& u, int k, double h) {
  StateVectord xp = x, xm = x;
  InputVectord up = u, um = u;
  if (k < kNumStates) {
    xp(k) += h;
    xm(k) -= h;
  } else {
    up(k - kNumStates) += h;
    um(k - kNumStates) -= h;
  }
  return (longitudinal_derivatives<double>(ac, o, xp, up) - longitudinal_derivatives<double>(ac, o, xm, um)) /
         (2 * h);
}

/// (f(x + h e_k) - f(x)) / h; backward for h < 0.
StateVectord one_sided(const Aircraft& ac, const AeroOptions& o, const StateVectord& x,
                       const InputVectord& u, int k, double h) {
  StateVectord xp = x;
  InputVectord up = u;
  if (k < kNumStates) {
    xp(k) += h;
  } else {
    up(k - kNumStates) += h;
  }
  return (longitudinal_derivatives<double>(ac, o, xp, up) - longitudinal_derivatives<double>(ac, o, x, u)) / h;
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
    const StateVectord fd = central(ac, o, x, u, k, steps[k]);
    const StateVectord fd_quarter = central(ac, o, x, u, k, steps[k] / 4);
    // A table breakpoint inside the stencil shows as two step sizes that
    // disagree: the derivative is not defined there, the direction is skipped.
    // A breakpoint exactly at the point (the two central differences then
    // agree on the mean of the two slopes) shows as forward and backward
    // differences that disagree.
    if (!fd.isApprox(fd_quarter, 1e-5)) continue;
    if (!one_sided(ac, o, x, u, k, steps[k]).isApprox(one_sided(ac, o, x, u, k, -steps[k]), 1e-4)) continue;
    ++compared;
    const StateVectord ad = k < kNumStates ? StateVectord(jac.a.col(k)) : StateVectord(jac.b.col(k - kNumStates));
    for (int i = 0; i < kNumStates; ++i) {
      const double scale = std::max(std::abs(ad(i)), 1e-3 * ad.cwiseAbs().maxCoeff());
      const double rounding = 1e-14 * (std::abs(jac.xdot(i)) + 1.0) / steps[k];
      RC_ASSERT(std::abs(ad(i) - fd(i)) <= 1e-6 * scale + rounding);
    }
  }
  RC_TAG(compared == kNumStates + kNumInputs ? "all 8 directions compared" : "a direction skipped (kink)");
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

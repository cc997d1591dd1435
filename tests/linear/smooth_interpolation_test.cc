// SPDX-License-Identifier: Apache-2.0
// The monotone-cubic option of the tables (AeroOptions::interpolation) on the
// real 747 data: Jacobians are free of breakpoint kinks (AD equals central
// differences at a Mach breakpoint, where linear interpolation has a kink
// that the difference stencil sees), the modes no longer jump across Mach
// 0.80, and a linearisation that sits on a breakpoint says so.

#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "aerolpv/atmosphere/isa.h"
#include "aerolpv/core/units.h"
#include "aerolpv/linear/linearize.h"
#include "aerolpv/linear/stability_derivatives.h"
#include "aerolpv/model/longitudinal_dynamics.h"
#include "finite_difference.h"
#include "test_utilities/b747.h"

namespace aerolpv {
namespace {

using S = StateIndex;

AeroOptions complete(Interpolation method) {
  AeroOptions o;
  o.model = AeroModelKind::kComplete;
  o.interpolation = method;
  return o;
}

// 40,000 ft (CR-2144 FC9): Mach 0.80 is a breakpoint of the Mach axes
// (cl_basic, cd_mach's neighbours, the aeroelastic tables).
TrimRequest at_mach(double mach, double altitude_ft = 40000.0) {
  TrimRequest r;
  r.mode = TrimMode::kConventional;
  r.altitude_m = altitude_ft * units::kFtToM;
  r.speed_m_s = mach * isa(r.altitude_m).speed_of_sound_m_s;
  return r;
}

bool has_axis(const std::vector<BreakpointHit>& hits, const std::string& axis) {
  for (const BreakpointHit& h : hits) {
    if (h.axis == axis) return true;
  }
  return false;
}

TEST(SmoothInterpolation, ALinearisationOnAMachBreakpointSaysSo) {
  const Aircraft& ac = *test::b747();
  const LinearModel lin = linearize_at_trim(ac, complete(Interpolation::kLinear), at_mach(0.80));
  ASSERT_TRUE(lin.trim && lin.trim->converged);
  EXPECT_TRUE(has_axis(lin.on_breakpoints, "mach"));
  EXPECT_NE(lin.FullReport().find("on a table breakpoint"), std::string::npos);
  EXPECT_EQ(lin.to_json()["on_breakpoints"].size(), lin.on_breakpoints.size());
  // Off the breakpoint, no Mach entry; with the cubic, none on it either.
  EXPECT_FALSE(has_axis(linearize_at_trim(ac, complete(Interpolation::kLinear), at_mach(0.79)).on_breakpoints, "mach"));
  const LinearModel cubic = linearize_at_trim(ac, complete(Interpolation::kMonotoneCubic), at_mach(0.80));
  EXPECT_FALSE(has_axis(cubic.on_breakpoints, "mach"));
  const StabilityDerivatives d = stability_derivatives_at_trim(ac, complete(Interpolation::kLinear), at_mach(0.80));
  EXPECT_TRUE(has_axis(d.on_breakpoints, "mach"));
}

TEST(SmoothInterpolation, CubicJacobianEqualsCentralDifferencesOfTheFullModel) {
  // Off the breakpoints (the stencil of a C1 function at a breakpoint has an
  // O(h) error from the jump in curvature), as the linear model's own test;
  // 33,000 ft, because 40,000 ft is the end of the altitude axes (a kink of
  // the held ends with either method) and 30,000 ft a breakpoint of some.
  const Aircraft& ac = *test::b747();
  const AeroOptions aero = complete(Interpolation::kMonotoneCubic);
  for (double mach : {0.62, 0.79, 0.86}) {
    const LinearModel lin = linearize_at_trim(ac, aero, at_mach(mach, 33000.0));
    ASSERT_TRUE(lin.trim && lin.trim->converged);
    EXPECT_TRUE(lin.on_breakpoints.empty());
    auto f = [&](const StateVectord& x, const InputVectord& u) {
      return StateVectord(longitudinal_derivatives<double>(ac, aero, x, u));
    };
    const test::FiniteDifferenceJacobian fd = test::central_differences(f, lin.x0, lin.u0);
    // The stencil's kink test also flags the theta column in level flight
    // (cos(theta - alpha) has a smooth maximum there: one-sided slopes of
    // opposite sign about A = 0); nothing else.
    EXPECT_LE(test::expect_jacobians_match(lin.a, lin.b, fd, 1e-6, "mach " + std::to_string(mach)), 2);
  }
}

TEST(SmoothInterpolation, CubicJacobianIsContinuousAcrossTheBreakpointWhereLinearJumps) {
  const Aircraft& ac = *test::b747();
  for (Interpolation method : {Interpolation::kLinear, Interpolation::kMonotoneCubic}) {
    const AeroOptions aero = complete(method);
    const LinearModel at = linearize_at_trim(ac, aero, at_mach(0.80));
    ASSERT_TRUE(at.trim && at.trim->converged);
    StateVectord below = at.x0, above = at.x0;
    below(S::kSpeed) *= 1.0 - 1e-9;
    above(S::kSpeed) *= 1.0 + 1e-9;
    const StateMatrix a_below = linearize(ac, aero, below, at.u0).a;
    const StateMatrix a_above = linearize(ac, aero, above, at.u0).a;
    // The largest jump of the speed column, relative to the entry.
    double jump = 0.0;
    for (int r = 0; r < kNumStates; ++r) {
      const double scale = std::max(std::abs(a_below(r, S::kSpeed)), 1e-6);
      jump = std::max(jump, std::abs(a_above(r, S::kSpeed) - a_below(r, S::kSpeed)) / scale);
    }
    if (method == Interpolation::kLinear) {
      EXPECT_GT(jump, 0.05) << "linear interpolation: the Mach slope changes at 0.80";
    } else {
      EXPECT_LT(jump, 1e-5) << "monotone cubic: continuous";
    }
  }
}

TEST(SmoothInterpolation, ModesDoNotJumpAcrossMach080) {
  const Aircraft& ac = *test::b747();
  auto modes = [&](Interpolation method, double mach) {
    const StabilityDerivatives d = stability_derivatives_at_trim(ac, complete(method), at_mach(mach));
    EXPECT_TRUE(d.trim && d.trim->converged);
    return d.four_state_modes;
  };
  auto rel = [](double a, double b) { return std::abs(a - b) / std::abs(b); };
  const FourStateModes lo_lin = modes(Interpolation::kLinear, 0.7999);
  const FourStateModes hi_lin = modes(Interpolation::kLinear, 0.8001);
  const FourStateModes lo_cub = modes(Interpolation::kMonotoneCubic, 0.7999);
  const FourStateModes hi_cub = modes(Interpolation::kMonotoneCubic, 0.8001);
  // Linear: over 0.0002 Mach the phugoid damping jumps by about 10 % (0.139
  // to 0.153) and its frequency by about 6 %.
  EXPECT_GT(rel(hi_lin.phugoid.damping_ratio, lo_lin.phugoid.damping_ratio), 0.05);
  EXPECT_GT(rel(hi_lin.phugoid.natural_frequency_rad_s, lo_lin.phugoid.natural_frequency_rad_s), 0.03);
  // Cubic: continuous (0.2 % over the same step).
  EXPECT_LT(rel(lo_cub.phugoid.damping_ratio, hi_cub.phugoid.damping_ratio), 0.01);
  EXPECT_LT(rel(lo_cub.phugoid.natural_frequency_rad_s, hi_cub.phugoid.natural_frequency_rad_s), 0.01);
  EXPECT_LT(rel(lo_cub.short_period.natural_frequency_rad_s, hi_cub.short_period.natural_frequency_rad_s), 0.01);
}

}  // namespace
}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/aircraft/hanke747/hanke_aero.h"
#include "aerolpv/model/longitudinal_dynamics.h"

#include <random>

#include <gtest/gtest.h>

#include "aerolpv/core/units.h"
#include "aerolpv/linear/jacobian.h"
#include "test_utilities/b747.h"
#include "test_utilities/central_difference.h"

namespace aerolpv {
namespace {

using units::kDegToRad;

StateVectord random_state(std::mt19937& rng) {
  std::uniform_real_distribution<double> alpha(-4, 14), q(-5, 5), v(130, 260), theta(-10, 20),
      h(1000, 11000);
  StateVectord x;
  x << alpha(rng) * kDegToRad, q(rng) * kDegToRad, v(rng), theta(rng) * kDegToRad, h(rng);
  return x;
}

InputVectord random_input(std::mt19937& rng) {
  std::uniform_real_distribution<double> de(-15, 10), sig(-10, 2), t(5000, 90000);
  InputVectord u;
  u << de(rng) * kDegToRad, sig(rng) * kDegToRad, t(rng);
  return u;
}

// AD Jacobians against central finite differences at many random points, for
// both aero models. Points whose stencil crosses a table breakpoint (forward
// and backward differences disagree) are skipped: the derivative is not
// defined there.
void check_jacobians(AeroModelKind kind) {
  const Aircraft& ac = *test::b747();
  AeroOptions o;
  o.model = kind;
  std::mt19937 rng(12345);
  const double steps[8] = {1e-6, 1e-6, 1e-4, 1e-6, 1e-2, 1e-6, 1e-6, 1e-1};
  int checked = 0, skipped = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const StateVectord x = random_state(rng);
    const InputVectord u = random_input(rng);
    const ModelJacobians jac = model_jacobians(ac, o, x, u);
    ASSERT_TRUE(jac.xdot.isApprox(longitudinal_derivatives<double>(ac, o, x, u), 1e-14));
    for (int k = 0; k < kNumStates + kNumInputs; ++k) {
      const StateVectord fd = test::central_difference(ac, o, x, u, k, steps[k]);
      const StateVectord fd_half = test::central_difference(ac, o, x, u, k, steps[k] / 4);
      // A kink inside the stencil shows as disagreement between step sizes.
      if (!fd.isApprox(fd_half, 1e-5)) {
        ++skipped;
        continue;
      }
      const auto ad = k < kNumStates ? StateVectord(jac.a.col(k)) : StateVectord(jac.b.col(k - kNumStates));
      for (int i = 0; i < kNumStates; ++i) {
        // Relative 1e-6, with a floor for entries much smaller than their
        // column and for the rounding noise of the difference quotient.
        const double scale = std::max(std::abs(ad(i)), 1e-3 * ad.cwiseAbs().maxCoeff());
        const double rounding = 1e-14 * (std::abs(jac.xdot(i)) + 1.0) / steps[k];
        EXPECT_LE(std::abs(ad(i) - fd(i)), 1e-6 * scale + rounding)
            << "trial " << trial << " d f" << i << " / d var" << k << ": AD " << ad(i) << " FD " << fd(i);
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 2000);
  EXPECT_LT(skipped, checked / 10);
}

TEST(ModelJacobian, ReducedMatchesCentralDifferencesAtRandomPoints) {
  check_jacobians(AeroModelKind::kReduced);
}

TEST(ModelJacobian, CompleteMatchesCentralDifferencesAtRandomPoints) {
  check_jacobians(AeroModelKind::kComplete);
}

TEST(ModelEquations, KinematicRowsAreExact) {
  const Aircraft& ac = *test::b747();
  std::mt19937 rng(7);
  for (int i = 0; i < 50; ++i) {
    const StateVectord x = random_state(rng);
    const StateVectord f = longitudinal_derivatives<double>(ac, AeroOptions{}, x, random_input(rng));
    EXPECT_DOUBLE_EQ(f(StateIndex::kPitch), x(StateIndex::kPitchRate));
    EXPECT_NEAR(f(StateIndex::kAltitude),
                x(StateIndex::kSpeed) * std::sin(x(StateIndex::kPitch) - x(StateIndex::kAlpha)), 1e-12);
  }
}

TEST(ModelEquations, GravityOnlyWithoutAerodynamicsAndThrust) {
  // At (almost) zero dynamic pressure, no thrust: V' = -g sin(gamma),
  // alpha' = q + g cos(gamma) / V, q' = 0: a ballistic point mass.
  const Aircraft& ac = *test::b747();
  StateVectord x;
  x << 0.1, 0.02, 1e-3, 0.3, 5000.0;
  InputVectord u(0.0, 0.0, 0.0);
  const StateVectord f = longitudinal_derivatives<double>(ac, AeroOptions{}, x, u);
  const double g = units::kStandardGravity, gamma = 0.3 - 0.1;
  EXPECT_NEAR(f(StateIndex::kSpeed), -g * std::sin(gamma), 1e-6);
  EXPECT_NEAR(f(StateIndex::kAlpha), 0.02 + g * std::cos(gamma) / 1e-3, 1e-2);
}

TEST(ModelEquations, ReducedAndCompleteDifferByTheDocumentedTerms) {
  // docs/model.md: the complete model adds aeroelastic increments, n_z relief,
  // CL_alphadot, stabilizer lift and drag. At the paper's point the extra
  // terms lower CL by dCL_ae + dCLalpha_ae alpha_w (+ n_z, alphadot terms).
  const Aircraft& ac = *test::b747();
  StateVectord x;
  x << 2.29 * kDegToRad, 0.0, 203.0, 2.29 * kDegToRad, 7000.0;
  InputVectord u(0.0, 0.0, 40000.0);
  FlightQuantities<double> red{}, com{};
  AeroOptions o_red, o_com;
  o_com.model = AeroModelKind::kComplete;
  longitudinal_derivatives<double>(ac, o_red, x, u, nullptr, &red);
  longitudinal_derivatives<double>(ac, o_com, x, u, nullptr, &com);
  // Independent recomputation of the complete-model lift from the tables.
  const double mach = red.mach, alt_ft = 7000.0 / 0.3048, aw = 4.29;
  const AeroTables& t = hanke_tables(ac);
  const double qs = red.dynamic_pressure_pa * ac.params.wing_area_m2;
  const double m = ac.params.mass_kg, g = units::kStandardGravity;
  const double cl_static = red.cl + t.cl_aeroelastic(mach, alt_ft) + t.cl_alpha_aeroelastic(mach, alt_ft) * aw;
  const double kad = t.cl_alphadot(mach) * 0.5 * ac.params.mean_chord_m / 203.0;
  const double knz = t.cl_nz(mach, alt_ft);
  const double p = (-4 * 40000.0 * std::sin(2.29 * kDegToRad + ac.params.thrust_inclination_rad) +
                    m * g * std::cos(0.0)) / (m * 203.0);
  const double bq = qs / (m * 203.0);
  const double cl_expected = (cl_static + kad * p) / (1 + kad * bq - knz * qs / (m * g));
  EXPECT_NEAR(com.cl, cl_expected, 1e-12);
  EXPECT_LT(com.cl, red.cl - 0.03);  // flexible airplane: less lift at the same alpha
  EXPECT_NEAR(com.load_factor, qs * com.cl / (m * g), 1e-12);
  // With zero stabilizer the stabilizer drag term vanishes: CD differs only via CL*.
  EXPECT_NEAR(com.cd, t.cd_mach(com.cl_star, mach), 1e-12);
}

}  // namespace
}  // namespace aerolpv

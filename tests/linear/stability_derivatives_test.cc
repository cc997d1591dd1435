// SPDX-License-Identifier: Apache-2.0
// Stability derivatives (linear/stability_derivatives.h): the AD values
// against central differences of the full nonlinear model, the four-state
// model against the model's own Jacobian, and the identities that tie the
// non-dimensional and dimensional sets together.

#include "aerolpv/linear/stability_derivatives.h"

#include <cmath>

#include <gtest/gtest.h>

#include "aerolpv/atmosphere/isa.h"
#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/model/longitudinal_dynamics.h"
#include "test_utilities/b747.h"

namespace aerolpv {
namespace {

using S = StateIndex;
using I = InputIndex;
using units::kDegToRad;

AeroOptions complete() {
  AeroOptions o;
  o.model = AeroModelKind::kComplete;
  return o;
}

// CR-2144 FC6 (20,000 ft, Mach 0.65), conventional trim, elevator 0: away
// from the breakpoints of the tables the stencils below touch.
TrimRequest fc6() {
  TrimRequest r;
  r.mode = TrimMode::kConventional;
  r.altitude_m = 20000.0 * units::kFtToM;
  r.speed_m_s = 0.65 * isa(r.altitude_m).speed_of_sound_m_s;
  return r;
}

/// (u', w', q', theta') of the full model at body-axis (u, w, q, theta).
Eigen::Vector4d body_rates(const Aircraft& ac, const AeroOptions& aero, const Eigen::Vector4d& z, double h,
                           const InputVectord& u) {
  StateVectord x;
  x(S::kAlpha) = std::atan(z(1) / z(0));
  x(S::kPitchRate) = z(2);
  x(S::kSpeed) = std::hypot(z(0), z(1));
  x(S::kPitch) = z(3);
  x(S::kAltitude) = h;
  const StateVectord f = longitudinal_derivatives<double>(ac, aero, x, u);
  const double a = x(S::kAlpha), v = x(S::kSpeed);
  Eigen::Vector4d out;
  out(0) = f(S::kSpeed) * std::cos(a) - v * std::sin(a) * f(S::kAlpha);
  out(1) = f(S::kSpeed) * std::sin(a) + v * std::cos(a) * f(S::kAlpha);
  out(2) = f(S::kPitchRate);
  out(3) = f(S::kPitch);
  return out;
}

void expect_four_state_matches_full_model(const AeroOptions& aero, const TrimRequest& req) {
  const Aircraft& ac = *test::b747();
  const StabilityDerivatives d = stability_derivatives_at_trim(ac, aero, req);
  ASSERT_TRUE(d.trim && d.trim->converged);
  const State& s = d.trim->state;
  const InputVectord u = d.trim->controls.to_vector();
  const Eigen::Vector4d z0(s.speed_m_s * std::cos(s.alpha_rad), s.speed_m_s * std::sin(s.alpha_rad), 0.0,
                           s.theta_rad);
  const Eigen::Vector4d scale(100.0, 10.0, 0.01, 0.01);
  Eigen::Matrix4d fd;
  for (int c = 0; c < 4; ++c) {
    Eigen::Vector4d step = Eigen::Vector4d::Zero();
    step(c) = 1e-5 * scale(c);
    fd.col(c) = (body_rates(ac, aero, z0 + step, s.altitude_m, u) - body_rates(ac, aero, z0 - step, s.altitude_m, u)) /
                (2.0 * step(c));
  }
  const Eigen::Matrix4d a = d.body.four_state_a();
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      const double tol = 1e-6 * (std::abs(fd(r, c)) + 1e-4);
      EXPECT_NEAR(a(r, c), fd(r, c), tol) << "A(" << r << "," << c << ")";
    }
  }
  // The stability-axis set describes the same motion: same eigenvalues.
  const FourStateModes ms = analyze_four_state_modes(d.stability.four_state_a());
  EXPECT_NEAR(ms.short_period.natural_frequency_rad_s, d.four_state_modes.short_period.natural_frequency_rad_s, 1e-9);
  EXPECT_NEAR(ms.phugoid.damping_ratio, d.four_state_modes.phugoid.damping_ratio, 1e-8);
}

TEST(StabilityDerivatives, FourStateModelEqualsCentralDifferencesOfTheFullModelComplete) {
  expect_four_state_matches_full_model(complete(), fc6());
}

TEST(StabilityDerivatives, FourStateModelEqualsCentralDifferencesOfTheFullModelReduced) {
  TrimRequest r;
  r.mode = TrimMode::kPaper;
  r.alpha_rad = 2.29 * kDegToRad;
  r.speed_m_s = 203.0;
  r.altitude_m = 7000.0;
  expect_four_state_matches_full_model(AeroOptions{}, r);
}

TEST(StabilityDerivatives, NondimensionalMatchCentralDifferencesOfTheModelCoefficients) {
  const Aircraft& ac = *test::b747();
  const AeroOptions aero = complete();
  const StabilityDerivatives d = stability_derivatives_at_trim(ac, aero, fc6());
  const StateVectord x = d.trim->state.to_vector();
  const InputVectord u = d.trim->controls.to_vector();
  // At the trim alpha' = 0, so the coefficients equal the model's own.
  FlightQuantities<double> fq;
  longitudinal_derivatives<double>(ac, aero, x, u, nullptr, &fq);
  EXPECT_NEAR(d.nondimensional.cl.value, fq.cl, 1e-12);
  EXPECT_NEAR(d.nondimensional.cd.value, fq.cd, 1e-12);
  EXPECT_NEAR(d.nondimensional.cm.value, fq.cm, 1e-12);
  auto values = [&](const StateVectord& xx, const InputVectord& uu) {
    const NondimensionalDerivatives n = stability_derivatives(ac, aero, xx, uu).nondimensional;
    return Eigen::Vector3d(n.cl.value, n.cd.value, n.cm.value);
  };
  auto check = [&](const char* what, const Eigen::Vector3d& ad, const Eigen::Vector3d& fd) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(ad(k), fd(k), 1e-6 * (std::abs(fd(k)) + 1e-3)) << what << " coefficient " << k;
    }
  };
  const double ha = 1e-6, hv = 1e-3, hu = 1e-6;
  StateVectord xp = x, xm = x;
  xp(S::kAlpha) += ha;
  xm(S::kAlpha) -= ha;
  check("alpha", {d.nondimensional.cl.alpha, d.nondimensional.cd.alpha, d.nondimensional.cm.alpha},
        (values(xp, u) - values(xm, u)) / (2 * ha));
  xp = x, xm = x;
  xp(S::kSpeed) += hv;
  xm(S::kSpeed) -= hv;
  const double dmach_dv = 1.0 / isa(x(S::kAltitude)).speed_of_sound_m_s;
  check("mach", {d.nondimensional.cl.mach, d.nondimensional.cd.mach, d.nondimensional.cm.mach},
        (values(xp, u) - values(xm, u)) / (2 * hv * dmach_dv));
  for (int j : {static_cast<int>(I::kElevator), static_cast<int>(I::kStabilizer)}) {
    InputVectord up = u, um = u;
    up(j) += hu;
    um(j) -= hu;
    const CoefficientDerivatives& cl = d.nondimensional.cl;
    const CoefficientDerivatives& cd = d.nondimensional.cd;
    const CoefficientDerivatives& cm = d.nondimensional.cm;
    const Eigen::Vector3d ad = j == I::kElevator ? Eigen::Vector3d(cl.elevator, cd.elevator, cm.elevator)
                                                 : Eigen::Vector3d(cl.stabilizer, cd.stabilizer, cm.stabilizer);
    check(j == I::kElevator ? "elevator" : "stabilizer", ad, (values(x, up) - values(x, um)) / (2 * hu));
  }
}

TEST(StabilityDerivatives, DimensionalFollowFromTheNondimensionalInStabilityAxes) {
  const Aircraft& ac = *test::b747();
  const StabilityDerivatives d = stability_derivatives_at_trim(ac, complete(), fc6());
  const AircraftParams& p = ac.params;
  const double v = d.point.speed_m_s, qs = d.point.dynamic_pressure_pa * p.wing_area_m2;
  const double c2v = p.mean_chord_m / (2.0 * v);
  const double k = qs * p.mean_chord_m / p.iyy_kg_m2;
  const NondimensionalDerivatives& n = d.nondimensional;
  const DimensionalDerivatives& s = d.stability;
  // Etkin & Reid, Table 4.4 (moment rows), stability axes, alpha' = w'/V.
  EXPECT_NEAR(s.mw, k * n.cm.alpha / v, 1e-9 * std::abs(s.mw));
  EXPECT_NEAR(s.mq, k * c2v * n.cm.q_hat, 1e-9 * std::abs(s.mq));
  EXPECT_NEAR(s.mwdot, k * c2v * n.cm.alpha_dot_hat / v, 1e-9 * std::abs(s.mwdot));
  EXPECT_NEAR(s.mu, k * (n.cm.u_hat + 2.0 * n.cm.value) / v, 1e-9 * (std::abs(s.mu) + 1e-9));
  // Force rows: Z = -L cos + ..., in stability axes Zw = -(qS/(m V)) (CL_alpha + CD).
  EXPECT_NEAR(s.zw, -qs / (p.mass_kg * v) * (n.cl.alpha + n.cd.value), 1e-9 * std::abs(s.zw));
  EXPECT_NEAR(s.xu, -qs / (p.mass_kg * v) * (n.cd.u_hat + 2.0 * n.cd.value), 1e-9 * std::abs(s.xu));
  EXPECT_NEAR(s.m_elevator, k * n.cm.elevator, 1e-9 * std::abs(s.m_elevator));
  EXPECT_DOUBLE_EQ(s.w0_m_s, 0.0);
}

TEST(StabilityDerivatives, SwitchedOffTermsChangeOnlyTheirContribution) {
  const Aircraft& ac = *test::b747();
  AeroOptions no_nz = complete();
  no_nz.load_factor_terms = false;
  const StabilityDerivatives with = stability_derivatives_at_trim(ac, complete(), fc6());
  // Same state and controls, load-factor terms off: Cm_alpha loses
  // dCm_nz dn_z/dalpha (stabilising, < 0) and gets less stiff.
  const StabilityDerivatives without =
      stability_derivatives(ac, no_nz, with.trim->state.to_vector(), with.trim->controls.to_vector());
  EXPECT_LT(with.nondimensional.cm.alpha, without.nondimensional.cm.alpha);
  AeroOptions no_ad = complete();
  no_ad.alpha_dot_terms = false;
  const StabilityDerivatives nad =
      stability_derivatives(ac, no_ad, with.trim->state.to_vector(), with.trim->controls.to_vector());
  EXPECT_EQ(nad.nondimensional.cm.alpha_dot_hat, 0.0);
  EXPECT_EQ(nad.nondimensional.cl.alpha_dot_hat, 0.0);
  EXPECT_NE(with.nondimensional.cm.alpha_dot_hat, 0.0);
}

TEST(StabilityDerivatives, RejectsAPullUpAndBadInput) {
  const Aircraft& ac = *test::b747();
  TrimRequest r = fc6();
  r.mode = TrimMode::kPullUp;
  r.load_factor = 1.5;
  EXPECT_THROW(stability_derivatives_at_trim(ac, complete(), r), InputError);
  StateVectord x;
  x << 0.04, 0.0, 200.0, 0.04, 6000.0;
  InputVectord u(0.0, 0.0, 40000.0);
  x(S::kSpeed) = std::nan("");
  EXPECT_THROW(stability_derivatives(ac, complete(), x, u), InputError);
  x(S::kSpeed) = 200.0;
  x(S::kPitchRate) = 0.01;
  EXPECT_THROW(stability_derivatives(ac, complete(), x, u), InputError);
}

}  // namespace
}  // namespace aerolpv

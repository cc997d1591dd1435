// SPDX-License-Identifier: Apache-2.0
// The scheduling family of an aircraft without a stabilizer (JSBSim's 737):
// the at-alpha trim against the pull-up trim solved with alpha free, and
// against the level trim; the trim functions' implicit-function derivatives
// against central differences of the trims; the State Transformation model
// against the nonlinear model on the family; Function Substitution refusing a
// point that is not an equilibrium.
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "aerolpv/aircraft/jsbsim_loader.h"
#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/model/longitudinal_dynamics.h"
#include "aerolpv/qlpv/function_substitution_model.h"
#include "aerolpv/qlpv/state_transformation_model.h"
#include "aerolpv/trim/trim.h"
#include "aerolpv/trim/trim_functions.h"
#include "test_utilities/b747.h"

namespace aerolpv {
namespace {

using units::kDegToRad;

std::shared_ptr<const Aircraft> jsbsim_737() {
  static const std::shared_ptr<const Aircraft> ac = std::make_shared<const Aircraft>(
      load_jsbsim_aircraft(std::filesystem::path(AEROLPV_TEST_DATA_DIR) / "jsbsim" / "737" / "737.xml"));
  return ac;
}

constexpr double kSpeed = 200.0, kAltitude = 7000.0;

/// The load factor the forces normal to the flight path give at a level
/// trim, n = (L + T sin(alpha + eps)) / W, from the right-hand side's own
/// lift (FlightQuantities: n_z = L / W): independent of the trim's n, which
/// is computed from q (n = 1 + q V / g).
double load_factor_of(const Aircraft& ac, const TrimResult& t) {
  FlightQuantities<double> q;
  (void)longitudinal_derivatives<double>(ac, AeroOptions{}, t.state.to_vector(), t.controls.to_vector(), nullptr, &q);
  const AircraftParams& p = ac.params;
  const double thrust_total = p.engines * t.controls.thrust_n;
  return q.load_factor + thrust_total * std::sin(t.state.alpha_rad + p.thrust_inclination_rad) /
                             (p.mass_kg * units::kStandardGravity);
}

TEST(NoStabilizerFamily, AtAlphaIsThePullUpTrimAtItsLoadFactor) {
  const Aircraft& ac = *jsbsim_737();
  ASSERT_FALSE(ac.effectors.stabilizer);
  for (double alpha_deg : {0.5, 2.0, 4.0, 6.5}) {
    const TrimResult at = trim_at_alpha(ac, AeroOptions{}, alpha_deg * kDegToRad, kSpeed, kAltitude);
    ASSERT_TRUE(at.acceptable) << alpha_deg << ": " << at.message;
    EXPECT_EQ(at.mode, TrimMode::kAtAlpha);
    EXPECT_EQ(at.state.theta_rad, at.state.alpha_rad);  // gamma = 0
    EXPECT_NEAR(at.load_factor, 1.0 + at.state.q_rad_s * kSpeed / units::kStandardGravity, 1e-12);
    // The same equilibrium from the other side: n given, alpha solved.
    const TrimResult pu = trim_pull_up(ac, AeroOptions{}, kSpeed, kAltitude, 0.0, at.load_factor,
                                       FixedEffector::kStabilizer, 0.0);
    ASSERT_TRUE(pu.converged) << pu.message;
    EXPECT_NEAR(pu.state.alpha_rad, alpha_deg * kDegToRad, 1e-9) << alpha_deg;
    EXPECT_NEAR(pu.state.q_rad_s, at.state.q_rad_s, 1e-10) << alpha_deg;
    EXPECT_NEAR(pu.controls.elevator_rad, at.controls.elevator_rad, 1e-8) << alpha_deg;
    EXPECT_NEAR(pu.controls.thrust_n, at.controls.thrust_n, 1e-6 * at.controls.thrust_n) << alpha_deg;
  }
}

// The load factors [-1, 4] g bound every trim mode (check_trim_limits): an
// at-alpha trim whose lift gives more than 4 g converges and is reported
// outside the limits, with the load factor the lift gives (n = L / W); a
// pull-up at exactly 4 g or -1 g is not.
TEST(NoStabilizerFamily, LoadFactorsBeyondTheEnvelopeAreViolationsOfEveryMode) {
  const Aircraft& ac = *jsbsim_737();
  const double speed = 250.0, h = 3000.0, alpha = 12.0 * kDegToRad;
  const TrimResult at = trim_at_alpha(ac, AeroOptions{}, alpha, speed, h);
  ASSERT_TRUE(at.converged) << at.message;
  ASSERT_GT(at.load_factor, 4.0);
  const double n_lift = load_factor_of(ac, at);
  EXPECT_NEAR(at.load_factor, n_lift, 1e-9 * n_lift);
  EXPECT_FALSE(at.acceptable);
  bool found = false;
  for (const TrimLimitViolation& v : at.violations) {
    if (v.limit != "load_factor_max") continue;
    found = true;
    EXPECT_EQ(v.bound, 4.0);
    EXPECT_NEAR(v.excess, at.load_factor - 4.0, 1e-15);
  }
  EXPECT_TRUE(found) << at.message;
  EXPECT_NE(at.message.find("outside the limits"), std::string::npos) << at.message;
  for (double n : {4.0, -1.0}) {
    const TrimResult pu = trim_pull_up(ac, AeroOptions{}, 150.0, h, 0.0, n, FixedEffector::kStabilizer, 0.0);
    for (const TrimLimitViolation& v : pu.violations) EXPECT_EQ(v.limit.rfind("load_factor", 0), std::string::npos) << n;
  }
}

// trim_level_start: the paper's trim at alpha with a stabilizer, the level
// trim by the elevator without one (alpha then not used).
TEST(NoStabilizerFamily, TheLevelStartIsThePapersTrimOrTheElevatorsLevelTrim) {
  const Aircraft& b737 = *jsbsim_737();
  const TrimResult s737 = trim_level_start(b737, AeroOptions{}, 9.0 * kDegToRad, kSpeed, kAltitude);
  const TrimResult c737 = trim_conventional(b737, AeroOptions{}, kSpeed, kAltitude, 0.0, FixedEffector::kStabilizer, 0.0);
  ASSERT_TRUE(s737.converged) << s737.message;
  EXPECT_EQ(s737.state.alpha_rad, c737.state.alpha_rad);
  EXPECT_EQ(s737.controls.elevator_rad, c737.controls.elevator_rad);
  EXPECT_EQ(s737.mode, TrimMode::kConventional);
  const Aircraft& b747 = *test::b747();
  const TrimResult s747 = trim_level_start(b747, AeroOptions{}, 3.0 * kDegToRad, 203.0, 7000.0);
  ASSERT_TRUE(s747.converged) << s747.message;
  EXPECT_EQ(s747.state.alpha_rad, 3.0 * kDegToRad);
  EXPECT_EQ(s747.mode, TrimMode::kPaper);
}

TEST(NoStabilizerFamily, AtTheLevelTrimsAlphaItIsTheLevelTrim) {
  const Aircraft& ac = *jsbsim_737();
  const TrimResult level =
      trim_conventional(ac, AeroOptions{}, kSpeed, kAltitude, 0.0, FixedEffector::kStabilizer, 0.0);
  ASSERT_TRUE(level.acceptable) << level.message;
  const TrimResult at = trim_scheduling_point(ac, AeroOptions{}, level.state.alpha_rad, kSpeed, kAltitude);
  ASSERT_TRUE(at.acceptable) << at.message;
  EXPECT_EQ(at.mode, TrimMode::kAtAlpha);
  EXPECT_NEAR(at.state.q_rad_s, 0.0, 1e-10);
  EXPECT_NEAR(at.load_factor, 1.0, 1e-9);
  EXPECT_NEAR(at.controls.elevator_rad, level.controls.elevator_rad, 1e-8);
  EXPECT_NEAR(at.controls.thrust_n, level.controls.thrust_n, 1e-6 * level.controls.thrust_n);
}

TEST(NoStabilizerFamily, WithAStabilizerTheSchedulingTrimIsThePapersAndAtAlphaHoldsIt) {
  const Aircraft& ac = *test::b747();
  const double alpha = 2.29 * kDegToRad;
  const TrimResult paper = trim_level_flight(ac, AeroOptions{}, alpha, 203.0, 7000.0);
  const TrimResult sched = trim_scheduling_point(ac, AeroOptions{}, alpha, 203.0, 7000.0);
  EXPECT_EQ(sched.mode, TrimMode::kPaper);
  EXPECT_EQ(sched.controls.elevator_rad, paper.controls.elevator_rad);
  EXPECT_EQ(sched.controls.stabilizer_rad, paper.controls.stabilizer_rad);
  // Holding the paper's stabilizer, the at-alpha trim is level flight again.
  const TrimResult at = trim_at_alpha(ac, AeroOptions{}, alpha, 203.0, 7000.0, paper.controls.stabilizer_rad);
  ASSERT_TRUE(at.converged) << at.message;
  EXPECT_NEAR(at.state.q_rad_s, 0.0, 1e-10);
  EXPECT_NEAR(at.controls.elevator_rad, paper.controls.elevator_rad, 1e-8);
  EXPECT_NEAR(at.controls.thrust_n, paper.controls.thrust_n, 1e-6 * paper.controls.thrust_n);
}

TEST(NoStabilizerFamily, TrimFunctionDerivativesMatchCentralDifferencesOfTheTrims) {
  const Aircraft& ac = *jsbsim_737();
  for (const Eigen::Vector3d& z : {Eigen::Vector3d(1.3 * kDegToRad, 195.0, 6500.0),
                                   Eigen::Vector3d(4.2 * kDegToRad, 175.0, 8200.0)}) {
    const TrimFunctionValue v = trim_function(ac, AeroOptions{}, z);
    ASSERT_TRUE(v.derivatives_valid) << v.trim.message;
    EXPECT_EQ(v.w_eq(0), v.trim.state.q_rad_s);
    EXPECT_EQ(v.w_eq(1), z(0));
    EXPECT_EQ(v.w_dot_eq(1), v.trim.state.q_rad_s);
    EXPECT_EQ(v.u_eq(1), 0.0);
    const double steps[3] = {1e-6, 1e-3, 0.1};  // rad, m/s, m
    for (int i = 0; i < 3; ++i) {
      Eigen::Vector3d zp = z, zm = z;
      zp(i) += steps[i];
      zm(i) -= steps[i];
      const TrimFunctionValue p = trim_function(ac, AeroOptions{}, zp), m = trim_function(ac, AeroOptions{}, zm);
      const Eigen::Vector3d du = (p.u_eq - m.u_eq) / (2 * steps[i]);
      const Eigen::Vector2d dw = (p.w_eq - m.w_eq) / (2 * steps[i]);
      for (int r = 0; r < 3; ++r) {
        EXPECT_NEAR(v.du_dz(r, i), du(r), 1e-5 * std::max(1.0, std::abs(du(r)))) << "du" << r << "/dz" << i;
      }
      for (int r = 0; r < 2; ++r) {
        EXPECT_NEAR(v.dw_dz(r, i), dw(r), 1e-6 * std::max(1.0, std::abs(dw(r)))) << "dw" << r << "/dz" << i;
      }
    }
    EXPECT_EQ(v.dw_dz(1, 0), 1.0);  // theta_eq = alpha
  }
}

TEST(NoStabilizerFamily, StateTransformationEqualsTheNonlinearModelOnTheFamily) {
  const auto ac = jsbsim_737();
  const StateTransformationModel st(ac, AeroOptions{});
  for (const Eigen::Vector3d& z : {Eigen::Vector3d(1.0 * kDegToRad, 190.0, 7000.0),
                                   Eigen::Vector3d(5.0 * kDegToRad, 210.0, 9000.0)}) {
    const TrimFunctionValue v = trim_function(*ac, AeroOptions{}, z);
    ASSERT_TRUE(v.trim.acceptable) << v.trim.message;
    const StateVectord x = v.trim.state.to_vector();
    const InputVectord u = v.trim.controls.to_vector();
    StateVectord xdot_st;
    EvalDiagnostics diag;
    st.derivatives(0.0, x, u, xdot_st, diag);
    const StateVectord xdot = longitudinal_derivatives<double>(*ac, AeroOptions{}, x, u);
    EXPECT_NEAR(xdot(StateIndex::kPitch), v.trim.state.q_rad_s, 1e-15);  // theta' = q != 0
    for (int k = 0; k < kNumStates; ++k) EXPECT_NEAR(xdot_st(k), xdot(k), 1e-9) << "state " << k;
  }
}

TEST(NoStabilizerFamily, FunctionSubstitutionNeedsLevelFlightAndSaysWhere) {
  const auto ac = jsbsim_737();
  FunctionSubstitutionOptions o;
  o.trim_alpha_rad = 4.0 * kDegToRad;
  o.trim_speed_m_s = kSpeed;
  o.trim_altitude_m = kAltitude;
  const TrimResult level =
      trim_conventional(*ac, AeroOptions{}, kSpeed, kAltitude, 0.0, FixedEffector::kStabilizer, 0.0);
  try {
    FunctionSubstitutionModel fs(ac, AeroOptions{}, o);
    FAIL() << "a pull-up point was accepted as the Function Substitution equilibrium";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("level trim at this V and h has alpha"), std::string::npos) << msg;
    EXPECT_NE(msg.find(fmt::format("{:.6f}", level.state.alpha_rad / kDegToRad)), std::string::npos) << msg;
  }
  o.trim_alpha_rad = level.state.alpha_rad;
  const FunctionSubstitutionModel fs(ac, AeroOptions{}, o);
  EXPECT_TRUE(fs.summary().ok());
  // At its equilibrium the model is at rest, as the nonlinear model is.
  StateVectord xdot;
  EvalDiagnostics diag;
  fs.derivatives(0.0, level.state.to_vector(), level.controls.to_vector(), xdot, diag);
  EXPECT_LT(xdot.cwiseAbs().maxCoeff(), 1e-8);
}

}  // namespace
}  // namespace aerolpv

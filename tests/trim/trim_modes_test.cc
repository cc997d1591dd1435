// SPDX-License-Identifier: Apache-2.0
// The alpha-free trim modes (conventional, climb, pull-up/push-over), their
// agreement with the paper mode, and the TrimRequest dispatcher.
#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/model/longitudinal_dynamics.h"
#include "aerolpv/trim/trim.h"
#include "aerolpv/trim/trim_request.h"
#include "test_utilities/b747.h"

namespace aerolpv {
namespace {

using units::kDegToRad;
using units::kRadToDeg;

void expect_same_controls(const Input& a, const Input& b, double tol) {
  EXPECT_NEAR(a.elevator_rad, b.elevator_rad, tol);
  EXPECT_NEAR(a.stabilizer_rad, b.stabilizer_rad, tol);
  EXPECT_NEAR(a.thrust_n, b.thrust_n, tol * std::max(1.0, std::abs(b.thrust_n)));
}

TEST(TrimModes, ConventionalAgreesWithPaperMode) {
  const Aircraft& ac = *test::b747();
  struct Case {
    double speed, altitude;
    FixedEffector fixed;
    double value_deg;
  };
  const Case cases[] = {{203, 7000, FixedEffector::kElevator, 0.0},   {185, 9000, FixedEffector::kElevator, 0.0},
                        {195, 10000, FixedEffector::kElevator, 0.0},  {230, 5000, FixedEffector::kElevator, -2.0},
                        {160, 3000, FixedEffector::kStabilizer, 1.0}, {250, 8000, FixedEffector::kStabilizer, -1.0}};
  for (const AeroModelKind kind : {AeroModelKind::kReduced, AeroModelKind::kComplete}) {
    AeroOptions aero;
    aero.model = kind;
    for (const Case& c : cases) {
      const TrimResult conv = trim_conventional(ac, aero, c.speed, c.altitude, 0.0, c.fixed, c.value_deg * kDegToRad);
      ASSERT_TRUE(conv.converged) << conv.FullReport();
      EXPECT_LT(conv.residual_norm, 1e-9);
      EXPECT_EQ(conv.mode, TrimMode::kConventional);
      EXPECT_DOUBLE_EQ(conv.state.theta_rad, conv.state.alpha_rad);
      const double fixed_now = c.fixed == FixedEffector::kElevator ? conv.controls.elevator_rad : conv.controls.stabilizer_rad;
      EXPECT_EQ(fixed_now, c.value_deg * kDegToRad);
      const TrimResult paper = trim_level_flight(ac, aero, conv.state.alpha_rad, c.speed, c.altitude);
      ASSERT_TRUE(paper.converged) << paper.FullReport();
      expect_same_controls(paper.controls, conv.controls, 1e-8);
    }
  }
}

TEST(TrimModes, StabilizerFixedSolvesTheElevator) {
  const Aircraft& ac = *test::b747();
  const TrimResult r = trim_conventional(ac, AeroOptions{}, 203.0, 7000.0, 0.0, FixedEffector::kStabilizer, 0.5 * kDegToRad);
  ASSERT_TRUE(r.acceptable) << r.FullReport();
  EXPECT_EQ(r.controls.stabilizer_rad, 0.5 * kDegToRad);
  ASSERT_TRUE(r.fixed_effector.has_value());
  EXPECT_EQ(*r.fixed_effector, FixedEffector::kStabilizer);
  EXPECT_NE(r.controls.elevator_rad, 0.0);
}

TEST(TrimModes, ClimbAndDescentReportTheClimbRate) {
  const Aircraft& ac = *test::b747();
  for (const double gamma_deg : {-3.0, 2.5}) {
    const double gamma = gamma_deg * kDegToRad;
    const TrimResult r = trim_climb(ac, AeroOptions{}, 200.0, 6000.0, gamma, FixedEffector::kElevator, 0.0);
    ASSERT_TRUE(r.converged) << r.FullReport();
    EXPECT_EQ(r.mode, TrimMode::kClimb);
    EXPECT_NEAR(r.state.theta_rad - r.state.alpha_rad, gamma, 1e-15);
    EXPECT_NEAR(r.climb_rate_m_s, 200.0 * std::sin(gamma), 1e-12);
    const StateVectord f = longitudinal_derivatives<double>(ac, AeroOptions{}, r.state.to_vector(), r.controls.to_vector());
    EXPECT_NEAR(f(StateIndex::kAltitude), r.climb_rate_m_s, 1e-9);
    EXPECT_NEAR(r.gamma_rad, gamma, 0.0);
    EXPECT_NEAR(r.to_json()["climb_rate_m_s"].get<double>(), r.climb_rate_m_s, 1e-12);
  }
  // A climb needs more thrust than level flight, a descent less.
  const double level = trim_conventional(ac, AeroOptions{}, 200.0, 6000.0, 0.0, FixedEffector::kElevator, 0.0).controls.thrust_n;
  const double up = trim_climb(ac, AeroOptions{}, 200.0, 6000.0, 2.5 * kDegToRad, FixedEffector::kElevator, 0.0).controls.thrust_n;
  const double down = trim_climb(ac, AeroOptions{}, 200.0, 6000.0, -1.0 * kDegToRad, FixedEffector::kElevator, 0.0).controls.thrust_n;
  EXPECT_GT(up, level);
  EXPECT_LT(down, level);
}

TEST(TrimModes, PullUpIsASteadyPitchRateEquilibrium) {
  const Aircraft& ac = *test::b747();
  const AircraftParams& p = ac.params;
  for (const AeroModelKind kind : {AeroModelKind::kReduced, AeroModelKind::kComplete}) {
    AeroOptions aero;
    aero.model = kind;
    for (const double n : {1.3, 0.7}) {  // pull-up, push-over
      const double speed = 210.0, gamma = 1.0 * kDegToRad;
      const TrimResult r = trim_pull_up(ac, aero, speed, 7000.0, gamma, n, FixedEffector::kElevator, 0.0);
      ASSERT_TRUE(r.converged) << r.FullReport();
      EXPECT_EQ(r.mode, TrimMode::kPullUp);
      const double q = units::kStandardGravity * (n - std::cos(gamma)) / speed;
      EXPECT_NEAR(r.state.q_rad_s, q, 1e-15);
      EXPECT_NEAR(pull_up_load_factor(r.state.q_rad_s, speed, gamma), n, 1e-12);
      FlightQuantities<double> fq;
      const StateVectord f = longitudinal_derivatives<double>(ac, aero, r.state.to_vector(), r.controls.to_vector(),
                                                               nullptr, &fq);
      EXPECT_NEAR(f(StateIndex::kSpeed), 0.0, 1e-9);
      EXPECT_NEAR(f(StateIndex::kAlpha), 0.0, 1e-10);
      EXPECT_NEAR(f(StateIndex::kPitchRate), 0.0, 1e-10);
      // gamma' = theta' - alpha' = q.
      EXPECT_NEAR(f(StateIndex::kPitch) - f(StateIndex::kAlpha), q, 1e-10);
      // The definition of n: force normal to the path (lift + thrust component) over the weight.
      const double lift = fq.dynamic_pressure_pa * p.wing_area_m2 * fq.cl;
      const double thrust_normal = p.engines * r.controls.thrust_n * std::sin(r.state.alpha_rad + p.thrust_inclination_rad);
      EXPECT_NEAR((lift + thrust_normal) / (p.mass_kg * units::kStandardGravity), n, 1e-9);
    }
  }
  // More load factor needs more alpha.
  const TrimResult n1 = trim_pull_up(ac, AeroOptions{}, 210.0, 7000.0, 0.0, 1.0, FixedEffector::kElevator, 0.0);
  const TrimResult n13 = trim_pull_up(ac, AeroOptions{}, 210.0, 7000.0, 0.0, 1.3, FixedEffector::kElevator, 0.0);
  EXPECT_GT(n13.state.alpha_rad, n1.state.alpha_rad);
  // n = 1 at gamma = 0 is level flight.
  const TrimResult lvl = trim_conventional(ac, AeroOptions{}, 210.0, 7000.0, 0.0, FixedEffector::kElevator, 0.0);
  EXPECT_NEAR(n1.state.alpha_rad, lvl.state.alpha_rad, 1e-10);
}

TEST(TrimModes, WarmStartConvergesFasterToTheSameTrim) {
  const Aircraft& ac = *test::b747();
  const TrimResult cold = trim_conventional(ac, AeroOptions{}, 203.0, 7000.0, 0.0, FixedEffector::kElevator, 0.0);
  TrimOptions opt;
  opt.initial_alpha_rad = cold.state.alpha_rad + 0.01 * kDegToRad;
  opt.initial_guess = cold.controls;
  const TrimResult warm = trim_conventional(ac, AeroOptions{}, 203.5, 7000.0, 0.0, FixedEffector::kElevator, 0.0, opt);
  const TrimResult cold2 = trim_conventional(ac, AeroOptions{}, 203.5, 7000.0, 0.0, FixedEffector::kElevator, 0.0);
  ASSERT_TRUE(warm.converged);
  EXPECT_EQ(warm.starts, 1);
  EXPECT_NEAR(warm.state.alpha_rad, cold2.state.alpha_rad, 1e-10);
  expect_same_controls(warm.controls, cold2.controls, 1e-9);
  // A bad warm start still converges (restarts from the cold guesses).
  TrimOptions bad;
  bad.initial_alpha_rad = 22.0 * kDegToRad;
  bad.initial_guess = Input{0.0, -11.0 * kDegToRad, 1.0};
  const TrimResult rescued = trim_conventional(ac, AeroOptions{}, 203.5, 7000.0, 0.0, FixedEffector::kElevator, 0.0, bad);
  EXPECT_TRUE(rescued.converged) << rescued.FullReport();
  EXPECT_NEAR(rescued.state.alpha_rad, cold2.state.alpha_rad, 1e-9);
}

TEST(TrimModes, InvalidArgumentsThrowNamingTheValue) {
  const Aircraft& ac = *test::b747();
  const AeroOptions aero;
  const auto fe = FixedEffector::kElevator;
  EXPECT_THROW(trim_conventional(ac, aero, NAN, 7000.0, 0.0, fe, 0.0), InputError);
  EXPECT_THROW(trim_conventional(ac, aero, 200.0, 7000.0, 45.0 * kDegToRad, fe, 0.0), InputError);
  EXPECT_THROW(trim_conventional(ac, aero, 200.0, 7000.0, 0.0, fe, 30.0 * kDegToRad), InputError);
  EXPECT_THROW(trim_pull_up(ac, aero, 200.0, 7000.0, 0.0, 9.0, fe, 0.0), InputError);
  EXPECT_THROW(trim_pull_up(ac, aero, 200.0, 7000.0, 0.0, NAN, fe, 0.0), InputError);
  try {
    trim_conventional(ac, aero, 200.0, 7000.0, 0.0, FixedEffector::kStabilizer, 5.0 * kDegToRad);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("fixed stabilizer = 5"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("[-12, 3] deg"), std::string::npos) << e.what();
  }
}

TEST(TrimModes, BelowStallIsAResultNotAnException) {
  const Aircraft& ac = *test::b747();
  // 60 m/s at 7000 m: no alpha in the data range gives the lift.
  const TrimResult r = trim_conventional(ac, AeroOptions{}, 60.0, 7000.0, 0.0, FixedEffector::kElevator, 0.0);
  EXPECT_FALSE(r.acceptable);
  EXPECT_FALSE(r.message.empty());
  std::cout << r.BriefReport() << "\n  " << r.message << "\n";
  const std::string dumped = r.to_json().dump();
  EXPECT_EQ(dumped.find("nan"), std::string::npos);
  EXPECT_EQ(dumped.find("NaN"), std::string::npos);
}

TEST(TrimRequest, DispatchesEveryMode) {
  const Aircraft& ac = *test::b747();
  const AeroOptions aero;
  TrimRequest req;
  req.speed_m_s = 203.0;
  req.altitude_m = 7000.0;
  req.alpha_rad = 2.29 * kDegToRad;
  req.mode = TrimMode::kPaper;
  EXPECT_EQ(trim(ac, aero, req).controls.thrust_n,
            trim_level_flight(ac, aero, req.alpha_rad, 203.0, 7000.0).controls.thrust_n);
  req.mode = TrimMode::kConventional;
  EXPECT_EQ(trim(ac, aero, req).state.alpha_rad,
            trim_conventional(ac, aero, 203.0, 7000.0, 0.0, FixedEffector::kElevator, 0.0).state.alpha_rad);
  req.mode = TrimMode::kClimb;
  req.gamma_rad = 2.0 * kDegToRad;
  const TrimResult climb = trim(ac, aero, req);
  EXPECT_EQ(climb.mode, TrimMode::kClimb);
  EXPECT_EQ(climb.state.alpha_rad,
            trim_climb(ac, aero, 203.0, 7000.0, req.gamma_rad, FixedEffector::kElevator, 0.0).state.alpha_rad);
  req.mode = TrimMode::kPullUp;
  req.gamma_rad = 0.0;
  req.load_factor = 1.2;
  const TrimResult by_n = trim(ac, aero, req);
  EXPECT_EQ(by_n.mode, TrimMode::kPullUp);
  EXPECT_NEAR(by_n.load_factor, 1.2, 1e-15);
  req.pitch_rate_rad_s = by_n.state.q_rad_s;
  const TrimResult by_q = trim(ac, aero, req);
  EXPECT_NEAR(by_q.state.alpha_rad, by_n.state.alpha_rad, 1e-12);
  EXPECT_NEAR(by_q.load_factor, 1.2, 1e-12);
}

TEST(TrimRequest, ParsesModeAndEffectorNames) {
  EXPECT_EQ(parse_trim_mode("paper"), TrimMode::kPaper);
  EXPECT_EQ(parse_trim_mode("level"), TrimMode::kConventional);
  EXPECT_EQ(parse_trim_mode("conventional"), TrimMode::kConventional);
  EXPECT_EQ(parse_trim_mode("descent"), TrimMode::kClimb);
  EXPECT_EQ(parse_trim_mode("push-over"), TrimMode::kPullUp);
  EXPECT_EQ(parse_trim_mode("pull-up"), TrimMode::kPullUp);
  EXPECT_EQ(parse_fixed_effector("stabilizer"), FixedEffector::kStabilizer);
  EXPECT_EQ(parse_fixed_effector("elevator"), FixedEffector::kElevator);
  try {
    parse_trim_mode("turn");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'turn'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("pull-up"), std::string::npos);
  }
  EXPECT_THROW(parse_fixed_effector("flaps"), InputError);
  for (const TrimModeInfo& info : trim_mode_infos()) {
    EXPECT_EQ(parse_trim_mode(info.name), info.mode);
    EXPECT_EQ(to_string(info.mode), info.name);
    EXPECT_FALSE(info.summary.empty());
    EXPECT_EQ(&trim_mode_info(info.mode), &info);
  }
}

}  // namespace
}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
#include <cmath>
#include <iostream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "aerolpv/core/error.h"

#include "aerolpv/core/units.h"
#include "aerolpv/model/longitudinal_dynamics.h"
#include "aerolpv/trim/trim.h"
#include "test_utilities/b747.h"

namespace aerolpv {
namespace {

using units::kDegToRad;
using units::kRadToDeg;

TEST(TrimLevelFlight, PaperPointTrimsInsideLimits) {
  const Aircraft& ac = *test::b747();
  const TrimResult r = trim_level_flight(ac, AeroOptions{}, 2.29 * kDegToRad, 203.0, 7000.0);
  std::cout << r.FullReport();
  EXPECT_TRUE(r.converged);
  EXPECT_TRUE(r.acceptable) << r.message;
  EXPECT_LT(r.residual_norm, 1e-9);
  // The residual is re-evaluated independently of the solver.
  const Eigen::Vector3d res =
      scaled_trim_residual(ac, AeroOptions{}, r.state.to_vector(), r.controls.to_vector());
  EXPECT_LT(res.norm(), 1e-9);
}

}  // namespace
}  // namespace aerolpv

namespace aerolpv {
namespace {

using units::kDegToRad;

TEST(TrimLevelFlight, NonConvergenceIsAResultNotAnException) {
  const Aircraft& ac = *test::b747();
  TrimOptions opt;
  opt.tolerance = 1e-300;  // unreachable in one step from a far guess
  opt.max_iterations = 1;
  opt.max_restarts = 2;
  opt.initial_guess = Input{0.3, -0.3, 1e6};
  const TrimResult r = trim_level_flight(ac, AeroOptions{}, 2.29 * kDegToRad, 203.0, 7000.0, opt);
  EXPECT_FALSE(r.converged);
  EXPECT_FALSE(r.acceptable);
  EXPECT_EQ(r.starts, 3);
  EXPECT_NE(r.message.find("did not converge"), std::string::npos) << r.message;
  EXPECT_NE(r.BriefReport().find("FAILED"), std::string::npos);
  // The best iterate is still reported.
  EXPECT_TRUE(std::isfinite(r.residual_norm));
  EXPECT_TRUE(std::isfinite(r.controls.thrust_n));
}

TEST(TrimLevelFlight, InvalidArgumentsThrowWithTheValueAndRange) {
  const Aircraft& ac = *test::b747();
  const AeroOptions aero;
  auto message = [&](double alpha, double speed, double altitude, const TrimOptions& opt = {}) {
    try {
      trim_level_flight(ac, aero, alpha, speed, altitude, opt);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_NE(message(NAN, 200.0, 7000.0).find("alpha = nan is not a finite number"), std::string::npos);
  EXPECT_NE(message(30.0 * kDegToRad, 200.0, 7000.0).find("alpha = 30 deg is outside the allowed range [-7, 23] deg"),
            std::string::npos);
  EXPECT_NE(message(0.04, 200.0, 13000.0).find("altitude = 13000 m is outside the allowed range [0, 12192] m"),
            std::string::npos);
  EXPECT_NE(message(0.04, -5.0, 7000.0).find("speed = -5 m/s must be positive"), std::string::npos);
  EXPECT_NE(message(0.04, 400.0, 7000.0).find("outside the data range Mach [0, 0.97]"), std::string::npos);
  TrimOptions bad;
  bad.max_iterations = 0;
  EXPECT_NE(message(0.04, 200.0, 7000.0, bad).find("TrimOptions.max_iterations = 0 is outside [1, 10000]"), std::string::npos);
  bad = {};
  bad.initial_guess = Input{NAN, 0.0, 0.0};
  EXPECT_NE(message(0.04, 200.0, 7000.0, bad).find("initial_guess.elevator_rad"), std::string::npos);
  bad = {};
  bad.max_restarts = -1;
  EXPECT_NE(message(0.04, 200.0, 7000.0, bad).find("max_restarts"), std::string::npos);
}

TEST(TrimLevelFlight, UnacceptableTrimListsEveryViolationAndItsSize) {
  const Aircraft& ac = *test::b747();
  // 11 deg at 203 m/s: far too much lift; the controls fight it.
  const TrimResult r = trim_level_flight(ac, AeroOptions{}, 11.0 * kDegToRad, 203.0, 7000.0);
  ASSERT_TRUE(r.converged);
  EXPECT_FALSE(r.acceptable);
  ASSERT_GE(r.violations.size(), 2u);
  for (const TrimLimitViolation& v : r.violations) {
    EXPECT_GT(v.excess, 0.0);
    EXPECT_NEAR(v.excess, std::abs(v.value - v.bound), 1e-9);
    EXPECT_FALSE(v.describe().empty());
  }
  EXPECT_EQ(r.violations.front().limit, "elevator_min");
  EXPECT_NE(r.FullReport().find("violation       elevator"), std::string::npos);
  const nlohmann::json j = r.to_json();
  EXPECT_EQ(j["violations"].size(), r.violations.size());
  EXPECT_EQ(j["mode"], "paper");
  EXPECT_FALSE(j["acceptable"].get<bool>());
  // Thrust limits are those available at this Mach and altitude.
  EXPECT_GT(r.thrust_max_n, r.thrust_idle_n);
  EXPECT_GT(r.thrust_idle_n, 0.0);
}

TEST(TrimLevelFlight, WarmStartFromANeighbourTakesOneStart) {
  const Aircraft& ac = *test::b747();
  const TrimResult a = trim_level_flight(ac, AeroOptions{}, 2.2 * kDegToRad, 202.0, 7000.0);
  TrimOptions opt;
  opt.initial_guess = a.controls;
  const TrimResult b = trim_level_flight(ac, AeroOptions{}, 2.29 * kDegToRad, 203.0, 7000.0, opt);
  const TrimResult c = trim_level_flight(ac, AeroOptions{}, 2.29 * kDegToRad, 203.0, 7000.0);
  EXPECT_TRUE(b.acceptable);
  EXPECT_EQ(b.starts, 1);
  EXPECT_NEAR(b.controls.elevator_rad, c.controls.elevator_rad, 1e-12);
  EXPECT_NEAR(b.controls.stabilizer_rad, c.controls.stabilizer_rad, 1e-12);
  EXPECT_NEAR(b.controls.thrust_n, c.controls.thrust_n, 1e-6);
  // A hopeless warm start falls back to the cold guesses.
  opt.initial_guess = Input{1.0, -1.0, -1e7};
  const TrimResult d = trim_level_flight(ac, AeroOptions{}, 2.29 * kDegToRad, 203.0, 7000.0, opt);
  EXPECT_TRUE(d.acceptable) << d.FullReport();
  EXPECT_NEAR(d.controls.thrust_n, c.controls.thrust_n, 1e-6);
}

}  // namespace
}  // namespace aerolpv

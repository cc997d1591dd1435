// SPDX-License-Identifier: Apache-2.0
// Every acceptable trim is an equilibrium: the scaled residual is below 1e-9
// at every acceptable point of the 7000 m map, and 60 s of simulation of the
// nonlinear model from about 20 of them, with no input, stays put.
#include <algorithm>
#include <cmath>
#include <iostream>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "aerolpv/core/units.h"
#include "aerolpv/model/nonlinear_model.h"
#include "aerolpv/sim/simulator.h"
#include "aerolpv/trim/grid_range.h"
#include "aerolpv/trim/trim.h"
#include "aerolpv/trim/trim_map.h"
#include "test_utilities/b747.h"

namespace aerolpv {
namespace {

using units::kDegToRad;
using units::kRadToDeg;

/// Tolerances of "stays put" over 60 s (documented in docs/trim.md).
constexpr double kAlphaTolRad = 1e-6;
constexpr double kPitchRateTolRadS = 1e-6;
constexpr double kSpeedTolMS = 1e-4;
constexpr double kPitchTolRad = 1e-6;
constexpr double kAltitudeTolM = 1e-3;

/// The default map grid (alpha -2:12:0.1 deg, speed 120:300:1 m/s) at one altitude.
TrimMapResult map_at(double altitude_m, const AeroOptions& aero) {
  TrimMapOptions mo;
  for (double a : parse_range("-2:12:0.1")) mo.alpha_rad.push_back(a * kDegToRad);
  mo.speed_m_s = parse_range("120:300:1");
  mo.altitude_m = {altitude_m};
  return compute_trim_map(*test::b747(), aero, mo);
}

/// About `n` acceptable points spread over the map (every k-th in index order).
std::vector<const TrimMapPoint*> spread(const TrimMapResult& map, size_t n) {
  std::vector<const TrimMapPoint*> acc;
  for (const TrimMapPoint& p : map.points) {
    if (p.acceptable) acc.push_back(&p);
  }
  std::vector<const TrimMapPoint*> out;
  if (acc.empty()) return out;
  const size_t step = std::max<size_t>(1, acc.size() / n);
  for (size_t k = 0; k < acc.size(); k += step) out.push_back(acc[k]);
  return out;
}

struct Drift {
  double alpha, q, speed, theta, altitude;
};

Drift simulate_drift(const AeroOptions& aero, const State& x0, const Input& u0) {
  const NonlinearModel model(test::b747(), aero);
  SimulationOptions so;
  so.duration_s = 60.0;
  so.output_rate_hz = 2.0;
  const SimulationResult sim = simulate(model, x0.to_vector(), u0.to_vector(), InputSignals{}, so);
  EXPECT_TRUE(sim.summary.completed()) << sim.summary.message;
  Drift d{0, 0, 0, 0, 0};
  const StateVectord x = x0.to_vector();
  for (const StateVectord& s : sim.states) {
    d.alpha = std::max(d.alpha, std::abs(s(StateIndex::kAlpha) - x(StateIndex::kAlpha)));
    d.q = std::max(d.q, std::abs(s(StateIndex::kPitchRate) - x(StateIndex::kPitchRate)));
    d.speed = std::max(d.speed, std::abs(s(StateIndex::kSpeed) - x(StateIndex::kSpeed)));
    d.theta = std::max(d.theta, std::abs(s(StateIndex::kPitch) - x(StateIndex::kPitch)));
    d.altitude = std::max(d.altitude, std::abs(s(StateIndex::kAltitude) - x(StateIndex::kAltitude)));
  }
  return d;
}

void expect_stays_put(const AeroOptions& aero, const TrimMapResult& map, size_t n_points) {
  const std::vector<const TrimMapPoint*> pts = spread(map, n_points);
  ASSERT_GE(pts.size(), n_points / 2) << "too few acceptable points";
  Drift worst{0, 0, 0, 0, 0};
  for (const TrimMapPoint* p : pts) {
    const TrimResult r = trim_level_flight(*test::b747(), aero, p->alpha_rad, p->speed_m_s, p->altitude_m);
    ASSERT_TRUE(r.acceptable) << r.FullReport();
    const Drift d = simulate_drift(aero, r.state, r.controls);
    const std::string where = fmt::format("alpha {:.2f} deg, V {:.0f} m/s, h {:.0f} m", p->alpha_rad * kRadToDeg,
                                          p->speed_m_s, p->altitude_m);
    EXPECT_LT(d.alpha, kAlphaTolRad) << where;
    EXPECT_LT(d.q, kPitchRateTolRadS) << where;
    EXPECT_LT(d.speed, kSpeedTolMS) << where;
    EXPECT_LT(d.theta, kPitchTolRad) << where;
    EXPECT_LT(d.altitude, kAltitudeTolM) << where;
    worst = {std::max(worst.alpha, d.alpha), std::max(worst.q, d.q), std::max(worst.speed, d.speed),
             std::max(worst.theta, d.theta), std::max(worst.altitude, d.altitude)};
  }
  std::cout << fmt::format("{} points, 60 s: worst drift alpha {:.2e} rad, q {:.2e} rad/s, V {:.2e} m/s, "
                           "theta {:.2e} rad, h {:.2e} m\n",
                           pts.size(), worst.alpha, worst.q, worst.speed, worst.theta, worst.altitude);
}

TEST(TrimEquilibrium, AcceptablePointsHaveTinyResidual) {
  for (const AeroModelKind kind : {AeroModelKind::kReduced, AeroModelKind::kComplete}) {
    AeroOptions aero;
    aero.model = kind;
    const TrimMapResult map = map_at(7000.0, aero);
    ASSERT_GT(map.acceptable, 20u);
    double worst = 0.0;
    for (const TrimMapPoint& p : map.points) {
      if (!p.acceptable) continue;
      // Re-evaluated independently of the solver.
      State x{p.alpha_rad, 0.0, p.speed_m_s, p.alpha_rad, p.altitude_m};
      const double res = scaled_trim_residual(*test::b747(), aero, x.to_vector(), p.controls.to_vector()).norm();
      EXPECT_LT(res, 1e-9);
      worst = std::max(worst, res);
    }
    std::cout << fmt::format("{}: {} acceptable points, worst scaled residual {:.2e} g\n", to_string(kind),
                             map.acceptable, worst);
  }
}

TEST(TrimEquilibrium, SixtySecondsFromAcceptableTrimsStayPutReduced) {
  const AeroOptions aero;
  expect_stays_put(aero, map_at(7000.0, aero), 20);
}

TEST(TrimEquilibrium, SixtySecondsFromAcceptableTrimsStayPutComplete) {
  AeroOptions aero;
  aero.model = AeroModelKind::kComplete;
  expect_stays_put(aero, map_at(7000.0, aero), 10);
}

TEST(TrimEquilibrium, ConventionalAndClimbTrimsAreEquilibria) {
  const Aircraft& ac = *test::b747();
  const AeroOptions aero;
  // Level flight, elevator fixed at 0: stays put.
  const TrimResult level = trim_conventional(ac, aero, 203.0, 7000.0, 0.0, FixedEffector::kElevator, 0.0);
  ASSERT_TRUE(level.acceptable) << level.FullReport();
  const Drift d = simulate_drift(aero, level.state, level.controls);
  EXPECT_LT(d.alpha, kAlphaTolRad);
  EXPECT_LT(d.speed, kSpeedTolMS);
  EXPECT_LT(d.altitude, kAltitudeTolM);
  // Climb: an instantaneous equilibrium of V, alpha, q, theta with h' = V sin(gamma).
  const double gamma = 2.0 * kDegToRad;
  const TrimResult climb = trim_climb(ac, aero, 203.0, 7000.0, gamma, FixedEffector::kElevator, 0.0);
  ASSERT_TRUE(climb.converged) << climb.FullReport();
  const StateVectord f = longitudinal_derivatives<double>(ac, aero, climb.state.to_vector(), climb.controls.to_vector());
  EXPECT_NEAR(f(StateIndex::kSpeed), 0.0, 1e-9);
  EXPECT_NEAR(f(StateIndex::kAlpha), 0.0, 1e-9);
  EXPECT_NEAR(f(StateIndex::kPitchRate), 0.0, 1e-9);
  EXPECT_NEAR(f(StateIndex::kPitch), 0.0, 1e-15);
  EXPECT_NEAR(f(StateIndex::kAltitude), 203.0 * std::sin(gamma), 1e-9);
  EXPECT_NEAR(climb.climb_rate_m_s, 203.0 * std::sin(gamma), 1e-12);
}

}  // namespace
}  // namespace aerolpv

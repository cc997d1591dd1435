// SPDX-License-Identifier: Apache-2.0
// The trim map: the default grid at the paper's three altitudes, determinism
// across thread counts, input checking, cancellation, CSV and JSON.
#include <atomic>
#include <cmath>
#include <iostream>
#include <sstream>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/trim/grid_range.h"
#include "aerolpv/trim/trim_map.h"
#include "test_utilities/b747.h"

namespace aerolpv {
namespace {

using units::kDegToRad;
using units::kRadToDeg;

/// The default grid of the CLI: alpha -2:12:0.1 deg, speed 120:300:1 m/s.
TrimMapOptions default_grid(double altitude_m, int threads = 0) {
  TrimMapOptions mo;
  for (double a : parse_range("-2:12:0.1")) mo.alpha_rad.push_back(a * kDegToRad);
  mo.speed_m_s = parse_range("120:300:1");
  mo.altitude_m = {altitude_m};
  mo.threads = threads;
  return mo;
}

struct PaperPoint {
  double alpha_deg, speed_m_s, altitude_m;
};
constexpr PaperPoint kTable2[] = {{2.29, 203.0, 7000.0}, {4.5, 185.0, 9000.0}, {5.5, 195.0, 10000.0}};

TEST(TrimMap, DefaultGridAtThePapersAltitudes) {
  const Aircraft& ac = *test::b747();
  for (const AeroModelKind kind : {AeroModelKind::kReduced, AeroModelKind::kComplete}) {
    AeroOptions aero;
    aero.model = kind;
    for (const PaperPoint& pp : kTable2) {
      const TrimMapResult map = compute_trim_map(ac, aero, default_grid(pp.altitude_m));
      ASSERT_EQ(map.points.size(), 141u * 181u);
      EXPECT_FALSE(map.cancelled);
      size_t sum = 0;
      for (size_t c : map.reason_counts) sum += c;
      EXPECT_EQ(sum, map.points.size());
      EXPECT_EQ(map.count(TrimMapReason::kNotComputed), 0u);
      for (const TrimMapPoint& p : map.points) {
        if (p.reason == TrimMapReason::kMachRange) {
          EXPECT_FALSE(p.converged);
          continue;
        }
        // Every trimmed point has finite controls and residual: no NaN.
        ASSERT_TRUE(std::isfinite(p.controls.elevator_rad) && std::isfinite(p.controls.stabilizer_rad) &&
                    std::isfinite(p.controls.thrust_n) && std::isfinite(p.residual_norm))
            << p.alpha_rad * kRadToDeg << " deg, " << p.speed_m_s << " m/s";
        EXPECT_EQ(p.acceptable, p.reason == TrimMapReason::kAcceptable);
        if (p.acceptable) {
          EXPECT_LT(p.residual_norm, 1e-9);
        }
        if (p.converged && !p.acceptable) {
          EXPECT_FALSE(p.violations.empty());
        }
      }
      const TrimResult exact = trim_level_flight(ac, aero, pp.alpha_deg * kDegToRad, pp.speed_m_s, pp.altitude_m);
      const TrimMapPoint& near = map.nearest(pp.alpha_deg * kDegToRad, pp.speed_m_s, pp.altitude_m);
      EXPECT_NEAR(near.alpha_rad * kRadToDeg, pp.alpha_deg, 0.05 + 1e-9);
      std::cout << fmt::format("{} {:5.0f} m: {:6.3f} % acceptable ({} of {}), Mach-range {}, {:.3f} s; "
                               "Table 2 point ({} deg, {} m/s) {}{}\n",
                               to_string(kind), pp.altitude_m, 100.0 * map.acceptable_fraction(), map.acceptable,
                               map.points.size(), map.count(TrimMapReason::kMachRange), map.wall_time_s,
                               pp.alpha_deg, pp.speed_m_s, exact.acceptable ? "ACCEPTABLE" : "unacceptable: ",
                               exact.acceptable ? "" : exact.violations.empty() ? exact.message
                                                                                 : exact.violations.front().describe());
      // The paper's Table 2 points are its (reduced-model) trim points, so
      // they must be acceptable; and the map's nearest node agrees with the
      // exact trim there. Point 3 (5.5 deg, 195 m/s, 10,000 m) is a KNOWN
      // FAILURE with this data: it needs 75.6 kN per engine, above the
      // 67.8 kN maximum (docs/trim.md), asserted with that excess (+-0.3 kN).
      // The complete model (not the paper's) trims 0.6-1.6 deg higher, so at
      // the paper's alphas its paper-mode trims need the elevator far beyond
      // its travel (docs/trim.md): unacceptable at all three.
      ASSERT_TRUE(exact.converged) << exact.FullReport();
      if (kind == AeroModelKind::kComplete) {
        EXPECT_FALSE(exact.acceptable) << pp.altitude_m;
        bool elevator = false;
        for (const TrimLimitViolation& v : exact.violations) elevator |= v.limit.rfind("elevator", 0) == 0;
        EXPECT_TRUE(elevator) << exact.FullReport();
      } else if (pp.altitude_m == 10000.0) {
        EXPECT_FALSE(exact.acceptable) << "KNOWN FAILURE fixed? Table 2 point 3 is acceptable now";
        ASSERT_EQ(exact.violations.size(), 1u) << exact.FullReport();
        EXPECT_EQ(exact.violations[0].limit, "thrust_max");
        EXPECT_NEAR(exact.controls.thrust_n - exact.thrust_max_n, 75.6e3 - 67.8e3, 300.0);
        std::cout << "[KNOWN FAILURE] Table 2 point 3 is not an acceptable trim: " << exact.violations[0].describe()
                  << "\n";
      } else {
        EXPECT_TRUE(exact.acceptable) << exact.FullReport();
        EXPECT_TRUE(near.acceptable);
      }
    }
  }
}

TEST(TrimMap, PaperPointAt7000mIsAcceptableInTheReducedModel) {
  const TrimMapResult map = compute_trim_map(*test::b747(), AeroOptions{}, default_grid(7000.0));
  const TrimMapPoint& p = map.nearest(2.3 * kDegToRad, 203.0, 7000.0);
  EXPECT_EQ(p.reason, TrimMapReason::kAcceptable);
  // The acceptable region is small ("meager"): a few per cent of the grid.
  EXPECT_GT(map.acceptable_fraction(), 0.01);
  EXPECT_LT(map.acceptable_fraction(), 0.2);
}

TEST(TrimMap, OneAndTwoThreadsGiveIdenticalMaps) {
  const Aircraft& ac = *test::b747();
  TrimMapOptions mo;
  for (double a : parse_range("-2:12:0.25")) mo.alpha_rad.push_back(a * kDegToRad);
  mo.speed_m_s = parse_range("120:300:3");
  mo.altitude_m = {7000.0, 9000.0, 10000.0};
  mo.threads = 1;
  const TrimMapResult one = compute_trim_map(ac, AeroOptions{}, mo);
  mo.threads = 2;
  const TrimMapResult two = compute_trim_map(ac, AeroOptions{}, mo);
  EXPECT_EQ(one.threads, 1);
  EXPECT_EQ(two.threads, 2);
  ASSERT_EQ(one.points.size(), two.points.size());
  for (size_t k = 0; k < one.points.size(); ++k) {
    const TrimMapPoint& a = one.points[k];
    const TrimMapPoint& b = two.points[k];
    ASSERT_EQ(a.reason, b.reason) << k;
    ASSERT_EQ(a.converged, b.converged) << k;
    ASSERT_EQ(a.iterations, b.iterations) << k;
    // Bitwise equal (NaN for the Mach-range points on both).
    ASSERT_EQ(std::isnan(a.controls.thrust_n), std::isnan(b.controls.thrust_n)) << k;
    if (!std::isnan(a.controls.thrust_n)) {
      ASSERT_EQ(a.controls.elevator_rad, b.controls.elevator_rad) << k;
      ASSERT_EQ(a.controls.stabilizer_rad, b.controls.stabilizer_rad) << k;
      ASSERT_EQ(a.controls.thrust_n, b.controls.thrust_n) << k;
      ASSERT_EQ(a.residual_norm, b.residual_norm) << k;
    }
    ASSERT_EQ(a.violations.size(), b.violations.size()) << k;
  }
  EXPECT_EQ(one.reason_counts, two.reason_counts);
  std::ostringstream c1, c2;
  write_trim_map_csv(one, c1);
  write_trim_map_csv(two, c2);
  EXPECT_EQ(c1.str(), c2.str());
}

TEST(TrimMap, BadGridsThrowClearErrors) {
  const Aircraft& ac = *test::b747();
  auto expect_error = [&](TrimMapOptions mo, const std::string& fragment) {
    try {
      compute_trim_map(ac, AeroOptions{}, mo);
      ADD_FAILURE() << "expected InputError mentioning '" << fragment << "'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  TrimMapOptions mo = default_grid(7000.0);
  mo.speed_m_s.clear();
  expect_error(mo, "speed_m_s is empty");
  mo = default_grid(7000.0);
  mo.alpha_rad[3] = NAN;
  expect_error(mo, "alpha_rad[3] = nan is not a finite number");
  mo = default_grid(7000.0);
  mo.altitude_m = {13000.0};
  expect_error(mo, "altitude_m[0] = 13000");
  mo = default_grid(7000.0);
  mo.alpha_rad = {30.0 * kDegToRad};
  expect_error(mo, "outside the aero data range [-7, 23] deg");
  mo = default_grid(7000.0);
  mo.speed_m_s = {-10.0, 100.0};
  expect_error(mo, "must be positive");
  mo = default_grid(7000.0);
  mo.speed_m_s = {200.0, 150.0};
  expect_error(mo, "strictly increasing");
  mo = default_grid(7000.0);
  mo.threads = -1;
  expect_error(mo, "threads = -1");
  mo = default_grid(7000.0);
  mo.trim.initial_guess = Input{};
  expect_error(mo, "initial_guess must be unset");
  mo = default_grid(7000.0);
  mo.trim.tolerance = 0.0;
  expect_error(mo, "tolerance");
}

TEST(TrimMap, UnreachablePointsGetAReasonNotAnError) {
  const Aircraft& ac = *test::b747();
  TrimMapOptions mo;
  mo.alpha_rad = {0.0, 4.0 * kDegToRad, 12.0 * kDegToRad};
  // 40 m/s: far below stall; 320 m/s at 10 km: Mach 1.07, beyond the data.
  mo.speed_m_s = {40.0, 200.0, 320.0};
  mo.altitude_m = {10000.0};
  const TrimMapResult map = compute_trim_map(ac, AeroOptions{}, mo);
  for (size_t ia = 0; ia < 3; ++ia) {
    EXPECT_EQ(map.at(ia, 2, 0).reason, TrimMapReason::kMachRange);
    const TrimMapPoint& slow = map.at(ia, 0, 0);
    EXPECT_FALSE(slow.acceptable);
    EXPECT_NE(slow.reason, TrimMapReason::kAcceptable);
    std::cout << fmt::format("40 m/s at {:.0f} deg: {} {}\n", slow.alpha_rad * kRadToDeg, to_string(slow.reason),
                             slow.violations.empty() ? "" : slow.violations.front().describe());
  }
  const std::string json = map.to_json(true).dump();
  EXPECT_EQ(json.find("nan"), std::string::npos);
  EXPECT_EQ(json.find("NaN"), std::string::npos);
  EXPECT_NE(json.find("\"mach_range\""), std::string::npos);
}

TEST(TrimMap, CancelAndProgress) {
  const Aircraft& ac = *test::b747();
  TrimMapOptions mo = default_grid(7000.0, 2);
  std::atomic<bool> cancel{true};
  mo.cancel = &cancel;
  const TrimMapResult none = compute_trim_map(ac, AeroOptions{}, mo);
  EXPECT_TRUE(none.cancelled);
  EXPECT_EQ(none.count(TrimMapReason::kNotComputed), none.points.size());
  EXPECT_NE(none.BriefReport().find("CANCELLED"), std::string::npos);

  // Progress: called once per line, monotone, ending at the total; cancelling
  // from the callback stops the map early.
  cancel = false;
  size_t calls = 0, last = 0, total_seen = 0;
  bool monotone = true;
  mo.progress = [&](size_t done, size_t total) {
    ++calls;
    monotone = monotone && done > last;
    last = done;
    total_seen = total;
    if (done >= total / 2) cancel = true;
  };
  const TrimMapResult half = compute_trim_map(ac, AeroOptions{}, mo);
  EXPECT_TRUE(monotone);
  EXPECT_EQ(total_seen, half.points.size());
  EXPECT_GE(calls, 1u);
  EXPECT_TRUE(half.cancelled);
  EXPECT_GT(half.count(TrimMapReason::kNotComputed), 0u);
  EXPECT_LT(half.count(TrimMapReason::kNotComputed), half.points.size());

  // An exception from the callback is rethrown, not lost in a thread.
  mo.cancel = nullptr;
  mo.progress = [](size_t, size_t) { throw std::runtime_error("stop from callback"); };
  EXPECT_THROW(compute_trim_map(ac, AeroOptions{}, mo), std::runtime_error);
}

TEST(TrimMap, CsvHasTheDocumentedColumns) {
  const Aircraft& ac = *test::b747();
  TrimMapOptions mo;
  mo.alpha_rad = {2.29 * kDegToRad, 11.0 * kDegToRad};
  mo.speed_m_s = {203.0, 330.0};
  mo.altitude_m = {7000.0};
  const TrimMapResult map = compute_trim_map(ac, AeroOptions{}, mo);
  std::ostringstream os;
  write_trim_map_csv(map, os);
  std::istringstream is(os.str());
  std::string line;
  std::getline(is, line);
  EXPECT_EQ(line,
            "alpha_deg,speed_m_s,altitude_m,converged,acceptable,reason,elevator_deg,stabilizer_deg,thrust_n,"
            "residual_norm,iterations,violations");
  std::getline(is, line);
  EXPECT_EQ(line.rfind("2.29,203,7000,1,1,acceptable,", 0), 0u) << line;
  EXPECT_EQ(line.substr(line.size() - 3), ",\"\"");
  std::getline(is, line);
  // 11 deg at 203 m/s: elevator, stabilizer and thrust all violated; the
  // stabilizer is the largest relative to its range (51/15 vs 95/38 deg).
  EXPECT_NE(line.find(",1,0,stabilizer_limit,"), std::string::npos) << line;
  EXPECT_NE(line.find("\"elevator -117.78 deg below its minimum -23.00 deg by 94.78 deg; stabilizer "),
            std::string::npos)
      << line;
  std::getline(is, line);  // 330 m/s at 7000 m is Mach 1.06: not trimmed, empty numbers
  EXPECT_EQ(line, "2.29,330,7000,0,0,mach_range,,,,,0,\"\"");
  const nlohmann::json j = map.to_json();
  EXPECT_EQ(j["points"].get<size_t>(), 4u);
  EXPECT_EQ(j["reason_counts"]["mach_range"].get<size_t>(), 2u);
  EXPECT_FALSE(map.FullReport().empty());
}

}  // namespace
}  // namespace aerolpv

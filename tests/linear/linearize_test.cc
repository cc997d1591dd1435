// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/linear/linearize.h"

#include <cstdio>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/model/longitudinal_dynamics.h"
#include "linear/finite_difference.h"
#include "test_utilities/b747.h"

namespace aerolpv {
namespace {

using units::kDegToRad;

/// A random state/input in the envelope (not a trim).
void random_point(std::mt19937& rng, StateVectord& x, InputVectord& u) {
  auto uni = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  x << uni(-2.0, 10.0) * kDegToRad, uni(-3.0, 3.0) * kDegToRad, uni(150.0, 260.0), uni(-10.0, 15.0) * kDegToRad,
      uni(4000.0, 11000.0);
  u << uni(-10.0, 10.0) * kDegToRad, uni(-5.0, 3.0) * kDegToRad, uni(1e4, 8e4);
}

TEST(LinearLinearize, MatchesCentralDifferencesAtRandomPoints) {
  const Aircraft& ac = *test::b747();
  const AeroOptions aero;
  std::mt19937 rng(20010806);
  const auto f = [&](const StateVectord& x, const InputVectord& u) {
    return longitudinal_derivatives<double>(ac, aero, x, u);
  };
  int kinks = 0;
  for (int k = 0; k < 40; ++k) {
    StateVectord x;
    InputVectord u;
    random_point(rng, x, u);
    const LinearModel lin = linearize(ac, aero, x, u);
    kinks += test::expect_jacobians_match(lin.a, lin.b, test::central_differences(f, x, u), 1e-6,
                                          "random point " + std::to_string(k));
    // The affine term is f itself.
    EXPECT_LT((lin.xdot0 - f(x, u)).norm(), 1e-14 * (1.0 + f(x, u).norm()));
  }
  EXPECT_LE(kinks, 20) << "too many table breakpoints inside the stencils";
  std::printf("[kinks] %d of %d entries skipped (share %.4f, bound %.4f)\n", kinks, 40 * 40,
              test::kink_share(kinks, 40), test::kMaxKinkShareRandomPoints);
  EXPECT_LE(test::kink_share(kinks, 40), test::kMaxKinkShareRandomPoints);
}

TEST(LinearLinearize, MatchesCentralDifferencesAtTrimPoints) {
  const Aircraft& ac = *test::b747();
  const AeroOptions aero;
  const auto f = [&](const StateVectord& x, const InputVectord& u) {
    return longitudinal_derivatives<double>(ac, aero, x, u);
  };
  const double points[][3] = {{2.29, 203.0, 7000.0}, {4.5, 185.0, 9000.0}, {5.5, 195.0, 10000.0},
                              {1.0, 230.0, 6000.0},  {3.0, 190.0, 7000.0}};
  int kinks = 0;
  for (const auto& p : points) {
    const LinearModel lin = linearize_at_trim(ac, aero, p[0] * kDegToRad, p[1], p[2]);
    ASSERT_TRUE(lin.trim.has_value());
    ASSERT_TRUE(lin.trim->converged) << lin.trim->message;
    EXPECT_TRUE(lin.is_equilibrium(ac));
    kinks += test::expect_jacobians_match(lin.a, lin.b, test::central_differences(f, lin.x0, lin.u0), 1e-6,
                                          fmt::format("trim ({}, {}, {})", p[0], p[1], p[2]));
  }
  std::printf("[kinks] %d of %d entries skipped (share %.4f, bound %.4f)\n", kinks, 40 * 5,
              test::kink_share(kinks, 5), test::kMaxKinkShareLevelTrims);
  EXPECT_LE(test::kink_share(kinks, 5), test::kMaxKinkShareLevelTrims) << kinks << " entries skipped as kinks";
}

TEST(LinearLinearize, PaperTrimPointIsAnEquilibrium) {
  const Aircraft& ac = *test::b747();
  const LinearModel lin = linearize_at_trim(ac, {}, 2.29 * kDegToRad, 203.0, 7000.0);
  ASSERT_TRUE(lin.trim && lin.trim->acceptable);
  EXPECT_TRUE(lin.is_equilibrium(ac, 1e-10));
  EXPECT_LT(lin.xdot0.cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_DOUBLE_EQ(lin.x0(StateIndex::kAlpha), 2.29 * kDegToRad);
  EXPECT_DOUBLE_EQ(lin.x0(StateIndex::kPitch), 2.29 * kDegToRad);
  EXPECT_EQ(lin.x0(StateIndex::kPitchRate), 0.0);
  // Kinematics: theta' = q, h' = V sin(theta - alpha).
  EXPECT_EQ(lin.a(StateIndex::kPitch, StateIndex::kPitchRate), 1.0);
  EXPECT_NEAR(lin.a(StateIndex::kAltitude, StateIndex::kPitch), 203.0, 1e-9);
  EXPECT_NEAR(lin.a(StateIndex::kAltitude, StateIndex::kAlpha), -203.0, 1e-9);
}

TEST(LinearLinearize, NonTrimPointReportsTheAffineTerm) {
  const Aircraft& ac = *test::b747();
  StateVectord x;
  x << 5.0 * kDegToRad, 0.0, 203.0, 5.0 * kDegToRad, 7000.0;
  const InputVectord u(0.0, 0.0, 40000.0);
  const LinearModel lin = linearize(ac, {}, x, u);
  EXPECT_FALSE(lin.is_equilibrium(ac));
  EXPECT_GT(lin.xdot0.norm(), 1e-3);
  EXPECT_FALSE(lin.trim.has_value());
}

TEST(LinearLinearize, JsonHasTheDocumentedFieldsAndNoNaN) {
  const Aircraft& ac = *test::b747();
  const LinearModel lin = linearize_at_trim(ac, {}, 2.29 * kDegToRad, 203.0, 7000.0);
  const nlohmann::json j = lin.to_json();
  for (const char* key : {"A", "B", "states", "inputs", "units", "eigenvalues", "modes", "x0", "u0", "xdot0", "trim"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["A"].size(), 5u);
  EXPECT_EQ(j["A"][0].size(), 5u);
  EXPECT_EQ(j["B"][0].size(), 3u);
  EXPECT_EQ(j["states"][2], "speed");
  EXPECT_EQ(j["inputs"][1], "stabilizer");
  EXPECT_EQ(j["units"]["states"][4], "m");
  EXPECT_EQ(j["eigenvalues"].size(), 5u);
  EXPECT_TRUE(j["modes"].contains("short_period"));
  EXPECT_TRUE(j["modes"].contains("phugoid"));
  EXPECT_TRUE(j["modes"].contains("height"));
  // Not applicable quantities are null, never NaN (dump would write NaN as null anyway; check the text).
  const std::string text = j.dump();
  EXPECT_EQ(text.find("NaN"), std::string::npos);
  EXPECT_EQ(text.find("nan"), std::string::npos);
  EXPECT_TRUE(j["modes"]["height"]["period_s"].is_null());
  const std::string report = lin.FullReport();
  EXPECT_THAT(report, ::testing::HasSubstr("short_period"));
}

TEST(LinearLinearize, RejectsNonFiniteAndNonPositiveSpeed) {
  const Aircraft& ac = *test::b747();
  StateVectord x;
  x << 0.04, 0.0, 203.0, 0.04, 7000.0;
  const InputVectord u(0.0, 0.0, 40000.0);
  StateVectord bad = x;
  bad(StateIndex::kPitch) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(linearize(ac, {}, bad, u), InputError);
  bad = x;
  bad(StateIndex::kSpeed) = 0.0;
  try {
    linearize(ac, {}, bad, u);
    ADD_FAILURE() << "no throw";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("speed"));
  }
  InputVectord ubad = u;
  ubad(InputIndex::kThrust) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(linearize(ac, {}, x, ubad), InputError);
  EXPECT_THROW(linearize_at_trim(ac, {}, 40.0 * kDegToRad, 203.0, 7000.0), InputError);
}

TEST(LinearLinearize, CompleteAeroModelMatchesCentralDifferences) {
  const Aircraft& ac = *test::b747();
  AeroOptions aero;
  aero.model = AeroModelKind::kComplete;
  const auto f = [&](const StateVectord& x, const InputVectord& u) {
    return longitudinal_derivatives<double>(ac, aero, x, u);
  };
  std::mt19937 rng(7);
  int kinks = 0;
  for (int k = 0; k < 10; ++k) {
    StateVectord x;
    InputVectord u;
    random_point(rng, x, u);
    const LinearModel lin = linearize(ac, aero, x, u);
    kinks += test::expect_jacobians_match(lin.a, lin.b, test::central_differences(f, x, u), 1e-6,
                                          "complete model, point " + std::to_string(k));
  }
  std::printf("[kinks] %d of %d entries skipped (share %.4f, bound %.4f)\n", kinks, 40 * 10,
              test::kink_share(kinks, 10), test::kMaxKinkShareRandomPoints);
  EXPECT_LE(test::kink_share(kinks, 10), test::kMaxKinkShareRandomPoints) << kinks << " entries skipped as kinks";
}

}  // namespace
}  // namespace aerolpv

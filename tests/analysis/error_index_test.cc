// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/analysis/error_index.h"

#include <cmath>

#include <gtest/gtest.h>

#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"

namespace aerolpv {
namespace {

using units::kDegToRad;

struct Runs {
  std::vector<double> t;
  std::vector<StateVectord> x;
};

Runs constant_run(double alpha_deg, double q_deg_s, double v, double theta_deg, double h,
                  double t_end = 60.0, double rate = 10.0) {
  Runs r;
  const int n = static_cast<int>(std::lround(t_end * rate));
  for (int k = 0; k <= n; ++k) {
    r.t.push_back(k / rate);
    StateVectord x;
    x << alpha_deg * kDegToRad, q_deg_s * kDegToRad, v, theta_deg * kDegToRad, h;
    r.x.push_back(x);
  }
  return r;
}

TEST(ErrorIndexTest, IdenticalRunsGiveZero) {
  const Runs a = constant_run(2.29, 0.1, 203, 2.29, 7000);
  const ErrorIndex e = error_index(a.t, a.x, a.t, a.x);
  for (double j : e.j) EXPECT_EQ(j, 0.0);
  EXPECT_EQ(e.sum, 0.0);
  EXPECT_EQ(e.coverage, 1.0);
}

TEST(ErrorIndexTest, KnownOffsetsGiveKnownValues) {
  // Constant offsets: J = offset^2 / S exactly (trapezoid is exact for constants).
  const Runs a = constant_run(2.0, 0.0, 200, 4.0, 7000);
  const Runs b = constant_run(2.5, 0.2, 202, 4.4, 7070);
  const ErrorIndex e = error_index(a.t, a.x, b.t, b.x);
  EXPECT_NEAR(e.j[0], 0.25, 1e-12);              // (0.5 deg)^2 / (1 deg)^2
  EXPECT_NEAR(e.j[1], 4.0 / (200.0 * 200.0), 1e-15);
  EXPECT_NEAR(e.j[2], 70.0 * 70.0 / (7000.0 * 7000.0), 1e-15);
  EXPECT_NEAR(e.j[3], 0.01, 1e-12);              // (0.4/4)^2
  EXPECT_NEAR(e.j[4], 0.04, 1e-12);              // (0.2 deg/s)^2
  EXPECT_NEAR(e.sum, 0.25 + 1e-4 + 1e-4 + 0.01 + 0.04, 1e-12);
}

TEST(ErrorIndexTest, RampOffsetMatchesTheIntegral) {
  // alpha error growing linearly to 1 deg at 60 s: (1/T) int (t/T)^2 dt = 1/3;
  // the trapezoid on 601 samples has error T^2 h^2 / (12 T^2) * 2/T ... < 1e-5.
  Runs a = constant_run(2.0, 0, 200, 4, 7000), b = a;
  for (size_t k = 0; k < b.t.size(); ++k) b.x[k](StateIndex::kAlpha) += (b.t[k] / 60.0) * kDegToRad;
  EXPECT_NEAR(error_index(a.t, a.x, b.t, b.x).j[0], 1.0 / 3.0, 1e-5);
}

TEST(ErrorIndexTest, AbsoluteTermsAreSymmetric) {
  // J1 and J5 (absolute scaling) do not depend on which run is the reference.
  const Runs a = constant_run(2.0, 0.3, 200, 4.0, 7000);
  const Runs b = constant_run(2.7, -0.1, 210, 5.0, 7100);
  const ErrorIndex ab = error_index(a.t, a.x, b.t, b.x), ba = error_index(b.t, b.x, a.t, a.x);
  EXPECT_DOUBLE_EQ(ab.j[0], ba.j[0]);
  EXPECT_DOUBLE_EQ(ab.j[4], ba.j[4]);
  EXPECT_NE(ab.j[1], ba.j[1]);  // relative terms are scaled by the reference
}

TEST(ErrorIndexTest, ThetaCrossingZeroUsesTheFloorAndSaysSo) {
  Runs a = constant_run(2.0, 0, 200, 0.0, 7000), b = a;
  for (auto& x : b.x) x(StateIndex::kPitch) += 0.1 * kDegToRad;
  const ErrorIndex e = error_index(a.t, a.x, b.t, b.x);
  EXPECT_NEAR(e.j[3], 0.01, 1e-12);  // (0.1 deg)^2 / (1 deg floor)^2
  EXPECT_EQ(e.floored_samples, static_cast<long>(a.t.size()));
  EXPECT_TRUE(std::isfinite(e.sum));
}

TEST(ErrorIndexTest, ShorterRunIsComparedOverTheCommonSpan) {
  const Runs a = constant_run(2.0, 0, 200, 4, 7000);
  Runs b = constant_run(2.5, 0, 200, 4, 7000, 20.0);
  const ErrorIndex e = error_index(a.t, a.x, b.t, b.x);
  EXPECT_NEAR(e.coverage, 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(e.j[0], 0.25, 1e-12);
}

TEST(ErrorIndexTest, RejectsDifferentGridsAndNaN) {
  const Runs a = constant_run(2.0, 0, 200, 4, 7000);
  const Runs b = constant_run(2.0, 0, 200, 4, 7000, 60.0, 20.0);
  EXPECT_THROW(error_index(a.t, a.x, b.t, b.x), InputError);
  Runs c = a;
  c.x[5](0) = std::nan("");
  EXPECT_THROW(error_index(a.t, a.x, c.t, c.x), InputError);
}

}  // namespace
}  // namespace aerolpv

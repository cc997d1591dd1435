// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/sim/rk4.h"

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "aerolpv/core/error.h"

namespace aerolpv {
namespace {

using Vec1 = Eigen::Matrix<double, 1, 1>;
using Vec2 = Eigen::Matrix<double, 2, 1>;

double rk4_gaussian_error(double h) {
  // y' = -2 t y, y(0) = 1: y(2) = exp(-4).
  Rk4Options o;
  o.step_s = h;
  Vec1 y;
  y << 1.0;
  const Rk4Result r =
      integrate_rk4<1>([](double t, const Vec1& x, Vec1& dx) { dx(0) = -2.0 * t * x(0); }, 0.0,
                       y, 2.0, o);
  EXPECT_EQ(r.status, Rk4Status::kOk);
  return std::abs(y(0) - std::exp(-4.0));
}

TEST(IntegratorRk4, ConvergenceOrderIsFourOnGaussian) {
  const double e1 = rk4_gaussian_error(0.1);
  const double e2 = rk4_gaussian_error(0.05);
  const double e3 = rk4_gaussian_error(0.025);
  EXPECT_NEAR(e1 / e2, 16.0, 16.0 * (std::pow(2.0, 0.3) - 1.0));
  EXPECT_NEAR(std::log2(e1 / e2), 4.0, 0.3);
  EXPECT_NEAR(std::log2(e2 / e3), 4.0, 0.3);
}

TEST(IntegratorRk4, ConvergenceOrderIsFourOnOscillator) {
  std::vector<double> errors;
  for (const double h : {0.1, 0.05, 0.025}) {
    Rk4Options o;
    o.step_s = h;
    Vec2 y(1.0, 0.0);
    integrate_rk4<2>(
        [](double, const Vec2& x, Vec2& dx) {
          dx(0) = x(1);
          dx(1) = -4.0 * x(0);
        },
        0.0, y, 5.0, o);
    errors.push_back((y - Vec2(std::cos(10.0), -2.0 * std::sin(10.0))).norm());
  }
  EXPECT_NEAR(std::log2(errors[0] / errors[1]), 4.0, 0.3);
  EXPECT_NEAR(std::log2(errors[1] / errors[2]), 4.0, 0.3);
}

TEST(IntegratorRk4, StepIsFittedSoTheEndIsHitExactly) {
  long calls = 0;
  auto f = [&calls](double, const Vec1& x, Vec1& dx) {
    ++calls;
    dx = -x;
  };
  Rk4Options o;
  o.step_s = 0.3;
  Vec1 y;
  y << 1.0;
  const Rk4Result r = integrate_rk4<1>(f, 0.0, y, 1.0, o);
  ASSERT_EQ(r.status, Rk4Status::kOk);
  EXPECT_EQ(r.t_final, 1.0);
  EXPECT_EQ(r.counters.accepted_steps, 4);  // ceil(1 / 0.3) steps of 0.25
  EXPECT_DOUBLE_EQ(r.counters.min_step_s, 0.25);
  EXPECT_DOUBLE_EQ(r.counters.max_step_s, 0.25);
  EXPECT_EQ(r.counters.rejected_steps, 0);
  EXPECT_EQ(calls, 1 + 4 * 4);
  EXPECT_EQ(r.counters.rhs_evaluations, calls);
}

TEST(IntegratorRk4, IntervalOfWholeStepsKeepsTheNominalStep) {
  Rk4Options o;
  o.step_s = 0.01;
  Vec1 y;
  y << 1.0;
  const Rk4Result r =
      integrate_rk4<1>([](double, const Vec1& x, Vec1& dx) { dx = -x; }, 0.0, y, 2.0, o);
  EXPECT_EQ(r.counters.accepted_steps, 200);
  EXPECT_EQ(r.t_final, 2.0);
}

TEST(IntegratorRk4, HermiteDenseOutputIsFourthOrderAccurate) {
  std::vector<double> times;
  for (int k = 0; k <= 300; ++k) times.push_back(0.01 * k + 0.003 * (k % 3));
  times.back() = 3.0;
  for (const double h : {0.1, 0.05}) {
    Rk4Options o;
    o.step_s = h;
    double max_err = 0.0;
    Vec1 y;
    y << 1.0;
    integrate_rk4<1>([](double t, const Vec1& x, Vec1& dx) { dx(0) = -2.0 * t * x(0); }, 0.0, y,
                     3.0, o, times, [&](double t, const Vec1& yt) {
                       max_err = std::max(max_err, std::abs(yt(0) - std::exp(-t * t)));
                     });
    EXPECT_LT(max_err, 2.0 * std::pow(h, 4)) << "h " << h;
  }
}

TEST(IntegratorRk4, NonFiniteStateIsReportedAndStateKept) {
  Rk4Options o;
  o.step_s = 0.1;
  Vec1 y;
  y << 1.0;
  const Rk4Result r = integrate_rk4<1>(
      [](double t, const Vec1& x, Vec1& dx) {
        dx(0) = t > 0.57 ? std::numeric_limits<double>::infinity() : -x(0);
      },
      0.0, y, 2.0, o);
  EXPECT_EQ(r.status, Rk4Status::kNonFinite);
  EXPECT_EQ(to_string(r.status), "non_finite");
  EXPECT_NEAR(r.t_final, 0.5, 1e-12);
  EXPECT_TRUE(y.allFinite());
}

TEST(IntegratorRk4, OptionsValidateNamesTheField) {
  Rk4Options o;
  o.step_s = 0.0;
  try {
    o.Validate();
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("step_s"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace aerolpv

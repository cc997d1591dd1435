// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/sim/dopri5.h"

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "aerolpv/core/error.h"

namespace aerolpv {
namespace {

using Vec1 = Eigen::Matrix<double, 1, 1>;
using Vec2 = Eigen::Matrix<double, 2, 1>;

// y' = -2 t y, y(0) = 1: y = exp(-t^2).
struct Gaussian {
  void operator()(double t, const Vec1& y, Vec1& dy) const { dy(0) = -2.0 * t * y(0); }
  static double exact(double t) { return std::exp(-t * t); }
};

// Harmonic oscillator y'' = -w^2 y, y(0) = 1, y'(0) = 0: y = cos(w t).
struct Oscillator {
  double w = 2.0;
  void operator()(double /*t*/, const Vec2& y, Vec2& dy) const {
    dy(0) = y(1);
    dy(1) = -w * w * y(0);
  }
  Vec2 exact(double t) const { return Vec2(std::cos(w * t), -w * std::sin(w * t)); }
};

Dopri5Options tolerances(double tol) {
  Dopri5Options o;
  o.rtol = tol;
  o.atol = tol;
  return o;
}

TEST(IntegratorDopri5, FixedStepConvergenceOrderIsFive) {
  // Huge atol: every step is accepted, so the steps are the fixed h.
  const Oscillator f;
  std::vector<double> errors;
  for (const double h : {0.2, 0.1, 0.05}) {
    Dopri5Options o;
    o.rtol = 1.0;
    o.atol = 1e6;
    o.initial_step_s = h;
    o.max_step_s = h;
    Vec2 y(1.0, 0.0);
    const Dopri5Result r = integrate_dopri5<2>(f, 0.0, y, 4.0, o);
    ASSERT_EQ(r.status, Dopri5Status::kOk);
    EXPECT_EQ(r.counters.rejected_steps, 0);
    EXPECT_NEAR(r.counters.max_step_s, h, 1e-12);
    errors.push_back((y - f.exact(4.0)).norm());
  }
  for (std::size_t i = 0; i + 1 < errors.size(); ++i) {
    const double order = std::log2(errors[i] / errors[i + 1]);
    EXPECT_NEAR(order, 5.0, 0.3) << "h ratio " << i;
  }
}

TEST(IntegratorDopri5, GlobalErrorScalesWithTolerance) {
  const Gaussian f;
  double previous_error = std::numeric_limits<double>::infinity();
  long previous_steps = 0;
  for (const double tol : {1e-4, 1e-6, 1e-8, 1e-10}) {
    Vec1 y;
    y << 1.0;
    const Dopri5Result r = integrate_dopri5<1>(f, 0.0, y, 3.0, tolerances(tol));
    ASSERT_EQ(r.status, Dopri5Status::kOk);
    EXPECT_EQ(r.t_final, 3.0);
    const double err = std::abs(y(0) - Gaussian::exact(3.0));
    EXPECT_LT(err, 20.0 * tol) << "tol " << tol;
    EXPECT_LT(err, previous_error) << "tol " << tol;
    EXPECT_GT(r.counters.accepted_steps, previous_steps);
    previous_error = err;
    previous_steps = r.counters.accepted_steps;
  }
}

TEST(IntegratorDopri5, OscillatorErrorScalesWithToleranceAndStepCountLikeFifthRoot) {
  const Oscillator f;
  std::vector<double> errors;
  std::vector<long> steps;
  for (const double tol : {1e-5, 1e-7, 1e-9, 1e-11}) {
    Vec2 y(1.0, 0.0);
    const Dopri5Result r = integrate_dopri5<2>(f, 0.0, y, 10.0, tolerances(tol));
    ASSERT_EQ(r.status, Dopri5Status::kOk);
    errors.push_back((y - f.exact(10.0)).norm());
    steps.push_back(r.counters.accepted_steps);
    EXPECT_LT(errors.back(), 200.0 * tol) << "tol " << tol;
  }
  for (std::size_t i = 0; i + 1 < errors.size(); ++i) {
    // 100x tighter tolerance: error down ~100x, steps up ~100^(1/5) = 2.5x.
    const double error_ratio = errors[i] / errors[i + 1];
    EXPECT_GT(error_ratio, 10.0);
    EXPECT_LT(error_ratio, 1000.0);
    const double step_ratio = static_cast<double>(steps[i + 1]) / static_cast<double>(steps[i]);
    EXPECT_GT(step_ratio, 1.8);
    EXPECT_LT(step_ratio, 3.5);
  }
}

TEST(IntegratorDopri5, DenseOutputAccurateToTolerance) {
  const Oscillator f;
  for (const double tol : {1e-6, 1e-9}) {
    std::vector<double> times;
    for (int k = 0; k <= 1000; ++k) times.push_back(0.01 * k);
    double max_err = 0.0;
    int calls = 0;
    Vec2 y(1.0, 0.0);
    const Dopri5Result r = integrate_dopri5<2>(
        f, 0.0, y, 10.0, tolerances(tol), times, [&](double t, const Vec2& yt) {
          EXPECT_DOUBLE_EQ(t, times[static_cast<std::size_t>(calls)]);
          ++calls;
          max_err = std::max(max_err, (yt - f.exact(t)).norm());
        });
    ASSERT_EQ(r.status, Dopri5Status::kOk);
    EXPECT_EQ(calls, 1001);
    EXPECT_LT(max_err, 100.0 * tol) << "tol " << tol;
    // Far fewer steps than output points: the samples really are interpolated.
    EXPECT_LT(r.counters.accepted_steps, 600);
  }
}

TEST(IntegratorDopri5, DenseOutputMatchesStepEnds) {
  const Oscillator f;
  Dopri5<2> stepper(tolerances(1e-8));
  Oscillator rhs = f;
  stepper.Initialize(rhs, 0.0, Vec2(1.0, 0.0), 5.0);
  while (stepper.t() < 5.0) {
    ASSERT_EQ(stepper.Step(rhs, 5.0), Dopri5Status::kOk);
    EXPECT_LT((stepper.DenseOutput(stepper.t_old()) - stepper.y_old()).norm(), 1e-14);
    EXPECT_LT((stepper.DenseOutput(stepper.t()) - stepper.y()).norm(), 1e-13);
  }
  EXPECT_EQ(stepper.t(), 5.0);  // the end is hit exactly
}

TEST(IntegratorDopri5, CountsRhsEvaluationsWithFsal) {
  long calls = 0;
  auto f = [&calls](double t, const Vec1& y, Vec1& dy) {
    ++calls;
    dy(0) = -2.0 * t * y(0);
  };
  Vec1 y;
  y << 1.0;
  const Dopri5Result r = integrate_dopri5<1>(f, 0.0, y, 3.0, tolerances(1e-9));
  ASSERT_EQ(r.status, Dopri5Status::kOk);
  EXPECT_EQ(r.counters.rhs_evaluations, calls);
  // f(t0) + one for the initial step estimate + 6 per attempted step (FSAL).
  EXPECT_EQ(calls, 2 + 6 * (r.counters.accepted_steps + r.counters.rejected_steps));
  EXPECT_GT(r.counters.min_step_s, 0.0);
  EXPECT_LE(r.counters.min_step_s, r.counters.max_step_s);
}

TEST(IntegratorDopri5, GivenInitialStepSkipsEstimate) {
  long calls = 0;
  auto f = [&calls](double, const Vec1& y, Vec1& dy) {
    ++calls;
    dy(0) = -y(0);
  };
  Dopri5Options o = tolerances(1e-8);
  o.initial_step_s = 1e-3;
  Vec1 y;
  y << 1.0;
  const Dopri5Result r = integrate_dopri5<1>(f, 0.0, y, 1.0, o);
  ASSERT_EQ(r.status, Dopri5Status::kOk);
  EXPECT_EQ(calls, 1 + 6 * (r.counters.accepted_steps + r.counters.rejected_steps));
  EXPECT_NEAR(r.counters.min_step_s, 1e-3, 1e-3);
  EXPECT_NEAR(y(0), std::exp(-1.0), 1e-8);
}

TEST(IntegratorDopri5, MaxStepIsRespected) {
  Dopri5Options o = tolerances(1e-6);
  o.max_step_s = 0.05;
  Vec1 y;
  y << 1.0;
  const Dopri5Result r =
      integrate_dopri5<1>([](double, const Vec1& x, Vec1& dx) { dx = -x; }, 0.0, y, 2.0, o);
  ASSERT_EQ(r.status, Dopri5Status::kOk);
  EXPECT_LE(r.counters.max_step_s, 0.05 + 1e-15);
  EXPECT_GE(r.counters.accepted_steps, 40);
}

TEST(IntegratorDopri5, StandardAndPiControllersBothMeetTolerance) {
  const Oscillator f;
  for (const Dopri5Controller c : {Dopri5Controller::kPI, Dopri5Controller::kStandard}) {
    Dopri5Options o = tolerances(1e-9);
    o.controller = c;
    Vec2 y(1.0, 0.0);
    const Dopri5Result r = integrate_dopri5<2>(f, 0.0, y, 10.0, o);
    ASSERT_EQ(r.status, Dopri5Status::kOk);
    EXPECT_LT((y - f.exact(10.0)).norm(), 1e-7);
  }
}

TEST(IntegratorDopri5, BlowUpEndsWithStepSizeCollapse) {
  // y' = y^2, y(0) = 1 blows up at t = 1.
  Vec1 y;
  y << 1.0;
  Dopri5Options o = tolerances(1e-8);
  o.min_step_s = 1e-9;
  const Dopri5Result r =
      integrate_dopri5<1>([](double, const Vec1& x, Vec1& dx) { dx(0) = x(0) * x(0); }, 0.0, y,
                          2.0, o);
  EXPECT_EQ(r.status, Dopri5Status::kStepSizeCollapse);
  EXPECT_EQ(to_string(r.status), "step_size_collapse");
  EXPECT_LT(r.t_final, 1.0);
  EXPECT_GT(r.t_final, 0.999);
  EXPECT_TRUE(y.allFinite());
}

TEST(IntegratorDopri5, NonFiniteRhsEndsWithNonFiniteStatus) {
  Vec1 y;
  y << 1.0;
  const Dopri5Result r = integrate_dopri5<1>(
      [](double t, const Vec1& x, Vec1& dx) {
        dx(0) = t > 0.5 ? std::numeric_limits<double>::quiet_NaN() : -x(0);
      },
      0.0, y, 2.0, tolerances(1e-8));
  EXPECT_EQ(r.status, Dopri5Status::kNonFinite);
  EXPECT_LE(r.t_final, 0.5);
  EXPECT_GT(r.t_final, 0.5 - 1e-6);
  EXPECT_TRUE(y.allFinite());
  EXPECT_NEAR(y(0), std::exp(-r.t_final), 1e-7);
}

TEST(IntegratorDopri5, FiveStateSystemIsSupported) {
  using Vec5 = Eigen::Matrix<double, 5, 1>;
  const Vec5 rate = (Vec5() << 0.5, 1.0, 2.0, 3.0, 4.0).finished();
  Vec5 y = Vec5::Ones();
  const Dopri5Result r = integrate_dopri5<5>(
      [&](double, const Vec5& x, Vec5& dx) { dx = -rate.cwiseProduct(x); }, 0.0, y, 2.0,
      tolerances(1e-10));
  ASSERT_EQ(r.status, Dopri5Status::kOk);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(y(i), std::exp(-2.0 * rate(i)), 1e-9) << i;
}

TEST(IntegratorDopri5, OptionsValidateNamesTheField) {
  const auto message = [](auto mutate) {
    Dopri5Options o;
    mutate(o);
    try {
      o.Validate();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message([](Dopri5Options& o) { o.rtol = 0.0; }).find("rtol"), std::string::npos);
  EXPECT_NE(message([](Dopri5Options& o) { o.atol = -1.0; }).find("atol"), std::string::npos);
  EXPECT_NE(message([](Dopri5Options& o) { o.max_step_s = 0.0; }).find("max_step_s"),
            std::string::npos);
  EXPECT_NE(message([](Dopri5Options& o) { o.min_step_s = std::nan(""); }).find("min_step_s"),
            std::string::npos);
  EXPECT_NE(message([](Dopri5Options& o) { o.initial_step_s = -1.0; }).find("initial_step_s"),
            std::string::npos);
  EXPECT_NE(message([](Dopri5Options& o) { o.safety = 1.5; }).find("safety"), std::string::npos);
  EXPECT_NE(message([](Dopri5Options& o) { o.min_factor = 0.0; }).find("min_factor"),
            std::string::npos);
  EXPECT_NE(message([](Dopri5Options& o) { o.max_factor = 1.0; }).find("max_factor"),
            std::string::npos);
  EXPECT_EQ(message([](Dopri5Options&) {}), "no error");
}

}  // namespace
}  // namespace aerolpv

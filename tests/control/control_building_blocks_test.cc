// SPDX-License-Identifier: Apache-2.0
// The control building blocks against analytic results: Lyapunov equations,
// balanced realizations, ZOH discretization, loop margins, actuator limits
// and the sampled, interpolated LPV controller.

#include <cmath>
#include <complex>
#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "aerolpv/control/actuator.h"
#include "aerolpv/control/loop_margins.h"
#include "aerolpv/control/pointwise_scheduling.h"
#include "aerolpv/control/sampled_controller.h"
#include "aerolpv/core/error.h"
#include "aerolpv/lti/hinf_norm.h"
#include "aerolpv/lti/realization.h"

namespace aerolpv {
namespace {

Eigen::MatrixXd random_stable(int n, unsigned seed) {
  std::mt19937 g(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd A(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) A(i, j) = u(g);
  const double shift = A.eigenvalues().real().maxCoeff() + 0.5;
  return A - shift * Eigen::MatrixXd::Identity(n, n);
}

TEST(Lyapunov, ScalarIsAnalytic) {
  // -2 x - 2 x + 3 = 0  ->  x = 3/4
  const Eigen::MatrixXd x = lti::solve_lyapunov(Eigen::MatrixXd::Constant(1, 1, -2.0), Eigen::MatrixXd::Constant(1, 1, 3.0));
  EXPECT_NEAR(x(0, 0), 0.75, 1e-15);
}

TEST(Lyapunov, ResidualOfRandomStableSystems) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Eigen::MatrixXd A = random_stable(9, seed);
    const Eigen::MatrixXd B = Eigen::MatrixXd::Random(9, 2);
    const Eigen::MatrixXd Q = B * B.transpose();
    const Eigen::MatrixXd X = lti::solve_lyapunov(A, Q);
    EXPECT_LT((A * X + X * A.transpose() + Q).norm(), 1e-10 * Q.norm()) << "seed " << seed;
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(X).eigenvalues().minCoeff(), 0.0);
  }
}

TEST(Lyapunov, SingularEquationIsAnInputError) {
  Eigen::MatrixXd A(2, 2);
  A << 1.0, 0.0, 0.0, -1.0;  // 1 + (-1) = 0
  EXPECT_THROW(lti::solve_lyapunov(A, Eigen::MatrixXd::Identity(2, 2)), InputError);
}

TEST(BalancedRealization, FirstOrderHankelValueIsOneHalf) {
  // 1/(s + 1): P = Q = 1/2, Hankel singular value 1/2
  const lti::StateSpace s = lti::transfer_function({1.0}, {1.0, 1.0}, "u", "y");
  const auto b = lti::balanced_realization(s, "first order");
  ASSERT_EQ(b.hankel_singular_values.size(), 1);
  EXPECT_NEAR(b.hankel_singular_values(0), 0.5, 1e-14);
}

TEST(BalancedRealization, GramiansAreEqualAndDiagonalAndTheSystemIsUnchanged) {
  lti::StateSpace s = lti::make_state_space(random_stable(6, 11), Eigen::MatrixXd::Random(6, 2),
                                            Eigen::MatrixXd::Random(3, 6), Eigen::MatrixXd::Zero(3, 2));
  const auto b = lti::balanced_realization(s, "random");
  const Eigen::MatrixXd P = lti::solve_lyapunov(b.system.A, b.system.B * b.system.B.transpose());
  const Eigen::MatrixXd Q = lti::solve_lyapunov(b.system.A.transpose(), b.system.C.transpose() * b.system.C);
  const Eigen::MatrixXd S = b.hankel_singular_values.asDiagonal();
  EXPECT_LT((P - S).norm(), 1e-8 * S.norm());
  EXPECT_LT((Q - S).norm(), 1e-8 * S.norm());
  for (double w : {0.0, 0.3, 2.0, 40.0}) {
    EXPECT_LT((lti::frequency_response(s, w) - lti::frequency_response(b.system, w)).norm(),
              1e-9 * (1.0 + lti::frequency_response(s, w).norm()))
        << "omega " << w;
  }
  for (int i = 1; i < b.hankel_singular_values.size(); ++i)
    EXPECT_GE(b.hankel_singular_values(i - 1), b.hankel_singular_values(i));
}

TEST(BalancedRealization, UnstableSystemIsAnInputError) {
  const lti::StateSpace s = lti::transfer_function({1.0}, {1.0, -1.0}, "u", "y");
  EXPECT_THROW(lti::balanced_realization(s, "unstable"), InputError);
}

TEST(Discretization, ScalarZohIsAnalytic) {
  const lti::StateSpace s = lti::make_state_space(Eigen::MatrixXd::Constant(1, 1, -2.0), Eigen::MatrixXd::Constant(1, 1, 3.0),
                                                  Eigen::MatrixXd::Constant(1, 1, 1.0), Eigen::MatrixXd::Zero(1, 1));
  const lti::StateSpace d = lti::discretize_zoh(s, 0.1);
  EXPECT_NEAR(d.A(0, 0), std::exp(-0.2), 1e-15);
  EXPECT_NEAR(d.B(0, 0), 1.5 * (1.0 - std::exp(-0.2)), 1e-15);
  EXPECT_THROW(lti::discretize_zoh(s, 0.0), InputError);
}

TEST(LoopMargins, ThirdOrderLoopMatchesTheTextbook) {
  // L(s) = K / (s (s + 1)(s + 2)), K = 2: the phase crossover is at
  // sqrt(2) rad/s with |L| = K/6, so GM = 20 log10(6/K) = 9.542 dB.
  const lti::StateSpace plant = lti::transfer_function({1.0}, {1.0, 3.0, 2.0, 0.0}, "u", "y");
  const lti::StateSpace controller = lti::static_gain(Eigen::MatrixXd::Constant(1, 1, -2.0), {"y"}, {"u"});
  const auto m = control::input_loop_margins(plant, controller);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_NEAR(m[0].gain_margin_db, 20.0 * std::log10(3.0), 1e-6);
  EXPECT_NEAR(m[0].phase_crossover_rad_s, std::sqrt(2.0), 1e-6);
  // gain crossover: w^2 (w^2 + 1)(w^2 + 4) = 4, solved here by bisection
  double lo = 0.1, hi = 2.0;
  for (int i = 0; i < 200; ++i) {
    const double w = 0.5 * (lo + hi);
    (w * w * (w * w + 1) * (w * w + 4) > 4.0 ? hi : lo) = w;
  }
  const double wc = 0.5 * (lo + hi);
  const double pm = 180.0 - 90.0 - std::atan(wc) * 180.0 / M_PI - std::atan(wc / 2.0) * 180.0 / M_PI;
  EXPECT_NEAR(m[0].gain_crossover_rad_s, wc, 1e-6);
  EXPECT_NEAR(m[0].phase_margin_deg, pm, 1e-4);
  EXPECT_TRUE(std::isinf(m[0].lower_gain_margin_db));
}

TEST(Actuator, PositionAndRateLimits) {
  control::FirstOrderActuator a{"elevator", "rad", 0.1, -0.4, 0.25, 0.6};
  control::ActuatorActivity act;
  EXPECT_DOUBLE_EQ(control::actuator_rate(a, 0.0, 0.01, &act), 0.1);  // (0.01 - 0)/0.1
  EXPECT_FALSE(act.position_limited);
  EXPECT_FALSE(act.rate_limited);
  EXPECT_DOUBLE_EQ(control::actuator_rate(a, 0.0, 1.0, &act), 0.6);  // clipped to 0.25, rate 2.5 -> 0.6
  EXPECT_TRUE(act.position_limited);
  EXPECT_TRUE(act.rate_limited);
  EXPECT_DOUBLE_EQ(control::actuator_rate(a, 0.25, 1.0, &act), 0.0);  // at the stop
  a.time_constant_s = 0.0;
  EXPECT_THROW(a.validate(), InputError);
}

lpv::GriddedLpvSystem two_gains(double rate_bound) {
  std::vector<lpv::SchedulingParameter> p = {{"speed", "m/s", {100.0, 200.0}, -rate_bound, rate_bound}};
  return lpv::GriddedLpvSystem(p, {lti::static_gain(Eigen::MatrixXd::Constant(1, 1, 1.0), {"y"}, {"u"}),
                                   lti::static_gain(Eigen::MatrixXd::Constant(1, 1, 3.0), {"y"}, {"u"})});
}

TEST(SampledController, InterpolatesAndCountsEveryExit) {
  control::SampledLpvController k(two_gains(1.0), 0.02);
  Eigen::VectorXd y(1), rho(1), rate(1);
  y << 1.0;
  rho << 150.0;
  rate << 0.0;
  EXPECT_DOUBLE_EQ(k.step(0.0, rho, rate, y)(0), 2.0);
  EXPECT_FALSE(k.violations().any());
  rho << 250.0;  // held at 200: gain 3, counted
  EXPECT_DOUBLE_EQ(k.step(0.02, rho, rate, y)(0), 3.0);
  EXPECT_EQ(k.violations().outside_grid, 1);
  EXPECT_EQ(k.violations().above[0], 1);
  EXPECT_DOUBLE_EQ(k.violations().first_violation_time_s, 0.02);
  rho << 150.0;
  rate << 2.0;  // rate outside [-1, 1]
  k.step(0.04, rho, rate, y);
  EXPECT_EQ(k.violations().rate_violation, 1);
  EXPECT_EQ(k.violations().samples, 3);
}

TEST(SampledController, DynamicNodeIsTheZohOfTheNode) {
  const lti::StateSpace s = lti::make_state_space(Eigen::MatrixXd::Constant(1, 1, -2.0), Eigen::MatrixXd::Constant(1, 1, 3.0),
                                                  Eigen::MatrixXd::Constant(1, 1, 1.0), Eigen::MatrixXd::Zero(1, 1),
                                                  {"x"}, {"y"}, {"u"});
  std::vector<lpv::SchedulingParameter> p = {{"speed", "m/s", {100.0, 200.0}}};
  control::SampledLpvController k(lpv::GriddedLpvSystem(p, {s, s}), 0.1);
  Eigen::VectorXd y(1), rho(1), rate(1);
  y << 1.0;
  rho << 120.0;
  rate << 0.0;
  double x = 0.0;
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(k.step(0.1 * i, rho, rate, y)(0), x, 1e-14);
    x = std::exp(-0.2) * x + 1.5 * (1.0 - std::exp(-0.2));
  }
}

TEST(PointwiseScheduling, BalancesEveryStableNode) {
  std::vector<lti::StateSpace> nodes;
  for (double p : {1.0, 2.0}) nodes.push_back(lti::transfer_function({p}, {1.0, p}, "y", "u"));
  std::vector<lpv::SchedulingParameter> par = {{"speed", "m/s", {100.0, 200.0}}};
  const auto s = control::schedule_pointwise(par, nodes, {});
  EXPECT_EQ(s.nodes_balanced, 2);
  EXPECT_TRUE(s.note.empty());
  // p/(s+p): Hankel singular value 1/2 for every p
  EXPECT_NEAR(s.hankel_singular_values[1](0), 0.5, 1e-12);
}

}  // namespace
}  // namespace aerolpv

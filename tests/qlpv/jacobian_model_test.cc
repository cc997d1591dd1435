// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/qlpv/jacobian_model.h"

#include <cstdio>
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "aerolpv/core/error.h"
#include "aerolpv/model/nonlinear_model.h"
#include "aerolpv/qlpv/qlpv_form_model.h"
#include "aerolpv/qlpv/state_transformation_model.h"
#include "aerolpv/sim/simulator.h"
#include "linear/finite_difference.h"
#include "qlpv/qlpv_test_support.h"

namespace aerolpv {
namespace {

using ::testing::HasSubstr;
using units::kDegToRad;

TEST(QlpvJacobian, EqualsTheNonlinearModelAtTheTrim) {
  const JacobianModel model(test::b747(), {});
  EXPECT_EQ(model.name(), "jacobian");
  const TrimResult& t = test::paper_trim();
  EvalDiagnostics diag;
  const StateVectord f = test::rhs(model, t.state.to_vector(), t.controls.to_vector(), &diag);
  EXPECT_LT(test::scaled_rates(*test::b747(), f, 203.0).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_EQ(diag.trim_failures, 0);
}

TEST(QlpvJacobian, IsTheTaylorExpansionAboutTheTrimOfTheCurrentPoint) {
  const JacobianModel model(test::b747(), {});
  std::mt19937 rng(3);
  for (int k = 0; k < 10; ++k) {
    const TrimResult t = test::random_acceptable_trim(rng);
    StateVectord x = t.state.to_vector();
    x(StateIndex::kPitchRate) = 0.01 * (k - 5);
    x(StateIndex::kPitch) += 0.002 * k;
    const InputVectord u = t.controls.to_vector() + InputVectord(0.01, -0.005, 2000.0);
    const JacobianModel::Linearization lin = model.linearization_at(Eigen::Vector3d(
        x(StateIndex::kAlpha), x(StateIndex::kSpeed), x(StateIndex::kAltitude)));
    ASSERT_TRUE(lin.trim.converged);
    // x_eq = [alpha, 0, V, alpha, h]: the deviation lives in q and theta only.
    const StateVectord dx = x - lin.x_eq;
    EXPECT_EQ(dx(StateIndex::kAlpha), 0.0);
    EXPECT_EQ(dx(StateIndex::kSpeed), 0.0);
    EXPECT_EQ(dx(StateIndex::kAltitude), 0.0);
    const ModelJacobians j = model_jacobians(*test::b747(), {}, lin.x_eq, lin.u_eq);
    const StateVectord expected = j.xdot + j.a * dx + j.b * (u - lin.u_eq);
    EXPECT_LT((test::rhs(model, x, u) - expected).norm(), 1e-12 * (1.0 + expected.norm()));
  }
}

TEST(QlpvJacobian, ExactOnTheTrimManifoldAndSecondOrderOff) {
  // Reduced aero model: affine in u, so on q = 0, theta = alpha it is exact.
  const auto ac = test::b747();
  const JacobianModel model(ac, {});
  const NonlinearModel nl(ac, {});
  const TrimResult& t = test::paper_trim();
  const InputVectord u = t.controls.to_vector() + InputVectord(-0.5 * kDegToRad, 0.3 * kDegToRad, 5000.0);
  StateVectord x = t.state.to_vector();
  x(StateIndex::kAlpha) += 0.2 * kDegToRad;
  x(StateIndex::kPitch) = x(StateIndex::kAlpha);
  x(StateIndex::kSpeed) -= 4.0;
  const StateVectord d0 = test::scaled_rates(*ac, test::rhs(model, x, u) - test::rhs(nl, x, u), 200.0);
  EXPECT_LT(d0.cwiseAbs().maxCoeff(), 1e-10);
  double previous = 0.0;
  for (double dth : {0.04, 0.02, 0.01}) {
    StateVectord xo = x;
    xo(StateIndex::kPitch) += dth;
    // alpha' carries g cos(theta - alpha) / V: its linearisation error is
    // second order (V' and h' see sin(theta - alpha): third order).
    const double e = std::abs((test::rhs(model, xo, u) - test::rhs(nl, xo, u))(StateIndex::kAlpha));
    if (previous > 0.0) {
      EXPECT_NEAR(previous / e, 4.0, 0.3);
    }
    previous = e;
  }
}

TEST(QlpvJacobian, JacobiansMatchCentralDifferencesAtRetrimmedPoints) {
  const auto ac = test::b747();
  const JacobianModel model(ac, {});
  const auto f = [&](const StateVectord& xx, const InputVectord& uu) {
    return longitudinal_derivatives<double>(*ac, {}, xx, uu);
  };
  std::mt19937 rng(17);
  int kinks = 0;
  for (int k = 0; k < 8; ++k) {
    const TrimResult t = test::random_acceptable_trim(rng);
    const JacobianModel::Linearization lin = model.linearization_at(
        Eigen::Vector3d(t.state.alpha_rad, t.state.speed_m_s, t.state.altitude_m));
    kinks += test::expect_jacobians_match(lin.jacobians.a, lin.jacobians.b,
                                          test::central_differences(f, lin.x_eq, lin.u_eq), 1e-6,
                                          "jacobian model " + std::to_string(k));
  }
  std::printf("[kinks] %d of %d entries skipped (share %.4f, bound %.4f)\n", kinks, 40 * 8,
              test::kink_share(kinks, 8), test::kMaxKinkShareLevelTrims);
  EXPECT_LE(test::kink_share(kinks, 8), test::kMaxKinkShareLevelTrims) << kinks << " entries skipped as kinks";
}

TEST(QlpvJacobian, CoincidesWithStateTransformationForConvergedTrims) {
  const auto ac = test::b747();
  const JacobianModel jac(ac, {});
  const StateTransformationModel st(ac, {});
  std::mt19937 rng(23);
  for (int k = 0; k < 10; ++k) {
    const TrimResult t = test::random_acceptable_trim(rng);
    StateVectord x = t.state.to_vector();
    x(StateIndex::kPitchRate) = 0.02;
    x(StateIndex::kPitch) -= 0.03;
    const InputVectord u = t.controls.to_vector() + InputVectord(0.005, 0.002, -3000.0);
    const StateVectord a = test::rhs(jac, x, u), b = test::rhs(st, x, u);
    EXPECT_LT(test::scaled_rates(*ac, a - b, x(StateIndex::kSpeed)).cwiseAbs().maxCoeff(), 1e-10);
  }
}

TEST(QlpvJacobian, StopPolicyNamesTimeStateAndReason) {
  JacobianModelOptions o;
  o.retrim.policy = TrimFailurePolicy::kStop;
  const JacobianModel model(test::b747(), {}, o);
  StateVectord x;
  x << 3.0 * kDegToRad, 0.0, 203.0, 3.0 * kDegToRad, 7000.0;  // stabilizer above +3 deg here
  EvalDiagnostics diag;
  StateVectord xdot;
  model.derivatives(12.5, x, test::paper_trim().controls.to_vector(), xdot, diag);
  EXPECT_TRUE(diag.stop_requested);
  EXPECT_TRUE(xdot.allFinite());
  EXPECT_EQ(diag.trim_failures, 1);
  EXPECT_DOUBLE_EQ(diag.first_trim_failure_time_s, 12.5);
  EXPECT_THAT(diag.stop_message, HasSubstr("trim failed at t = 12.50 s, alpha 3.00 deg, V 203.0 m/s, h 7000 m"));
  EXPECT_THAT(diag.stop_message, HasSubstr("stabilizer"));
  EXPECT_THAT(diag.stop_message, HasSubstr("above its maximum"));
}

TEST(QlpvJacobian, ContinuePolicyCountsAndGoesOn) {
  const JacobianModel model(test::b747(), {});  // default: continue
  StateVectord x;
  x << 3.0 * kDegToRad, 0.0, 203.0, 3.0 * kDegToRad, 7000.0;
  EvalDiagnostics diag;
  StateVectord xdot;
  for (double t : {1.0, 2.0, 3.0}) model.derivatives(t, x, test::paper_trim().controls.to_vector(), xdot, diag);
  EXPECT_FALSE(diag.stop_requested);
  EXPECT_EQ(diag.trim_failures, 3);
  EXPECT_DOUBLE_EQ(diag.first_trim_failure_time_s, 1.0);
  // Criterion "unconverged": a converged trim outside the limits is no failure.
  JacobianModelOptions o;
  o.retrim.criterion = TrimFailureCriterion::kNotConverged;
  o.retrim.policy = TrimFailurePolicy::kStop;
  const JacobianModel lenient(test::b747(), {}, o);
  EvalDiagnostics d2;
  lenient.derivatives(1.0, x, test::paper_trim().controls.to_vector(), xdot, d2);
  EXPECT_FALSE(d2.stop_requested);
  EXPECT_EQ(d2.trim_failures, 0);
}

TEST(QlpvJacobian, OutsideTheDataRangeIsAFailureNotAnException) {
  JacobianModelOptions o;
  o.retrim.policy = TrimFailurePolicy::kStop;
  const JacobianModel model(test::b747(), {}, o);
  StateVectord x;
  x << -9.0 * kDegToRad, 0.0, 203.0, -9.0 * kDegToRad, 7000.0;
  EvalDiagnostics diag;
  StateVectord xdot;
  EXPECT_NO_THROW(model.derivatives(4.0, x, test::paper_trim().controls.to_vector(), xdot, diag));
  EXPECT_TRUE(diag.stop_requested);
  EXPECT_TRUE(xdot.allFinite());
  EXPECT_THAT(diag.stop_message, HasSubstr("outside the model's data range"));
  EXPECT_THAT(diag.stop_message, HasSubstr("alpha -9.00 deg"));
}

TEST(QlpvJacobian, BadConstruction) {
  EXPECT_THROW(JacobianModel(nullptr, {}), InputError);
  JacobianModelOptions o;
  o.retrim.trim.max_iterations = 0;
  EXPECT_THROW(JacobianModel(test::b747(), {}, o), InputError);
  EXPECT_EQ(parse_trim_failure_policy("stop"), TrimFailurePolicy::kStop);
  EXPECT_EQ(parse_trim_failure_policy("continue"), TrimFailurePolicy::kContinue);
  try {
    parse_trim_failure_policy("halt");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("stop, continue"));
  }
  EXPECT_EQ(parse_trim_failure_criterion("unconverged"), TrimFailureCriterion::kNotConverged);
  EXPECT_THROW(parse_trim_failure_criterion("x"), InputError);
}

}  // namespace
}  // namespace aerolpv

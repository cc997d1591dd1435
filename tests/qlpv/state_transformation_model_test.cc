// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/qlpv/state_transformation_model.h"

#include <cstdio>
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "aerolpv/core/error.h"
#include "aerolpv/model/longitudinal_dynamics.h"
#include "aerolpv/model/nonlinear_model.h"
#include "aerolpv/qlpv/qlpv_form_model.h"
#include "linear/finite_difference.h"
#include "qlpv/qlpv_test_support.h"

namespace aerolpv {
namespace {

using ::testing::HasSubstr;
using units::kDegToRad;

TEST(QlpvState, TrimFunctionDerivativeIsThePapersEq32) {
  const StateTransformationModel model(test::b747(), {});
  EXPECT_EQ(model.name(), "state");
  std::mt19937 rng(1);
  for (int k = 0; k < 5; ++k) {
    const TrimResult t = test::random_acceptable_trim(rng);
    const StateTransformationMatrices m =
        model.matrices_at(Eigen::Vector3d(t.state.alpha_rad, t.state.speed_m_s, t.state.altitude_m));
    Eigen::Matrix<double, 2, 3> eq32;
    eq32 << 0, 0, 0, 1, 0, 0;  // dq_eq/dz = [0 0 0], dtheta_eq/dz = [1 0 0]
    EXPECT_EQ(m.trim.dw_dz, eq32);
    EXPECT_EQ(m.trim.w_eq(NonSchedulingIndex::kPitchRate), 0.0);
    EXPECT_EQ(m.trim.w_eq(NonSchedulingIndex::kPitch), t.state.alpha_rad);
  }
}

TEST(QlpvState, ZeroAtTheTrim) {
  const StateTransformationModel model(test::b747(), {});
  const TrimResult& t = test::paper_trim();
  EvalDiagnostics diag;
  const StateVectord f = test::rhs(model, t.state.to_vector(), t.controls.to_vector(), &diag);
  EXPECT_LT(f.cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(diag.trim_failures, 0);
}

TEST(QlpvState, ExactOnTheTrimManifoldForAnyInput) {
  const auto ac = test::b747();
  const StateTransformationModel model(ac, {});
  const NonlinearModel nl(ac, {});
  std::mt19937 rng(2);
  for (int k = 0; k < 10; ++k) {
    const TrimResult t = test::random_acceptable_trim(rng);
    const StateVectord x = t.state.to_vector();  // w = w_eq(z)
    std::uniform_real_distribution<double> d(-1.0, 1.0);
    const InputVectord u =
        t.controls.to_vector() + InputVectord(2.0 * kDegToRad * d(rng), 1.0 * kDegToRad * d(rng), 1e4 * d(rng));
    const StateVectord e = test::scaled_rates(*ac, test::rhs(model, x, u) - test::rhs(nl, x, u), t.state.speed_m_s);
    EXPECT_LT(e.cwiseAbs().maxCoeff(), 1e-10) << "trim " << t.BriefReport();
  }
}

TEST(QlpvState, EqualsTheEq31FormExpandedAboutTheTrimOfTheCurrentPoint) {
  const auto ac = test::b747();
  const StateTransformationModel model(ac, {});
  std::mt19937 rng(4);
  for (int k = 0; k < 10; ++k) {
    const TrimResult t = test::random_acceptable_trim(rng);
    StateVectord x = t.state.to_vector();
    x(StateIndex::kPitchRate) = 0.03 * std::uniform_real_distribution<double>(-1, 1)(rng);
    x(StateIndex::kPitch) += 0.05 * std::uniform_real_distribution<double>(-1, 1)(rng);
    const InputVectord u = t.controls.to_vector() + InputVectord(0.01, -0.01, 4000.0);
    const QlpvFormModel form(ac, {}, t.state.alpha_rad, 0.0);
    const StateVectord e = test::scaled_rates(*ac, test::rhs(model, x, u) - test::rhs(form, x, u), t.state.speed_m_s);
    EXPECT_LT(e.cwiseAbs().maxCoeff(), 1e-10);
  }
}

TEST(QlpvState, PartitionsMatchCentralDifferencesOfTheNonlinearModel) {
  const auto ac = test::b747();
  const StateTransformationModel model(ac, {});
  const auto f = [&](const StateVectord& xx, const InputVectord& uu) {
    return longitudinal_derivatives<double>(*ac, {}, xx, uu);
  };
  std::mt19937 rng(6);
  int kinks = 0;
  for (int k = 0; k < 8; ++k) {
    const TrimResult t = test::random_acceptable_trim(rng);
    const StateTransformationMatrices m =
        model.matrices_at(Eigen::Vector3d(t.state.alpha_rad, t.state.speed_m_s, t.state.altitude_m));
    const test::FiniteDifferenceJacobian fd = test::central_differences(f, t.state.to_vector(), t.controls.to_vector());
    // Assemble [A | B] with only the w-columns of A (the z-columns never act).
    StateMatrix a = StateMatrix::Zero();
    InputMatrix b = InputMatrix::Zero();
    const int zs[3] = {StateIndex::kAlpha, StateIndex::kSpeed, StateIndex::kAltitude};
    const int ws[2] = {StateIndex::kPitchRate, StateIndex::kPitch};
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 2; ++c) a(zs[r], ws[c]) = m.a12(r, c);
      b.row(zs[r]) = m.b1.row(r);
    }
    for (int r = 0; r < 2; ++r) {
      for (int c = 0; c < 2; ++c) a(ws[r], ws[c]) = m.a22(r, c);
      b.row(ws[r]) = m.b2.row(r);
    }
    test::FiniteDifferenceJacobian g = fd;
    for (int c : zs) g.j.col(c).setZero();
    kinks += test::expect_jacobians_match(a, b, g, 1e-6, fmt::format("state transformation {}", k));
    // Eq. (7) transformed matrices: the theta row loses dtheta_eq/dalpha times the alpha row.
    EXPECT_LT((m.a22_transformed().row(1) - (m.a22.row(1) - m.a12.row(0))).norm(), 1e-15);
    EXPECT_LT((m.b2_transformed().row(1) - (m.b2.row(1) - m.b1.row(0))).norm(), 1e-15);
    EXPECT_EQ(m.a22_transformed().row(0), m.a22.row(0));
  }
  std::printf("[kinks] %d of %d entries skipped (share %.4f, bound %.4f)\n", kinks, 40 * 8,
              test::kink_share(kinks, 8), test::kMaxKinkShareLevelTrims);
  EXPECT_LE(test::kink_share(kinks, 8), test::kMaxKinkShareLevelTrims) << kinks << " entries skipped as kinks";
}

TEST(QlpvState, StopPolicyOutsideTheTrimMap) {
  StateTransformationOptions o;
  o.retrim.policy = TrimFailurePolicy::kStop;
  const StateTransformationModel model(test::b747(), {}, o);
  StateVectord x;
  x << 2.29 * kDegToRad, 0.0, 215.0, 2.29 * kDegToRad, 7000.0;
  EvalDiagnostics diag;
  StateVectord xdot;
  model.derivatives(7.0, x, test::paper_trim().controls.to_vector(), xdot, diag);
  EXPECT_TRUE(diag.stop_requested);
  EXPECT_THAT(diag.stop_message, HasSubstr("trim failed at t = 7.00 s, alpha 2.29 deg, V 215.0 m/s, h 7000 m"));
  EXPECT_THAT(diag.stop_message, HasSubstr("stabilizer"));
  EXPECT_THROW(StateTransformationModel(nullptr, {}), InputError);
}

}  // namespace
}  // namespace aerolpv

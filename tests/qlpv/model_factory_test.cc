// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/qlpv/model_factory.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "aerolpv/core/error.h"
#include "aerolpv/model/nonlinear_model.h"
#include "qlpv/qlpv_test_support.h"

namespace aerolpv {
namespace {

using ::testing::HasSubstr;
using units::kDegToRad;

/// Small grids so that building every model is quick.
ModelFactoryOptions quick_options() {
  ModelFactoryOptions o;
  o.jacobian_grid.alpha_rad = {1.29 * kDegToRad, 2.29 * kDegToRad, 3.29 * kDegToRad};
  o.jacobian_grid.speed_m_s = {193.0, 203.0, 213.0};
  o.jacobian_grid.altitude_m = {6000.0, 7000.0, 8000.0};
  o.function_grid.alpha_rad = {0.0, 5.0 * kDegToRad};
  o.function_grid.speed_m_s = {180.0, 220.0};
  o.function_grid.altitude_m = {6000.0, 8000.0};
  return o;
}

TEST(QlpvFactory, BuildsEveryNamedModel) {
  for (std::string_view name : kModelNames) {
    const auto m = make_model(name, test::b747(), {}, quick_options());
    ASSERT_NE(m, nullptr);
    EXPECT_EQ(m->name(), name);
  }
}

TEST(QlpvFactory, EveryModelEqualsTheNonlinearModelAtTheTrim) {
  const auto ac = test::b747();
  const TrimResult& t = test::paper_trim();
  const StateVectord x = t.state.to_vector();
  const InputVectord u = t.controls.to_vector();
  const StateVectord f_nl = test::rhs(NonlinearModel(ac, {}), x, u);
  for (std::string_view name : kModelNames) {
    const auto m = make_model(name, ac, {}, quick_options());
    EvalDiagnostics diag;
    const StateVectord f = test::rhs(*m, x, u, &diag);
    EXPECT_LT(test::scaled_rates(*ac, f, 203.0).cwiseAbs().maxCoeff(), 1e-10) << name;
    EXPECT_LT(test::scaled_rates(*ac, f - f_nl, 203.0).cwiseAbs().maxCoeff(), 1e-10) << name;
    EXPECT_FALSE(diag.stop_requested) << name;
    EXPECT_EQ(diag.trim_failures, 0) << name;
  }
}

TEST(QlpvFactory, UnknownNameListsTheAllowedNames) {
  try {
    make_model("lpv", test::b747(), {}, {});
    ADD_FAILURE() << "no throw";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown model 'lpv'"));
    EXPECT_THAT(e.what(), HasSubstr("nonlinear, qlpv-form, jacobian, jacobian-grid, state, function"));
  }
  EXPECT_THROW(make_model("nonlinear", nullptr, {}, {}), InputError);
}

TEST(QlpvFactory, OptionsReachTheModels) {
  ModelFactoryOptions o = quick_options();
  o.gamma = -1.0;
  EXPECT_THROW(make_model("function", test::b747(), {}, o), InputError);
  o = quick_options();
  o.trim_speed_m_s = 215.0;  // does not trim acceptably at alpha 2.29 deg
  try {
    make_model("function", test::b747(), {}, o);
    ADD_FAILURE() << "no throw";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("does not trim acceptably"));
  }
  o = quick_options();
  o.trim_failure_policy = TrimFailurePolicy::kStop;
  const auto jac = make_model("jacobian", test::b747(), {}, o);
  StateVectord x;
  x << 3.0 * kDegToRad, 0.0, 203.0, 3.0 * kDegToRad, 7000.0;
  EvalDiagnostics diag;
  test::rhs(*jac, x, test::paper_trim().controls.to_vector(), &diag);
  EXPECT_TRUE(diag.stop_requested);
}

}  // namespace
}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/qlpv/model_factory.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <string>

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
  // The names are the ones docs/cli.md documents for `simulate --model`.
  std::ifstream doc(std::filesystem::path(AEROLPV_TEST_SOURCE_DIR) / ".." / "docs" / "cli.md");
  ASSERT_TRUE(doc.good());
  std::string text((std::istreambuf_iterator<char>(doc)), std::istreambuf_iterator<char>());
  const size_t at = text.find("`--model` selects");
  ASSERT_NE(at, std::string::npos) << "docs/cli.md no longer documents --model";
  const std::string sentence = text.substr(at, text.find('.', text.find("(Function Substitution)", at)) - at);
  std::set<std::string> documented;
  const std::regex quoted("`([a-z][a-z-]*)`");
  for (auto it = std::sregex_iterator(sentence.begin(), sentence.end(), quoted); it != std::sregex_iterator(); ++it) {
    documented.insert((*it)[1]);
  }
  EXPECT_EQ(documented, std::set<std::string>(kModelNames.begin(), kModelNames.end()));
  // Each builds, has its name, and evaluates a finite right-hand side off the
  // trim; "nonlinear" is the nonlinear model itself there.
  const auto ac = test::b747();
  const TrimResult& t = test::paper_trim();
  StateVectord x = t.state.to_vector();
  x(StateIndex::kAlpha) += 0.3 * kDegToRad;
  x(StateIndex::kSpeed) += 2.0;
  const InputVectord u = t.controls.to_vector();
  for (std::string_view name : kModelNames) {
    const auto m = make_model(name, ac, {}, quick_options());
    ASSERT_NE(m, nullptr);
    EXPECT_EQ(m->name(), name);
    EXPECT_TRUE(test::rhs(*m, x, u).allFinite()) << name;
  }
  EXPECT_EQ(test::rhs(*make_model("nonlinear", ac, {}, quick_options()), x, u), test::rhs(NonlinearModel(ac, {}), x, u));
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

// SPDX-License-Identifier: Apache-2.0
/// @file
/// Running models on one grid and comparing them (analysis/model_comparison.h):
/// the reference has no error index, State Transformation and Jacobian agree,
/// and runs that fail or stop early are results.

#include "aerolpv/analysis/model_comparison.h"

#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/sim/signals.h"
#include "aerolpv/trim/trim.h"
#include "test_utilities/b747.h"

namespace aerolpv {
namespace {

using units::kDegToRad;

bool has_non_finite_text(const std::string& s) {
  return std::regex_search(s, std::regex(R"((^|[^A-Za-z])(nan|NaN|NAN|inf|Inf)([^A-Za-z]|$))"));
}

TEST(ModelComparison, StateAndJacobianAgreeAndTheReferenceHasNoIndex) {
  ComparisonOptions o;
  o.models = {"nonlinear", "state", "jacobian"};
  o.input_specs = {"elevator=step:2:-0.5"};
  o.signals = parse_input_specs(o.input_specs, ".");
  o.sim.duration_s = 20.0;
  const ComparisonResult r = compare_models(test::b747(), AeroOptions{}, o);
  ASSERT_EQ(r.rows.size(), 3u);
  EXPECT_TRUE(r.all_completed());
  EXPECT_FALSE(r.rows[0].comparison.index.has_value());
  ASSERT_TRUE(r.rows[1].comparison.index.has_value());
  ASSERT_TRUE(r.rows[2].comparison.index.has_value());
  const double js = r.rows[1].comparison.index->sum, jj = r.rows[2].comparison.index->sum;
  EXPECT_GT(js, 0.0);
  EXPECT_NEAR(js, jj, 0.05 * js);  // the two are equal in exact arithmetic
  EXPECT_EQ(r.rows[1].comparison.index->samples, 201);
  EXPECT_NE(r.Table().find("state"), std::string::npos);
  EXPECT_FALSE(has_non_finite_text(r.to_json().dump()));
  o.models = {"nonlinear", "no-such-model"};
  EXPECT_THROW(compare_models(test::b747(), AeroOptions{}, o), InputError);
}

TEST(ModelComparison, RunsThatFailOrStopAreResults) {
  // The paper's strong doublet.
  const InputSignals strong = parse_input_specs({"stabilizer=pulses:2-10:+5,20-28:-5"}, ".");
  const TrimResult trim = trim_level_flight(*test::b747(), AeroOptions{}, 2.29 * kDegToRad, 203.0, 7000.0);
  SimulationOptions sim;
  sim.duration_s = 30.0;
  const StateVectord x0 = trim.state.to_vector();
  const InputVectord u0 = trim.controls.to_vector();
  ModelFactoryOptions f;
  f.trim_failure_policy = TrimFailurePolicy::kStop;
  const ModelRun ref = run_model("nonlinear", "nonlinear", test::b747(), AeroOptions{}, f, x0, u0, strong, sim);
  const ModelRun stopped = run_model("state", "state", test::b747(), AeroOptions{}, f, x0, u0, strong, sim);
  const ModelRun broken = run_model("bogus", "bogus", test::b747(), AeroOptions{}, f, x0, u0, strong, sim);
  ASSERT_TRUE(ref.completed());
  EXPECT_EQ(stopped.status, ModelRunStatus::kStoppedByModel);
  EXPECT_EQ(stopped.to_json().at("status"), "stopped_by_model");
  EXPECT_NE(stopped.message.find("trim failed"), std::string::npos) << stopped.message;
  EXPECT_EQ(broken.status, ModelRunStatus::kBuildFailed);
  EXPECT_EQ(broken.to_json().at("status"), "build_failed");
  EXPECT_NE(broken.message.find("unknown model"), std::string::npos) << broken.message;
  const RunComparison c = compare_runs(ref, stopped);
  ASSERT_TRUE(c.index.has_value()) << c.message;
  EXPECT_LT(c.index->coverage, 1.0);
  EXPECT_GT(c.index->coverage, 0.0);
  const RunComparison none = compare_runs(ref, broken);
  EXPECT_FALSE(none.index.has_value());
  EXPECT_NE(none.message.find("unknown model"), std::string::npos);
  EXPECT_TRUE(none.to_json()["sum"].is_null());
}

}  // namespace
}  // namespace aerolpv

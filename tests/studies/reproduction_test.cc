// SPDX-License-Identifier: Apache-2.0
/// @file
/// The reproduction study (studies/marcos_balas_2001: reproduction.h,
/// paper_data.h, report.h): the paper data is read from the data directory,
/// a failing experiment is reported while the rest runs, and the results are
/// deterministic.

#include "marcos_balas_2001/reproduction.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>

#include "aerolpv/analysis/model_comparison.h"
#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/sim/signals.h"
#include "marcos_balas_2001/paper_data.h"
#include "marcos_balas_2001/report.h"
#include "test_utilities/b747.h"
#include "test_utilities/temp_dir.h"

namespace aerolpv {
namespace {
// Its own namespace: tests/studies/control_study_test.cc has its own paper()
// (and a using-directive), and the two files can share a unity batch.
namespace reproduction_study {

namespace fs = std::filesystem;
using units::kDegToRad;

const PaperData& paper() {
  static const PaperData p = load_paper_data(fs::path(AEROLPV_TEST_DATA_DIR) / "paper");
  return p;
}


std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool has_nan_text(const std::string& s) {
  return std::regex_search(s, std::regex(R"((^|[^A-Za-z])(nan|NaN|NAN|inf|Inf)([^A-Za-z]|$))"));
}

TEST(PaperData, ReadsTheTablesAndExperimentsFromTheDataDir) {
  const PaperData& p = paper();
  EXPECT_EQ(p.table3.size(), 15u);
  EXPECT_EQ(p.deflections.size(), 4u);
  EXPECT_EQ(p.function_trim_points.size(), 3u);
  EXPECT_EQ(p.claims.size(), 5u);
  EXPECT_DOUBLE_EQ(p.duration_s, 60.0);
  EXPECT_DOUBLE_EQ(p.trim_point.alpha_deg, 2.29);
  const PaperTable3Row* r = p.table3_row("state", "1");
  ASSERT_NE(r, nullptr);
  EXPECT_FALSE(r->j[0].has_value());  // lost in the paper's text
  ASSERT_TRUE(r->sum.has_value());
  EXPECT_DOUBLE_EQ(*r->sum, 2.6641e-05);
  EXPECT_EQ(p.deflection("strong").inputs.front(), "stabilizer=pulses:2-10:+5,20-28:-5");
  EXPECT_THROW(p.deflection("9"), InputError);
  EXPECT_EQ(p.table3_row("nonsense", "1"), nullptr);
}

TEST(PaperData, MalformedFilesAreDataErrorsNamingTheFile) {
  const aerolpv::testing::TempDir tmp("repro_test_paper");  // unique, removed also on failure
  const fs::path& d = tmp.path();
  fs::copy_file(fs::path(AEROLPV_TEST_DATA_DIR) / "paper" / "marcos_balas_2001_experiments.json",
                d / "marcos_balas_2001_experiments.json");
  {
    std::ofstream out(d / "marcos_balas_2001_table3.csv");
    out << "model,deflection,J1,J2,J3,J4,J5,sum\nstate,1,,1e-8,2e-9,x,1e-6,2e-5\n";
  }
  try {
    load_paper_data(d);
    FAIL() << "no DataError";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("marcos_balas_2001_table3.csv:2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_paper_data(d / "missing"), DataError);
}

TEST(Reproduction, AFailingExperimentIsReportedAndTheRestStillRuns) {
  ReproductionOptions o;
  o.models.jacobian = "no-such-model";
  o.trim_failure_policy = TrimFailurePolicy::kStop;
  o.experiments = {"fig3", "fig5", "table3"};
  const ReproductionResult r = run_reproduction(test::b747(), AeroOptions{}, paper(), o);
  ASSERT_EQ(r.table3.size(), 9u);
  for (const ErrorTableRow& row : r.table3) {
    if (row.model_label == "no-such-model") {
      EXPECT_EQ(row.status, RunOutcome::kNotBuilt);
      EXPECT_FALSE(row.comparison.index.has_value());
      EXPECT_NE(row.message.find("unknown model"), std::string::npos) << row.message;
      ASSERT_TRUE(row.paper.has_value());  // the slot still compares with the paper's Jacobian row
      EXPECT_EQ(row.paper_model, "jacobian");
    } else if (row.model_label == "state") {
      EXPECT_EQ(row.status, RunOutcome::kStoppedByModel);  // leaves the acceptable trim map within seconds
      ASSERT_TRUE(row.comparison.index.has_value());
      EXPECT_LT(row.comparison.index->coverage, 1.0);
    } else {
      EXPECT_EQ(row.model_label, "function");
      EXPECT_EQ(row.status, RunOutcome::kCompleted);
      ASSERT_TRUE(row.comparison.index.has_value());
      EXPECT_EQ(row.comparison.index->coverage, 1.0);
      EXPECT_GT(row.comparison.index->sum, 0.0);
    }
  }
  std::map<std::string, ExperimentStatus> status;
  for (const ExperimentRecord& e : r.experiments) status[e.id] = e.status;
  EXPECT_EQ(status["fig3"], ExperimentStatus::kPartial);
  EXPECT_EQ(status["fig5"], ExperimentStatus::kFailed);
  EXPECT_EQ(status["table3"], ExperimentStatus::kPartial);
  EXPECT_EQ(status["fig1"], ExperimentStatus::kSkipped);
  EXPECT_EQ(status["table4"], ExperimentStatus::kSkipped);
  ASSERT_EQ(r.claims.size(), 5u);
  for (const ClaimVerdict& c : r.claims) {
    EXPECT_FALSE(c.reason.empty()) << c.id;
  }
  const std::string json = r.results_json().dump();
  EXPECT_FALSE(has_nan_text(json));

  const aerolpv::testing::TempDir tmp("repro_test_failing");
  const fs::path& dir = tmp.path();
  write_reproduction_data(r, *test::b747(), dir);
  ReportOptions ro;
  ro.figures_note = "plotting skipped in this test";
  write_reproduction_report(r, ro, dir);
  const std::string md = slurp(dir / "report.md");
  EXPECT_NE(md.find("no-such-model"), std::string::npos);
  EXPECT_NE(md.find("build_failed"), std::string::npos);
  EXPECT_NE(md.find("stopped_by_model"), std::string::npos);
  EXPECT_NE(md.find("figure not drawn"), std::string::npos);
  EXPECT_FALSE(has_nan_text(md));
  EXPECT_TRUE(fs::exists(dir / "report.html"));
  EXPECT_TRUE(fs::exists(dir / "tables" / "table3.csv"));
  EXPECT_TRUE(fs::exists(dir / "data" / "state_defl1.csv"));
  EXPECT_FALSE(fs::exists(dir / "data" / "no-such-model_defl1.csv"));  // nothing simulated, no CSV
}

TEST(Reproduction, ResultsAreIdenticalForAnyThreadCount) {
  ReproductionOptions o;
  o.experiments = {"fig2", "fig4", "fig6"};
  o.map_alpha_rad = {};
  for (double a = -1.0; a <= 6.0 + 1e-9; a += 0.5) o.map_alpha_rad.push_back(a * kDegToRad);
  o.map_speed_m_s = {150, 175, 200, 225, 250};
  o.threads = 1;
  const ReproductionResult a = run_reproduction(test::b747(), AeroOptions{}, paper(), o);
  o.threads = 2;
  const ReproductionResult b = run_reproduction(test::b747(), AeroOptions{}, paper(), o);
  EXPECT_EQ(a.results_json().dump(), b.results_json().dump());
  // The strong doublet pushes both re-trimming models out of the acceptable map.
  bool checked = false;
  for (const ClaimVerdict& c : a.claims) {
    if (c.id != "strong_only_function") continue;
    checked = true;
    EXPECT_EQ(c.verdict, ClaimOutcome::kNotEvaluated);  // fig8 was not selected
  }
  EXPECT_TRUE(checked);
  const ReproductionRun* s = a.run("state/strong");
  ASSERT_NE(s, nullptr);
  EXPECT_GT(s->run.result.summary.trim_failures, 0);
  EXPECT_TRUE(a.fig2.computed);
  EXPECT_GT(a.fig2.map.acceptable, 0u);
}

TEST(Reproduction, InvalidOptionsThrowInputError) {
  ReproductionOptions unknown_id;
  unknown_id.experiments = {"fig9"};
  EXPECT_THROW(run_reproduction(test::b747(), AeroOptions{}, paper(), unknown_id), InputError);
  ReproductionOptions bad_rate;
  bad_rate.output_rate_hz = 0.0;
  EXPECT_THROW(run_reproduction(test::b747(), AeroOptions{}, paper(), bad_rate), InputError);
  const ReproductionOptions defaults;
  EXPECT_THROW(run_reproduction(nullptr, AeroOptions{}, paper(), defaults), InputError);
}

}  // namespace reproduction_study
}  // namespace
}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
// Limits of validity are visible: lookups outside the data, a collapsing
// step, a trim outside the limits and an infeasible decomposition LP are
// counted and reported (summary fields, JSON, messages), never silent.
// docs/reliability.md lists what the user sees for each class.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "aerolpv/core/units.h"
#include "aerolpv/model/nonlinear_model.h"
#include "aerolpv/qlpv/lp_decomposition.h"
#include "aerolpv/sim/simulator.h"
#include "aerolpv/trim/trim.h"
#include "reliability/cli_process.h"
#include "test_utilities/b747.h"

namespace aerolpv::test {
namespace {

using units::kDegToRad;

TEST(ReliabilityLimits, ClampedLookupsAreCountedInTheSimulateJson) {
  ScratchDir dir("limits_clamp");
  // -20 deg of elevator pitches the aircraft up beyond the drag table's CL range.
  const CliResult r = run_cli({"simulate", "--alpha", "2.29", "--speed", "203", "--altitude", "7000",
                               "--input", "elevator=step:1:-20", "--duration", "60", "--out", "x.csv",
                               "--json"},
                              dir.path());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_GT(j["clamped_lookups"].get<long>(), 0);
  ASSERT_TRUE(j["first_clamped_table"].is_string());
  EXPECT_FALSE(j["first_clamped_table"].get<std::string>().empty());
  EXPECT_EQ(j["trim_failures"].get<long>(), 0);
  // The table named is the drag table CD(CL*, M), and rightly so: read from
  // the data set itself (aircraft.json names its file, whose first column is
  // the CL* axis), its CL* axis ends at 1.3, and the run's lift coefficient
  // (the CSV's cl; CL* is larger still, without the negative elevator lift)
  // goes beyond it, while the Mach number stays inside the table's columns.
  EXPECT_EQ(j["first_clamped_table"].get<std::string>(), "cd_mach");
  const fs::path data = fs::path(AEROLPV_TEST_DATA_DIR) / "b747";
  const nlohmann::json ac = nlohmann::json::parse(slurp(data / "aircraft.json"));
  std::string file;
  for (const auto& [key, value] : ac.items()) {
    if (value.is_object() && value.contains("cd_mach")) file = value["cd_mach"].get<std::string>();
  }
  ASSERT_FALSE(file.empty()) << "aircraft.json has no cd_mach table";
  std::istringstream table(slurp(data / file));
  double cl_axis_max = -1e300, mach_axis_max = -1e300;
  bool header = false;
  for (std::string line; std::getline(table, line);) {
    if (line.empty() || line[0] == '#') continue;
    if (!header) {  // CL_star\mach,0.0000,...,0.9200
      header = true;
      mach_axis_max = std::stod(line.substr(line.rfind(',') + 1));
      continue;
    }
    cl_axis_max = std::max(cl_axis_max, std::stod(line.substr(0, line.find(','))));
  }
  EXPECT_DOUBLE_EQ(cl_axis_max, 1.3);
  std::istringstream run_csv(slurp(dir / "x.csv"));
  std::string line;
  std::getline(run_csv, line);
  std::vector<std::string> names;
  for (std::istringstream h(line); std::getline(h, line, ',');) names.push_back(line);
  const auto col = [&](const std::string& n) {
    return static_cast<size_t>(std::find(names.begin(), names.end(), n) - names.begin());
  };
  const size_t icl = col("cl"), imach = col("mach");
  ASSERT_LT(icl, names.size());
  ASSERT_LT(imach, names.size());
  double cl_max = -1e300, mach_max = -1e300;
  while (std::getline(run_csv, line)) {
    std::vector<std::string> f;
    for (std::istringstream ls(line); std::getline(ls, line, ',');) f.push_back(line);
    ASSERT_EQ(f.size(), names.size());
    cl_max = std::max(cl_max, std::stod(f[icl]));
    mach_max = std::max(mach_max, std::stod(f[imach]));
  }
  EXPECT_GT(cl_max, cl_axis_max) << "the run stays inside the CL* axis: why is cd_mach clamped?";
  EXPECT_LT(mach_max, mach_axis_max);
}

TEST(ReliabilityLimits, NoClampedLookupsAtThePaperPoint) {
  ScratchDir dir("limits_noclamp");
  const CliResult r = run_cli({"simulate", "--alpha", "2.29", "--speed", "203", "--altitude", "7000",
                               "--input", "elevator=step:2:-0.5", "--duration", "20", "--out", "x.csv",
                               "--json"},
                              dir.path());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["clamped_lookups"].get<long>(), 0);
  EXPECT_TRUE(j["first_clamped_table"].is_null());
}

TEST(ReliabilityLimits, AbsurdInputEndsTheRunWithAStatusAndExitCode1) {
  ScratchDir dir("limits_absurd");
  // 1e300 N per engine: the step size collapses (DOPRI5) at the step edge.
  const CliResult r = run_cli({"simulate", "--alpha", "2.29", "--speed", "203", "--altitude", "7000",
                               "--input", "thrust=step:1:1e300", "--duration", "10", "--out", "x.csv",
                               "--json"},
                              dir.path());
  EXPECT_EQ(r.code, 1) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "step_size_collapse");
  EXPECT_FALSE(j["completed"].get<bool>());
  EXPECT_NE(j["message"].get<std::string>().find("min_step_s"), std::string::npos);
  EXPECT_LT(j["final_time_s"].get<double>(), 10.0);
}

TEST(ReliabilityLimits, StepSizeCollapseIsReportedInTheSummary) {
  const auto& ac = test::b747();
  const AeroOptions aero;
  const TrimResult trim = trim_level_flight(*ac, aero, 2.29 * kDegToRad, 203.0, 7000.0);
  ASSERT_TRUE(trim.acceptable);
  const NonlinearModel model(ac, aero);
  SimulationOptions opt;
  opt.duration_s = 20.0;
  opt.rtol = 1e-14;
  opt.atol = 1e-16;
  opt.min_step_s = 0.5;  // a 1-deg elevator step needs far smaller steps at this tolerance
  const InputSignals signals = parse_input_specs({"elevator=step:1:-1"}, ".");
  const SimulationResult r = simulate(model, trim.state.to_vector(), trim.controls.to_vector(), signals, opt);
  EXPECT_EQ(r.summary.status, SimulationStatus::kStepSizeCollapse);
  EXPECT_FALSE(r.summary.completed());
  EXPECT_NE(r.summary.message.find("min_step_s"), std::string::npos) << r.summary.message;
  EXPECT_LT(r.summary.final_time_s, opt.duration_s);
  EXPECT_EQ(r.summary.to_json()["status"], "step_size_collapse");
  EXPECT_NE(r.summary.BriefReport().find("step_size_collapse"), std::string::npos)
      << r.summary.BriefReport();
  EXPECT_EQ(r.time_s.size(), r.states.size());
  EXPECT_FALSE(r.time_s.empty());
}

TEST(ReliabilityLimits, TrimOutsideTheLimitsIsReportedNotHidden) {
  ScratchDir dir("limits_trim");
  const CliResult r =
      run_cli({"trim", "--alpha", "12", "--speed", "250", "--altitude", "7000", "--json"}, dir.path());
  ASSERT_EQ(r.code, 0) << r.err;  // an unacceptable trim is a result (docs/cli.md)
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["converged"].get<bool>());
  EXPECT_FALSE(j["acceptable"].get<bool>());
  EXPECT_GE(j["violations"].size(), 1u);
  EXPECT_NE(j["message"].get<std::string>().find("outside the limits"), std::string::npos);
}

TEST(ReliabilityLimits, SimulateFromAnUnacceptableTrimWarns) {
  ScratchDir dir("limits_trim_sim");
  const CliResult r = run_cli({"simulate", "--alpha", "12", "--speed", "250", "--altitude", "7000",
                               "--duration", "1", "--out", "x.csv"},
                              dir.path());
  EXPECT_NE(r.err.find("warning: starting from an unacceptable trim"), std::string::npos) << r.err;
}

TEST(ReliabilityLimits, InfeasibleDecompositionIsAStatusNotAnException) {
  // eta = 0 with F != 0: no coefficients can reproduce F.
  Eigen::VectorXd eta = Eigen::VectorXd::Zero(3), f_eq = Eigen::VectorXd::Ones(3);
  const DecompositionPointResult lp = decompose_point(eta, 1.0, f_eq);
  EXPECT_EQ(lp.status, LpStatus::Infeasible) << lp.BriefReport();
  EXPECT_FALSE(is_solution(lp.status));
  EXPECT_FALSE(lp.message.empty());
  EXPECT_TRUE(std::isinf(lp.eps));
  const nlohmann::json j = lp.to_json();
  EXPECT_EQ(j.dump().find("NaN"), std::string::npos);
  EXPECT_EQ(j.dump().find("inf"), std::string::npos);
  const DecompositionPointResult cf = decompose_point_closed_form(eta, 1.0, f_eq);
  EXPECT_EQ(cf.status, LpStatus::Infeasible);
}

}  // namespace
}  // namespace aerolpv::test

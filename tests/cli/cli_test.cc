// SPDX-License-Identifier: Apache-2.0
// The command-line interface, run as a user would: exit codes, one-line
// errors, JSON fields, and no partial output file on failure.

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_utilities/cli_runner.h"

namespace {
namespace cli_basics {

namespace fs = std::filesystem;

using aerolpv::testing::CliRun;

fs::path scratch_dir() { return aerolpv::testing::cli_scratch_dir(); }

CliRun run(const std::string& args) { return aerolpv::testing::run_cli(args); }

const std::string kPaperPoint = "--alpha 2.29 --speed 203 --altitude 7000";

TEST(Cli, TrimJsonHasTheDocumentedFields) {
  const CliRun r = run("trim " + kPaperPoint + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"converged", "acceptable", "elevator_deg", "stabilizer_deg", "thrust_n",
                          "residual_norm", "iterations", "violations"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_TRUE(j["acceptable"].get<bool>());
  EXPECT_LT(j["residual_norm"].get<double>(), 1e-9);
}

TEST(Cli, SimulateWritesCsvAndJsonSummary) {
  const fs::path csv = scratch_dir() / "run.csv";
  const CliRun r = run("simulate " + kPaperPoint + " --input elevator=step:2:-0.5 --duration 60 --out " +
                    csv.string() + " --rate 10 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "completed");
  for (const char* key : {"alpha_deg", "q_deg_s", "speed_m_s", "theta_deg", "altitude_m"}) {
    EXPECT_TRUE(j["final_state"].contains(key)) << key;
  }
  EXPECT_TRUE(j.contains("rhs_evaluations"));
  EXPECT_TRUE(j.contains("steps"));
  EXPECT_TRUE(j.contains("clamped_lookups"));
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("time_s,alpha_deg,q_deg_s,speed_m_s,theta_deg,altitude_m,elevator_deg,"
                         "stabilizer_deg,thrust_n,mach",
                         0),
            0u);
  int rows = 0;
  for (std::string line; std::getline(in, line);) ++rows;
  EXPECT_EQ(rows, 601);
}

void expect_bad_input(const std::string& args, const std::string& fragment,
                      const fs::path& must_not_exist = {}) {
  const CliRun r = run(args);
  EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(fragment), std::string::npos) << args << "\nstderr: " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line expected: " << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  if (!must_not_exist.empty()) {
    EXPECT_FALSE(fs::exists(must_not_exist)) << must_not_exist;
    for (const auto& e : fs::directory_iterator(must_not_exist.parent_path())) {
      EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << "temporary left: " << e.path();
    }
  }
}

TEST(Cli, BadInputGivesOneLineAndExitCode2) {
  const fs::path csv = scratch_dir() / "bad.csv";
  expect_bad_input("trim " + kPaperPoint + " --bogus", "--bogus");
  expect_bad_input("trim --alpha 2.29 --speed -5 --altitude 7000", "speed = -5 m/s must be positive");
  expect_bad_input("trim --alpha 2.29 --speed nan --altitude 7000", "not a finite number");
  expect_bad_input("trim --alpha 2.29 --speed 203 --altitude 30000", "altitude = 30000 m is outside");
  expect_bad_input("trim --alpha 2.29 --speed 400 --altitude 7000", "outside the data range Mach");
  expect_bad_input("trim --alpha 40 --speed 203 --altitude 7000", "alpha = 40 deg is outside");
  expect_bad_input("simulate " + kPaperPoint + " --input elevator=stp:2:1 --out " + csv.string(),
                   "unknown signal kind 'stp'", csv);
  expect_bad_input("simulate " + kPaperPoint + " --input elevator=step:2:nan --out " + csv.string(),
                   "elevator=step:2:nan", csv);
  expect_bad_input("simulate " + kPaperPoint + " --input elevator=csv:/nonexistent.csv --out " + csv.string(),
                   "/nonexistent.csv", csv);
  expect_bad_input("simulate " + kPaperPoint + " --out /nonexistent_dir/x.csv", "/nonexistent_dir", {});
  expect_bad_input("simulate " + kPaperPoint + " --duration -1 --out " + csv.string(), "duration", csv);
}

TEST(Cli, MalformedInputCsvNamesFileAndLine) {
  const fs::path series = scratch_dir() / "series.csv";
  std::ofstream(series) << "time_s,value\n0,0\n1,abc\n";
  const fs::path csv = scratch_dir() / "out2.csv";
  expect_bad_input("simulate " + kPaperPoint + " --input elevator=csv:" + series.string() + " --out " + csv.string(),
                   "series.csv' line 3", csv);
}

TEST(Cli, HelpExitsZero) {
  EXPECT_EQ(run("--help").code, 0);
  EXPECT_EQ(run("simulate --help").code, 0);
}

TEST(Cli, ExportWritesTheGriddedModel) {
  const fs::path json = scratch_dir() / "jg.json";
  const CliRun r = run("export --model jacobian-grid --out " + json.string() + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto summary = nlohmann::json::parse(r.out);
  EXPECT_EQ(summary["model"], "jacobian-grid");
  std::ifstream in(json);
  const auto file = nlohmann::json::parse(in);
  EXPECT_FALSE(file.empty());
  const fs::path mat = scratch_dir() / "jg.mat";
  EXPECT_EQ(run("export --model jacobian-grid --format mat --out " + mat.string()).code, 0);
  EXPECT_GT(fs::file_size(mat), 1000u);
  const fs::path bad = scratch_dir() / "jg.txt";
  const CliRun b = run("export --model state --out " + bad.string());
  EXPECT_EQ(b.code, 2);
  EXPECT_FALSE(fs::exists(bad));
}

}  // namespace cli_basics
}  // namespace

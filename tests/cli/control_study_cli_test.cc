// SPDX-License-Identifier: Apache-2.0
// aerolpv control-study run as a user would, on a small grid: the report
// directory and its verdicts, and one-line errors with exit code 2 and no
// output directory for bad input.

#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_utilities/cli_runner.h"

namespace aerolpv {
namespace control_study_cli {

namespace fs = std::filesystem;
using testing::run_cli;

TEST(ControlStudyCli, WritesTheReportOnASmallGrid) {
#ifdef AEROLPV_SANITIZED
  GTEST_SKIP() << "release build only (four syntheses)";
#endif
  const fs::path dir = testing::cli_scratch_dir() / "control_small";
  const auto r = run_cli("control-study --out " + dir.string() +
                             " --no-figures --speed-grid 190,230 --altitude-grid 6000,9000 --scenario regulation_2",
                         "control_small");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"report.md", "report.html", "results.json", "timing.json", "data/grid.csv", "data/nodes.csv",
                        "data/run_regulation_2_lpv_bounded.csv"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
  const auto j = nlohmann::json::parse(testing::slurp(dir / "results.json"));
  ASSERT_EQ(j["designs"].size(), 4u);
  EXPECT_EQ(j["runs"].size(), 4u);  // one scenario, four designs
  for (const auto& d : j["designs"]) EXPECT_TRUE(d["ok"].get<bool>()) << d["kind"];
  EXPECT_EQ(j["design_model"]["active_nodes"].get<int>(), 4);
  const std::string md = testing::slurp(dir / "report.md");
  EXPECT_NE(md.find("| rate_bounded_gamma |"), std::string::npos);
  EXPECT_EQ(md.find(" nan "), std::string::npos) << "no NaN printed as a number";
}

TEST(ControlStudyCli, BadInputExitsTwoWithoutOutput) {
  const fs::path dir = testing::cli_scratch_dir() / "control_bad";
  auto r = run_cli("control-study --out " + dir.string() + " --scenario barrel_roll", "control_bad1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown scenario 'barrel_roll'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir));
  r = run_cli("control-study --out " + dir.string() + " --speed-grid 230,190", "control_bad2");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("must increase strictly"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir));
}

}  // namespace control_study_cli
}  // namespace aerolpv

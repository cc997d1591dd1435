// SPDX-License-Identifier: Apache-2.0
// aerolpv lpv-norm and lpv-synthesize, run as a user would: published
// bounds, the controller file read back and verified independently of the
// run, one-line errors with exit code 2 and no partial output file.

#include <filesystem>
#include <fstream>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "aerolpv/lpv/lpv_synthesis.h"
#include "aerolpv/lpv/lpv_system_file.h"
#include "aerolpv/lpv/synthesis_problem.h"
#include "aerolpv/lti/hinf_norm.h"
#include "lpv/lpv_reference_systems.h"
#include "test_utilities/cli_runner.h"

namespace aerolpv {
namespace {

namespace fs = std::filesystem;
using testing::run_cli;

fs::path fixture(const std::string& name) { return fs::path(AEROLPV_TEST_FIXTURE_DIR) / "lpv" / name; }

fs::path write_delta_commutator() {
  const fs::path p = testing::cli_scratch_dir() / "delta_commutator.json";
  lpv::write_lpv_system(lpv::testing::delta_commutator(), p);
  return p;
}

TEST(LpvCli, NormOfTheGridAnalysisTutorialMatchesLpvTools) {
  // LPVTools' grid-analysis tutorial: rate-unbounded bound 1.0024 (published).
  const fs::path sys = write_delta_commutator();
  const auto r = run_cli("lpv-norm " + sys.string() + " --json", "norm1");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "bounded");
  EXPECT_NEAR(j["upper_bound"].get<double>(), 1.0024, 0.005);
  EXPECT_LT(j["lower_bound"].get<double>(), 1e-9);
  // Rate-bounded, basis [1 delta delta^2 delta^3], rate 0.1: never above the
  // rate-unbounded bound, never below the nodal one.
  const auto b = run_cli("lpv-norm " + sys.string() +
                             " --rate delta=-0.1:0.1 --basis 1 --basis delta --basis delta^2 --basis delta^3 --json",
                         "norm2");
  ASSERT_EQ(b.code, 0) << b.err;
  const auto jb = nlohmann::json::parse(b.out);
  EXPECT_EQ(jb["status"], "bounded");
  EXPECT_TRUE(jb["rate_bounded"].get<bool>());
  EXPECT_LE(jb["upper_bound"].get<double>(), j["upper_bound"].get<double>() + 1e-6);
  EXPECT_GE(jb["upper_bound"].get<double>(), jb["lower_bound"].get<double>());
  EXPECT_EQ(jb["basis"].size(), 4u);
}

TEST(LpvCli, NormOfAnUnstablePlantIsReportedNotPrintedAsANumber) {
  const auto r = run_cli("lpv-norm " + (fs::path(AEROLPV_TEST_SOURCE_DIR) / ".." / "examples" / "lpv" /
                                        "rotation_plant.json").string() + " --json", "norm3");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "unstable_node");
  EXPECT_TRUE(j["upper_bound"].is_null());
  for (const auto& node : j["nodes"]) {
    EXPECT_FALSE(node["stable"].get<bool>());
    EXPECT_TRUE(node["hinf_norm"].is_null());  // infinite: null, never a number
  }
}

TEST(LpvCli, SynthesizeWritesAControllerThatIsVerifiedAgainAfterReadingItBack) {
  const fs::path out = testing::cli_scratch_dir() / "K_state_feedback.mat";
  const fs::path report = testing::cli_scratch_dir() / "K_state_feedback.report.json";
  const auto r = run_cli("lpv-synthesize " + fixture("rotation_state_feedback.json").string() + " --out " +
                             out.string() + " --report " + report.string() + " --json",
                         "syn1");
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "verified");
  EXPECT_EQ(nlohmann::json::parse(testing::slurp(report)), j);
  // The same problem through the library gives the same gamma (the same DSDP
  // solves, so to rounding), and the same status.
  const auto p = lpv::read_synthesis_problem(fixture("rotation_state_feedback.json"));
  const lpv::SynthesisResult lib = lpv::solve_synthesis_problem(p);
  ASSERT_TRUE(lib.ok()) << lib.message;
  EXPECT_NEAR(j["gamma"].get<double>(), lib.gamma, 1e-9 * lib.gamma);
  EXPECT_NEAR(j["gamma_optimal"].get<double>(), lib.gamma_optimal, 1e-9 * lib.gamma_optimal);
  // Read the controller back and close the loop at every node and rate vertex:
  // stable, and no frozen-parameter norm above the reported gamma.
  const lpv::GriddedLpvSystem K = lpv::read_lpv_system_file(out);
  const double gamma = j["gamma"].get<double>();
  EXPECT_GT(gamma, 0.8);
  EXPECT_LT(gamma, 1.0);
  const int rate_params = K.num_parameters() - p.plant.num_parameters();
  for (int v = 0; v < (1 << rate_params); ++v) {
    Eigen::VectorXd rate = Eigen::VectorXd::Zero(p.plant.num_parameters());
    if (rate_params > 0) rate(0) = v ? 5.0 : -5.0;
    const lpv::GriddedLpvSystem cl = lpv::close_loop(p.plant, K, p.channels, rate);
    for (int k = 0; k < cl.num_nodes(); ++k) {
      const auto h = lti::hinf_norm(cl.node(k));
      EXPECT_TRUE(h.stable) << k;
      EXPECT_LE(h.norm, gamma * (1 + 1e-6)) << k;
    }
  }
}

TEST(LpvCli, BadInputIsOneLineExitTwoAndNoFile) {
  const fs::path sys = write_delta_commutator();
  const fs::path out = testing::cli_scratch_dir() / "never.json";
  struct Case {
    std::string args, expected;
  } cases[] = {
      {"lpv-norm " + sys.string() + " --rate delta=1:-1", "rate"},
      {"lpv-norm " + sys.string() + " --rate delta", "--rate 'delta' must be NAME=MIN:MAX"},
      {"lpv-norm " + sys.string() + " --rate theta=-1:1", "no scheduling parameter 'theta'"},
      {"lpv-norm " + sys.string() + " --basis 'tan(delta)'", "unknown function 'tan'"},
      {"lpv-norm " + sys.string() + " --sdp-gap-tolerance 2", "sdp.gap_tolerance = 2 is outside (0, 0.5]"},
      {"lpv-norm " + sys.string() + " --inputs nosuch", "nosuch"},
      {"lpv-synthesize " + fixture("rotation_state_feedback.json").string() + " --backoff -1 --out " + out.string(),
       "backoff = -1 is outside [0, 10]"},
      {"lpv-synthesize " + sys.string() + " --out " + out.string(), "unknown entry 'format'"},
  };
  for (const auto& c : cases) {
    const auto r = run_cli(c.args, "bad");
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
}


// Optional entries of the LPV files with null or another wrong type (found
// by mutating system files through the CLI: "unit": null was an internal
// error, exit 3): exit 2, one line naming the entry, no output file.
TEST(LpvCli, NullOrWrongTypeInAnOptionalEntryIsExitTwoNamingIt) {
  const nlohmann::json sys = lpv::lpv_system_to_json(lpv::testing::delta_commutator());
  const fs::path out = testing::cli_scratch_dir() / "never_written.json";
  struct Case {
    std::string tag;
    nlohmann::json file;
    std::string expected;
  };
  std::vector<Case> cases;
  nlohmann::json j = sys;
  j["parameters"][0]["unit"] = nullptr;
  cases.push_back({"unit_null", j, "parameters[0].unit = null must be a string"});
  j = sys;
  j["parameters"][0]["unit"] = 3;
  cases.push_back({"unit_number", j, "parameters[0].unit = 3 must be a string"});
  j = sys;
  j["format"] = nullptr;
  cases.push_back({"format_null", j, "key 'format' is null"});
  j = sys;
  j["parameters"][0]["rate_max"] = "fast";
  cases.push_back({"rate_string", j, "parameters[0].rate_max = \"fast\" must be a number or null"});
  for (const auto& c : cases) {
    const fs::path file = testing::cli_scratch_dir() / (c.tag + ".json");
    std::ofstream(file) << c.file.dump(1);
    const auto r = run_cli("lpv-norm " + file.string() + " --report " + out.string(), "null_" + c.tag);
    EXPECT_EQ(r.code, 2) << c.tag << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.tag << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.tag;
  }
  // A block's optional "name" in a synthesis problem.
  const fs::path dir = fs::path(AEROLPV_TEST_SOURCE_DIR) / ".." / "examples" / "lpv";
  nlohmann::json problem = nlohmann::json::parse(testing::slurp(dir / "rotation_problem.json"));
  problem["plant"]["file"] = (dir / "rotation_plant.json").string();
  problem["blocks"][0]["name"] = nullptr;
  const fs::path pfile = testing::cli_scratch_dir() / "name_null_problem.json";
  std::ofstream(pfile) << problem.dump(1);
  const auto r = run_cli("lpv-synthesize " + pfile.string() + " --out " + out.string(), "null_block_name");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("blocks[0].name = null must be a string"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace aerolpv

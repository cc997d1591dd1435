// SPDX-License-Identifier: Apache-2.0
/// @file
/// `aerolpv reproduce` and `aerolpv compare` run as a user would: the whole
/// paper into a temporary directory (all eight figures, both tables, the
/// report in Markdown and HTML, results.json), a second run giving a
/// byte-identical results.json, and bad input exiting with code 2.

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_utilities/cli_runner.h"

namespace {
// Its own namespace: tests/cli/cli_test.cc has a different CliRun, run()
// and scratch_dir(), and the two files can share a unity batch.
namespace reproduce_cli {

namespace fs = std::filesystem;

using aerolpv::testing::CliRun;
using aerolpv::testing::slurp;

fs::path scratch_dir() { return aerolpv::testing::cli_scratch_dir(); }

CliRun run(const std::string& args) { return aerolpv::testing::run_cli(args); }

bool has_nan_text(const std::string& s) {
  return std::regex_search(s, std::regex(R"((^|[^A-Za-z])(nan|NaN|NAN|inf|Inf)([^A-Za-z]|$))"));
}

/// One full reproduction (with figures) shared by the tests below.
const fs::path& full_run_dir() {
  static const fs::path dir = [] {
    const fs::path d = scratch_dir() / "paper";
    const CliRun r = run("reproduce --out " + d.string());
    EXPECT_EQ(r.code, 0) << r.err << r.out;
    return d;
  }();
  return dir;
}

TEST(ReproduceCli, WritesEveryFigureTableAndReport) {
  const fs::path& d = full_run_dir();
  for (const char* f : {"report.md", "report.html", "results.json", "timing.json", "tables/table3.md",
                        "tables/table3.csv", "tables/table4.md", "tables/table4.csv", "tables/claims.md",
                        "figures/figures.json", "data/nonlinear_defl1.csv", "data/trim_map_7000m.csv"}) {
    EXPECT_TRUE(fs::exists(d / f)) << f;
  }
  const nlohmann::json j = nlohmann::json::parse(slurp(d / "results.json"));
  ASSERT_EQ(j["figures"].size(), 8u);
  const std::string md = slurp(d / "report.md");
  const std::string html = slurp(d / "report.html");
  for (const auto& f : j["figures"]) {
    const std::string file = f["file"].get<std::string>();
    ASSERT_TRUE(fs::exists(d / file)) << file;
    EXPECT_GT(fs::file_size(d / file), 10000u) << file;
    EXPECT_EQ(slurp(d / file).substr(1, 3), "PNG") << file;
    EXPECT_NE(md.find("](" + file + ")"), std::string::npos) << file;
    EXPECT_NE(html.find("src=\"" + file + "\""), std::string::npos) << file;
  }
  // Every experiment and claim is there with a status / verdict.
  ASSERT_EQ(j["experiments"].size(), 10u);
  for (const auto& e : j["experiments"]) {
    const std::string s = e["status"].get<std::string>();
    EXPECT_TRUE(s == "ok" || s == "partial" || s == "failed") << e.dump();
  }
  const std::set<std::string> verdicts = {"holds", "partly holds", "does not hold", "not evaluated"};
  ASSERT_EQ(j["claims"].size(), 5u);
  for (const auto& c : j["claims"]) EXPECT_TRUE(verdicts.count(c["verdict"].get<std::string>())) << c.dump();
  // Pinned (docs/reproduction.md, "Claims, one by one"): every experiment but
  // Table 4 succeeds; Table 4 is partial because Function Substitution model 3
  // cannot be built with this data (its Table 2 trim point needs more thrust
  // than the engines have). A change of any status shows here.
  std::map<std::string, std::string> experiment_status;
  for (const auto& e : j["experiments"]) experiment_status[e["id"].get<std::string>()] = e["status"].get<std::string>();
  for (const char* id : {"fig1", "fig2", "fig3", "fig4", "fig5", "fig6", "fig7", "fig8", "table3"}) {
    EXPECT_EQ(experiment_status[id], "ok") << id;
  }
  EXPECT_EQ(experiment_status["table4"], "partial");
  // The five verdicts, each against the paper's claim (data/paper/
  // marcos_balas_2001_experiments.json): claim 1 holds; claims 2, 4, 5 partly
  // hold; claim 3 (only Function Substitution follows the strong doublet) is
  // a KNOWN FAILURE: it does not hold with this data set (docs/qlpv.md §6).
  std::map<std::string, std::string> verdict;
  for (const auto& c : j["claims"]) verdict[c["id"].get<std::string>()] = c["verdict"].get<std::string>();
  EXPECT_EQ(verdict["inside_map_all_track"], "holds");
  EXPECT_EQ(verdict["state_jacobian_close"], "partly holds");
  EXPECT_EQ(verdict["strong_only_function"], "does not hold") << "KNOWN FAILURE of the paper's claim 3; if it "
                                                                 "holds now, update docs/reproduction.md";
  EXPECT_EQ(verdict["function_points_similar"], "partly holds");
  EXPECT_EQ(verdict["retrim_slow"], "partly holds");
  // Table 3 against the paper's (data/paper/marcos_balas_2001_table3.csv, from
  // the paper's Table 3): each sum J within one decade of the paper's, except
  // the known failures, asserted as misses of their documented size
  // (docs/reproduction.md, "Table 3 and Table 4"): deflection 2, where the
  // paper's J of every model is three decades above its deflections 1 and 3
  // and ours is 2.8-4.2 decades below the paper's; and the Jacobian's
  // deflection 3, 1.03 decades above.
  int compared = 0;
  for (const auto& row : j["table3"]) {
    const std::string model = row["model"].get<std::string>();
    const std::string defl = row["deflection"].is_string() ? row["deflection"].get<std::string>()
                                                           : std::to_string(row["deflection"].get<int>());
    ASSERT_TRUE(row["ours"]["sum"].is_number() && row["paper"]["sum"].is_number()) << row.dump();
    const double decades = std::log10(row["ours"]["sum"].get<double>() / row["paper"]["sum"].get<double>());
    const std::string what = model + " deflection " + defl;
    ++compared;
    if (defl == "2") {
      EXPECT_LT(decades, -1.0) << "KNOWN FAILURE (deflection 2, paper's J three decades high) fixed? " << what;
      EXPECT_GT(decades, -5.0) << what;
      std::printf("[KNOWN FAILURE] Table 3 %s: %.2f decades from the paper's (band: +-1)\n", what.c_str(), decades);
    } else if (model == "jacobian" && defl == "3") {
      EXPECT_GT(decades, 1.0) << "KNOWN FAILURE fixed? " << what;
      EXPECT_LT(decades, 1.5) << what;
      std::printf("[KNOWN FAILURE] Table 3 %s: %.2f decades from the paper's (band: +-1)\n", what.c_str(), decades);
    } else {
      EXPECT_LE(std::abs(decades), 1.0) << what << ": " << decades << " decades from the paper's";
    }
  }
  EXPECT_EQ(compared, 9);
  EXPECT_EQ(j["table3"].size(), 9u);
  EXPECT_EQ(j["table4"].size(), 9u);
  // Our values beside the paper's.
  for (const auto& row : j["table3"]) {
    EXPECT_FALSE(row["paper"].is_null()) << row.dump();
    EXPECT_TRUE(row["ours"]["sum"].is_number()) << row.dump();
  }
  EXPECT_NE(md.find("## Table 3"), std::string::npos);
  EXPECT_NE(md.find("## Claims"), std::string::npos);
  EXPECT_NE(md.find("2.6641e-05"), std::string::npos);  // a paper value, read from data/paper
  EXPECT_NE(html.find("id=\"image-check\""), std::string::npos);
  EXPECT_FALSE(has_nan_text(md));
  EXPECT_FALSE(has_nan_text(slurp(d / "results.json")));
  EXPECT_FALSE(has_nan_text(slurp(d / "tables/table3.csv")));
  // Timing only in timing.json.
  const nlohmann::json t = nlohmann::json::parse(slurp(d / "timing.json"));
  EXPECT_GT(t["total_s"].get<double>(), 0.0);
  const std::string results = slurp(d / "results.json");
  for (const char* key : {"wall_time", "build_time_s", "simulate_time_s", "setup_time_s", "solve_time_s"}) {
    EXPECT_EQ(results.find(key), std::string::npos) << key;
  }
  // No temporary files left behind.
  for (const auto& e : fs::recursive_directory_iterator(d)) {
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  }
}

TEST(ReproduceCli, TwoRunsGiveIdenticalResults) {
  // Without figures (they do not enter results.json) to keep the test fast;
  // one run on 1 thread, one on all cores.
  const fs::path a = scratch_dir() / "first";
  const fs::path b = scratch_dir() / "again";
  const CliRun first = run("reproduce --no-figures --out " + a.string());
  ASSERT_EQ(first.code, 0) << first.err;
  const CliRun r = run("reproduce --no-figures --threads 1 --out " + b.string() + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(slurp(a / "results.json"), slurp(b / "results.json"));
  EXPECT_EQ(slurp(a / "tables/table3.csv"), slurp(b / "tables/table3.csv"));
  EXPECT_EQ(slurp(a / "tables/table4.md"), slurp(b / "tables/table4.md"));
  EXPECT_EQ(slurp(a / "tables/claims.md"), slurp(b / "tables/claims.md"));
  EXPECT_EQ(slurp(a / "data/state_strong.csv"), slurp(b / "data/state_strong.csv"));
  // --json: one line with the statuses and verdicts.
  const size_t line = r.out.rfind("\n{");
  ASSERT_NE(line, std::string::npos) << r.out;
  const std::string last = r.out.substr(line + 1);
  const nlohmann::json j = nlohmann::json::parse(last);
  EXPECT_EQ(j["claims"].size(), 5u);
  EXPECT_EQ(j["experiments"].size(), 10u);
  EXPECT_NE(slurp(b / "report.md").find("plotting skipped"), std::string::npos);
}

TEST(ReproduceCli, AFailingModelIsReportedAndTheRestRuns) {
  const fs::path d = scratch_dir() / "failing";
  const CliRun r = run("reproduce --no-figures --models state,jacobian,nosuch --on-trim-failure stop "
                       "--experiments fig4,fig6,fig8 --out " + d.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(d / "results.json"));
  std::map<std::string, std::string> status;
  for (const auto& e : j["experiments"]) status[e["id"].get<std::string>()] = e["status"].get<std::string>();
  EXPECT_EQ(status["fig8"], "failed");
  EXPECT_EQ(status["fig4"], "partial");  // stopped when it left the trim map
  EXPECT_EQ(status["fig6"], "partial");
  EXPECT_EQ(status["table3"], "skipped");
  const std::string md = slurp(d / "report.md");
  EXPECT_NE(md.find("unknown model 'nosuch'"), std::string::npos);
  EXPECT_NE(md.find("coverage"), std::string::npos);
}

TEST(ReproduceCli, BadInputExitsWithCode2AndWritesNothing) {
  EXPECT_EQ(run("reproduce").code, 2);  // --out missing
  const fs::path d = scratch_dir() / "bad";
  CliRun r = run("reproduce --experiments fig9 --out " + d.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("fig9"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "results.json"));
  r = run("reproduce --rate -1 --out " + d.string());
  EXPECT_EQ(r.code, 2);
  r = run("reproduce --out /proc/aerolpv_no_such_dir/x");
  EXPECT_EQ(r.code, 2) << r.err;
  r = run("reproduce --paper-dir /nonexistent --out " + d.string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("marcos_balas_2001"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "results.json"));
}

TEST(CompareCli, PrintsTheErrorIndexOfEachModel) {
  CliRun r = run("compare --models nonlinear,jacobian,state --alpha 2.29 --speed 203 --altitude 7000 "
                 "--input elevator=step:2:-0.5 --duration 30 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["runs"].size(), 3u);
  EXPECT_TRUE(j["runs"][0]["error_index"].is_null());
  for (int k = 1; k < 3; ++k) {
    EXPECT_EQ(j["runs"][k]["status"], "completed");
    EXPECT_GT(j["runs"][k]["error_index"]["sum"].get<double>(), 0.0);
    EXPECT_EQ(j["runs"][k]["error_index"]["coverage"].get<double>(), 1.0);
    EXPECT_EQ(j["runs"][k]["error_index"]["samples"].get<int>(), 301);
  }
  r = run("compare --models nonlinear,state --input stabilizer=pulses:2-10:+5,20-28:-5 --on-trim-failure stop");
  EXPECT_EQ(r.code, 1) << r.err;  // a run stopped early
  EXPECT_NE(r.out.find("stopped_by_model"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("trim failed at t ="), std::string::npos) << r.out;
  EXPECT_FALSE(has_nan_text(r.out));
  EXPECT_EQ(run("compare --models nonlinear,bogus").code, 2);
  EXPECT_EQ(run("compare --models nonlinear,state --rate 0").code, 2);
}

}  // namespace reproduce_cli
}  // namespace

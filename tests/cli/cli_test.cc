// SPDX-License-Identifier: Apache-2.0
// The command-line interface, run as a user would: exit codes, one-line
// errors, JSON fields, and no partial output file on failure.

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "aerolpv/io/lpv_export.h"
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

/// The subcommands docs/cli.md documents (its "## `aerolpv NAME`" sections),
/// each with the `--flags` its section names.
std::map<std::string, std::set<std::string>> documented_commands() {
  std::ifstream in(fs::path(AEROLPV_TEST_SOURCE_DIR) / ".." / "docs" / "cli.md");
  EXPECT_TRUE(in.good()) << "docs/cli.md";
  std::map<std::string, std::set<std::string>> out;
  std::string current;
  const std::regex heading(R"(^## `aerolpv ([a-z-]+)`)"), flag(R"(`(--[a-z][a-z0-9-]*)[ `=])");
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (std::regex_search(line, m, heading)) {
      current = m[1];
      out[current];
      continue;
    }
    if (line.rfind("## ", 0) == 0) current.clear();
    if (current.empty()) continue;
    for (auto it = std::sregex_iterator(line.begin(), line.end(), flag); it != std::sregex_iterator(); ++it) {
      out[current].insert((*it)[1]);
    }
  }
  return out;
}

TEST(Cli, HelpExitsZero) {
  // Against docs/cli.md: the top-level help lists every documented command,
  // and each command's help exits 0 and has every flag its section names.
  const CliRun top = run("--help");
  EXPECT_EQ(top.code, 0) << top.err;
  const auto commands = documented_commands();
  ASSERT_GE(commands.size(), 11u);
  size_t flags = 0;
  for (const auto& [name, documented] : commands) {
    EXPECT_NE(top.out.find(" " + name + " "), std::string::npos) << name << " missing from --help";
    const CliRun h = aerolpv::testing::run_cli(name + " --help", "help_" + name);
    EXPECT_EQ(h.code, 0) << name << ": " << h.err;
    for (const std::string& f : documented) {
      EXPECT_NE(h.out.find(f), std::string::npos) << "docs/cli.md names " << f << " for " << name;
      ++flags;
    }
  }
  EXPECT_GT(flags, 20u);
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
  // Both files read back (the library's readers) hold the same model.
  const aerolpv::LpvExport ej = aerolpv::read_lpv_export(json), em = aerolpv::read_lpv_export(mat);
  ASSERT_EQ(ej.model, "jacobian-grid");
  ASSERT_EQ(em.model, "jacobian-grid");
  ASSERT_EQ(ej.size(), em.size());
  ASSERT_GT(ej.size(), 100u);
  EXPECT_EQ(ej.alpha_rad, em.alpha_rad);
  EXPECT_EQ(ej.speed_m_s, em.speed_m_s);
  EXPECT_EQ(ej.altitude_m, em.altitude_m);
  EXPECT_EQ(ej.mask, em.mask);
  for (size_t k = 0; k < ej.size(); ++k) {
    if (!ej.mask[k]) continue;
    EXPECT_LT((ej.a[k] - em.a[k]).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + ej.a[k].cwiseAbs().maxCoeff())) << k;
  }
  // A at a usable node (the one nearest the paper's point, 2.29 deg, 203 m/s,
  // 7000 m) equals what `aerolpv linearize` computes there (its paper-mode
  // trim and AD Jacobian), to 1e-9.
  constexpr double kPi = 3.14159265358979323846;
  size_t node = ej.size(), ia = 0, iv = 0, ih = 0;
  double best = 1e300;
  for (size_t i = 0; i < ej.alpha_rad.size(); ++i) {
    for (size_t jv = 0; jv < ej.speed_m_s.size(); ++jv) {
      for (size_t k = 0; k < ej.altitude_m.size(); ++k) {
        const size_t n = ej.index(i, jv, k);
        const double d = std::abs(ej.alpha_rad[i] * 180.0 / kPi - 2.29) + std::abs(ej.speed_m_s[jv] - 203.0) / 10.0 +
                         std::abs(ej.altitude_m[k] - 7000.0) / 1000.0;
        if (ej.mask[n] && d < best) {
          best = d;
          node = n;
          ia = i;
          iv = jv;
          ih = k;
        }
      }
    }
  }
  ASSERT_LT(node, ej.size()) << "no usable node";
  const CliRun lin = run(fmt::format("linearize --alpha {:.17g} --speed {:.17g} --altitude {:.17g} --json",
                                     ej.alpha_rad[ia] * 180.0 / kPi, ej.speed_m_s[iv], ej.altitude_m[ih]));
  ASSERT_EQ(lin.code, 0) << lin.err;
  const auto lj = nlohmann::json::parse(lin.out);
  ASSERT_EQ(lj["A"].size(), 5u);
  for (int row = 0; row < 5; ++row) {
    for (int col = 0; col < 5; ++col) {
      const double expected = lj["A"][row][col].get<double>();
      EXPECT_NEAR(ej.a[node](row, col), expected, 1e-9 * std::max(1.0, std::abs(expected))) << row << "," << col;
      EXPECT_NEAR(em.a[node](row, col), expected, 1e-9 * std::max(1.0, std::abs(expected))) << row << "," << col;
    }
  }
  // The mask (acceptable trim at the node) counts as many nodes as
  // `aerolpv trim-map` finds acceptable on the same grid.
  auto list = [](const std::vector<double>& v, double scale) {
    std::string s;
    for (double x : v) {
      if (!s.empty()) s.push_back(',');
      s.append(fmt::format("{:.17g}", x * scale));
    }
    return s;
  };
  const fs::path map = scratch_dir() / "jg_map.csv";
  const CliRun m = run("trim-map --no-progress --alpha " + list(ej.alpha_rad, 180.0 / kPi) +
                       " --speed " + list(ej.speed_m_s, 1.0) + " --altitude " + list(ej.altitude_m, 1.0) +
                       " --out " + map.string());
  ASSERT_EQ(m.code, 0) << m.err;
  std::ifstream mi(map);
  std::string line;
  std::getline(mi, line);
  ASSERT_EQ(line.rfind("alpha_deg,speed_m_s,altitude_m,converged,acceptable,", 0), 0u) << line;
  size_t rows = 0, acceptable = 0;
  while (std::getline(mi, line)) {
    ++rows;
    std::stringstream ls(line);
    std::string cell;
    for (int k = 0; k < 5 && std::getline(ls, cell, ','); ++k) {}
    acceptable += cell == "1" ? 1 : 0;
  }
  EXPECT_EQ(rows, ej.size());
  EXPECT_EQ(acceptable, ej.num_usable());
  EXPECT_GT(acceptable, 0u);
  const fs::path bad = scratch_dir() / "jg.txt";
  const CliRun b = run("export --model state --out " + bad.string());
  EXPECT_EQ(b.code, 2);
  EXPECT_FALSE(fs::exists(bad));
}

}  // namespace cli_basics
}  // namespace

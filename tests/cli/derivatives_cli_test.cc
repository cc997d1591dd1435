// SPDX-License-Identifier: Apache-2.0
// `aerolpv derivatives` and the trim-point options shared with trim and
// linearize (--mode in linearize, --mach), run as a user would.

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_utilities/cli_runner.h"

namespace {
namespace derivatives_cli {

namespace fs = std::filesystem;

using aerolpv::testing::CliRun;

CliRun run(const std::string& args) { return aerolpv::testing::run_cli(args, "derivatives"); }

TEST(DerivativesCli, JsonHasTheDocumentedFields) {
  const CliRun r = run("derivatives --aero complete --mode conventional --mach 0.65 --altitude 6096 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* c : {"CL", "CD", "Cm"}) {
    for (const char* k : {"value", "alpha", "mach", "u_hat", "q_hat", "alpha_dot_hat", "elevator", "stabilizer"}) {
      EXPECT_TRUE(j["nondimensional"][c][k].is_number()) << c << "." << k;
    }
  }
  for (const char* axes : {"body", "stability"}) {
    for (const char* k : {"Xu", "Xw", "Zu", "Zw", "Zwdot", "Zq", "Mu", "Mw", "Mwdot", "Mq", "M_elevator",
                          "M_stabilizer", "X_thrust"}) {
      EXPECT_TRUE(j["dimensional"][axes][k].is_number()) << axes << "." << k;
    }
  }
  EXPECT_NEAR(j["point"]["mach"].get<double>(), 0.65, 1e-9);
  EXPECT_TRUE(j["four_state"]["short_period"]["oscillatory"].get<bool>());
  EXPECT_TRUE(j["trim"]["converged"].get<bool>());
  EXPECT_LT(j["nondimensional"]["Cm"]["alpha"].get<double>(), 0.0);
}

TEST(DerivativesCli, BadInputIsOneLineAndExitTwo) {
  for (const std::string args : {"derivatives --mode pull-up --speed 203 --altitude 7000 --load-factor 1.3",
                                 "derivatives --alpha 2.29 --speed 203 --mach 0.6 --altitude 7000",
                                 "derivatives --mode conventional --altitude 7000",
                                 "derivatives --speed 203 --altitude 7000"}) {
    const CliRun r = run(args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
    EXPECT_EQ(r.out, "") << args;
  }
}

TEST(DerivativesCli, Cr2144AndInterpolationFlagsAndBreakpointReport) {
  // --cr2144 is the four flags it stands for: the same JSON.
  const CliRun a = run("derivatives --cr2144 --mode conventional --mach 0.65 --altitude 6096 --json");
  const CliRun b = run(
      "derivatives --aero complete --drag-correction --cm-correction --cm-mach-slope-correction --no-load-factor "
      "--mode conventional --mach 0.65 --altitude 6096 --json");
  ASSERT_EQ(a.code, 0) << a.err;
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_EQ(nlohmann::json::parse(a.out)["aero"]["interpolation"], "linear");
  // On Mach 0.80 (a breakpoint) the linear report names it; the cubic's does not.
  const CliRun lin = run("linearize --aero complete --mode conventional --mach 0.8 --altitude 12192 --json");
  ASSERT_EQ(lin.code, 0) << lin.err;
  const nlohmann::json lj = nlohmann::json::parse(lin.out);
  bool mach_hit = false;
  for (const auto& h : lj["on_breakpoints"]) mach_hit = mach_hit || h["axis"] == "mach";
  EXPECT_TRUE(mach_hit);
  const CliRun cub = run("derivatives --aero complete --interpolation monotone-cubic --mode conventional --mach 0.8 "
                         "--altitude 12192");
  ASSERT_EQ(cub.code, 0) << cub.err;
  EXPECT_EQ(cub.out.find("mach = 0.8"), std::string::npos) << cub.out;
  // Bad values: one line, exit 2.
  for (const std::string args : {"derivatives --cr2144 --aero reduced --mode conventional --mach 0.6 --altitude 7000",
                                 "derivatives --interpolation spline --mode conventional --mach 0.6 --altitude 7000"}) {
    const CliRun r = run(args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
  }
}

TEST(DerivativesCli, TheFunctionSubstitutionGammaFlagIsRenamed) {
  // --gamma in simulate/compare/export/reproduce was the LP band; it is now
  // --fs-gamma, and the old name says so (one line, exit 2, no output).
  for (const std::string cmd : {"compare --alpha 2.29 --speed 203 --altitude 7000 --models nonlinear,function",
                                "reproduce --out /nonexistent/aerolpv-x --no-figures"}) {
    const CliRun r = run(cmd + " --gamma 0.1");
    EXPECT_EQ(r.code, 2) << cmd;
    EXPECT_NE(r.err.find("--fs-gamma"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  const CliRun ok = run("compare --alpha 2.29 --speed 203 --altitude 7000 --models nonlinear,function --duration 2 "
                        "--fs-gamma 0.2 --json");
  ASSERT_EQ(ok.code, 0) << ok.err;
  // --gamma keeps its meaning in trim: the flight-path angle.
  const CliRun t = run("trim --mode climb --speed 200 --altitude 7000 --gamma 2 --json");
  ASSERT_EQ(t.code, 0) << t.err;
  EXPECT_NEAR(nlohmann::json::parse(t.out)["gamma_deg"].get<double>(), 2.0, 1e-9);
}

TEST(DerivativesCli, LinearizeAcceptsEveryStraightTrimModeAndMach) {
  const CliRun r = run("linearize --mode conventional --mach 0.8 --altitude 6096 --aero complete --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["trim"]["mode"], "conventional");
  EXPECT_NEAR(j["flight"]["mach"].get<double>(), 0.8, 1e-9);
  for (const char* k : {"dynamic_pressure_pa", "CL", "CD", "Cm", "load_factor"}) {
    EXPECT_TRUE(j["flight"][k].is_number()) << k;
  }
  EXPECT_TRUE(j["four_state_modes"]["short_period"]["natural_frequency_rad_s"].is_number());
  // The paper's call is unchanged.
  const CliRun p = run("linearize --alpha 2.29 --speed 203 --altitude 7000 --json");
  ASSERT_EQ(p.code, 0) << p.err;
  EXPECT_EQ(nlohmann::json::parse(p.out)["trim"]["mode"], "paper");
}

}  // namespace derivatives_cli
}  // namespace

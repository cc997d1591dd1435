// SPDX-License-Identifier: Apache-2.0
// No data lost, no partial file: a long CLI run interrupted by SIGINT or
// SIGTERM stops with a message and exit code 130 and leaves neither the
// output file nor a temporary (<out>.tmp-*); after SIGKILL the output file
// does not exist (a temporary may remain: nothing can clean up after
// SIGKILL, docs/reliability.md).
#include <signal.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "reliability/cli_process.h"

namespace aerolpv::test {
namespace {

using namespace std::chrono_literals;

// A legal run that takes minutes: 1e8 fixed RK4 steps, one sample a second.
const std::vector<std::string> kLongSimulate = {
    "simulate", "--alpha", "2.29", "--speed", "203", "--altitude", "7000", "--integrator", "rk4",
    "--step", "0.001", "--duration", "100000", "--rate", "1", "--out", "x.csv"};

void expect_no_output(const ScratchDir& dir) {
  EXPECT_FALSE(fs::exists(dir / "x.csv")) << "the output of an interrupted run exists";
  for (const std::string& name : dir.entries()) {
    EXPECT_EQ(name.find("x.csv.tmp-"), std::string::npos) << "temporary left behind: " << name;
  }
}

/// Runs `args` in `dir`, sends `sig` 0.3 s after the handler is installed,
/// and checks a clean stop: exit 130 and "interrupted; no output written".
void interrupt_and_expect_clean_stop(const std::vector<std::string>& args, const ScratchDir& dir, int sig) {
  CliProcess p(args, dir.path());
  ASSERT_TRUE(p.started());
  // The handler is installed right after the command line is parsed; a
  // signal before that would kill the process by the default action.
  ASSERT_TRUE(p.wait_for_handler(sig, 20s)) << "no handler for signal " << sig;
  std::this_thread::sleep_for(300ms);
  p.send(sig);
  ASSERT_TRUE(p.wait(60s)) << args.front() << " did not stop within 60 s of signal " << sig;
  EXPECT_TRUE(p.exited()) << "killed by the signal instead of stopping cleanly";
  EXPECT_EQ(p.exit_code(), 130) << p.err();
  EXPECT_NE(p.err().find("interrupted"), std::string::npos) << p.err();
  EXPECT_NE(p.err().find("no output written"), std::string::npos) << p.err();
}

void interrupt_and_check(int sig) {
  ScratchDir dir("interrupt");
  interrupt_and_expect_clean_stop(kLongSimulate, dir, sig);
  expect_no_output(dir);
}

TEST(ReliabilityInterrupt, SigintStopsSimulateWithAMessageAndNoFile) { interrupt_and_check(SIGINT); }

TEST(ReliabilityInterrupt, SigtermStopsSimulateWithAMessageAndNoFile) { interrupt_and_check(SIGTERM); }

TEST(ReliabilityInterrupt, SigkillLeavesNoOutputFile) {
  ScratchDir dir("sigkill");
  CliProcess p(kLongSimulate, dir.path());
  ASSERT_TRUE(p.started());
  ASSERT_TRUE(p.wait_for_handler(SIGINT, 20s));
  std::this_thread::sleep_for(300ms);
  p.send(SIGKILL);
  ASSERT_TRUE(p.wait(20s));
  EXPECT_TRUE(p.killed_by(SIGKILL));
  EXPECT_FALSE(fs::exists(dir / "x.csv"));
  // simulate opens its temporary only after the integration, so none exists
  // here either; a kill during the write could leave x.csv.tmp-<pid>-<n>.
  for (const std::string& name : dir.entries()) {
    EXPECT_EQ(name.find("x.csv.tmp-"), std::string::npos) << name;
  }
}

TEST(ReliabilityInterrupt, SigintStopsTrimMapWithNoFile) {
  ScratchDir dir("interrupt_map");
  // 281 x 181 x 25 = 1.3 million trims: minutes even on many cores.
  interrupt_and_expect_clean_stop({"trim-map", "--alpha", "-2:12:0.05", "--speed", "120:300:1", "--altitude",
                                   "0:12000:500", "--out", "x.csv", "--no-progress"},
                                  dir, SIGINT);
  expect_no_output(dir);
}

TEST(ReliabilityInterrupt, SigintStopsReproduceWithNoReport) {
  ScratchDir dir("interrupt_repro");
  // A Fig. 2 map 50 times finer than the default (7001 x 361 points per
  // altitude): seconds of work after the handler is installed.
  interrupt_and_expect_clean_stop({"reproduce", "--out", "paper", "--no-figures", "--map-alpha", "-2:12:0.002",
                                   "--map-speed", "120:300:0.5"},
                                  dir, SIGINT);
  // The output directory may exist (it is created first); nothing is in it.
  if (fs::exists(dir / "paper")) {
    EXPECT_TRUE(fs::is_empty(dir / "paper")) << "files written by an interrupted reproduce";
  }
}

}  // namespace
}  // namespace aerolpv::test

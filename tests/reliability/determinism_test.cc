// SPDX-License-Identifier: Apache-2.0
// Determinism: the same CLI command gives bit-identical output files across
// runs, and (for the OpenMP-parallel trim-map and the SDP layer) across
// thread counts.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "reliability/cli_process.h"

namespace aerolpv::test {
namespace {

const std::vector<std::string> kPaperPoint = {"--alpha", "2.29", "--speed", "203", "--altitude", "7000"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

TEST(ReliabilityDeterminism, SimulateTwiceGivesBitIdenticalCsv) {
  ScratchDir dir("determinism");
  const auto args = with(with({"simulate"}, kPaperPoint),
                         {"--input", "stabilizer=pulses:2-5:+0.5,12-15:-0.5", "--input",
                          "thrust=step:4:5000", "--duration", "30", "--rate", "20"});
  const CliResult a = run_cli(with(args, {"--out", "a.csv"}), dir.path());
  const CliResult b = run_cli(with(args, {"--out", "b.csv"}), dir.path());
  ASSERT_EQ(a.code, 0) << a.err;
  ASSERT_EQ(b.code, 0) << b.err;
  const std::string ca = slurp(dir / "a.csv"), cb = slurp(dir / "b.csv");
  ASSERT_GT(ca.size(), 1000u);
  EXPECT_TRUE(ca == cb) << "two identical simulate runs wrote different bytes";
}

TEST(ReliabilityDeterminism, SimulateRk4CompleteAeroTwiceGivesBitIdenticalCsv) {
  ScratchDir dir("determinism_rk4");
  const auto args = with(with({"simulate"}, kPaperPoint),
                         {"--input", "elevator=doublet:1:2:1", "--aero", "complete", "--integrator",
                          "rk4", "--step", "0.02", "--duration", "20", "--rate", "10"});
  const CliResult a = run_cli(with(args, {"--out", "a.csv"}), dir.path(), {"OMP_NUM_THREADS=1"});
  const CliResult b = run_cli(with(args, {"--out", "b.csv"}), dir.path(), {"OMP_NUM_THREADS=2"});
  ASSERT_EQ(a.code, 0) << a.err;
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_TRUE(slurp(dir / "a.csv") == slurp(dir / "b.csv"));
}

TEST(ReliabilityDeterminism, TrimMapIsBitIdenticalAcrossRunsAndThreadCounts) {
  ScratchDir dir("determinism_map");
  const std::vector<std::string> args = {"trim-map", "--alpha", "0:8:2", "--speed", "180:240:20",
                                         "--altitude", "6000", "--altitude", "9000", "--no-progress"};
  const CliResult a = run_cli(with(args, {"--out", "a.csv"}), dir.path(), {"OMP_NUM_THREADS=1"});
  const CliResult b = run_cli(with(args, {"--out", "b.csv"}), dir.path(), {"OMP_NUM_THREADS=2"});
  const CliResult c = run_cli(with(args, {"--out", "c.csv"}), dir.path(), {"OMP_NUM_THREADS=2"});
  ASSERT_EQ(a.code, 0) << a.err;
  ASSERT_EQ(b.code, 0) << b.err;
  ASSERT_EQ(c.code, 0) << c.err;
  const std::string ca = slurp(dir / "a.csv");
  ASSERT_FALSE(ca.empty());
  EXPECT_TRUE(ca == slurp(dir / "b.csv")) << "trim-map differs between 1 and 2 threads";
  EXPECT_TRUE(slurp(dir / "b.csv") == slurp(dir / "c.csv")) << "trim-map differs between two runs";
}

// The SDP layer (aerolpv's interior-point method, and Eigen's products
// inside it, which may use OpenMP threads for large sizes): the Wu et al.
// output-feedback synthesis writes a byte-identical controller at 1 and 2
// threads and in two runs.
TEST(ReliabilityDeterminism, SynthesisControllerIsBitIdenticalAcrossRunsAndThreadCounts) {
  ScratchDir dir("determinism_synthesis");
  const std::string problem = std::string(AEROLPV_TEST_SOURCE_DIR) + "/../examples/lpv/rotation_problem.json";
  const std::vector<std::string> args = {"lpv-synthesize", problem, "--sdp-backend", "interior_point"};
  const CliResult a = run_cli(with(args, {"--out", "a.json"}), dir.path(), {"OMP_NUM_THREADS=1"});
  const CliResult b = run_cli(with(args, {"--out", "b.json"}), dir.path(), {"OMP_NUM_THREADS=2"});
  const CliResult c = run_cli(with(args, {"--out", "c.json"}), dir.path(), {"OMP_NUM_THREADS=2"});
  ASSERT_EQ(a.code, 0) << a.err;
  ASSERT_EQ(b.code, 0) << b.err;
  ASSERT_EQ(c.code, 0) << c.err;
  const std::string ka = slurp(dir / "a.json");
  ASSERT_FALSE(ka.empty());
  EXPECT_TRUE(ka == slurp(dir / "b.json")) << "the controller differs between 1 and 2 threads";
  EXPECT_TRUE(slurp(dir / "b.json") == slurp(dir / "c.json")) << "the controller differs between two runs";
}

}  // namespace
}  // namespace aerolpv::test

// SPDX-License-Identifier: Apache-2.0
// The LPV reference problems with both SDP backends (aerolpv's
// interior-point method and DSDP) and with cvxopt on the SDPA export: the
// LPVTools grid analysis (rate-unbounded, rate-bounded) and stage 1 of the
// Wu et al. rotation synthesis (state and output feedback). The optima
// agree to 1e-6 relative; the published values are checked in
// lpv_norm_test.cc and lpv_synthesis_test.cc.
#include <stdlib.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>

#include <sys/wait.h>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "aerolpv/lpv/lpv_norm.h"
#include "aerolpv/lpv/lpv_synthesis.h"
#include "aerolpv/lpv/lpv_system_file.h"
#include "aerolpv/lpv/synthesis_problem.h"
#include "lpv/lpv_reference_systems.h"
#include "sdp/second_solver_reports.h"
#include "test_utilities/temp_dir.h"

namespace aerolpv::lpv {
namespace {

namespace fs = std::filesystem;

// A directory of this test's own, removed at the end (also on failure).
struct ScratchDir {
  aerolpv::testing::TempDir dir{"sdp_backends"};
  fs::path path = dir.path();
};

std::pair<int, std::string> run_and_capture(const std::string& cmd) {
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return {-1, "popen failed: " + cmd};
  std::string text;
  char buf[4096];
  size_t got = 0;
  while ((got = std::fread(buf, 1, sizeof buf, pipe)) > 0) text.append(buf, got);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text};
}

bool have_cvxopt() { return std::system("/usr/bin/python3 -c 'import cvxopt' >/dev/null 2>&1") == 0; }

// cvxopt's verdict on an SDPA file against `reference` (1e-6 relative).
void expect_cvxopt_agrees(const fs::path& sdpa, double reference, const std::string& what) {
  if (!have_cvxopt()) {
    if (std::getenv("CI") != nullptr) ADD_FAILURE() << "python3-cvxopt is not installed";
    return;
  }
  const std::string cmd = fmt::format("/usr/bin/python3 '{}' '{}'", AEROLPV_TEST_SOURCE_DIR "/sdp/cvxopt_solve_sdpa.py",
                                      sdpa.string());
  const auto [code, text] = run_and_capture(cmd);
  ASSERT_EQ(code, 0) << cmd << "\n" << text;
  const sdp::cross_check::Verdict v =
      sdp::cross_check::judge_cvxopt(sdp::cross_check::parse_cvxopt_output(text), reference, 1e-6);
  EXPECT_TRUE(v.accepted) << what << ": " << v.reason;
}

sdp::SdpOptions backend(sdp::SdpBackend b, const fs::path& sdpa = {}) {
  sdp::SdpOptions o;
  o.backend = b;
  o.sdpa_path = sdpa;
  return o;
}

void expect_same(double a, double b, const std::string& what) {
  EXPECT_LE(std::abs(a - b), 1e-6 * std::max(1.0, std::abs(b))) << what << ": " << a << " vs " << b;
}

TEST(LpvSdpBackends, GridAnalysisAgreesWithDsdpAndCvxopt) {
  ScratchDir dir;
  ASSERT_FALSE(dir.path.empty());
  const GriddedLpvSystem unbounded = testing::delta_commutator();
  const GriddedLpvSystem bounded = testing::delta_commutator(0.1);
  LpvNormOptions rb;
  rb.basis = polynomial_basis(bounded, "delta", 3);
  const std::pair<const GriddedLpvSystem*, LpvNormOptions> cases[] = {{&unbounded, LpvNormOptions{}}, {&bounded, rb}};
  int i = 0;
  for (const auto& [sys, base] : cases) {
    const std::string what = i == 0 ? "rate-unbounded" : "rate 0.1, [1 d d^2 d^3]";
    LpvNormOptions o = base;
    o.sdp = backend(sdp::SdpBackend::kInteriorPoint, dir.path / fmt::format("norm{}.dat-s", i++));
    const LpvNormResult ipm = lpv_norm(*sys, o);
    ASSERT_EQ(ipm.status, LpvNormStatus::kBounded) << what << "\n" << ipm.FullReport();
    EXPECT_EQ(ipm.sdp.status, sdp::SdpStatus::kOptimal) << what << "\n" << ipm.sdp.FullReport();
    o.sdp = backend(sdp::SdpBackend::kDsdp);
    const LpvNormResult dsdp = lpv_norm(*sys, o);
    ASSERT_EQ(dsdp.status, LpvNormStatus::kBounded) << what << "\n" << dsdp.FullReport();
    expect_same(ipm.sdp.primal_objective, dsdp.sdp.primal_objective, what + ": SDP optimum, IPM vs DSDP");
    expect_same(ipm.upper_bound, dsdp.upper_bound, what + ": certified bound, IPM vs DSDP");
    expect_cvxopt_agrees(dir.path / fmt::format("norm{}.dat-s", i - 1), ipm.sdp.primal_objective, what);
  }
}

// Three rate-bounded analyses of the SDP benchmark set (bench/sdp: the
// random systems 02, 04 and 18, seeds 1002, 1004 and 1018, basis [1 rho],
// rate bound 1; the files are that program's own system files) on which
// the interior-point method used to stall near the optimum: relative gap
// about 1e-7, primal residual 1-2e-8 above its 1e-8 tolerance, so
// `feasible`, not `optimal`. They are proved optimal now and agree with
// cvxopt (its status and residuals judged, then the optimum to 1e-6) and
// with DSDP's verified point.
TEST(LpvSdpBackends, RateBoundedProblemsThatStalledAreOptimalAndAgreeWithCvxopt) {
  ScratchDir dir;
  ASSERT_FALSE(dir.path.empty());
  for (const char* name : {"sdp_bench_random_02.json", "sdp_bench_random_04.json", "sdp_bench_random_18.json"}) {
    const GriddedLpvSystem sys =
        read_lpv_system_file(fs::path(AEROLPV_TEST_FIXTURE_DIR) / "lpv" / name).with_rate_bounds("rho", -1.0, 1.0);
    LpvNormOptions o;
    o.basis = polynomial_basis(sys, "rho", 1);
    const fs::path sdpa = dir.path / (std::string(name) + ".dat-s");
    o.sdp = backend(sdp::SdpBackend::kInteriorPoint, sdpa);
    const LpvNormResult ipm = lpv_norm(sys, o);
    ASSERT_EQ(ipm.status, LpvNormStatus::kBounded) << name << "\n" << ipm.FullReport();
    EXPECT_EQ(ipm.sdp.status, sdp::SdpStatus::kOptimal) << name << "\n" << ipm.sdp.FullReport();
    EXPECT_LE(ipm.sdp.gap, 1e-6) << name;
    expect_cvxopt_agrees(sdpa, ipm.sdp.primal_objective, name);
    o.sdp = backend(sdp::SdpBackend::kDsdp);
    const LpvNormResult dsdp = lpv_norm(sys, o);
    ASSERT_TRUE(dsdp.sdp.usable()) << name << "\n" << dsdp.sdp.FullReport();
    // DSDP's verified point is an upper bound on the optimum: not below it
    // by more than the tolerance.
    EXPECT_GE(dsdp.sdp.primal_objective, ipm.sdp.primal_objective * (1.0 - 1e-6)) << name;
  }
}

// Stage 1 (back-off 0) of the rotation syntheses: the optimal gamma. Its
// optimum is not attained (X, Y grow without bound toward it, up to the
// box |x_i| <= 1e7), so no solver proves it optimal: DSDP stops with
// "indefinite Schur matrix", the interior-point method stalls at a relative
// gap of about 1e-6, and cvxopt (without the box, from the SDPA file) ends
// 'unknown' with a large primal residual. The two backends' verified
// points agree to 1e-6, and so does the synthesis' verified gamma.
TEST(LpvSdpBackends, RotationSynthesisStageOneAgreesWithDsdp) {
  ScratchDir dir;
  ASSERT_FALSE(dir.path.empty());
  const fs::path files[] = {fs::path(AEROLPV_TEST_FIXTURE_DIR) / "lpv" / "rotation_state_feedback.json",
                            fs::path(AEROLPV_TEST_SOURCE_DIR) / ".." / "examples" / "lpv" / "rotation_problem.json"};
  int i = 0;
  for (const auto& file : files) {
    SynthesisProblem p = read_synthesis_problem(file);
    p.options.backoff = 0.0;
    const fs::path sdpa = dir.path / fmt::format("stage1_{}.dat-s", i++);
    p.options.sdp = backend(sdp::SdpBackend::kInteriorPoint, sdpa);
    const SynthesisResult ipm = solve_synthesis_problem(p);
    ASSERT_TRUE(ipm.stage1.usable()) << file << "\n" << ipm.stage1.FullReport();
    EXPECT_TRUE(ipm.stage1.verified);
    p.options.sdp = backend(sdp::SdpBackend::kDsdp);
    const SynthesisResult dsdp = solve_synthesis_problem(p);
    ASSERT_TRUE(dsdp.stage1.usable()) << dsdp.stage1.FullReport();
    expect_same(ipm.gamma_optimal, dsdp.gamma_optimal, file.filename().string() + ": stage-1 gamma, IPM vs DSDP");
    EXPECT_TRUE(fs::exists(sdpa));
  }
  // With the file's own back-off, both give a verified controller with the
  // same gamma (state feedback; the output-feedback one with DSDP is in
  // lpv_synthesis_test.cc, with the interior-point method in
  // ReliabilityDeterminism.SynthesisControllerIsBitIdenticalAcrossRunsAndThreadCounts).
  {
    SynthesisProblem p = read_synthesis_problem(files[0]);
    const fs::path& file = files[0];
    p.options.sdp = backend(sdp::SdpBackend::kInteriorPoint);
    const SynthesisResult ipm = solve_synthesis_problem(p);
    p.options.sdp = backend(sdp::SdpBackend::kDsdp);
    const SynthesisResult dsdp = solve_synthesis_problem(p);
    EXPECT_TRUE(ipm.ok()) << ipm.FullReport();
    EXPECT_TRUE(dsdp.ok()) << dsdp.FullReport();
    expect_same(ipm.gamma, dsdp.gamma, file.filename().string() + ": verified gamma, IPM vs DSDP");
  }
}

}  // namespace
}  // namespace aerolpv::lpv

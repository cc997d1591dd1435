// SPDX-License-Identifier: Apache-2.0
// The judges of the SDP cross-checks (second_solver_reports.h) on recorded
// csdp reports (tests/fixtures/csdp/) and on cvxopt report lines: each
// verdict can fail on any machine, whatever csdp does on its CPU.
#include "sdp/second_solver_reports.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace aerolpv::sdp::cross_check {
namespace {

std::string recorded(const std::string& name) {
  std::ifstream in(std::filesystem::path(AEROLPV_TEST_FIXTURE_DIR) / "csdp" / name);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The optimum of trial 0 of SdpSolver.SdpaExportSolvedByCsdpMatchesDsdp
// (DSDP 2.96090803342 and aerolpv's interior-point method 2.96090803038).
constexpr double kTrial0 = 2.96090803342;
constexpr double kTrial1 = 6.72722893326;

TEST(CsdpReport, ParsesTheObjectivesAndTheDimacsErrors) {
  const CsdpReport r = parse_csdp_output(3, recorded("exit3_reduced_accuracy.txt"));
  ASSERT_TRUE(r.primal_objective && r.dual_objective && r.dimacs);
  EXPECT_EQ(*r.primal_objective, 2.9609080);
  EXPECT_EQ(*r.dual_objective, 2.9609034);
  EXPECT_EQ((*r.dimacs)[2], 9.72e-07);
  EXPECT_EQ((*r.dimacs)[4], -6.74e-07);
  const CsdpReport none = parse_csdp_output(2, recorded("exit2_dual_infeasible.txt"));
  EXPECT_FALSE(none.primal_objective || none.dual_objective || none.dimacs);
}

TEST(CsdpReport, ReducedAccuracyWithSmallDimacsErrorsIsAccepted) {
  const Verdict v = judge_csdp(parse_csdp_output(3, recorded("exit3_reduced_accuracy.txt")), kTrial0);
  EXPECT_TRUE(v.accepted) << v.reason;
  // ... but not against another optimum: the objectives are still compared.
  const Verdict off = judge_csdp(parse_csdp_output(3, recorded("exit3_reduced_accuracy.txt")), kTrial0 * (1 + 1e-5));
  EXPECT_FALSE(off.accepted);
  EXPECT_NE(off.reason.find("objective"), std::string::npos) << off.reason;
}

TEST(CsdpReport, ReducedAccuracyWithALargeDimacsErrorIsRefusedWithTheReport) {
  const Verdict v = judge_csdp(parse_csdp_output(3, recorded("exit3_bad_dual_infeasibility.txt")), kTrial0);
  EXPECT_FALSE(v.accepted);
  EXPECT_NE(v.reason.find("DIMACS error 3 is 3.200e-05"), std::string::npos) << v.reason;
  EXPECT_NE(v.reason.find("Partial Success"), std::string::npos) << "csdp's report is in the message: " << v.reason;
  // A report without DIMACS measures cannot show reduced accuracy to be enough.
  std::string text = recorded("exit3_reduced_accuracy.txt");
  text.erase(text.find("DIMACS"));
  EXPECT_FALSE(judge_csdp(parse_csdp_output(3, text), kTrial0).accepted);
}

TEST(CsdpReport, SolvedIsAcceptedOnlyWithTheSameOptimum) {
  EXPECT_TRUE(judge_csdp(parse_csdp_output(0, recorded("exit0_solved.txt")), kTrial1).accepted);
  EXPECT_FALSE(judge_csdp(parse_csdp_output(0, recorded("exit0_solved.txt")), kTrial1 + 1e-4).accepted);
  // Exit 0 keeps the tighter bound, 1e-6 * max(1, |optimum|): trial 0's
  // reduced-accuracy dual objective would not pass it.
  EXPECT_FALSE(judge_csdp(parse_csdp_output(0, recorded("exit3_reduced_accuracy.txt")), kTrial0).accepted);
}

TEST(CsdpReport, InfeasibleAndOtherExitCodesAreRefused) {
  const Verdict v1 = judge_csdp(parse_csdp_output(1, recorded("exit1_primal_infeasible.txt")), 0.0);
  EXPECT_FALSE(v1.accepted);
  EXPECT_NE(v1.reason.find("primal infeasible"), std::string::npos) << v1.reason;
  EXPECT_NE(v1.reason.find("Certificate of primal infeasibility"), std::string::npos) << v1.reason;
  EXPECT_FALSE(judge_csdp(parse_csdp_output(2, recorded("exit2_dual_infeasible.txt")), 0.0).accepted);
  // Exit 4 (iteration limit) even with a good-looking report.
  EXPECT_FALSE(judge_csdp(parse_csdp_output(4, recorded("exit0_solved.txt")), kTrial1).accepted);
}

TEST(CvxoptReport, OptimalWithSmallResidualsAndTheSameOptimumIsAccepted) {
  const std::string good = "optimal 1.2345678 1.2345677 1.1e-09 9.0e-10 3.0e-11 4.0e-12\n";
  EXPECT_TRUE(judge_cvxopt(parse_cvxopt_output(good), 1.2345678, 1e-6).accepted);
  EXPECT_FALSE(judge_cvxopt(parse_cvxopt_output(good), 1.2346, 1e-6).accepted);
  const Verdict unknown = judge_cvxopt(parse_cvxopt_output("unknown 1.2345678 1.2 1e-2 1e-2 1e-3 1e-3\n"), 1.2345678, 1e-6);
  EXPECT_FALSE(unknown.accepted);
  EXPECT_NE(unknown.reason.find("unknown"), std::string::npos) << unknown.reason;
  // 'optimal' is not enough: the residuals and the gap are checked too.
  EXPECT_FALSE(judge_cvxopt(parse_cvxopt_output("optimal 1.2345678 1.2345677 1e-9 1e-9 2e-6 1e-12\n"), 1.2345678, 1e-6)
                   .accepted);
  EXPECT_FALSE(judge_cvxopt(parse_cvxopt_output("optimal 1.2345678 1.2345677 1e-9 1e-9 1e-12 2e-6\n"), 1.2345678, 1e-6)
                   .accepted);
  EXPECT_FALSE(judge_cvxopt(parse_cvxopt_output("optimal 1.2345678 1.2340000 5e-4 4e-4 1e-12 1e-12\n"), 1.2345678, 1e-6)
                   .accepted);
  EXPECT_FALSE(judge_cvxopt(parse_cvxopt_output("optimal nan nan nan nan nan nan\n"), 1.0, 1e-6).accepted);
}

}  // namespace
}  // namespace aerolpv::sdp::cross_check

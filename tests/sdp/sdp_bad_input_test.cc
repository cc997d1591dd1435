// SPDX-License-Identifier: Apache-2.0
// Bad input to the SDP layer, with both backends: NaN or inf in an LMI, a
// non-symmetric block (input errors naming the LMI, the entry and its
// value), an empty problem, constant LMIs, and problems without a strictly
// feasible point (a clear status, never a crash or a hang; the sanitizer
// phase of CI runs these too).
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "aerolpv/core/error.h"
#include "aerolpv/sdp/sdp_solver.h"

namespace aerolpv::sdp {
namespace {

constexpr SdpBackend kBadInputBackends[] = {SdpBackend::kInteriorPoint, SdpBackend::kDsdp};

SdpOptions bad_input_options(SdpBackend b) {
  SdpOptions o;
  o.backend = b;
  return o;
}

std::string add_lmi_error(const AffineMatrix& F, LmiProblem* p) {
  try {
    p->add_lmi("probe LMI", F);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SdpBadInput, NanOrInfInAnLmiIsAnInputErrorNamingTheEntry) {
  LmiProblem p;
  const int x = p.add_scalar("x");
  Eigen::MatrixXd F0 = -Eigen::MatrixXd::Identity(2, 2);
  F0(1, 0) = F0(0, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(add_lmi_error(AffineMatrix(F0), &p),
            "LMI 'probe LMI': the constant term: entry (2, 1) is nan; every entry must be finite");
  AffineMatrix F(Eigen::MatrixXd(-Eigen::MatrixXd::Identity(2, 2)));
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(2, 2);
  E(1, 1) = std::numeric_limits<double>::infinity();
  F.add_term(x, E);
  EXPECT_EQ(add_lmi_error(F, &p), "LMI 'probe LMI': the coefficient of x: entry (2, 2) is inf; every entry must be finite");
  EXPECT_TRUE(p.lmis().empty());
  EXPECT_THROW(p.set_objective_coefficient(x, std::numeric_limits<double>::infinity()), InputError);
}

TEST(SdpBadInput, NonSymmetricBlockIsAnInputErrorWithBothEntries) {
  LmiProblem p;
  const int x = p.add_scalar("x");
  AffineMatrix F(Eigen::MatrixXd(-Eigen::MatrixXd::Identity(3, 3)));
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(3, 3);
  E(2, 0) = 0.5;
  F.add_term(x, E);
  const std::string msg = add_lmi_error(F, &p);
  EXPECT_NE(msg.find("LMI 'probe LMI': the coefficient of x: it is not symmetric: entry (3, 1) = 0.5 but (1, 3) = 0"),
            std::string::npos) << msg;
  // Not square.
  EXPECT_NE(add_lmi_error(AffineMatrix(Eigen::MatrixXd::Zero(2, 3)), &p).find("must be square"), std::string::npos);
  EXPECT_TRUE(p.lmis().empty());
}

TEST(SdpBadInput, EmptyProblemAndConstantLmisHaveAStatus) {
  for (SdpBackend b : kBadInputBackends) {
    LmiProblem empty;
    const SdpSummary e = solve(empty, bad_input_options(b));
    EXPECT_EQ(e.status, SdpStatus::kOptimal) << e.FullReport();
    EXPECT_EQ(e.x.size(), 0);
    // Variables, no LMI: x = 0 without a cost, unbounded with one.
    LmiProblem free;
    const int x = free.add_scalar("x");
    EXPECT_EQ(solve(free, bad_input_options(b)).status, SdpStatus::kOptimal);
    free.set_objective_coefficient(x, 1.0);
    EXPECT_EQ(solve(free, bad_input_options(b)).status, SdpStatus::kUnbounded);
    // A variable that occurs in no LMI, and constant LMIs that hold or fail.
    LmiProblem holds;
    holds.add_scalar("unused");
    holds.add_lmi("-I <= 0", AffineMatrix(Eigen::MatrixXd(-Eigen::MatrixXd::Identity(2, 2))));
    const SdpSummary h = solve(holds, bad_input_options(b));
    EXPECT_EQ(h.status, SdpStatus::kOptimal) << h.FullReport();
    EXPECT_TRUE(h.verified);
    LmiProblem fails;
    fails.add_scalar("unused");
    fails.add_lmi("I <= 0", AffineMatrix(Eigen::MatrixXd(Eigen::MatrixXd::Identity(2, 2))));
    const SdpSummary f = solve(fails, bad_input_options(b));
    EXPECT_EQ(f.status, SdpStatus::kInfeasible) << f.FullReport();
    EXPECT_FALSE(f.usable());
  }
}

// x >= 0 and x <= 0: one feasible point, no interior. min x has the
// optimum 0; any status but a wrong "optimal" is acceptable, and a usable
// answer must be that point.
TEST(SdpBadInput, NoStrictlyFeasiblePointGivesAStatus) {
  for (SdpBackend b : kBadInputBackends) {
    LmiProblem p;
    const int x = p.add_scalar("x");
    AffineMatrix ge(1, 1), le(1, 1);
    ge.add_term(x, Eigen::MatrixXd::Constant(1, 1, -1.0));
    le.add_term(x, Eigen::MatrixXd::Constant(1, 1, 1.0));
    p.add_lmi("x >= 0", ge);
    p.add_lmi("x <= 0", le);
    p.set_objective_coefficient(x, 1.0);
    const SdpSummary s = solve(p, bad_input_options(b));
    if (s.usable()) {
      EXPECT_TRUE(s.verified) << s.FullReport();
      EXPECT_NEAR(s.x(x), 0.0, 1e-6) << s.FullReport();
    }
    EXPECT_NE(s.status, SdpStatus::kNotSolved);
    EXPECT_FALSE(s.message.empty());

    // P >= 0 and P <= 0 for a 3x3 P: only P = 0.
    LmiProblem q;
    const SymmetricVariable P = q.add_symmetric("P", 3);
    q.add_lmi("P >= 0", -P.expr());
    q.add_lmi("P <= 0", P.expr());
    q.set_objective_coefficient(P.first_index, 1.0);
    const SdpSummary t = solve(q, bad_input_options(b));
    if (t.usable()) {
      EXPECT_TRUE(t.verified) << t.FullReport();
      EXPECT_LE(t.x.cwiseAbs().maxCoeff(), 1e-5) << t.FullReport();
    }
    EXPECT_FALSE(t.message.empty());
  }
}

// [[x, 1], [1, 0]] >= 0 is infeasible, but only weakly: no certificate
// exists, and its violation 1/x -> 0 as x -> infinity. At x near the bound
// 1e7 the violation 1e-7 is within the relative tolerance of the check
// (1e-7 * the largest |eigenvalue|), so a returned point there may verify;
// but it cannot be proved optimal. DSDP calls such a point "converged"
// (docs/lpv.md lists it among DSDP's failure modes); the interior-point
// method does not.
TEST(SdpBadInput, WeaklyInfeasibleLmiIsNeverOptimal) {
  for (SdpBackend b : kBadInputBackends) {
    LmiProblem p;
    const int x = p.add_scalar("x");
    Eigen::MatrixXd F0(2, 2), F1 = Eigen::MatrixXd::Zero(2, 2);
    F0 << 0.0, -1.0, -1.0, 0.0;
    F1(0, 0) = -1.0;
    AffineMatrix F(F0);
    F.add_term(x, F1);
    p.add_lmi("[[x, 1], [1, 0]] >= 0", F);
    const SdpSummary s = solve(p, bad_input_options(b));
    if (b == SdpBackend::kInteriorPoint) {
      EXPECT_NE(s.status, SdpStatus::kOptimal) << s.FullReport();
    }
    if (s.usable()) {
      EXPECT_TRUE(s.verified) << to_string(b) << "\n" << s.FullReport();
      EXPECT_GE(s.x(x), 1e6) << to_string(b) << "\n" << s.FullReport();
    }
  }
}

// Entries of 1e150 (finite, but their squares overflow in a solver):
// a status, and a usable answer only if the independent check holds.
TEST(SdpBadInput, HugeEntriesGiveAStatusNotACrash) {
  for (SdpBackend b : kBadInputBackends) {
    LmiProblem p;
    const int x = p.add_scalar("x");
    AffineMatrix F(Eigen::MatrixXd(-1e150 * Eigen::MatrixXd::Identity(2, 2)));
    F.add_term(x, Eigen::MatrixXd::Identity(2, 2));
    p.add_lmi("x I <= 1e150 I", F);
    p.set_objective_coefficient(x, -1.0);
    const SdpSummary s = solve(p, bad_input_options(b));
    EXPECT_NE(s.status, SdpStatus::kNotSolved);
    if (s.usable()) {
      EXPECT_TRUE(s.verified) << s.FullReport();
    }
  }
}

}  // namespace
}  // namespace aerolpv::sdp

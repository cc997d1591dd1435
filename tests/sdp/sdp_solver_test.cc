// SPDX-License-Identifier: Apache-2.0
// The SDP layer against closed-form optima, a second solver (csdp on the
// SDPA export) and infeasible / unbounded problems.
#include "aerolpv/sdp/sdp_solver.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "aerolpv/core/error.h"
#include "aerolpv/sdp/sdpa_format.h"
#include "test_utilities/temp_dir.h"

namespace aerolpv::sdp {
namespace {

// max y  s.t. diag(1,2,3) - y E_31 >= 0 with E_31 the (3,1)/(1,3) unit pair:
// y^2 <= 1 * 3, so y* = sqrt(3). Fails if an off-diagonal entry lands in the
// wrong place of DSDP's packed storage or is counted twice.
TEST(SdpSolver, OffDiagonalStorageMatchesTheClosedForm) {
  LmiProblem p;
  const int y = p.add_scalar("y");
  Eigen::MatrixXd F0 = Eigen::MatrixXd::Zero(3, 3);
  F0.diagonal() << -1.0, -2.0, -3.0;
  AffineMatrix F(F0);
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(3, 3);
  E(2, 0) = E(0, 2) = 1.0;
  F.add_term(y, E);
  p.add_lmi("probe", F);
  p.set_objective_coefficient(y, -1.0);
  const SdpSummary s = solve(p);
  ASSERT_EQ(s.status, SdpStatus::kOptimal) << s.FullReport();
  EXPECT_NEAR(s.x(y), std::sqrt(3.0), 1e-6);
  EXPECT_TRUE(s.verified);
}

// min t s.t. M <= t I has the optimum lambda_max(M) (Eigen's eigenvalues as
// the independent reference), for random symmetric M.
TEST(SdpSolver, LargestEigenvalueOfRandomMatrices) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  for (int n : {1, 2, 5, 9}) {
    Eigen::MatrixXd M(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) M(i, j) = g(rng);
    M = 0.5 * (M + M.transpose()).eval();
    LmiProblem p;
    const int t = p.add_scalar("t");
    AffineMatrix F(M);
    F.add_term(t, -Eigen::MatrixXd::Identity(n, n));
    p.add_lmi("M - t I <= 0", F);
    p.set_objective_coefficient(t, 1.0);
    const SdpSummary s = solve(p);
    ASSERT_EQ(s.status, SdpStatus::kOptimal) << s.FullReport();
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(M);
    EXPECT_NEAR(s.x(t), es.eigenvalues().maxCoeff(), 1e-6 * std::max(1.0, std::abs(s.x(t))))
        << "n = " << n;
  }
}

// Lyapunov: for stable A, min trace(P) s.t. A'P + PA + I <= 0 is attained by
// the solution of A'P + PA + I = 0 (solved here by Kronecker vectorisation).
TEST(SdpSolver, LyapunovTraceMinimumIsTheLyapunovEquationSolution) {
  Eigen::Matrix3d A;
  A << -1, 2, 0, -0.5, -2, 1, 0, -1, -3;
  const int n = 3;
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(n * n, n * n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        // (A'P + PA)_{ij} = sum_k A_ki P_kj + P_ik A_kj
        L(i + n * j, k + n * j) += A(k, i);
        L(i + n * j, i + n * k) += A(k, j);
      }
  const Eigen::Matrix3d I3 = Eigen::Matrix3d::Identity();
  Eigen::VectorXd rhs = -Eigen::Map<const Eigen::VectorXd>(I3.data(), 9);
  Eigen::VectorXd pvec = L.fullPivLu().solve(rhs);
  Eigen::Matrix3d Pref = Eigen::Map<Eigen::Matrix3d>(pvec.data());

  LmiProblem p;
  const SymmetricVariable P = p.add_symmetric("P", n);
  AffineMatrix lyap = (P.expr() * Eigen::MatrixXd(A)).plus_transpose() +
                      Eigen::MatrixXd(Eigen::Matrix3d::Identity());
  p.add_lmi("A'P + PA + I <= 0", lyap);
  for (int j = 0; j < n; ++j) p.set_objective_coefficient(P.first_index + (j == 0 ? 0 : j == 1 ? 3 : 5), 1.0);
  const SdpSummary s = solve(p);
  ASSERT_EQ(s.status, SdpStatus::kOptimal) << s.FullReport();
  EXPECT_NEAR(s.primal_objective, Pref.trace(), 1e-5 * Pref.trace());
}

TEST(SdpSolver, InfeasibleLmisAreReportedNotThrown) {
  LmiProblem p;
  const int x = p.add_scalar("x");
  AffineMatrix ge1(Eigen::MatrixXd::Constant(1, 1, 1.0));  // 1 - x <= 0
  ge1.add_term(x, Eigen::MatrixXd::Constant(1, 1, -1.0));
  AffineMatrix le_m1(Eigen::MatrixXd::Constant(1, 1, 1.0));  // x + 1 <= 0
  le_m1.add_term(x, Eigen::MatrixXd::Constant(1, 1, 1.0));
  p.add_lmi("x >= 1", ge1);
  p.add_lmi("x <= -1", le_m1);
  p.set_objective_coefficient(x, 1.0);
  const SdpSummary s = solve(p);
  EXPECT_EQ(s.status, SdpStatus::kInfeasible) << s.FullReport();
  EXPECT_FALSE(s.usable());
  EXPECT_FALSE(s.verified);
}

TEST(SdpSolver, InfeasibleMatrixLmiIsReported) {
  // A stable-looking but impossible pair: P >= I and A'P + PA >= 0 for Hurwitz A.
  LmiProblem p;
  const SymmetricVariable P = p.add_symmetric("P", 2);
  Eigen::Matrix2d A;
  A << -1, 1, 0, -2;
  p.add_lmi("P >= I", -P.expr() + Eigen::MatrixXd(Eigen::Matrix2d::Identity()));
  p.add_lmi("A'P + PA >= I", -(P.expr() * Eigen::MatrixXd(A)).plus_transpose() +
                                 Eigen::MatrixXd(Eigen::Matrix2d::Identity()));
  const SdpSummary s = solve(p);
  EXPECT_NE(s.status, SdpStatus::kOptimal) << s.FullReport();
  EXPECT_FALSE(s.verified);
}

TEST(SdpSolver, CostOnAnUnconstrainedVariableIsUnbounded) {
  LmiProblem p;
  const int x = p.add_scalar("x");
  const int z = p.add_scalar("z");
  AffineMatrix F(Eigen::MatrixXd::Constant(1, 1, -1.0));
  F.add_term(x, Eigen::MatrixXd::Constant(1, 1, 1.0));
  p.add_lmi("x <= 1", F);
  p.set_objective_coefficient(z, 1.0);
  EXPECT_EQ(solve(p).status, SdpStatus::kUnbounded);
}

TEST(SdpSolver, NonSymmetricLmiIsAnInputErrorNamingIt) {
  LmiProblem p;
  const int x = p.add_scalar("x");
  AffineMatrix F(2, 2);
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(2, 2);
  E(0, 1) = 1.0;
  F.add_term(x, E);
  try {
    p.add_lmi("lopsided", F);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("lopsided"), std::string::npos) << e.what();
  }
}

// The SDPA export solved by csdp (coinor-csdp) gives the same optimum as
// DSDP. csdp's "dual" objective in its solution file is our c'x.
TEST(SdpSolver, SdpaExportSolvedByCsdpMatchesDsdp) {
  if (std::system("command -v csdp >/dev/null 2>&1") != 0) {
    if (std::getenv("CI") != nullptr) FAIL() << "csdp is not installed (coinor-csdp)";
    GTEST_SKIP() << "csdp is not installed";
  }
  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  const aerolpv::testing::TempDir tmp("sdp_csdp");  // unique, removed also on failure
  const auto& dir = tmp.path();
  for (int trial = 0; trial < 4; ++trial) {
    // min trace(W P) s.t. A'P + PA + Q <= 0 for a random Hurwitz A.
    const int n = 2 + trial;
    Eigen::MatrixXd A(n, n), W(n, n), Q(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        A(i, j) = g(rng);
        W(i, j) = g(rng);
        Q(i, j) = g(rng);
      }
    A.diagonal().array() -= 1.0 + A.cwiseAbs().rowwise().sum().maxCoeff();
    W = (W * W.transpose()).eval() + Eigen::MatrixXd::Identity(n, n);
    Q = (Q * Q.transpose()).eval() + Eigen::MatrixXd::Identity(n, n);
    LmiProblem p;
    const SymmetricVariable P = p.add_symmetric("P", n);
    p.add_lmi("lyapunov", (P.expr() * A).plus_transpose() + Q);
    Eigen::VectorXd c = Eigen::VectorXd::Zero(p.num_variables());
    int k = 0;
    for (int j = 0; j < n; ++j)
      for (int i = j; i < n; ++i, ++k) c(k) = (i == j) ? W(i, i) : 2.0 * W(i, j);
    p.set_objective(c);
    const SdpSummary s = solve(p);
    ASSERT_EQ(s.status, SdpStatus::kOptimal) << s.FullReport();
    const auto in = dir / fmt::format("p{}.dat-s", trial);
    const auto out = dir / fmt::format("p{}.sol", trial);
    write_sdpa(p, in);
    const std::string cmd = fmt::format("csdp '{}' '{}' >/dev/null 2>&1", in.string(), out.string());
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    std::ifstream sol(out);
    Eigen::VectorXd y(p.num_variables());
    for (int i = 0; i < y.size(); ++i) sol >> y(i);
    ASSERT_TRUE(sol.good());
    EXPECT_NEAR(c.dot(y), s.primal_objective, 1e-6 * std::max(1.0, std::abs(s.primal_objective)))
        << "trial " << trial;
  }
}

// The same kind of problems, and an LPV-sized one, solved by cvxopt
// (python3-cvxopt, solvers.sdp) from the SDPA export.
TEST(SdpSolver, SdpaExportSolvedByCvxoptMatchesDsdp) {
  if (std::system("/usr/bin/python3 -c 'import cvxopt' >/dev/null 2>&1") != 0) {
    if (std::getenv("CI") != nullptr) FAIL() << "python3-cvxopt is not installed";
    GTEST_SKIP() << "python3-cvxopt is not installed";
  }
  std::mt19937 rng(5);
  std::normal_distribution<double> g;
  const aerolpv::testing::TempDir tmp("sdp_cvxopt");  // unique, removed also on failure
  const auto& dir = tmp.path();
  for (int trial = 0; trial < 3; ++trial) {
    // min gamma s.t. the bounded real lemma of a random stable system with a
    // constant P: gamma is its H-infinity norm (checked in tests/lpv too).
    const int n = 2 + 2 * trial;
    Eigen::MatrixXd A(n, n), B(n, 2), C(2, n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) A(i, j) = g(rng);
      B(i, 0) = g(rng);
      B(i, 1) = g(rng);
      C(0, i) = g(rng);
      C(1, i) = g(rng);
    }
    A.diagonal().array() -= 1.0 + A.cwiseAbs().rowwise().sum().maxCoeff();
    LmiProblem p;
    const SymmetricVariable P = p.add_symmetric("P", n);
    const int gam = p.add_scalar("gamma");
    BlockMatrix L({n, 2, 2}, {n, 2, 2});
    L.set(0, 0, (P.expr() * A).plus_transpose());
    L.set_symmetric(1, 0, Eigen::MatrixXd(B.transpose()) * P.expr());
    L.set_symmetric(2, 0, AffineMatrix(C));
    AffineMatrix gI(2, 2);
    gI.add_term(gam, Eigen::MatrixXd::Identity(2, 2));
    L.set(1, 1, -gI);
    L.set(2, 2, -gI);
    p.add_lmi("bounded real lemma", L.build(), 1e-9);
    p.add_lmi("P > 0", -P.expr(), 1e-9);
    p.set_objective_coefficient(gam, 1.0);
    const SdpSummary s = solve(p);
    ASSERT_TRUE(s.usable()) << s.FullReport();
    const auto file = dir / fmt::format("brl{}.dat-s", trial);
    write_sdpa(p, file);
    const std::string cmd = fmt::format("/usr/bin/python3 '{}' '{}'", AEROLPV_TEST_SOURCE_DIR "/sdp/cvxopt_solve_sdpa.py",
                                        file.string());
    FILE* pipe = popen(cmd.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    char buf[256] = {0};
    const bool got = std::fgets(buf, sizeof buf, pipe) != nullptr;
    pclose(pipe);
    ASSERT_TRUE(got) << cmd;
    std::istringstream line(buf);
    std::string status;
    double objective = 0.0;
    line >> status >> objective;
    ASSERT_EQ(status, "optimal") << buf;
    EXPECT_NEAR(s.primal_objective, objective, 1e-5 * std::max(1.0, std::abs(objective))) << "trial " << trial;
  }
}

}  // namespace
}  // namespace aerolpv::sdp

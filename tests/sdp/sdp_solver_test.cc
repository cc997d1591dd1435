// SPDX-License-Identifier: Apache-2.0
// The SDP layer, both backends, against closed-form optima, second solvers
// (csdp and cvxopt on the SDPA export) and infeasible / unbounded problems.
#include "aerolpv/sdp/sdp_solver.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <utility>

#include <sys/wait.h>

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "aerolpv/core/error.h"
#include "aerolpv/sdp/sdpa_format.h"
#include "sdp/second_solver_reports.h"
#include "test_utilities/temp_dir.h"

namespace aerolpv::sdp {
namespace {

// Every test with both backends: aerolpv's interior-point method and DSDP
// (the default).
constexpr SdpBackend kBackends[] = {SdpBackend::kInteriorPoint, SdpBackend::kDsdp};

SdpOptions with(SdpBackend b) {
  SdpOptions o;
  o.backend = b;
  return o;
}

// Runs a shell command; its exit code and everything it printed on stdout.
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

// csdp's parameter file: its documented defaults, printlevel 1.
void write_csdp_parameters(const std::filesystem::path& path) {
  std::ofstream(path) << "axtol=1.0e-8\natytol=1.0e-8\nobjtol=1.0e-8\npinftol=1.0e8\ndinftol=1.0e8\n"
                         "maxiter=100\nminstepfrac=0.90\nmaxstepfrac=0.97\nminstepp=1.0e-8\nminstepd=1.0e-8\n"
                         "usexzgap=1\ntweakgap=0\naffine=0\nprintlevel=1\nperturbobj=1\nfastmode=0\n";
}

// max y  s.t. diag(1,2,3) - y E_31 >= 0 with E_31 the (3,1)/(1,3) unit pair:
// y^2 <= 1 * 3, so y* = sqrt(3). Fails if an off-diagonal entry lands in the
// wrong place of DSDP's packed storage (or the interior-point method's
// upper-triangle terms) or is counted twice.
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
  for (SdpBackend b : kBackends) {
    const SdpSummary s = solve(p, with(b));
    ASSERT_EQ(s.status, SdpStatus::kOptimal) << to_string(b) << "\n" << s.FullReport();
    EXPECT_NEAR(s.x(y), std::sqrt(3.0), 1e-6) << to_string(b);
    EXPECT_TRUE(s.verified);
  }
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
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(M);
    for (SdpBackend b : kBackends) {
      const SdpSummary s = solve(p, with(b));
      ASSERT_EQ(s.status, SdpStatus::kOptimal) << to_string(b) << "\n" << s.FullReport();
      EXPECT_NEAR(s.x(t), es.eigenvalues().maxCoeff(), 1e-6 * std::max(1.0, std::abs(s.x(t))))
          << "n = " << n << ", " << to_string(b);
    }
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
  for (SdpBackend b : kBackends) {
    const SdpSummary s = solve(p, with(b));
    ASSERT_EQ(s.status, SdpStatus::kOptimal) << to_string(b) << "\n" << s.FullReport();
    EXPECT_NEAR(s.primal_objective, Pref.trace(), 1e-5 * Pref.trace()) << to_string(b);
  }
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
  for (SdpBackend b : kBackends) {
    const SdpSummary s = solve(p, with(b));
    EXPECT_EQ(s.status, SdpStatus::kInfeasible) << to_string(b) << "\n" << s.FullReport();
    EXPECT_FALSE(s.usable());
    EXPECT_FALSE(s.verified);
  }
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
  for (SdpBackend b : kBackends) {
    const SdpSummary s = solve(p, with(b));
    EXPECT_NE(s.status, SdpStatus::kOptimal) << to_string(b) << "\n" << s.FullReport();
    EXPECT_FALSE(s.verified);
  }
  // aerolpv's interior-point method proves it: a Farkas certificate, checked.
  EXPECT_EQ(solve(p, with(SdpBackend::kInteriorPoint)).status, SdpStatus::kInfeasible);
}

TEST(SdpSolver, CostOnAnUnconstrainedVariableIsUnbounded) {
  LmiProblem p;
  const int x = p.add_scalar("x");
  const int z = p.add_scalar("z");
  AffineMatrix F(Eigen::MatrixXd::Constant(1, 1, -1.0));
  F.add_term(x, Eigen::MatrixXd::Constant(1, 1, 1.0));
  p.add_lmi("x <= 1", F);
  p.set_objective_coefficient(z, 1.0);
  for (SdpBackend b : kBackends) EXPECT_EQ(solve(p, with(b)).status, SdpStatus::kUnbounded) << to_string(b);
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
// the interior-point method and DSDP. csdp's "dual" objective in its solution file is our c'x. csdp's
// answer is judged on its exit code, its printed objectives and its DIMACS
// error measures (second_solver_reports.h): exit 3, "reduced accuracy",
// which csdp 6.2.0 gives on some CPUs (AMD EPYC) for trial 0, counts only
// with every DIMACS error <= 1e-6.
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
    const SdpSummary s = solve(p, with(SdpBackend::kInteriorPoint));
    ASSERT_EQ(s.status, SdpStatus::kOptimal) << s.FullReport();
    const SdpSummary d = solve(p, with(SdpBackend::kDsdp));
    ASSERT_EQ(d.status, SdpStatus::kOptimal) << d.FullReport();
    EXPECT_NEAR(d.primal_objective, s.primal_objective, 1e-6 * std::max(1.0, std::abs(s.primal_objective)))
        << "trial " << trial << ": DSDP against the interior-point method";
    const auto in = dir / fmt::format("p{}.dat-s", trial);
    const auto out = dir / fmt::format("p{}.sol", trial);
    write_sdpa(p, in);
    // csdp reads param.csdp from its working directory: ours, with csdp's
    // documented defaults and printlevel 1 (the objectives and the DIMACS
    // error measures), so that no file elsewhere changes the run.
    write_csdp_parameters(dir / "param.csdp");
    const std::string cmd = fmt::format("cd '{}' && csdp '{}' '{}' 2>&1", dir.string(), in.string(), out.string());
    const auto [exit_code, text] = run_and_capture(cmd);
    const cross_check::Verdict v =
        cross_check::judge_csdp(cross_check::parse_csdp_output(exit_code, text), s.primal_objective);
    ASSERT_TRUE(v.accepted) << "trial " << trial << ": " << v.reason;
    std::ifstream sol(out);
    Eigen::VectorXd y(p.num_variables());
    for (int i = 0; i < y.size(); ++i) sol >> y(i);
    ASSERT_TRUE(sol.good());
    // Its y from the solution file, to the tolerance its exit code allows.
    EXPECT_NEAR(c.dot(y), s.primal_objective,
                cross_check::csdp_objective_tolerance(exit_code, c.dot(y), s.primal_objective))
        << "trial " << trial << ", csdp exit " << exit_code;
  }
}

// The same kind of problems, and an LPV-sized one, solved by cvxopt
// (python3-cvxopt, solvers.sdp) from the SDPA export, against both backends.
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
    const SdpSummary s = solve(p, with(SdpBackend::kInteriorPoint));
    ASSERT_EQ(s.status, SdpStatus::kOptimal) << s.FullReport();
    const SdpSummary d = solve(p, with(SdpBackend::kDsdp));
    ASSERT_TRUE(d.usable()) << d.FullReport();
    EXPECT_NEAR(d.primal_objective, s.primal_objective, 1e-6 * std::max(1.0, std::abs(s.primal_objective)))
        << "trial " << trial << ": DSDP against the interior-point method";
    const auto file = dir / fmt::format("brl{}.dat-s", trial);
    write_sdpa(p, file);
    const std::string cmd = fmt::format("/usr/bin/python3 '{}' '{}'", AEROLPV_TEST_SOURCE_DIR "/sdp/cvxopt_solve_sdpa.py",
                                        file.string());
    const auto [exit_code, text] = run_and_capture(cmd);
    ASSERT_EQ(exit_code, 0) << cmd << "\n" << text;
    // cvxopt's own word (status 'optimal'), its residuals and gap, then both
    // of its objectives against ours.
    const cross_check::Verdict v =
        cross_check::judge_cvxopt(cross_check::parse_cvxopt_output(text), s.primal_objective, 1e-6);
    EXPECT_TRUE(v.accepted) << "trial " << trial << ": " << v.reason;
  }
}

}  // namespace
}  // namespace aerolpv::sdp

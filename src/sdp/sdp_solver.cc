// SPDX-License-Identifier: Apache-2.0
// Solves an LmiProblem with DSDP 5.8 and verifies the answer with Eigen.
#include "aerolpv/core/stopwatch.h"
#include "aerolpv/sdp/sdp_solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

extern "C" {
#include <dsdp/dsdp5.h>
}

#include "aerolpv/core/error.h"
#include "aerolpv/core/json_number.h"
#include "aerolpv/sdp/sdpa_format.h"

namespace aerolpv::sdp {

std::string_view to_string(SdpStatus status) { return enum_name(status); }

namespace {

using Clock = SteadyClock;
// One DSDP data matrix in DSDP's packed lower-triangular storage: entry
// (i, j), i >= j, at i (i + 1) / 2 + j. DSDP keeps pointers to these arrays
// until it is destroyed, so they live in DsdpData.
struct PackedSparse {
  std::vector<int> index;
  std::vector<double> value;
};

PackedSparse pack(const Eigen::MatrixXd& m, double scale) {
  PackedSparse p;
  const int n = static_cast<int>(m.rows());
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j <= i; ++j) {
      const double v = scale * m(i, j);
      if (v != 0.0) {
        p.index.push_back(i * (i + 1) / 2 + j);
        p.value.push_back(v);
      }
    }
  }
  return p;
}

std::string_view stop_reason_words(DSDPTerminationReason r) {
  switch (r) {
    case DSDP_CONVERGED: return "converged";
    case DSDP_INFEASIBLE_START: return "infeasible start";
    case DSDP_SMALL_STEPS: return "small steps";
    case DSDP_INDEFINITE_SCHUR_MATRIX: return "indefinite Schur matrix";
    case DSDP_MAX_IT: return "iteration limit";
    case DSDP_NUMERICAL_ERROR: return "numerical error";
    case DSDP_UPPERBOUND: return "objective bound reached";
    case DSDP_USER_TERMINATION: return "user termination";
    case CONTINUE_ITERATING: return "not finished";
  }
  return "unknown";
}

std::string_view solution_type_words(DSDPSolutionType t) {
  switch (t) {
    case DSDP_PDFEASIBLE: return "primal and dual feasible";
    case DSDP_UNBOUNDED: return "dual unbounded (primal infeasible)";
    case DSDP_INFEASIBLE: return "dual infeasible";
    case DSDP_PDUNKNOWN: return "feasibility unknown";
  }
  return "unknown";
}

void check_options(const SdpOptions& o) { validate_options(o, "SDP options"); }

// The DSDP run. Variables that occur in no LMI are left out of DSDP (its
// Schur matrix would be singular); `used` maps DSDP's y to our x.
struct DsdpRun {
  std::vector<int> used;
  std::vector<std::vector<PackedSparse>> data;  // per block, per stored matrix
  DSDPTerminationReason reason = CONTINUE_ITERATING;
  DSDPSolutionType type = DSDP_PDUNKNOWN;
  Eigen::VectorXd y;
  double pobj = 0.0, dobj = 0.0;
  int iterations = 0;
  int error_code = 0;
};

DsdpRun run_dsdp(const LmiProblem& problem, const Eigen::VectorXd& c, const SdpOptions& options,
                 double* assembly_time, double* solve_time) {
  DsdpRun run;
  const auto t0 = Clock::now();
  const int n_all = problem.num_variables();
  std::vector<int> dsdp_index(n_all, -1);
  for (const auto& lmi : problem.lmis())
    for (const auto& term : lmi.F.terms()) dsdp_index[term.first] = 0;
  for (int i = 0; i < n_all; ++i) {
    if (dsdp_index[i] == 0) {
      dsdp_index[i] = static_cast<int>(run.used.size());
      run.used.push_back(i);
    }
  }
  const int m = static_cast<int>(run.used.size());
  DSDP dsdp = nullptr;
  SDPCone cone = nullptr;
  int info = DSDPCreate(m, &dsdp);
  const int nblocks = static_cast<int>(problem.lmis().size());
  if (info == 0) info = DSDPCreateSDPCone(dsdp, nblocks, &cone);
  run.data.resize(nblocks);
  for (int b = 0; b < nblocks && info == 0; ++b) {
    const Lmi& lmi = problem.lmis()[b];
    const int k = lmi.F.rows();
    info = SDPConeSetBlockSize(cone, b, k);
    auto& store = run.data[b];
    store.reserve(lmi.F.terms().size() + 1);
    // C = -(F0 + margin I)
    Eigen::MatrixXd C = lmi.F.constant();
    C.diagonal().array() += lmi.margin;
    store.push_back(pack(C, -1.0));
    if (!store.back().index.empty() && info == 0) {
      info = SDPConeSetASparseVecMat(cone, b, 0, k, 1.0, 0, store.back().index.data(),
                                     store.back().value.data(),
                                     static_cast<int>(store.back().index.size()));
    }
    for (const auto& [var, coeff] : lmi.F.terms()) {
      store.push_back(pack(coeff, 1.0));
      if (store.back().index.empty() || info != 0) continue;
      info = SDPConeSetASparseVecMat(cone, b, dsdp_index[var] + 1, k, 1.0, 0,
                                     store.back().index.data(), store.back().value.data(),
                                     static_cast<int>(store.back().index.size()));
    }
  }
  for (int j = 0; j < m && info == 0; ++j) info = DSDPSetDualObjective(dsdp, j + 1, -c(run.used[j]));
  if (info == 0) info = DSDPSetGapTolerance(dsdp, options.gap_tolerance);
  if (info == 0) info = DSDPSetMaxIts(dsdp, options.max_iterations);
  if (info == 0) info = DSDPSetYBounds(dsdp, -options.variable_bound, options.variable_bound);
  if (info == 0 && options.verbose) info = DSDPSetStandardMonitor(dsdp, 1);
  *assembly_time = seconds_since(t0);
  const auto t1 = Clock::now();
  if (info == 0) info = DSDPSetup(dsdp);
  if (info == 0) info = DSDPSolve(dsdp);
  if (info == 0) {
    DSDPStopReason(dsdp, &run.reason);
    DSDPGetSolutionType(dsdp, &run.type);
    run.y.resize(m);
    DSDPGetY(dsdp, run.y.data(), m);
    DSDPGetDObjective(dsdp, &run.dobj);
    DSDPGetPObjective(dsdp, &run.pobj);
    DSDPGetIts(dsdp, &run.iterations);
  }
  run.error_code = info;
  if (dsdp != nullptr) DSDPDestroy(dsdp);
  *solve_time = seconds_since(t1);
  return run;
}

}  // namespace

namespace {
// min t s.t. F_l(x) + margin_l I - t I <= 0 for every l, t >= -1; returns the
// largest LMI eigenvalue at the returned point (+inf if the run failed).
double best_violation(const LmiProblem& problem, const SdpOptions& options) {
  LmiProblem phase1;
  for (int i = 0; i < problem.num_variables(); ++i) phase1.add_scalar(problem.variable_name(i));
  const int t = phase1.add_scalar("t");
  phase1.set_objective_coefficient(t, 1.0);
  for (const auto& lmi : problem.lmis()) {
    AffineMatrix F = lmi.F;
    F.add_term(t, -Eigen::MatrixXd::Identity(F.rows(), F.cols()));
    phase1.add_lmi(lmi.name, F, lmi.margin);
  }
  AffineMatrix floor(Eigen::MatrixXd::Constant(1, 1, -1.0));
  floor.add_term(t, Eigen::MatrixXd::Constant(1, 1, -1.0));
  phase1.add_lmi("t >= -1", floor);
  double assembly = 0.0, solve_time = 0.0;
  const DsdpRun run = run_dsdp(phase1, phase1.objective(), options, &assembly, &solve_time);
  if (run.error_code != 0 || run.y.size() == 0) return std::numeric_limits<double>::infinity();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(problem.num_variables());
  for (size_t j = 0; j < run.used.size(); ++j) {
    if (run.used[j] < problem.num_variables()) x(run.used[j]) = run.y(j);
  }
  double worst = -std::numeric_limits<double>::infinity();
  for (const auto& ch : check_lmis(problem, x, 0.0)) worst = std::max(worst, ch.max_eigenvalue);
  return worst;
}
}  // namespace

std::vector<LmiCheck> check_lmis(const LmiProblem& problem, const Eigen::VectorXd& x,
                                 double feasibility_tolerance) {
  std::vector<LmiCheck> checks;
  const auto values = problem.evaluate(x);
  checks.reserve(values.size());
  for (size_t l = 0; l < values.size(); ++l) {
    const Eigen::MatrixXd& v = values[l];
    LmiCheck check{problem.lmis()[l].name, static_cast<int>(v.rows())};
    if (!v.allFinite()) {
      check.max_eigenvalue = std::numeric_limits<double>::infinity();
      check.holds = false;
    } else {
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(v, Eigen::EigenvaluesOnly);
      check.max_eigenvalue = es.eigenvalues().maxCoeff();
      const double scale = std::max(1.0, es.eigenvalues().cwiseAbs().maxCoeff());
      // A strict LMI (margin > 0) must also hold strictly: F(x) < 0.
      const double margin = problem.lmis()[l].margin;
      check.holds = check.max_eigenvalue <= feasibility_tolerance * scale &&
                    (margin == 0.0 || check.max_eigenvalue - margin < 0.0);
    }
    checks.push_back(std::move(check));
  }
  return checks;
}

SdpSummary solve(const LmiProblem& problem, const SdpOptions& options) {
  check_options(options);
  if (!options.sdpa_path.empty()) write_sdpa(problem, options.sdpa_path);
  SdpSummary s;
  s.num_variables = problem.num_variables();
  s.num_lmis = static_cast<int>(problem.lmis().size());
  const Eigen::VectorXd c = problem.objective();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(problem.num_variables());

  DsdpRun run;
  if (problem.num_variables() > 0 && !problem.lmis().empty()) {
    run = run_dsdp(problem, c, options, &s.assembly_time_s, &s.solve_time_s);
    for (size_t j = 0; j < run.used.size() && run.error_code == 0; ++j) x(run.used[j]) = run.y(j);
  }
  // A variable in no LMI with a non-zero cost makes the problem unbounded.
  std::vector<bool> in_lmi(problem.num_variables(), false);
  for (const auto& lmi : problem.lmis())
    for (const auto& term : lmi.F.terms()) in_lmi[term.first] = true;
  bool free_cost = false;
  for (int i = 0; i < problem.num_variables(); ++i) free_cost |= (!in_lmi[i] && c(i) != 0.0);

  s.iterations = run.iterations;
  s.solver_status = fmt::format("DSDP: {}; {}", stop_reason_words(run.reason),
                                solution_type_words(run.type));
  const auto t2 = Clock::now();
  s.checks = check_lmis(problem, x, options.feasibility_tolerance);
  s.verification_time_s = seconds_since(t2);
  s.verified = std::all_of(s.checks.begin(), s.checks.end(), [](const LmiCheck& ch) { return ch.holds; });
  s.worst_max_eigenvalue = -std::numeric_limits<double>::infinity();
  for (const auto& ch : s.checks) s.worst_max_eigenvalue = std::max(s.worst_max_eigenvalue, ch.max_eigenvalue);
  s.x = x;
  s.primal_objective = c.dot(x);
  s.dual_objective = -run.pobj;
  s.gap = std::abs(s.primal_objective - s.dual_objective) / std::max(1.0, std::abs(s.primal_objective));

  if (free_cost) {
    s.status = SdpStatus::kUnbounded;
    s.message = "a variable with a non-zero cost occurs in no LMI: the objective is unbounded";
  } else if (run.error_code != 0) {
    s.status = SdpStatus::kNumericalFailure;
    s.message = fmt::format("DSDP returned error code {}", run.error_code);
  } else if (problem.num_variables() == 0 || problem.lmis().empty()) {
    s.status = s.verified ? SdpStatus::kOptimal : SdpStatus::kInfeasible;
    s.message = s.verified ? "no decision variables: the constant LMIs hold"
                           : "no decision variables: a constant LMI fails";
  } else if (run.type == DSDP_INFEASIBLE) {
    s.status = SdpStatus::kInfeasible;
    s.message = "the LMIs are infeasible (DSDP found a certificate: the dual is infeasible)";
  } else if (run.type == DSDP_UNBOUNDED) {
    s.status = SdpStatus::kUnbounded;
    s.message = "the objective is unbounded below on the LMIs";
  } else if (run.reason == DSDP_MAX_IT) {
    s.status = SdpStatus::kIterationLimit;
    s.message = fmt::format("DSDP reached its iteration limit ({})", options.max_iterations);
  } else if (!s.verified) {
    const auto worst = std::max_element(s.checks.begin(), s.checks.end(),
        [](const LmiCheck& a, const LmiCheck& b) { return a.max_eigenvalue < b.max_eigenvalue; });
    // Phase 1: the smallest common violation t of all LMIs. It is strictly
    // feasible for large t, so the solver is on safe ground; t* > 0 (checked
    // at its returned point) shows that no x within the bounds satisfies the LMIs.
    const double t_star = best_violation(problem, options);
    if (t_star > options.feasibility_tolerance) {
      s.status = SdpStatus::kInfeasible;
      s.message = fmt::format("the LMIs are infeasible: the smallest achievable largest eigenvalue "
                              "(phase 1, |x_i| <= {:g}) is {:.3e} > 0", options.variable_bound, t_star);
    } else {
      s.status = SdpStatus::kNumericalFailure;
      s.message = fmt::format("the returned point fails LMI '{}' (largest eigenvalue {:.3e}), although "
                              "phase 1 finds the LMIs feasible (t* = {:.3e}); {}", worst->name,
                              worst->max_eigenvalue, t_star, s.solver_status);
    }
  } else if (run.reason != DSDP_CONVERGED || run.type != DSDP_PDFEASIBLE) {
    s.status = SdpStatus::kFeasible;
    s.message = fmt::format("the LMIs hold at the returned point, but the solver stopped before "
                            "proving optimality ({})", s.solver_status);
  } else {
    s.status = SdpStatus::kOptimal;
    s.message = "converged; every LMI holds at the solution";
  }
  return s;
}

nlohmann::json SdpSummary::to_json() const {
  return {{"status", std::string(to_string(status))}, {"message", message}, {"solver_status", solver_status},
          {"primal_objective", json_number(primal_objective)}, {"dual_objective", json_number(dual_objective)},
          {"gap", json_number(gap)}, {"iterations", iterations}, {"num_variables", num_variables},
          {"num_lmis", num_lmis}, {"verified", verified}, {"worst_max_eigenvalue", json_number(worst_max_eigenvalue)},
          {"assembly_time_s", assembly_time_s}, {"solve_time_s", solve_time_s},
          {"verification_time_s", verification_time_s}};
}

std::string SdpSummary::BriefReport() const {
  return fmt::format("SDP {}: objective {:.10g} (dual bound {:.10g}, gap {:.2e}), {} iterations, "
                     "{:.3f} ms, {} LMIs, worst eigenvalue {:.3e}{}",
                     to_string(status), primal_objective, dual_objective, gap, iterations,
                     1e3 * (assembly_time_s + solve_time_s + verification_time_s), num_lmis,
                     worst_max_eigenvalue, verified ? " (verified)" : " (NOT verified)");
}

std::string SdpSummary::FullReport() const {
  std::string r = fmt::format(
      "SDP summary\n  status          {}\n  message         {}\n  solver          {}\n"
      "  variables       {}\n  LMIs            {}\n  objective       {:.12g}\n"
      "  dual bound      {:.12g}\n  gap             {:.3e}\n  iterations      {}\n"
      "  time            assembly {:.3f} ms, solve {:.3f} ms, verification {:.3f} ms\n"
      "  verified        {}\n  LMI checks (largest eigenvalue of F(x) + margin I):\n",
      to_string(status), message, solver_status, num_variables, num_lmis, primal_objective,
      dual_objective, gap, iterations, 1e3 * assembly_time_s, 1e3 * solve_time_s,
      1e3 * verification_time_s, verified ? "yes" : "no");
  for (const auto& ch : checks) {
    r += fmt::format("    {:>4}x{:<4} {:>12.4e}  {}  {}\n", ch.size, ch.size, ch.max_eigenvalue,
                     ch.holds ? "holds" : "FAILS", ch.name);
  }
  return r;
}

}  // namespace aerolpv::sdp

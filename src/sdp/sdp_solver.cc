// SPDX-License-Identifier: Apache-2.0
// Solves an LmiProblem with aerolpv's interior-point method or DSDP 5.8 and
// verifies the answer with Eigen.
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
#include "interior_point.h"

namespace aerolpv::sdp {

std::string_view to_string(SdpStatus status) { return enum_name(status); }
std::string_view to_string(SdpBackend backend) { return enum_name(backend); }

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

// What a backend reports, in the terms solve() decides on.
enum class RunOutcome {
  kConverged,       ///< optimal to the tolerances (DSDP: converged, primal and dual feasible)
  kInfeasible,      ///< a certificate that the LMIs have no solution in the box
  kUnbounded,       ///< the objective is unbounded below (DSDP's word)
  kIterationLimit,
  kNotConverged,    ///< stopped early (DSDP's other reasons; IPM stalled or a factorisation failed)
  kError,           ///< the backend returned an error code
};

struct BackendRun {
  std::vector<int> used;     ///< backend variable j is our x(used[j])
  Eigen::VectorXd y;         ///< empty when no point was returned
  double lower_bound = 0.0;  ///< the backend's bound on c'x from its dual
  int iterations = 0;
  RunOutcome outcome = RunOutcome::kError;
  std::string words;         ///< the backend's own termination words
  int error_code = 0;
};

BackendRun from_dsdp(const DsdpRun& d) {
  BackendRun r;
  r.used = d.used;
  r.y = d.y;
  r.lower_bound = -d.pobj;
  r.iterations = d.iterations;
  r.error_code = d.error_code;
  r.words = fmt::format("DSDP: {}; {}", stop_reason_words(d.reason), solution_type_words(d.type));
  if (d.error_code != 0) {
    r.outcome = RunOutcome::kError;
  } else if (d.type == DSDP_INFEASIBLE) {
    r.outcome = RunOutcome::kInfeasible;
  } else if (d.type == DSDP_UNBOUNDED) {
    r.outcome = RunOutcome::kUnbounded;
  } else if (d.reason == DSDP_MAX_IT) {
    r.outcome = RunOutcome::kIterationLimit;
  } else if (d.reason == DSDP_CONVERGED && d.type == DSDP_PDFEASIBLE) {
    r.outcome = RunOutcome::kConverged;
  } else {
    r.outcome = RunOutcome::kNotConverged;
  }
  return r;
}

// The variables that occur in some LMI (the others are left out of the
// backend: its Schur matrix would be singular), and our index -> theirs.
std::vector<int> used_variables(const LmiProblem& problem, std::vector<int>* index) {
  const int n_all = problem.num_variables();
  index->assign(n_all, -1);
  for (const auto& lmi : problem.lmis())
    for (const auto& term : lmi.F.terms()) (*index)[term.first] = 0;
  std::vector<int> used;
  for (int i = 0; i < n_all; ++i) {
    if ((*index)[i] == 0) {
      (*index)[i] = static_cast<int>(used.size());
      used.push_back(i);
    }
  }
  return used;
}

// An independent check of the interior-point method's infeasibility
// certificate: X_l projected onto the PSD cone (eigenvalues), u, w clipped
// at 0; then for every y in the box, 0 <= sum_l <C_l - A'y, X_l> +
// sum_i (bound - y_i) u_i + (bound + y_i) w_i = pobj - y'r with
// r = A(X) + u - w, so pobj + ||r||_1 bound < 0 proves that no y in the box
// satisfies the LMIs. Returns that margin (< 0: proved).
double farkas_margin(const internal::IpmProblem& P, const internal::IpmResult& r) {
  if (r.X.size() != P.blocks.size()) return std::numeric_limits<double>::infinity();
  double pobj = 0.0;
  Eigen::VectorXd res = Eigen::VectorXd::Zero(P.m);
  for (size_t l = 0; l < P.blocks.size(); ++l) {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (r.X[l] + r.X[l].transpose()));
    const Eigen::MatrixXd Xp =
        es.eigenvectors() * es.eigenvalues().cwiseMax(0.0).asDiagonal() * es.eigenvectors().transpose();
    pobj += (P.blocks[l].C.array() * Xp.array()).sum();
    for (const auto& t : P.blocks[l].terms) {
      for (size_t e = 0; e < t.value.size(); ++e) {
        const int i = t.row[e], j = t.col[e];
        res(t.var) += t.value[e] * (i == j ? Xp(i, j) : Xp(i, j) + Xp(j, i));
      }
    }
  }
  const Eigen::VectorXd u = r.u.cwiseMax(0.0), w = r.w.cwiseMax(0.0);
  pobj += P.bound * (u.sum() + w.sum());
  res += u - w;
  return pobj + P.bound * res.lpNorm<1>();
}

BackendRun run_interior_point(const LmiProblem& problem, const Eigen::VectorXd& c, const SdpOptions& options,
                              double* assembly_time, double* solve_time) {
  BackendRun run;
  const auto t0 = Clock::now();
  std::vector<int> index;
  run.used = used_variables(problem, &index);
  internal::IpmProblem P;
  P.m = static_cast<int>(run.used.size());
  P.bound = options.variable_bound;
  P.b.resize(P.m);
  for (int j = 0; j < P.m; ++j) P.b(j) = -c(run.used[j]);
  P.blocks.reserve(problem.lmis().size());
  for (const auto& lmi : problem.lmis()) {
    internal::IpmBlock blk;
    blk.size = lmi.F.rows();
    blk.C = -lmi.F.constant();
    blk.C.diagonal().array() -= lmi.margin;
    for (const auto& [var, coeff] : lmi.F.terms()) {
      internal::IpmTerm t;
      t.var = index[var];
      for (int j = 0; j < blk.size; ++j) {
        for (int i = 0; i <= j; ++i) {
          if (coeff(i, j) != 0.0) {
            t.row.push_back(i);
            t.col.push_back(j);
            t.value.push_back(coeff(i, j));
          }
        }
      }
      if (!t.value.empty()) blk.terms.push_back(std::move(t));
    }
    P.blocks.push_back(std::move(blk));
  }
  *assembly_time = seconds_since(t0);
  const auto t1 = Clock::now();
  internal::IpmOptions o;
  o.gap_tolerance = options.gap_tolerance;
  o.max_iterations = options.max_iterations;
  o.verbose = options.verbose;
  const internal::IpmResult r = internal::solve_interior_point(P, o);
  *solve_time = seconds_since(t1);
  run.iterations = r.iterations;
  run.y = r.y;
  run.lower_bound = -r.primal_objective;
  run.words = fmt::format("interior point: {}", r.message);
  switch (r.outcome) {
    case internal::IpmOutcome::kOptimal:
    case internal::IpmOutcome::kOptimalReducedAccuracy: {
      run.outcome = RunOutcome::kConverged;
      // The box is part of the problem (as DSDP's y bounds): an optimum on
      // it is the optimum, but say so.
      const double largest = r.y.size() ? r.y.cwiseAbs().maxCoeff() : 0.0;
      if (largest >= 0.999 * P.bound) {
        run.words += fmt::format("; the box |x_i| <= {:g} is active (largest |x_i| = {:.6g})", P.bound, largest);
      }
      break;
    }
    case internal::IpmOutcome::kDualInfeasible: {
      const double margin = farkas_margin(P, r);
      if (margin < 0.0) {
        run.outcome = RunOutcome::kInfeasible;
        run.words += fmt::format("; certificate checked (margin {:.3e} < 0)", margin);
      } else {
        run.outcome = RunOutcome::kNotConverged;
        run.words += fmt::format("; but the certificate does not hold when checked (margin {:.3e})", margin);
      }
      run.y.resize(0);
      break;
    }
    case internal::IpmOutcome::kIterationLimit: run.outcome = RunOutcome::kIterationLimit; break;
    case internal::IpmOutcome::kStalled:
    case internal::IpmOutcome::kNumericalFailure: run.outcome = RunOutcome::kNotConverged; break;
  }
  return run;
}

BackendRun run_backend(const LmiProblem& problem, const Eigen::VectorXd& c, const SdpOptions& options,
                       double* assembly_time, double* solve_time) {
  if (options.backend == SdpBackend::kDsdp) return from_dsdp(run_dsdp(problem, c, options, assembly_time, solve_time));
  return run_interior_point(problem, c, options, assembly_time, solve_time);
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
  const BackendRun run = run_backend(phase1, phase1.objective(), options, &assembly, &solve_time);
  if (run.outcome == RunOutcome::kError || run.y.size() == 0) return std::numeric_limits<double>::infinity();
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

  // A variable in no LMI with a non-zero cost makes the problem unbounded.
  std::vector<bool> in_lmi(problem.num_variables(), false);
  for (const auto& lmi : problem.lmis())
    for (const auto& term : lmi.F.terms()) in_lmi[term.first] = true;
  bool free_cost = false;
  for (int i = 0; i < problem.num_variables(); ++i) free_cost |= (!in_lmi[i] && c(i) != 0.0);
  // Constant LMIs only (no variable occurs in one): nothing to solve.
  const bool constant_lmis = std::find(in_lmi.begin(), in_lmi.end(), true) == in_lmi.end();

  BackendRun run;
  run.outcome = RunOutcome::kConverged;
  if (!constant_lmis && !free_cost) {
    run = run_backend(problem, c, options, &s.assembly_time_s, &s.solve_time_s);
    if (run.y.size() == static_cast<Eigen::Index>(run.used.size())) {
      for (size_t j = 0; j < run.used.size(); ++j) x(run.used[j]) = run.y(j);
    }
  }
  s.iterations = run.iterations;
  s.solver_status = run.words;
  const auto t2 = Clock::now();
  s.checks = check_lmis(problem, x, options.feasibility_tolerance);
  s.verification_time_s = seconds_since(t2);
  s.verified = std::all_of(s.checks.begin(), s.checks.end(), [](const LmiCheck& ch) { return ch.holds; });
  s.worst_max_eigenvalue = -std::numeric_limits<double>::infinity();
  for (const auto& ch : s.checks) s.worst_max_eigenvalue = std::max(s.worst_max_eigenvalue, ch.max_eigenvalue);
  s.x = x;
  s.primal_objective = c.dot(x);
  s.dual_objective = run.lower_bound;
  s.gap = std::abs(s.primal_objective - s.dual_objective) / std::max(1.0, std::abs(s.primal_objective));

  if (free_cost) {
    s.status = SdpStatus::kUnbounded;
    s.message = "a variable with a non-zero cost occurs in no LMI: the objective is unbounded";
  } else if (run.outcome == RunOutcome::kError) {
    s.status = SdpStatus::kNumericalFailure;
    s.message = fmt::format("DSDP returned error code {}", run.error_code);
  } else if (constant_lmis) {
    s.status = s.verified ? SdpStatus::kOptimal : SdpStatus::kInfeasible;
    s.message = s.verified ? (problem.lmis().empty() ? "no LMIs: nothing to satisfy, x = 0"
                                                     : "no decision variable occurs in an LMI: the constant LMIs hold")
                           : "no decision variable occurs in an LMI, and a constant LMI fails";
  } else if (run.outcome == RunOutcome::kInfeasible) {
    s.status = SdpStatus::kInfeasible;
    s.message = fmt::format("the LMIs are infeasible (|x_i| <= {:g}): the solver found a certificate ({})",
                            options.variable_bound, s.solver_status);
  } else if (run.outcome == RunOutcome::kUnbounded) {
    s.status = SdpStatus::kUnbounded;
    s.message = fmt::format("the objective is unbounded below on the LMIs ({})", s.solver_status);
  } else if (run.outcome == RunOutcome::kIterationLimit) {
    s.status = SdpStatus::kIterationLimit;
    s.message = fmt::format("the solver reached its iteration limit ({})", options.max_iterations);
  } else if (!s.verified) {
    const auto worst = std::max_element(s.checks.begin(), s.checks.end(),
        [](const LmiCheck& a, const LmiCheck& b) { return a.max_eigenvalue < b.max_eigenvalue; });
    // Phase 1: the smallest common violation t of all LMIs. It is strictly
    // feasible for large t, so the solver is on safe ground; t* > 0 (checked
    // at its returned point) shows that no x within the bounds satisfies the LMIs.
    const auto tp = Clock::now();
    const double t_star = best_violation(problem, options);
    s.solve_time_s += seconds_since(tp);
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
  } else if (run.outcome != RunOutcome::kConverged) {
    s.status = SdpStatus::kFeasible;
    s.message = fmt::format("the LMIs hold at the returned point, but the solver stopped before "
                            "proving optimality ({})", s.solver_status);
  } else if (options.backend == SdpBackend::kInteriorPoint &&
             !(s.gap <= std::max(1e-6, 10.0 * options.gap_tolerance))) {
    // "Converged" with its dual bound far from c'x: the point is valid, its
    // optimality is not proved. (DSDP's primal objective is not a bound it
    // maintains, -1e10 unless computed; its own gap test is taken instead.)
    s.status = SdpStatus::kFeasible;
    s.message = fmt::format("the LMIs hold at the returned point, but the gap to the solver's dual bound, "
                            "{:.3e}, is above {:.1e} ({})", s.gap, std::max(1e-6, 10.0 * options.gap_tolerance),
                            s.solver_status);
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

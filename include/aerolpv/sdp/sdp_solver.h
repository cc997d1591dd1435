// SPDX-License-Identifier: Apache-2.0
/// @file
/// Solves an LmiProblem (sdp/lmi_problem.h) with aerolpv's primal-dual
/// interior-point method or DSDP 5.8 (Benson & Ye's dual-scaling
/// interior-point method, Debian's libdsdp), SdpOptions::backend, and checks
/// the answer independently: every LMI is evaluated at the returned x and its
/// largest eigenvalue is computed with Eigen. The solver's own word is never
/// enough: `Summary::verified` is true only if every LMI holds at x.
///
/// Options in, Summary out (the Ceres pattern). A failed or infeasible SDP is
/// a Summary with a status and a message, never an exception.
///
/// Mapping to both solvers' form `max b'y  s.t.  C - sum_i y_i A_i >= 0`,
/// `|y_i| <= variable_bound`: y = x, b = -c, and per LMI block
/// C = -(F_0 + margin I), A_i = F_i.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include "aerolpv/core/enum_names.h"
#include "aerolpv/core/options_schema.h"
#include "aerolpv/sdp/lmi_problem.h"

namespace aerolpv::sdp {

enum class SdpStatus {
  kOptimal,           ///< solver converged and every LMI holds at x (interior point: and c'x is within max(1e-6, 10 gap_tolerance) of its dual bound)
  kFeasible,          ///< every LMI holds at x, but the solver stopped before proving optimality
  kInfeasible,        ///< the LMIs have no solution (DSDP: dual infeasible)
  kUnbounded,         ///< the objective is unbounded below (DSDP: primal infeasible)
  kNumericalFailure,  ///< the solver stopped on a numerical problem, or its x fails the LMI check
  kIterationLimit,    ///< the iteration limit was reached
  kNotSolved,         ///< solve() was not called
};
}  // namespace aerolpv::sdp
namespace aerolpv {
template <>
struct EnumNames<sdp::SdpStatus> {
  static constexpr std::string_view kWhat = "SDP status";
  static constexpr std::array<std::pair<sdp::SdpStatus, std::string_view>, 7> kNames{{
      {sdp::SdpStatus::kOptimal, "optimal"}, {sdp::SdpStatus::kFeasible, "feasible"},
      {sdp::SdpStatus::kInfeasible, "infeasible"}, {sdp::SdpStatus::kUnbounded, "unbounded"},
      {sdp::SdpStatus::kNumericalFailure, "numerical_failure"},
      {sdp::SdpStatus::kIterationLimit, "iteration_limit"}, {sdp::SdpStatus::kNotSolved, "not_solved"}}};
};
}  // namespace aerolpv
namespace aerolpv::sdp {

/// `optimal`, `feasible`, `infeasible`, `unbounded`, `numerical_failure`, `iteration_limit`, `not_solved`.
std::string_view to_string(SdpStatus status);

/// The SDP solver behind solve(). Both answers go through the same
/// independent eigenvalue check of every LMI.
enum class SdpBackend {
  /// aerolpv's primal-dual interior-point method (Nesterov-Todd scaling,
  /// Mehrotra predictor-corrector), written for many small dense blocks; the default.
  kInteriorPoint,
  /// DSDP 5.8 (Benson & Ye's dual-scaling method, Debian's libdsdp).
  kDsdp,
};
}  // namespace aerolpv::sdp
namespace aerolpv {
template <>
struct EnumNames<sdp::SdpBackend> {
  static constexpr std::string_view kWhat = "SDP backend";
  static constexpr std::array<std::pair<sdp::SdpBackend, std::string_view>, 2> kNames{{
      {sdp::SdpBackend::kInteriorPoint, "interior_point"}, {sdp::SdpBackend::kDsdp, "dsdp"}}};
};
}  // namespace aerolpv
namespace aerolpv::sdp {

/// `interior_point`, `dsdp`.
std::string_view to_string(SdpBackend backend);

struct SdpOptions {
  /// The solver (both are checked the same way): aerolpv's interior-point
  /// method by default, DSDP on request (docs/lpv.md, "The SDP solver").
  SdpBackend backend = SdpBackend::kInteriorPoint;
  double gap_tolerance = 1e-8;      ///< relative duality-gap tolerance
  int max_iterations = 200;         ///< iteration limit
  double variable_bound = 1e7;      ///< |x_i| <= bound (DSDP's y bounds; a box in the interior-point method)
  /// An LMI holds at x when its largest eigenvalue (of F(x) + margin I) is
  /// at most `feasibility_tolerance * max(1, max |eigenvalue|)` and, for a
  /// strict LMI (margin > 0), F(x) itself is negative definite.
  double feasibility_tolerance = 1e-7;
  bool verbose = false;             ///< DSDP's own iteration monitor to stdout (DSDP only)
  /// Non-empty: the problem is also written there in SDPA format
  /// (sdp/sdpa_format.h) before it is solved, for a second solver. In a
  /// synthesis: its stage SDPs (stage 2 overwrites stage 1), not the
  /// controller reconstructions.
  std::filesystem::path sdpa_path;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit(field("backend", &backend).described("SDP solver: interior_point (aerolpv's) or dsdp"));
    a->Visit(field("gap_tolerance", &gap_tolerance).above(0).at_most(0.5)
                 .described("relative duality-gap tolerance of the SDP solver"));
    a->Visit(field("max_iterations", &max_iterations).at_least(1).at_most(100000)
                 .described("iteration limit of the SDP solver"));
    a->Visit(field("variable_bound", &variable_bound).above(0).at_most(1e15)
                 .described("bound on every decision variable, |x_i| <= bound"));
    a->Visit(field("feasibility_tolerance", &feasibility_tolerance).at_least(0).at_most(1)
                 .described("relative tolerance of the independent eigenvalue check of every LMI"));
    a->Visit(field("verbose", &verbose).described("print DSDP's iteration monitor"));
    a->Visit(field("sdpa_path", &sdpa_path).described("also write each SDP there in SDPA format"));
  }
};

/// Result of the independent check of one LMI at the returned x.
struct LmiCheck {
  std::string name;
  int size = 0;
  double max_eigenvalue = 0.0;  ///< of F(x) + margin I; must be <= the tolerance
  bool holds = false;
};

struct SdpSummary {
  SdpStatus status = SdpStatus::kNotSolved;
  std::string message = "solve was not called";
  std::string solver_status;     ///< the backend's own termination words
  Eigen::VectorXd x;             ///< the decision variables (empty when none was returned)
  double primal_objective = 0.0; ///< c'x at the returned x
  double dual_objective = 0.0;   ///< the lower bound from the dual
  double gap = 0.0;              ///< |primal - dual| / max(1, |primal|)
  int iterations = 0;
  double solve_time_s = 0.0;     ///< the backend's set-up and solve (and phase 1, if run)
  double assembly_time_s = 0.0;  ///< conversion of the problem to the backend's data
  double verification_time_s = 0.0;
  std::vector<LmiCheck> checks;  ///< one per LMI, in the problem's order
  bool verified = false;         ///< every LMI holds at x
  double worst_max_eigenvalue = 0.0;
  int num_variables = 0;
  int num_lmis = 0;

  /// True for kOptimal and kFeasible: the LMIs hold at x (checked here), so
  /// x is a valid point and its objective a valid upper bound on the optimum.
  bool usable() const { return status == SdpStatus::kOptimal || status == SdpStatus::kFeasible; }
  /// One line: status, objective, gap, iterations, time, worst eigenvalue.
  std::string BriefReport() const;
  /// A table with every LMI check.
  std::string FullReport() const;
  /// Status, objectives, gap, iterations, times, the worst LMI eigenvalue.
  nlohmann::json to_json() const;
};

/// Solves `problem` and verifies the result. Never throws for a solver
/// failure; throws InputError only for invalid options.
SdpSummary solve(const LmiProblem& problem, const SdpOptions& options = {});

/// Evaluates every LMI of `problem` at `x` (the independent check `solve`
/// uses); exposed so that a caller can check any candidate point.
std::vector<LmiCheck> check_lmis(const LmiProblem& problem, const Eigen::VectorXd& x,
                                 double feasibility_tolerance);

}  // namespace aerolpv::sdp

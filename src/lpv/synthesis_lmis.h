// SPDX-License-Identifier: Apache-2.0
// Internal: how gamma enters the synthesis LMIs. Stage 1 minimises gamma (a
// variable); the back-off stage fixes gamma at (1 + backoff) gamma_opt and
// the caller sets a conditioning objective.
#pragma once

#include <string>

#include <Eigen/Core>

#include "aerolpv/core/stopwatch.h"
#include "aerolpv/lpv/lpv_synthesis.h"
#include "aerolpv/sdp/lmi_problem.h"
#include "aerolpv/sdp/sdp_solver.h"

namespace aerolpv::lpv::internal {

struct StageTerms {
  int gamma_var = -1;      ///< >= 0: gamma is this variable
  double gamma_value = 0;  ///< otherwise gamma is this number
  int margin_var = -1;     ///< >= 0 (back-off stage): every LMI gets + s I, s maximised

  /// gamma I of the given size.
  sdp::AffineMatrix gamma_identity(int size) const;
  /// Adds `F (+ s I) <= -strictness I`.
  void add(sdp::LmiProblem& problem, std::string name, sdp::AffineMatrix F, double strictness) const;
};

/// Sets up the two stages on a fresh problem: stage 1 adds gamma (minimised);
/// the back-off stage fixes gamma and adds the common margin s (maximised,
/// s <= 1).
StageTerms stage_one(sdp::LmiProblem& problem);
StageTerms stage_two(sdp::LmiProblem& problem, double gamma);

/// The two stages of every synthesis. `build(fixed_gamma, bound)` returns a
/// problem with members `problem` (sdp::LmiProblem) and `terms`
/// (StageTerms); fixed_gamma = 0 is stage 1. Fills r.stage1/stage2,
/// gamma_optimal, gamma and the times; returns the problem and point to use,
/// or nullptr (r.status and r.message set) when stage 1 failed.
template <class Problem, class Build>
const Problem* solve_stages(Build&& build, const SynthesisOptions& options, SynthesisResult& r, Problem& s1,
                            Problem& s2, const Eigen::VectorXd** x) {
  const auto t0 = SteadyClock::now();
  s1 = build(0.0, 0.0);
  r.assembly_time_s += seconds_since(t0);
  r.stage1 = sdp::solve(s1.problem, options.sdp);
  r.solve_time_s = r.stage1.assembly_time_s + r.stage1.solve_time_s;
  if (!r.stage1.usable()) {
    r.status = r.stage1.status == sdp::SdpStatus::kInfeasible ? SynthesisStatus::kInfeasible
                                                               : SynthesisStatus::kSolverFailure;
    r.message = "stage 1 (minimum gamma): " + r.stage1.message;
    return nullptr;
  }
  r.gamma_optimal = r.stage1.x(s1.terms.gamma_var);
  r.gamma = r.gamma_optimal;
  *x = &r.stage1.x;
  if (!(options.backoff > 0.0)) return &s1;
  const auto t1 = SteadyClock::now();
  s2 = build((1.0 + options.backoff) * r.gamma_optimal, options.lyapunov_bound);
  r.assembly_time_s += seconds_since(t1);
  r.stage2 = sdp::solve(s2.problem, options.sdp);
  r.solve_time_s += r.stage2.assembly_time_s + r.stage2.solve_time_s;
  // The back-off solution is used only with a positive common margin s.
  if (r.stage2.usable() && -r.stage2.primal_objective > options.strictness) {
    *x = &r.stage2.x;
    r.gamma = (1.0 + options.backoff) * r.gamma_optimal;
    return &s2;
  }
  return &s1;
}

}  // namespace aerolpv::lpv::internal

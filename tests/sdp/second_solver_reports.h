// SPDX-License-Identifier: Apache-2.0
/// @file
/// Reading and judging what the second solvers of the SDP tests report:
/// csdp (coinor-csdp, run on the SDPA export) and cvxopt (solvers.sdp, run
/// through tests/sdp/cvxopt_solve_sdpa.py). A cross-check accepts a second
/// solver's answer on its own word *and* on its own error measures, never on
/// the exit code or a number alone. The judges are plain functions so that
/// tests/sdp/second_solver_reports_test.cc can feed them recorded reports
/// (every verdict can fail on any machine).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>

#include <fmt/format.h>

namespace aerolpv::sdp::cross_check {

// ------------------------------------------------------------------ csdp

/// csdp's exit codes, as its user's guide documents them. With an SDPA file
/// csdp's "primal" is max tr(F0 X) s.t. tr(F_i X) = c_i, X >= 0, and its
/// "dual" is our problem, min c'x s.t. sum x_i F_i - F0 >= 0; so "dual
/// infeasible" (2) means that our LMIs are infeasible, and "primal
/// infeasible" (1) that our objective is unbounded below.
inline std::string_view csdp_exit_meaning(int code) {
  switch (code) {
    case 0: return "success: problem solved";
    case 1: return "success: primal infeasible (the LMI objective is unbounded)";
    case 2: return "success: dual infeasible (the LMIs are infeasible)";
    case 3: return "partial success: solved with reduced accuracy";
    case 4: return "failure: maximum iterations reached";
    case 5: return "failure: stuck at edge of primal feasibility";
    case 6: return "failure: stuck at edge of dual feasibility";
    case 7: return "failure: lack of progress";
    case 8: return "failure: X, Z or O was singular";
    case 9: return "failure: NaN or Inf values";
    default: return "unknown exit code";
  }
}

/// What csdp printed at its end (printlevel = 1).
struct CsdpReport {
  int exit_code = -1;
  std::optional<double> primal_objective;  ///< "Primal objective value:", tr(F0 X)
  std::optional<double> dual_objective;    ///< "Dual objective value:", c'y: our objective
  /// "DIMACS error measures:" - relative primal infeasibility, primal cone
  /// violation, relative dual infeasibility, dual cone violation, relative
  /// objective gap, relative tr(XZ) gap.
  std::optional<std::array<double, 6>> dimacs;
  std::string text;  ///< everything csdp printed
};

/// The number after `label` on the first line that starts with it.
inline std::optional<double> csdp_value_after(const std::string& text, std::string_view label) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(label, 0) != 0) continue;
    std::istringstream rest(line.substr(label.size()));
    double v = 0.0;
    if (rest >> v) return v;
    return std::nullopt;
  }
  return std::nullopt;
}

/// Parses csdp's standard output for its exit code.
inline CsdpReport parse_csdp_output(int exit_code, std::string text) {
  CsdpReport r;
  r.exit_code = exit_code;
  r.text = std::move(text);
  r.primal_objective = csdp_value_after(r.text, "Primal objective value:");
  r.dual_objective = csdp_value_after(r.text, "Dual objective value:");
  std::istringstream in(r.text);
  std::string line;
  while (std::getline(in, line)) {
    constexpr std::string_view kLabel = "DIMACS error measures:";
    if (line.rfind(kLabel, 0) != 0) continue;
    std::istringstream rest(line.substr(kLabel.size()));
    std::array<double, 6> e{};
    bool ok = true;
    for (double& v : e) ok = ok && static_cast<bool>(rest >> v);
    if (ok) r.dimacs = e;
    break;
  }
  return r;
}

struct Verdict {
  bool accepted = false;
  std::string reason;  ///< why, with the solver's report when it is refused
};

/// How far csdp's objective `value` may be from the reference optimum.
/// Exit 0: `objective_rtol * max(1, |reference|)`, the bound of the other
/// SDP cross-checks. Exit 3 (reduced accuracy): `objective_rtol * (1 +
/// |value| + |reference|)`, the normalisation of csdp's own relative gap
/// (DIMACS error 5): its y may then be dual infeasible by up to the DIMACS
/// bound, and its objective c'y is off the optimum by the same relative
/// amount (2.9609034 for 2.9609080 in the recorded trial 0: 6.7e-7 in this
/// normalisation, 1.6e-6 of |optimum|).
inline double csdp_objective_tolerance(int exit_code, double value, double reference, double objective_rtol = 1e-6) {
  return exit_code == 3 ? objective_rtol * (1.0 + std::abs(value) + std::abs(reference))
                        : objective_rtol * std::max(1.0, std::abs(reference));
}

/// Judges csdp's answer to a problem whose optimum (our objective) is
/// `reference`. Accepted:
///  - exit 0, with both printed objectives within csdp_objective_tolerance
///    of the reference;
///  - exit 3 (reduced accuracy) only if all six DIMACS error measures are
///    printed and at most `dimacs_bound` in magnitude (X and y feasible and
///    optimal to that relative accuracy, the 1e-6 to which the cross-check
///    compares optima), and both objectives are within
///    csdp_objective_tolerance of the reference.
/// Anything else is refused, with csdp's report in the reason.
inline Verdict judge_csdp(const CsdpReport& r, double reference, double dimacs_bound = 1e-6,
                          double objective_rtol = 1e-6) {
  const auto refuse = [&](const std::string& why) {
    return Verdict{false, fmt::format("csdp exit {} ({}): {}\n--- csdp's report ---\n{}", r.exit_code,
                                      csdp_exit_meaning(r.exit_code), why, r.text)};
  };
  if (r.exit_code != 0 && r.exit_code != 3) return refuse("not a solved problem");
  if (!r.primal_objective || !r.dual_objective) return refuse("no primal and dual objective in its report");
  if (r.exit_code == 3) {
    if (!r.dimacs) return refuse("reduced accuracy and no DIMACS error measures in its report");
    for (size_t k = 0; k < r.dimacs->size(); ++k) {
      if (!(std::abs((*r.dimacs)[k]) <= dimacs_bound)) {
        return refuse(fmt::format("reduced accuracy and DIMACS error {} is {:.3e}, above {:g}", k + 1,
                                  (*r.dimacs)[k], dimacs_bound));
      }
    }
  }
  for (const auto& [what, value] : {std::pair{"primal", *r.primal_objective}, std::pair{"dual", *r.dual_objective}}) {
    const double tol = csdp_objective_tolerance(r.exit_code, value, reference, objective_rtol);
    if (!(std::abs(value - reference) <= tol)) {
      return refuse(fmt::format("{} objective {:.10g} differs from {:.10g} by {:.3e}, above {:.3e}", what, value,
                                reference, std::abs(value - reference), tol));
    }
  }
  if (r.exit_code == 3) {
    return Verdict{true, fmt::format("csdp: reduced accuracy, but every DIMACS error <= {:g} and both objectives "
                                     "agree with {:.10g}", dimacs_bound, reference)};
  }
  return Verdict{true, "csdp: solved, both objectives agree"};
}

// ------------------------------------------------------------------ cvxopt

/// The line printed by tests/sdp/cvxopt_solve_sdpa.py: cvxopt's status, its
/// primal and dual objectives, absolute and relative gap, and its primal
/// and dual infeasibility (residual norms relative to the data).
struct CvxoptReport {
  std::string status;
  static constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
  double primal_objective = kNan, dual_objective = kNan;
  double gap = kNan, relative_gap = kNan;
  double primal_infeasibility = kNan, dual_infeasibility = kNan;
  std::string text;
};

/// Parses `status pobj dobj gap relgap pres dres` ("nan" where cvxopt gave None).
inline CvxoptReport parse_cvxopt_output(std::string text) {
  CvxoptReport r;
  r.text = std::move(text);
  std::istringstream in(r.text);
  std::string tok[7];
  for (auto& t : tok) in >> t;
  r.status = tok[0];
  const auto num = [](const std::string& s) -> double {
    constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
    try {
      size_t used = 0;
      const double v = std::stod(s, &used);
      return used == s.size() ? v : kNan;
    } catch (const std::exception&) {
      return kNan;
    }
  };
  r.primal_objective = num(tok[1]);
  r.dual_objective = num(tok[2]);
  r.gap = num(tok[3]);
  r.relative_gap = num(tok[4]);
  r.primal_infeasibility = num(tok[5]);
  r.dual_infeasibility = num(tok[6]);
  return r;
}

/// Accepted only with status `optimal`, primal and dual infeasibility at
/// most `residual_bound`, a duality gap with `gap <= gap_bound * max(1,
/// |primal|)` (absolute) or relative gap at most `gap_bound`, and both
/// objectives within `objective_rtol * max(1, |reference|)` of the reference.
inline Verdict judge_cvxopt(const CvxoptReport& r, double reference, double objective_rtol,
                            double residual_bound = 1e-8, double gap_bound = 1e-7) {
  const auto refuse = [&](const std::string& why) {
    return Verdict{false, fmt::format("cvxopt: {}; its report: {}", why, r.text)};
  };
  if (r.status != "optimal") return refuse(fmt::format("status '{}', not 'optimal'", r.status));
  if (!(r.primal_infeasibility <= residual_bound) || !(r.dual_infeasibility <= residual_bound)) {
    return refuse(fmt::format("primal/dual infeasibility {:.3e}/{:.3e} above {:g}", r.primal_infeasibility,
                              r.dual_infeasibility, residual_bound));
  }
  const bool small_gap = r.gap <= gap_bound * std::max(1.0, std::abs(r.primal_objective)) ||
                         r.relative_gap <= gap_bound;
  if (!small_gap) {
    return refuse(fmt::format("duality gap {:.3e} (relative {:.3e}) above {:g}", r.gap, r.relative_gap, gap_bound));
  }
  const double scale = std::max(1.0, std::abs(reference));
  if (!(std::abs(r.primal_objective - reference) <= objective_rtol * scale) ||
      !(std::abs(r.dual_objective - reference) <= objective_rtol * scale)) {
    return refuse(fmt::format("objectives {:.10g} (primal) and {:.10g} (dual) are not within {:g} relative of {:.10g}",
                              r.primal_objective, r.dual_objective, objective_rtol, reference));
  }
  return Verdict{true, "cvxopt: optimal, residuals and gap small, objectives agree"};
}

}  // namespace aerolpv::sdp::cross_check

// SPDX-License-Identifier: Apache-2.0
// Induced-L2 analysis of a gridded LPV system: nodal H-infinity norms and the
// bounded-real-lemma upper bound, certified by eigenvalues.
#include "aerolpv/core/json_number.h"
#include "aerolpv/core/stopwatch.h"
#include "aerolpv/lpv/lpv_norm.h"

#include <chrono>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "lmi_terms.h"
#include "plant_partition.h"

namespace aerolpv::lpv {

namespace {
using Clock = SteadyClock;
constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

std::string_view to_string(LpvNormStatus status) { return enum_name(status); }

Eigen::VectorXd balance_states(const GriddedLpvSystem& system) {
  const int n = system.num_states();
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd b_rows = Eigen::VectorXd::Zero(n), c_cols = Eigen::VectorXd::Zero(n);
  int active = 0;
  for (int k = 0; k < system.num_nodes(); ++k) {
    if (!system.active(k)) continue;
    const lti::StateSpace& s = system.node(k);
    a += s.A.cwiseAbs();
    b_rows += s.B.cwiseAbs().rowwise().sum();
    c_cols += s.C.cwiseAbs().colwise().sum().transpose();
    ++active;
  }
  Eigen::VectorXd t = Eigen::VectorXd::Ones(n);
  if (active == 0 || !a.allFinite() || !b_rows.allFinite() || !c_cols.allFinite()) return t;
  a.diagonal().setZero();
  // Osborne: scale state i by 2^k so that its row norm (A row, B row) and
  // column norm (A column, C column) of T^-1 M T come closest; powers of two
  // keep the scaling exact.
  for (int sweep = 0; sweep < 64; ++sweep) {
    bool changed = false;
    for (int i = 0; i < n; ++i) {
      // Row i of T^-1 M T is divided by t_i, column i multiplied by it.
      double row = b_rows(i) / t(i), col = c_cols(i) * t(i);
      for (int j = 0; j < n; ++j) {
        row += a(i, j) * t(j) / t(i);
        col += a(j, i) * t(i) / t(j);
      }
      if (!(row > 0.0) || !(col > 0.0)) continue;
      // Multiplying t_i by 2^e divides the row by 2^e and multiplies the column.
      const int e = static_cast<int>(std::lround(0.5 * std::log2(row / col)));
      if (e != 0 && std::abs(e) < 60) {
        t(i) = std::ldexp(t(i), e);
        changed = true;
      }
    }
    if (!changed) break;
  }
  return t;
}

GriddedLpvSystem scale_states(const GriddedLpvSystem& system, const Eigen::VectorXd& t) {
  std::vector<lti::StateSpace> nodes = system.nodes();
  const Eigen::VectorXd inv = t.cwiseInverse();
  for (lti::StateSpace& s : nodes) {
    s.A = inv.asDiagonal() * s.A * t.asDiagonal();
    s.B = inv.asDiagonal() * s.B;
    s.C = s.C * t.asDiagonal();
  }
  return GriddedLpvSystem(system.parameters(), std::move(nodes), system.mask());
}

std::vector<NodeAnalysis> analyse_nodes(const GriddedLpvSystem& system) {
  std::vector<NodeAnalysis> out;
  for (int k = 0; k < system.num_nodes(); ++k) {
    if (!system.active(k)) continue;
    out.push_back({k, system.describe_node(k), lti::poles(system.node(k)), lti::hinf_norm(system.node(k))});
  }
  return out;
}

LpvNormResult lpv_norm(const GriddedLpvSystem& original, const LpvNormOptions& options) {
  using internal::BasisMatrixVariable;
  validate_options(options, "LPV norm options");
  const Eigen::VectorXd scaling =
      options.balance_states ? balance_states(original) : Eigen::VectorXd::Ones(original.num_states());
  const bool scaled = (scaling.array() != 1.0).any();
  const GriddedLpvSystem scaled_system = scaled ? scale_states(original, scaling) : GriddedLpvSystem();
  const GriddedLpvSystem& system = scaled ? scaled_system : original;
  LpvNormResult r;
  r.rate_bounded = !options.basis.empty();
  const auto t0 = Clock::now();
  r.nodes = analyse_nodes(original);  // invariant under the scaling
  r.lower_bound = 0.0;
  for (const auto& na : r.nodes) {
    if (na.hinf.norm >= r.lower_bound) {
      r.lower_bound = na.hinf.norm;
      r.worst_node = na.node;
    }
  }
  r.analysis_time_s = seconds_since(t0);
  r.upper_bound = kInf;
  if (!std::isfinite(r.lower_bound)) {
    r.status = LpvNormStatus::kUnstableNode;
    r.message = fmt::format("node {} ({}) is unstable: the induced L2 norm is infinite",
                            r.worst_node, system.describe_node(r.worst_node));
    return r;
  }

  const auto t1 = Clock::now();
  const auto evals = internal::evaluate_on_grid(system, options.basis);
  const auto rate_params = internal::rate_parameters(system, options.basis, evals, "lpv_norm");
  const auto vertices = internal::rate_vertices(system, rate_params);
  const int n = system.num_states(), m = system.num_inputs(), p = system.num_outputs();
  const int K = options.basis.empty() ? 1 : static_cast<int>(options.basis.size());

  sdp::LmiProblem problem;
  const BasisMatrixVariable P = internal::add_basis_variable(problem, "P", n, K);
  const int gamma = problem.add_scalar("gamma");
  problem.set_objective_coefficient(gamma, 1.0);
  sdp::AffineMatrix gI_m(m, m), gI_p(p, p);
  gI_m.add_term(gamma, Eigen::MatrixXd::Identity(m, m));
  gI_p.add_term(gamma, Eigen::MatrixXd::Identity(p, p));
  for (int k = 0; k < system.num_nodes(); ++k) {
    if (!system.active(k)) continue;
    const lti::StateSpace& s = system.node(k);
    const sdp::AffineMatrix Pk = P.at(evals[k].value);
    // A constant P needs P > 0 once, not at every node (the copies are the
    // same LMI, a block each for the solver).
    if (!options.basis.empty()) {
      problem.add_lmi(fmt::format("P > 0 at node {} ({})", k, system.describe_node(k)), -Pk, options.strictness);
    } else if (problem.lmis().empty()) {
      problem.add_lmi("P > 0 (constant P)", -Pk, options.strictness);
    }
    for (const auto& v : vertices) {
      const sdp::AffineMatrix Q = (Pk * s.A).plus_transpose() + P.rate(evals[k].gradient, v);
      sdp::BlockMatrix L({n, m, p}, {n, m, p});
      L.set(0, 0, Q);
      L.set_symmetric(1, 0, (s.B.transpose() * Pk));
      L.set_symmetric(2, 0, sdp::AffineMatrix(s.C));
      L.set(1, 1, -gI_m);
      L.set_symmetric(2, 1, sdp::AffineMatrix(s.D));
      L.set(2, 2, -gI_p);
      problem.add_lmi(fmt::format("bounded real lemma at node {} ({}){}", k, system.describe_node(k),
                                  internal::describe_rate(system, rate_params, v)),
                      L.build(), options.strictness);
    }
  }
  r.num_lmis = static_cast<int>(problem.lmis().size());
  r.assembly_time_s = seconds_since(t1);
  r.sdp = sdp::solve(problem, options.sdp);
  if (r.sdp.status == sdp::SdpStatus::kInfeasible) {
    r.status = LpvNormStatus::kInfeasible;
    r.message = "no Lyapunov matrix of this structure proves a finite bound: " + r.sdp.message;
    return r;
  }
  if (r.sdp.x.size() == 0) {
    r.status = LpvNormStatus::kSolverFailure;
    r.message = r.sdp.message;
    return r;
  }
  r.solver_gamma = r.sdp.x(gamma);
  r.lyapunov = P.coefficient_values(r.sdp.x);
  if (scaled) {  // back to x: P = T^-1 P_s T^-1
    const Eigen::VectorXd inv = scaling.cwiseInverse();
    for (Eigen::MatrixXd& Pk : r.lyapunov) Pk = inv.asDiagonal() * Pk * inv.asDiagonal();
  }

  // Certification: P fixed, every LMI by its eigenvalues at gamma, raising
  // gamma in small relative steps if the solver's value fails by its tolerance.
  const auto t2 = Clock::now();
  bool pd = true;
  std::vector<std::pair<int, Eigen::MatrixXd>> P_nodes, dP_nodes;
  for (int k = 0; k < system.num_nodes(); ++k) {
    if (!system.active(k)) continue;
    const Eigen::MatrixXd Pk = P.value(r.sdp.x, evals[k].value);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Pk, Eigen::EigenvaluesOnly);
    pd = pd && es.eigenvalues().minCoeff() > 0.0;
    P_nodes.emplace_back(k, Pk);
  }
  auto worst_at = [&](double g) {
    double worst = -kInf;
    for (const auto& [k, Pk] : P_nodes) {
      for (const auto& v : vertices) {
        const Eigen::MatrixXd dP = P.rate_value(r.sdp.x, evals[k].gradient, v);
        worst = std::max(worst, internal::max_eigenvalue(internal::brl_matrix(system.node(k), Pk, dP, g)));
      }
    }
    return worst;
  };
  double g = std::max(r.solver_gamma, r.lower_bound);
  double worst = worst_at(g);
  for (int step = 0; step < 16 && !(worst < 0.0); ++step) {
    g = std::max(r.solver_gamma, r.lower_bound) * (1.0 + 1e-9 * std::pow(4.0, step));
    worst = worst_at(g);
  }
  r.certification_time_s = seconds_since(t2);
  r.worst_lmi_eigenvalue = worst;
  if (!pd || !(worst < 0.0) || !std::isfinite(g)) {
    r.status = LpvNormStatus::kSolverFailure;
    r.message = fmt::format("the solver's Lyapunov matrix does not certify a bound ({}; largest LMI "
                            "eigenvalue {:.3e}); {}", pd ? "P > 0 at every node" : "P is not > 0 at every node",
                            worst, r.sdp.message);
    return r;
  }
  r.upper_bound = g;
  r.status = LpvNormStatus::kBounded;
  r.message = fmt::format("certified: every LMI has largest eigenvalue <= {:.3e} at gamma = {:.10g}",
                          worst, g);
  return r;
}

nlohmann::json LpvNormResult::to_json() const {
  nlohmann::json nodes_json = nlohmann::json::array();
  for (const auto& n : nodes) {
    nlohmann::json poles_json = nlohmann::json::array();
    for (const auto& p : n.poles) {
      poles_json.push_back({{"real", json_number(p.value.real())}, {"imag", json_number(p.value.imag())},
                            {"damping", json_number(p.damping)},
                            {"natural_frequency_rad_s", json_number(p.natural_frequency_rad_s)}});
    }
    nodes_json.push_back({{"node", n.node}, {"point", n.point}, {"stable", n.hinf.stable},
                          {"hinf_norm", json_number(n.hinf.norm)},
                          {"peak_frequency_rad_s", json_number(n.hinf.peak_frequency_rad_s)}, {"poles", poles_json}});
  }
  return {{"status", std::string(to_string(status))}, {"message", message}, {"rate_bounded", rate_bounded},
          {"upper_bound", status == LpvNormStatus::kBounded ? json_number(upper_bound) : nullptr},
          {"lower_bound", json_number(lower_bound)}, {"worst_node", worst_node},
          {"worst_lmi_eigenvalue", status == LpvNormStatus::kBounded ? json_number(worst_lmi_eigenvalue) : nullptr},
          {"num_lmis", num_lmis}, {"nodes", nodes_json}, {"sdp", sdp.to_json()},
          {"assembly_time_s", assembly_time_s}, {"analysis_time_s", analysis_time_s},
          {"certification_time_s", certification_time_s}};
}

std::string LpvNormResult::BriefReport() const {
  return fmt::format("LPV induced L2 norm ({}): {} upper bound {:.6g}, lower bound {:.6g} "
                     "(node {}), {} LMIs, SDP {}", rate_bounded ? "rate-bounded" : "rate-unbounded",
                     to_string(status), upper_bound, lower_bound, worst_node, num_lmis,
                     sdp::to_string(sdp.status));
}

std::string LpvNormResult::FullReport() const {
  std::string s = BriefReport() + "\n" + message + "\n";
  s += fmt::format("time: node analysis {:.3f} ms, LMI assembly {:.3f} ms, SDP {:.3f} ms, "
                   "certification {:.3f} ms\n", 1e3 * analysis_time_s, 1e3 * assembly_time_s,
                   1e3 * (sdp.assembly_time_s + sdp.solve_time_s), 1e3 * certification_time_s);
  s += "nodes (H-infinity norm, peak frequency rad/s):\n";
  for (const auto& na : nodes) {
    s += fmt::format("  {:>4}  {:<40} {:>12.6g} {:>10.4g}{}\n", na.node, na.point, na.hinf.norm,
                     na.hinf.peak_frequency_rad_s, na.hinf.stable ? "" : "  UNSTABLE");
  }
  return s + sdp.FullReport();
}

}  // namespace aerolpv::lpv

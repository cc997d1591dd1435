// SPDX-License-Identifier: Apache-2.0
// State-feedback LPV synthesis u = K(rho) x: LMIs in X(rho) = P(rho)^-1 and
// W(rho) = K(rho) X(rho) (free at every node), then K = W X^-1 and the
// closed-loop verification. docs/lpv.md states the LMIs.
#include <chrono>
#include <cmath>
#include <limits>

#include <Eigen/LU>
#include <fmt/format.h>

#include "aerolpv/core/stopwatch.h"
#include "aerolpv/core/error.h"
#include "aerolpv/lpv/lpv_synthesis.h"
#include "lmi_terms.h"
#include "plant_partition.h"
#include "synthesis_lmis.h"

namespace aerolpv::lpv {

namespace {
using Clock = SteadyClock;
struct SfProblem {
  sdp::LmiProblem problem;
  internal::BasisMatrixVariable X;
  std::vector<sdp::MatrixVariable> W;  // per node (inactive: unused)
  internal::StageTerms terms;
};

SfProblem build(const GriddedLpvSystem& plant, const std::vector<internal::PartitionedPlant>& parts,
                const std::vector<BasisEvaluation>& ex, const std::vector<int>& px,
                const std::vector<Eigen::VectorXd>& vx, int kx, double strictness, double fixed_gamma,
                double bound) {
  SfProblem sp;
  const int n = plant.num_states();
  sp.X = internal::add_basis_variable(sp.problem, "X", n, kx);
  sp.terms = fixed_gamma > 0 ? internal::stage_two(sp.problem, fixed_gamma) : internal::stage_one(sp.problem);
  sp.W.resize(plant.num_nodes());
  // Back-off stage: X <= bound I, every LMI (+ s I) <= 0 with s maximised
  // (X >= s I bounds cond X by bound / s).
  const bool backoff = fixed_gamma > 0;
  for (int k = 0; k < plant.num_nodes(); ++k) {
    if (!plant.active(k)) continue;
    const auto& p = parts[k];
    const int nd = static_cast<int>(p.B1.cols()), ne = static_cast<int>(p.C1.rows());
    const int nu = static_cast<int>(p.B2.cols());
    sp.W[k] = sp.problem.add_matrix(fmt::format("W_{}", k), nu, n);
    const sdp::AffineMatrix X = sp.X.at(ex[k].value), W = sp.W[k].expr();
    const std::string at = fmt::format("node {} ({})", k, plant.describe_node(k));
    for (const auto& v : vx) {
      sdp::BlockMatrix L({n, nd, ne}, {n, nd, ne});
      L.set(0, 0, (p.A * X + p.B2 * W).plus_transpose() - sp.X.rate(ex[k].gradient, v));
      L.set_symmetric(1, 0, sdp::AffineMatrix(Eigen::MatrixXd(p.B1.transpose())));
      L.set(1, 1, -sp.terms.gamma_identity(nd));
      L.set_symmetric(2, 0, p.C1 * X + p.D12 * W);
      L.set_symmetric(2, 1, sdp::AffineMatrix(p.D11));
      L.set(2, 2, -sp.terms.gamma_identity(ne));
      sp.terms.add(sp.problem, "state-feedback LMI at " + at + internal::describe_rate(plant, px, v),
                   L.build(), strictness);
    }
    if (backoff) {
      sp.problem.add_lmi("X <= bound I at " + at, X - Eigen::MatrixXd(bound * Eigen::MatrixXd::Identity(n, n)));
    }
    sp.terms.add(sp.problem, "X > 0 at " + at, -X, strictness);
  }
  return sp;
}
}  // namespace

SynthesisResult synthesize_state_feedback(const GriddedLpvSystem& plant, const SynthesisChannels& channels,
                                          const SynthesisOptions& options) {
  const std::string what = "state-feedback synthesis";
  validate_options(options, "synthesis options");
  auto idx = internal::resolve_channels(plant, channels, false, what);
  const auto t0 = Clock::now();
  SynthesisResult r;
  std::vector<internal::PartitionedPlant> parts(plant.num_nodes());
  for (int k = 0; k < plant.num_nodes(); ++k) {
    if (!plant.active(k)) continue;
    parts[k] = internal::partition(plant.node(k), idx);
    internal::check_regularity(parts[k], plant, k, false, what);
    // The "measurement" of state feedback is the state itself.
    const int n = plant.num_states(), nd = static_cast<int>(parts[k].B1.cols());
    parts[k].C2 = Eigen::MatrixXd::Identity(n, n);
    parts[k].D21 = Eigen::MatrixXd::Zero(n, nd);
    parts[k].D22 = Eigen::MatrixXd::Zero(n, parts[k].B2.cols());
  }
  const auto ex = internal::evaluate_on_grid(plant, options.x_basis);
  const auto px = internal::rate_parameters(plant, options.x_basis, ex, what);
  const auto vx = internal::rate_vertices(plant, px);
  const int kx = options.x_basis.empty() ? 1 : static_cast<int>(options.x_basis.size());
  r.rate_bounded = !px.empty();

  r.assembly_time_s = seconds_since(t0);  // partitioning and bases
  SfProblem s1, s2;
  const Eigen::VectorXd* x = nullptr;
  const SfProblem* used = internal::solve_stages(
      [&](double fixed_gamma, double bound) {
        return build(plant, parts, ex, px, vx, kx, options.strictness, fixed_gamma, bound);
      },
      options, r, s1, s2, &x);
  if (used == nullptr) return r;

  const auto tr = Clock::now();
  const int n = plant.num_states();
  std::vector<lti::StateSpace> knodes(plant.num_nodes());
  std::vector<Eigen::MatrixXd> Xn(plant.num_nodes());
  for (int k = 0; k < plant.num_nodes(); ++k) {
    lti::StateSpace& K = knodes[k];
    K.A = Eigen::MatrixXd::Zero(0, 0);
    K.B = Eigen::MatrixXd::Zero(0, n);
    K.C = Eigen::MatrixXd::Zero(channels.controls.size(), 0);
    K.input_names = plant.state_names();
    K.output_names = channels.controls;
    if (!plant.active(k)) {
      K.D = Eigen::MatrixXd::Zero(channels.controls.size(), n);
      continue;
    }
    Xn[k] = used->X.value(*x, ex[k].value);
    K.D = used->W[k].value(*x) * Xn[k].inverse();
  }
  r.controller = GriddedLpvSystem(plant.parameters(), std::move(knodes), plant.mask());
  r.reconstruction_time_s = seconds_since(tr);

  const auto tv = Clock::now();
  for (int k = 0; k < plant.num_nodes(); ++k) {
    if (!plant.active(k)) continue;
    NodeVerification nv;
    nv.node = k;
    nv.point = plant.describe_node(k);
    const Eigen::MatrixXd& Kk = r.controller.node(k).D;
    const lti::StateSpace cl = internal::close_partitioned(parts[k], Eigen::MatrixXd(0, 0),
                                                           Eigen::MatrixXd(0, n), Eigen::MatrixXd(Kk.rows(), 0), Kk);
    const Eigen::MatrixXd P = Xn[k].inverse();
    nv.worst_lmi_eigenvalue = -std::numeric_limits<double>::infinity();
    for (const auto& v : vx) {
      const Eigen::MatrixXd dP = -P * used->X.rate_value(*x, ex[k].gradient, v) * P;
      const Eigen::MatrixXd Lcl = internal::brl_matrix(cl, P, dP, r.gamma);
      nv.worst_lmi_eigenvalue = std::max(nv.worst_lmi_eigenvalue, internal::max_eigenvalue(Lcl));
      nv.lmi_scale = std::max(nv.lmi_scale, Lcl.norm());
    }
    internal::frozen_checks(cl, &nv);
    internal::record_verification(r, std::move(nv));
  }
  r.verification_time_s = seconds_since(tv);
  internal::conclude_verification(r);
  return r;
}

}  // namespace aerolpv::lpv

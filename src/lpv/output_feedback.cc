// SPDX-License-Identifier: Apache-2.0
// Output-feedback LPV synthesis: the projected (elimination) LMIs in X(rho),
// Y(rho) and gamma, then the controller at every node (and rate vertex) from
// the linearising change of variables, then the closed-loop verification.
// docs/lpv.md derives every formula used here.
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
using internal::BasisMatrixVariable;
using internal::PartitionedPlant;

struct Workspace {
  std::vector<PartitionedPlant> parts;     // per node (active ones filled)
  std::vector<Eigen::MatrixXd> TR, TS;     // per node: blkdiag(ker [B2' D12'], I_d), blkdiag(ker [C2 D21], I_e)
  std::vector<BasisEvaluation> ex, ey;     // basis values per node
  std::vector<int> px, py;                 // rate parameters of X and Y
  std::vector<Eigen::VectorXd> vx, vy;     // their rate vertices
};

// blkdiag(N, I_k): the congruence that projects an LMI on ker(.) x R^k.
Eigen::MatrixXd projector(const Eigen::MatrixXd& N, int k) {
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(N.rows() + k, N.cols() + k);
  T.topLeftCorner(N.rows(), N.cols()) = N;
  T.bottomRightCorner(k, k).setIdentity();
  return T;
}

// The projected LMIs of one stage.
struct ProjectedProblem {
  sdp::LmiProblem problem;
  BasisMatrixVariable X, Y;
  internal::StageTerms terms;
};

// Stage 1 (fixed_gamma = 0): min gamma. Back-off stage: gamma fixed,
// X, Y <= bound I at every node, every LMI (+ s I) <= 0 with s maximised.
ProjectedProblem build_projected(const GriddedLpvSystem& plant, const Workspace& w, int kx, int ky,
                                 double strictness, double fixed_gamma, double bound) {
  ProjectedProblem pp;
  const int n = plant.num_states();
  pp.X = internal::add_basis_variable(pp.problem, "X", n, kx);
  pp.Y = internal::add_basis_variable(pp.problem, "Y", n, ky);
  pp.terms = fixed_gamma > 0 ? internal::stage_two(pp.problem, fixed_gamma)
                             : internal::stage_one(pp.problem);
  const Eigen::MatrixXd In = Eigen::MatrixXd::Identity(n, n);
  const bool backoff = fixed_gamma > 0;
  for (int k = 0; k < plant.num_nodes(); ++k) {
    if (!plant.active(k)) continue;
    const PartitionedPlant& p = w.parts[k];
    const int nd = static_cast<int>(p.B1.cols()), ne = static_cast<int>(p.C1.rows());
    const std::string at = fmt::format("node {} ({})", k, plant.describe_node(k));
    const sdp::AffineMatrix X = pp.X.at(w.ex[k].value), Y = pp.Y.at(w.ey[k].value);
    // X-LMI in (x, e, d), projected on ker [B2' D12'] x I.
    for (const auto& v : w.vx) {
      sdp::BlockMatrix L({n, ne, nd}, {n, ne, nd});
      L.set(0, 0, (p.A * X).plus_transpose() - pp.X.rate(w.ex[k].gradient, v));
      L.set_symmetric(1, 0, p.C1 * X);
      L.set(1, 1, -pp.terms.gamma_identity(ne));
      L.set_symmetric(2, 0, sdp::AffineMatrix(Eigen::MatrixXd(p.B1.transpose())));
      L.set_symmetric(2, 1, sdp::AffineMatrix(Eigen::MatrixXd(p.D11.transpose())));
      L.set(2, 2, -pp.terms.gamma_identity(nd));
      const Eigen::MatrixXd& T = w.TR[k];
      pp.terms.add(pp.problem, "X-LMI at " + at + internal::describe_rate(plant, w.px, v),
                   Eigen::MatrixXd(T.transpose()) * L.build() * T, strictness);
    }
    // Y-LMI in (x, d, e), projected on ker [C2 D21] x I.
    for (const auto& v : w.vy) {
      sdp::BlockMatrix L({n, nd, ne}, {n, nd, ne});
      L.set(0, 0, (Y * p.A).plus_transpose() + pp.Y.rate(w.ey[k].gradient, v));
      L.set_symmetric(1, 0, Eigen::MatrixXd(p.B1.transpose()) * Y);
      L.set(1, 1, -pp.terms.gamma_identity(nd));
      L.set_symmetric(2, 0, sdp::AffineMatrix(p.C1));
      L.set_symmetric(2, 1, sdp::AffineMatrix(p.D11));
      L.set(2, 2, -pp.terms.gamma_identity(ne));
      const Eigen::MatrixXd& T = w.TS[k];
      pp.terms.add(pp.problem, "Y-LMI at " + at + internal::describe_rate(plant, w.py, v),
                   Eigen::MatrixXd(T.transpose()) * L.build() * T, strictness);
    }
    sdp::BlockMatrix C({n, n}, {n, n});
    C.set(0, 0, -X);
    C.set_symmetric(1, 0, sdp::AffineMatrix(Eigen::MatrixXd(-In)));
    C.set(1, 1, -Y);
    pp.terms.add(pp.problem, "[X I; I Y] > 0 at " + at, C.build(), strictness);
    if (backoff) {
      pp.problem.add_lmi("X <= bound I at " + at, X - Eigen::MatrixXd(bound * In));
      pp.problem.add_lmi("Y <= bound I at " + at, Y - Eigen::MatrixXd(bound * In));
    }
  }
  return pp;
}

// The numbers of the Lyapunov structure at one node and rate vertex.
struct NodeLyapunov {
  Eigen::MatrixXd X, Y, dX, dY;
};

struct Gains {
  Eigen::MatrixXd Ak, Bk, Ck, Dk;
  double margin = 0.0;  // t of the reconstruction SDP (< 0)
  bool ok = false;
  std::string message;
};

// Solves the change-of-variables LMI for (Ahat_v, Bhat, Chat, Dhat) with X, Y
// fixed, then recovers the controller with M = I, N = I - Y X.
Gains reconstruct(const PartitionedPlant& p, const NodeLyapunov& L, double gamma, double strictness,
                  const sdp::SdpOptions& sdp_options) {
  const int n = static_cast<int>(p.A.rows()), nd = static_cast<int>(p.B1.cols());
  const int nu = static_cast<int>(p.B2.cols()), ny = static_cast<int>(p.C2.rows());
  const int ne = static_cast<int>(p.C1.rows());
  sdp::LmiProblem prob;
  const sdp::MatrixVariable Ah = prob.add_matrix("Ahat", n, n);
  const sdp::MatrixVariable Bh = prob.add_matrix("Bhat", n, ny);
  const sdp::MatrixVariable Ch = prob.add_matrix("Chat", nu, n);
  const sdp::MatrixVariable Dh = prob.add_matrix("Dhat", nu, ny);
  const int t = prob.add_scalar("t");
  prob.set_objective_coefficient(t, 1.0);
  const sdp::AffineMatrix A_ = Ah.expr(), B_ = Bh.expr(), C_ = Ch.expr(), D_ = Dh.expr();
  const Eigen::MatrixXd Ie = Eigen::MatrixXd::Identity(ne, ne), Id = Eigen::MatrixXd::Identity(nd, nd);
  sdp::BlockMatrix M({n, n, nd, ne}, {n, n, nd, ne});
  M.set(0, 0, (p.B2 * C_).plus_transpose() + Eigen::MatrixXd(p.A * L.X + L.X * p.A.transpose() - L.dX));
  M.set_symmetric(1, 0, A_ + (p.B2 * D_ * p.C2).transpose() + Eigen::MatrixXd(p.A.transpose()));
  M.set(1, 1, (B_ * p.C2).plus_transpose() + Eigen::MatrixXd(p.A.transpose() * L.Y + L.Y * p.A + L.dY));
  M.set_symmetric(2, 0, (p.B2 * D_ * p.D21).transpose() + Eigen::MatrixXd(p.B1.transpose()));
  M.set_symmetric(2, 1, (B_ * p.D21).transpose() + Eigen::MatrixXd(p.B1.transpose() * L.Y));
  M.set(2, 2, sdp::AffineMatrix(Eigen::MatrixXd(-gamma * Id)));
  M.set_symmetric(3, 0, p.D12 * C_ + Eigen::MatrixXd(p.C1 * L.X));
  M.set_symmetric(3, 1, p.D12 * D_ * p.C2 + p.C1);
  M.set_symmetric(3, 2, p.D12 * D_ * p.D21 + p.D11);
  M.set(3, 3, sdp::AffineMatrix(Eigen::MatrixXd(-gamma * Ie)));
  sdp::AffineMatrix F = M.build();
  F.add_term(t, -Eigen::MatrixXd::Identity(F.rows(), F.cols()));
  prob.add_lmi("change-of-variables LMI - t I", F);
  sdp::AffineMatrix floor(Eigen::MatrixXd::Constant(1, 1, -gamma));  // t >= -gamma
  floor.add_term(t, Eigen::MatrixXd::Constant(1, 1, -1.0));
  prob.add_lmi("t >= -gamma", floor);
  // SdpOptions::sdpa_path keeps the synthesis stages, not these small SDPs.
  sdp::SdpOptions options = sdp_options;
  options.sdpa_path.clear();
  const sdp::SdpSummary s = sdp::solve(prob, options);
  Gains g;
  if (s.x.size() == 0 || !(s.x(t) < -strictness)) {
    g.message = fmt::format("controller reconstruction LMI not strictly feasible (t = {:.3e}): {}",
                            s.x.size() ? s.x(t) : std::nan(""), s.message);
    return g;
  }
  g.margin = s.x(t);
  const Eigen::MatrixXd Ahat = Ah.value(s.x), Bhat = Bh.value(s.x), Chat = Ch.value(s.x);
  g.Dk = Dh.value(s.x);
  const Eigen::MatrixXd N = Eigen::MatrixXd::Identity(n, n) - L.Y * L.X;
  const Eigen::PartialPivLU<Eigen::MatrixXd> Nlu(N);
  g.Ck = Chat - g.Dk * p.C2 * L.X;
  g.Bk = Nlu.solve(Bhat - L.Y * p.B2 * g.Dk);
  const Eigen::MatrixXd Atrue = Ahat + L.Y * L.dX;  // Ahat_v + (Y dX + N dM'), dM = 0
  g.Ak = Nlu.solve(Atrue - N * g.Bk * p.C2 * L.X - L.Y * p.B2 * g.Ck -
                   L.Y * (p.A + p.B2 * g.Dk * p.C2) * L.X);
  g.ok = g.Ak.allFinite() && g.Bk.allFinite() && g.Ck.allFinite() && g.Dk.allFinite();
  if (!g.ok) g.message = "controller reconstruction produced non-finite matrices";
  return g;
}

// Closed-loop Lyapunov matrix P = [Y N/c; N'/c W/c^2] (W = -N' X) and its
// rate, for the controller state scaled by the constant c (x_k -> c x_k).
void closed_loop_lyapunov(const NodeLyapunov& L, double c, Eigen::MatrixXd* P, Eigen::MatrixXd* dP) {
  const int n = static_cast<int>(L.X.rows());
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd N = I - L.Y * L.X, dN = -(L.dY * L.X + L.Y * L.dX);
  P->resize(2 * n, 2 * n);
  *P << L.Y, N / c, N.transpose() / c, -N.transpose() * L.X / (c * c);
  dP->resize(2 * n, 2 * n);
  *dP << L.dY, dN / c, dN.transpose() / c, -(dN.transpose() * L.X + N.transpose() * L.dX) / (c * c);
}

// The constant controller-state scaling that balances the blocks of P:
// c = sqrt(max ||N' X|| / max ||Y||) over the nodes.
double state_scaling(const std::vector<std::vector<NodeLyapunov>>& lyap) {
  double w = 0.0, y = 0.0;
  for (const auto& node : lyap) {
    for (const auto& L : node) {
      if (L.X.size() == 0) continue;
      const Eigen::MatrixXd N = Eigen::MatrixXd::Identity(L.X.rows(), L.X.cols()) - L.Y * L.X;
      w = std::max(w, (N.transpose() * L.X).norm());
      y = std::max(y, L.Y.norm());
    }
  }
  return (w > 0.0 && y > 0.0) ? std::sqrt(w / y) : 1.0;
}

}  // namespace

SynthesisResult synthesize_output_feedback(const GriddedLpvSystem& plant,
                                           const SynthesisChannels& channels,
                                           const SynthesisOptions& options) {
  const std::string what = "output-feedback synthesis";
  validate_options(options, "synthesis options");
  const auto idx = internal::resolve_channels(plant, channels, true, what);
  const auto t0 = Clock::now();
  SynthesisResult r;
  Workspace w;
  w.parts.resize(plant.num_nodes());
  w.TR.resize(plant.num_nodes());
  w.TS.resize(plant.num_nodes());
  for (int k = 0; k < plant.num_nodes(); ++k) {
    if (!plant.active(k)) continue;
    w.parts[k] = internal::partition(plant.node(k), idx);
    internal::check_regularity(w.parts[k], plant, k, true, what);
    const auto& p = w.parts[k];
    Eigen::MatrixXd BD(p.B2.cols(), p.A.rows() + p.D12.rows());
    BD << p.B2.transpose(), p.D12.transpose();
    w.TR[k] = projector(internal::null_space(BD), static_cast<int>(p.B1.cols()));
    Eigen::MatrixXd CD(p.C2.rows(), p.A.rows() + p.D21.cols());
    CD << p.C2, p.D21;
    w.TS[k] = projector(internal::null_space(CD), static_cast<int>(p.C1.rows()));
  }
  const auto& xb = options.x_basis;
  const auto& yb = (options.y_basis.empty() && options.same_basis_for_y) ? options.x_basis : options.y_basis;
  w.ex = internal::evaluate_on_grid(plant, xb);
  w.ey = internal::evaluate_on_grid(plant, yb);
  w.px = internal::rate_parameters(plant, xb, w.ex, what + " (X basis)");
  w.py = internal::rate_parameters(plant, yb, w.ey, what + " (Y basis)");
  w.vx = internal::rate_vertices(plant, w.px);
  w.vy = internal::rate_vertices(plant, w.py);
  const int kx = xb.empty() ? 1 : static_cast<int>(xb.size());
  const int ky = yb.empty() ? 1 : static_cast<int>(yb.size());
  r.rate_bounded = !w.px.empty() || !w.py.empty();

  r.assembly_time_s = seconds_since(t0);  // partitioning and bases
  ProjectedProblem s1, s2;
  const Eigen::VectorXd* x = nullptr;
  const ProjectedProblem* used = internal::solve_stages(
      [&](double fixed_gamma, double bound) {
        return build_projected(plant, w, kx, ky, options.strictness, fixed_gamma, bound);
      },
      options, r, s1, s2, &x);
  if (used == nullptr) return r;

  // Controller at every node and rate vertex.
  const auto tr = Clock::now();
  std::vector<int> rate_params = w.px;
  for (int q : w.py)
    if (std::find(rate_params.begin(), rate_params.end(), q) == rate_params.end()) rate_params.push_back(q);
  std::sort(rate_params.begin(), rate_params.end());
  const auto vertices = internal::rate_vertices(plant, rate_params);
  r.controller_depends_on_rate = !rate_params.empty();
  const int n = plant.num_states(), nN = plant.num_nodes();
  std::vector<lti::StateSpace> knodes(nN * vertices.size());
  std::vector<std::string> kstates, kin = channels.measurements, kout = channels.controls;
  for (int i = 0; i < n; ++i) kstates.push_back(fmt::format("k{}", i + 1));
  std::vector<bool> kmask;
  std::string failure;
  std::vector<std::vector<NodeLyapunov>> lyap(nN, std::vector<NodeLyapunov>(vertices.size()));
  for (size_t v = 0; v < vertices.size(); ++v) {
    for (int k = 0; k < nN; ++k) {
      lti::StateSpace& K = knodes[k + nN * v];
      K.state_names = kstates;
      K.input_names = kin;
      K.output_names = kout;
      if (!plant.active(k)) {  // placeholder, masked out
        K.A = Eigen::MatrixXd::Zero(n, n);
        K.B = Eigen::MatrixXd::Zero(n, kin.size());
        K.C = Eigen::MatrixXd::Zero(kout.size(), n);
        K.D = Eigen::MatrixXd::Zero(kout.size(), kin.size());
        continue;
      }
      NodeLyapunov& L = lyap[k][v];
      L.X = used->X.value(*x, w.ex[k].value);
      L.Y = used->Y.value(*x, w.ey[k].value);
      L.dX = used->X.rate_value(*x, w.ex[k].gradient, vertices[v]);
      L.dY = used->Y.rate_value(*x, w.ey[k].gradient, vertices[v]);
      const Gains g = reconstruct(w.parts[k], L, r.gamma, options.strictness, options.sdp);
      ++r.reconstruction_sdps;
      if (!g.ok && failure.empty()) {
        failure = fmt::format("node {} ({}){}: {}", k, plant.describe_node(k),
                              internal::describe_rate(plant, rate_params, vertices[v]), g.message);
      }
      K.A = g.ok ? g.Ak : Eigen::MatrixXd::Zero(n, n);
      K.B = g.ok ? g.Bk : Eigen::MatrixXd::Zero(n, kin.size());
      K.C = g.ok ? g.Ck : Eigen::MatrixXd::Zero(kout.size(), n);
      K.D = g.ok ? g.Dk : Eigen::MatrixXd::Zero(kout.size(), kin.size());
    }
  }
  auto kparams = plant.parameters();
  for (int q : rate_params) {
    const auto& sp = plant.parameters()[q];
    kparams.push_back({sp.name + "_rate", sp.unit.empty() ? "1/s" : sp.unit + "/s",
                       {sp.rate_min, sp.rate_max}});
  }
  if (!plant.mask().empty()) {
    for (size_t v = 0; v < vertices.size(); ++v) kmask.insert(kmask.end(), plant.mask().begin(), plant.mask().end());
  }
  if (rate_params.size() > 0) {
    for (int q : rate_params) {
      if (!(plant.parameters()[q].rate_max > plant.parameters()[q].rate_min)) {
        throw InputError(fmt::format("{}: parameter '{}' has equal rate bounds {}; a rate-bounded basis "
                                     "needs rate_min < rate_max", what, plant.parameters()[q].name,
                                     plant.parameters()[q].rate_min));
      }
    }
  }
  // Scale the controller state for a balanced P (a constant similarity, so
  // the controller's input-output map is unchanged).
  const double c = state_scaling(lyap);
  for (auto& K : knodes) {
    K.B *= c;
    K.C /= c;
  }
  r.controller = GriddedLpvSystem(std::move(kparams), std::move(knodes), std::move(kmask));
  r.reconstruction_time_s = seconds_since(tr);
  if (!failure.empty()) {
    r.status = SynthesisStatus::kSolverFailure;
    r.message = failure;
    return r;
  }

  // Verification, independent of the SDPs.
  const auto tv = Clock::now();
  for (int k = 0; k < nN; ++k) {
    if (!plant.active(k)) continue;
    NodeVerification nv;
    nv.node = k;
    nv.point = plant.describe_node(k);
    nv.worst_lmi_eigenvalue = -std::numeric_limits<double>::infinity();
    for (size_t v = 0; v < vertices.size(); ++v) {
      const lti::StateSpace& K = r.controller.node(k + nN * static_cast<int>(v));
      const lti::StateSpace cl = internal::close_partitioned(w.parts[k], K.A, K.B, K.C, K.D);
      Eigen::MatrixXd P, dP;
      closed_loop_lyapunov(lyap[k][v], c, &P, &dP);
      const Eigen::MatrixXd Lcl = internal::brl_matrix(cl, P, dP, r.gamma);
      nv.worst_lmi_eigenvalue = std::max(nv.worst_lmi_eigenvalue, internal::max_eigenvalue(Lcl));
      nv.lmi_scale = std::max(nv.lmi_scale, Lcl.norm());
    }
    const lti::StateSpace K0 = internal::controller_at(r.controller, nN, k, rate_params, plant,
                                                       Eigen::VectorXd::Zero(plant.num_parameters()));
    internal::frozen_checks(internal::close_partitioned(w.parts[k], K0.A, K0.B, K0.C, K0.D), &nv);
    internal::record_verification(r, std::move(nv));
  }
  r.verification_time_s = seconds_since(tv);
  internal::conclude_verification(r);
  return r;
}

}  // namespace aerolpv::lpv

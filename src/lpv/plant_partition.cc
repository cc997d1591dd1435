// SPDX-License-Identifier: Apache-2.0
#include "plant_partition.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/LU>
#include <Eigen/SVD>
#include <fmt/format.h>

#include "aerolpv/core/error.h"
#include "aerolpv/lti/hinf_norm.h"

namespace aerolpv::lpv::internal {

namespace {
std::vector<int> lookup(const std::vector<std::string>& names, const std::vector<std::string>& known,
                        const std::string& what, const std::string& field) {
  std::vector<int> idx;
  for (const auto& n : names) {
    const auto it = std::find(known.begin(), known.end(), n);
    if (it == known.end()) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      throw InputError(fmt::format("{}: {} '{}' is not a plant signal (known: {})", what, field, n, list));
    }
    const int i = static_cast<int>(it - known.begin());
    if (std::find(idx.begin(), idx.end(), i) != idx.end()) {
      throw InputError(fmt::format("{}: {} '{}' is listed twice", what, field, n));
    }
    idx.push_back(i);
  }
  return idx;
}

int rank_of(const Eigen::MatrixXd& M) {
  if (M.size() == 0) return 0;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(M);
  const auto& s = svd.singularValues();
  const double tol = static_cast<double>(std::max(M.rows(), M.cols())) * 1e-10 * std::max(1.0, s(0));
  return static_cast<int>((s.array() > tol).count());
}

Eigen::MatrixXd rows_of(const Eigen::MatrixXd& M, const std::vector<int>& r) {
  Eigen::MatrixXd out(r.size(), M.cols());
  for (size_t i = 0; i < r.size(); ++i) out.row(i) = M.row(r[i]);
  return out;
}
Eigen::MatrixXd cols_of(const Eigen::MatrixXd& M, const std::vector<int>& c) {
  Eigen::MatrixXd out(M.rows(), c.size());
  for (size_t i = 0; i < c.size(); ++i) out.col(i) = M.col(c[i]);
  return out;
}
}  // namespace

ChannelIndices resolve_channels(const GriddedLpvSystem& plant, const SynthesisChannels& ch,
                                bool need_measurements, const std::string& what) {
  ChannelIndices idx;
  idx.d = lookup(ch.disturbances, plant.input_names(), what, "disturbance");
  idx.u = lookup(ch.controls, plant.input_names(), what, "control");
  idx.e = lookup(ch.errors, plant.output_names(), what, "error");
  if (need_measurements) idx.y = lookup(ch.measurements, plant.output_names(), what, "measurement");
  for (int i : idx.u) {
    if (std::find(idx.d.begin(), idx.d.end(), i) != idx.d.end()) {
      throw InputError(fmt::format("{}: input '{}' is both a disturbance and a control", what,
                                   plant.input_names()[i]));
    }
  }
  for (int i : idx.y) {
    if (std::find(idx.e.begin(), idx.e.end(), i) != idx.e.end()) {
      throw InputError(fmt::format("{}: output '{}' is both an error and a measurement", what,
                                   plant.output_names()[i]));
    }
  }
  if (idx.u.empty()) throw InputError(fmt::format("{}: no control input given", what));
  if (idx.e.empty()) throw InputError(fmt::format("{}: no error output given", what));
  if (idx.d.empty()) throw InputError(fmt::format("{}: no disturbance input given", what));
  if (need_measurements && idx.y.empty()) throw InputError(fmt::format("{}: no measurement given", what));
  return idx;
}

PartitionedPlant partition(const lti::StateSpace& s, const ChannelIndices& idx) {
  PartitionedPlant p;
  p.A = s.A;
  p.B1 = cols_of(s.B, idx.d);
  p.B2 = cols_of(s.B, idx.u);
  p.C1 = rows_of(s.C, idx.e);
  p.C2 = rows_of(s.C, idx.y);
  const Eigen::MatrixXd De = rows_of(s.D, idx.e), Dy = rows_of(s.D, idx.y);
  p.D11 = cols_of(De, idx.d);
  p.D12 = cols_of(De, idx.u);
  p.D21 = cols_of(Dy, idx.d);
  p.D22 = cols_of(Dy, idx.u);
  return p;
}

void check_regularity(const PartitionedPlant& p, const GriddedLpvSystem& plant, int node,
                      bool output_feedback, const std::string& what) {
  const std::string where = fmt::format("node {} ({})", node, plant.describe_node(node));
  if (rank_of(p.D12) < p.D12.cols()) {
    throw InputError(fmt::format("{}: D12 (errors x controls, {}x{}) must have full column rank {} "
                                 "at {}; it has rank {}: weight every control in the errors",
                                 what, p.D12.rows(), p.D12.cols(), p.D12.cols(), where, rank_of(p.D12)));
  }
  if (!output_feedback) return;
  if (rank_of(p.D21) < p.D21.rows()) {
    throw InputError(fmt::format("{}: D21 (measurements x disturbances, {}x{}) must have full row "
                                 "rank {} at {}; it has rank {}: add sensor noise to every measurement",
                                 what, p.D21.rows(), p.D21.cols(), p.D21.rows(), where, rank_of(p.D21)));
  }
  if (p.D22.size() > 0 && p.D22.cwiseAbs().maxCoeff() != 0.0) {
    throw InputError(fmt::format("{}: D22 (measurements x controls) must be zero at {}; its largest "
                                 "entry is {}", what, where, p.D22.cwiseAbs().maxCoeff()));
  }
}

lti::StateSpace close_partitioned(const PartitionedPlant& p, const Eigen::MatrixXd& Ak,
                                  const Eigen::MatrixXd& Bk, const Eigen::MatrixXd& Ck,
                                  const Eigen::MatrixXd& Dk) {
  const int n = static_cast<int>(p.A.rows()), nk = static_cast<int>(Ak.rows());
  const int nd = static_cast<int>(p.B1.cols()), nu = static_cast<int>(p.B2.cols());
  const int ny = static_cast<int>(p.C2.rows()), ne = static_cast<int>(p.C1.rows());
  // u = F (Dk C2 x + Ck xk + Dk D21 d), F = (I - Dk D22)^-1; y = C2 x + D21 d + D22 u.
  const Eigen::MatrixXd F = (Eigen::MatrixXd::Identity(nu, nu) - Dk * p.D22).inverse();
  Eigen::MatrixXd Ux(nu, n + nk), Ud(nu, nd);
  Ux.leftCols(n) = F * Dk * p.C2;
  if (nk) Ux.rightCols(nk) = F * Ck;
  Ud = F * Dk * p.D21;
  Eigen::MatrixXd Yx(ny, n + nk), Yd(ny, nd);
  Yx.setZero();
  Yx.leftCols(n) = p.C2;
  Yx += p.D22 * Ux;
  Yd = p.D21 + p.D22 * Ud;
  lti::StateSpace cl;
  cl.A = Eigen::MatrixXd::Zero(n + nk, n + nk);
  cl.A.topRows(n).leftCols(n) = p.A;
  cl.A.topRows(n) += p.B2 * Ux;
  if (nk) {
    cl.A.bottomRows(nk) = Bk * Yx;
    cl.A.bottomRightCorner(nk, nk) += Ak;
  }
  cl.B = Eigen::MatrixXd::Zero(n + nk, nd);
  cl.B.topRows(n) = p.B1 + p.B2 * Ud;
  if (nk) cl.B.bottomRows(nk) = Bk * Yd;
  cl.C = Eigen::MatrixXd::Zero(ne, n + nk);
  cl.C.leftCols(n) = p.C1;
  cl.C += p.D12 * Ux;
  cl.D = p.D11 + p.D12 * Ud;
  for (int i = 0; i < n + nk; ++i) cl.state_names.push_back(fmt::format("x{}", i + 1));
  for (int i = 0; i < nd; ++i) cl.input_names.push_back(fmt::format("d{}", i + 1));
  for (int i = 0; i < ne; ++i) cl.output_names.push_back(fmt::format("e{}", i + 1));
  return cl;
}

Eigen::MatrixXd brl_matrix(const lti::StateSpace& s, const Eigen::MatrixXd& P, const Eigen::MatrixXd& dP,
                           double gamma) {
  const int n = s.num_states(), m = s.num_inputs(), p = s.num_outputs();
  Eigen::MatrixXd L(n + m + p, n + m + p);
  L.topLeftCorner(n, n) = s.A.transpose() * P + P * s.A + dP;
  L.block(0, n, n, m) = P * s.B;
  L.block(0, n + m, n, p) = s.C.transpose();
  L.block(n, 0, m, n) = s.B.transpose() * P;
  L.block(n, n, m, m) = -gamma * Eigen::MatrixXd::Identity(m, m);
  L.block(n, n + m, m, p) = s.D.transpose();
  L.block(n + m, 0, p, n) = s.C;
  L.block(n + m, n, p, m) = s.D;
  L.block(n + m, n + m, p, p) = -gamma * Eigen::MatrixXd::Identity(p, p);
  return L;
}

lti::StateSpace controller_at(const GriddedLpvSystem& controller, int num_plant_nodes, int node,
                              const std::vector<int>& rate_params, const GriddedLpvSystem& plant,
                              const Eigen::VectorXd& rate) {
  if (controller.num_nodes() == num_plant_nodes) return controller.node(node);
  lti::StateSpace out = controller.node(node);
  out.A.setZero();
  out.B.setZero();
  out.C.setZero();
  out.D.setZero();
  const int corners = 1 << rate_params.size();
  for (int c = 0; c < corners; ++c) {
    double w = 1.0;
    for (size_t i = 0; i < rate_params.size(); ++i) {
      const auto& sp = plant.parameters()[rate_params[i]];
      const double r = rate.size() ? rate(rate_params[i]) : 0.0;
      const double t = (sp.rate_max > sp.rate_min) ? (r - sp.rate_min) / (sp.rate_max - sp.rate_min) : 0.5;
      w *= ((c >> i) & 1) ? t : 1.0 - t;
    }
    const lti::StateSpace& k = controller.node(node + num_plant_nodes * c);
    out.A += w * k.A;
    out.B += w * k.B;
    out.C += w * k.C;
    out.D += w * k.D;
  }
  return out;
}

void frozen_checks(const lti::StateSpace& closed_loop, NodeVerification* v) {
  const auto poles = lti::poles(closed_loop);
  v->max_real_pole = -std::numeric_limits<double>::infinity();
  v->min_damping = std::numeric_limits<double>::infinity();
  for (const auto& p : poles) {
    v->max_real_pole = std::max(v->max_real_pole, p.value.real());
    v->min_damping = std::min(v->min_damping, p.damping);
  }
  const auto h = lti::hinf_norm(closed_loop);
  v->stable = h.stable;
  v->hinf_norm = h.norm;
}

void record_verification(SynthesisResult& r, NodeVerification nv) {
  nv.lmi_holds = nv.worst_lmi_eigenvalue <= kCertificateTolerance * nv.lmi_scale;
  r.worst_nodal_norm = std::max(r.worst_nodal_norm, nv.hinf_norm);
  r.verification.push_back(std::move(nv));
}

void conclude_verification(SynthesisResult& r) {
  const bool all = !r.verification.empty() &&
                   std::all_of(r.verification.begin(), r.verification.end(), [&](const NodeVerification& v) {
                     return v.lmi_holds && v.stable && v.hinf_norm <= r.gamma * (1.0 + 1e-9);
                   });
  r.status = all ? SynthesisStatus::kVerified : SynthesisStatus::kNotVerified;
  r.message = all ? fmt::format("verified at {} nodes: closed-loop LMIs hold at gamma = {:.6g}, every frozen "
                                "closed loop is stable with H-infinity norm <= {:.6g}",
                                r.verification.size(), r.gamma, r.worst_nodal_norm)
                  : "a closed-loop check failed; see the verification table";
}

}  // namespace aerolpv::lpv::internal

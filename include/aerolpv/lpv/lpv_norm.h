// SPDX-License-Identifier: Apache-2.0
/// @file
/// Induced-L2 analysis of a gridded LPV system (LPVTools' `lpvnorm`):
///
/// * at every node the LTI poles and H-infinity norm (lti/hinf_norm.h); the
///   largest nodal norm is a lower bound on the LPV induced L2 norm;
/// * the upper bound from the bounded real lemma imposed at every node (and,
///   rate-bounded, at every vertex of the rate box):
///
/// \f[ \begin{bmatrix} A^T P + P A + \sum_i \dot\rho_i \partial_i P & P B & C^T
///     \\ B^T P & -\gamma I & D^T \\ C & D & -\gamma I \end{bmatrix} \prec 0,
///     \qquad P(\rho) \succ 0, \f]
///
///   with a constant `P` when no basis is given (rate-unbounded) and
///   `P(rho) = sum_k f_k(rho) P_k` otherwise (lpv/basis.h).
///
/// The bound is certified: with the solver's P fixed, every LMI is checked
/// by its eigenvalues at the reported gamma (raised in small steps if the
/// solver's own gamma fails the check by its tolerance).
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include "aerolpv/core/enum_names.h"
#include "aerolpv/lpv/basis.h"
#include "aerolpv/lpv/gridded_lpv_system.h"
#include "aerolpv/lti/hinf_norm.h"
#include "aerolpv/sdp/sdp_solver.h"

namespace aerolpv::lpv {

struct LpvNormOptions {
  /// Basis of P(rho); empty: a constant P (rate-unbounded analysis). Every
  /// parameter a basis function depends on must have finite rate bounds.
  std::vector<BasisFunction> basis;
  /// Strict LMIs are imposed as `<= -strictness I`.
  double strictness = 1e-7;
  /// Solve the LMIs in balanced state coordinates x = T x_s, with one
  /// diagonal T of powers of two for every node (balance_states()): the
  /// induced L2 norm does not change, and an SI model whose states differ by
  /// orders of magnitude (rad, m/s, m) stops being ill-conditioned. The
  /// reported Lyapunov matrices are in the original coordinates.
  bool balance_states = true;
  sdp::SdpOptions sdp;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit(field("strictness", &strictness).at_least(0).at_most(1)
                 .described("strict LMIs are imposed as <= -strictness I"));
    a->Visit(field("balance_states", &balance_states)
                 .described("solve in balanced state coordinates (one diagonal scaling for all nodes)"));
    a->Visit(field("sdp", &sdp).described("SDP solver options"));
  }
};

/// The diagonal state scaling `t` (powers of two) that balances the nodes'
/// mean `[|A| |B|; |C| 0]` over the states (Osborne's iteration): in
/// `x = diag(t) x_s` the rows and columns of the state part have comparable
/// norms. All ones for a system that is balanced already.
Eigen::VectorXd balance_states(const GriddedLpvSystem& system);

/// The system in the coordinates `x = diag(t) x_s`: A_s = T^-1 A T, B_s =
/// T^-1 B, C_s = C T (same grid, names and mask).
GriddedLpvSystem scale_states(const GriddedLpvSystem& system, const Eigen::VectorXd& t);

/// The LTI analysis of one node.
struct NodeAnalysis {
  int node = 0;
  std::string point;                 ///< `rho = 1.047 rad`
  std::vector<lti::Pole> poles;
  lti::HinfNormResult hinf;
};

enum class LpvNormStatus {
  kBounded,        ///< a certified upper bound was found
  kUnstableNode,   ///< some node is unstable: the induced L2 norm is infinite
  kInfeasible,     ///< the SDP is infeasible: no bound with this Lyapunov structure
  kSolverFailure,  ///< the SDP failed numerically, or its answer could not be certified
};

}  // namespace aerolpv::lpv
namespace aerolpv {
template <>
struct EnumNames<lpv::LpvNormStatus> {
  static constexpr std::string_view kWhat = "LPV norm status";
  static constexpr std::array<std::pair<lpv::LpvNormStatus, std::string_view>, 4> kNames{{
      {lpv::LpvNormStatus::kBounded, "bounded"}, {lpv::LpvNormStatus::kUnstableNode, "unstable_node"},
      {lpv::LpvNormStatus::kInfeasible, "infeasible"}, {lpv::LpvNormStatus::kSolverFailure, "solver_failure"}}};
};
}  // namespace aerolpv
namespace aerolpv::lpv {
std::string_view to_string(LpvNormStatus status);

struct LpvNormResult {
  LpvNormStatus status = LpvNormStatus::kSolverFailure;
  std::string message;
  bool rate_bounded = false;
  double upper_bound = 0.0;     ///< certified gamma (+inf unless kBounded)
  double solver_gamma = 0.0;    ///< gamma the SDP returned
  double lower_bound = 0.0;     ///< max nodal H-infinity norm
  int worst_node = -1;          ///< node of the lower bound
  std::vector<NodeAnalysis> nodes;  ///< active nodes only
  std::vector<Eigen::MatrixXd> lyapunov;  ///< P_k, one per basis function (one if constant)
  double worst_lmi_eigenvalue = 0.0;      ///< at the certified gamma (< 0)
  int num_lmis = 0;
  sdp::SdpSummary sdp;
  double assembly_time_s = 0.0, analysis_time_s = 0.0, certification_time_s = 0.0;

  bool ok() const { return status == LpvNormStatus::kBounded; }
  std::string BriefReport() const;
  std::string FullReport() const;
  /// Status, bounds, per-node analysis, SDP summary and times; an infinite
  /// or unset bound is null, never a number.
  nlohmann::json to_json() const;
};

/// Analyses `system` (all its inputs to all its outputs).
LpvNormResult lpv_norm(const GriddedLpvSystem& system, const LpvNormOptions& options = {});

/// The LTI part alone: poles and H-infinity norm at every active node.
std::vector<NodeAnalysis> analyse_nodes(const GriddedLpvSystem& system);

}  // namespace aerolpv::lpv

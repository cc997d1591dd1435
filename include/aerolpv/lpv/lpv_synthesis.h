// SPDX-License-Identifier: Apache-2.0
/// @file
/// Gain-scheduled controller synthesis on gridded LPV plants, minimising the
/// induced L2 norm from the disturbances to the errors:
///
/// * `synthesize_state_feedback`: `u = K(rho) x` (LPVTools' `lpvsfsyn`);
/// * `synthesize_output_feedback`: a full-order dynamic controller
///   (LPVTools' `lpvsyn`; Becker 1993; Wu, Yang, Packard & Becker 1996;
///   Apkarian & Adams 1998), rate-unbounded with constant `X, Y` or
///   rate-bounded with `X(rho), Y(rho)` over basis functions.
///
/// The plant's inputs are `[d; u]` and outputs `[e; y]`, picked by name:
///
/// \f[ \dot x = A x + B_1 d + B_2 u,\quad e = C_1 x + D_{11} d + D_{12} u,\quad
///     y = C_2 x + D_{21} d + D_{22} u. \f]
///
/// Assumptions, checked at every active node (InputError naming the node and
/// the assumption when one fails): `D12` has full column rank, `D21` full row
/// rank (output feedback), and `D22 = 0`. Stabilisability of `(A, B2)` and
/// detectability of `(C2, A)` are not checked directly; without them the
/// LMIs are infeasible and the result says so.
///
/// After every synthesis the closed loop is verified at every node,
/// independently of the SDP: the closed-loop bounded real lemma with the
/// reconstructed Lyapunov matrix at every node and rate vertex (eigenvalues),
/// and the frozen-parameter closed loop's stability and H-infinity norm
/// against gamma. See docs/lpv.md for the LMIs and formulas.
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
#include "aerolpv/sdp/sdp_solver.h"

namespace aerolpv::lpv {

struct SynthesisOptions {
  /// Basis of X(rho) (and of Y(rho) for output feedback when `y_basis` is
  /// empty and `same_basis_for_y` is true). Empty: constant, rate-unbounded.
  std::vector<BasisFunction> x_basis;
  std::vector<BasisFunction> y_basis;
  bool same_basis_for_y = true;
  /// Re-solve with gamma fixed at (1 + backoff) gamma_opt for a
  /// better-conditioned controller (LPVTools' BackOffFactor is 1 + backoff):
  /// with X(rho), Y(rho) <= lyapunov_bound I at every node, maximise a common
  /// margin s <= 1 of every LMI (F + s I <= 0; LPVTools' "MaxFeas"), which
  /// keeps [X I; I Y] and the controller well conditioned. 0: keep stage 1's
  /// solution.
  double backoff = 0.2;
  /// Upper bound on the Lyapunov matrices in the back-off stage.
  double lyapunov_bound = 1e5;
  double strictness = 1e-6;  ///< strict LMIs are imposed as <= -strictness I
  sdp::SdpOptions sdp;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit(field("same_basis_for_y", &same_basis_for_y)
                 .described("Y(rho) uses the basis of X(rho) when no y basis is given"));
    a->Visit(field("backoff", &backoff).at_least(0).at_most(10)
                 .described("re-solve at (1 + backoff) gamma_opt for a better-conditioned controller; 0: none"));
    a->Visit(field("lyapunov_bound", &lyapunov_bound).above(0).at_most(1e12)
                 .described("X(rho), Y(rho) <= lyapunov_bound I in the back-off stage"));
    a->Visit(field("strictness", &strictness).at_least(0).at_most(1)
                 .described("strict LMIs are imposed as <= -strictness I"));
    a->Visit(field("sdp", &sdp).described("SDP solver options"));
  }
};

/// Names of the plant's channels.
struct SynthesisChannels {
  std::vector<std::string> disturbances;  ///< d (plant inputs)
  std::vector<std::string> controls;      ///< u (plant inputs)
  std::vector<std::string> errors;        ///< e (plant outputs)
  std::vector<std::string> measurements;  ///< y (plant outputs; output feedback only)
};

enum class SynthesisStatus {
  kVerified,       ///< controller found and the closed loop verified at every node
  kNotVerified,    ///< controller found, but a closed-loop check failed (see message)
  kInfeasible,     ///< the synthesis LMIs are infeasible
  kSolverFailure,  ///< the SDP failed numerically
};

}  // namespace aerolpv::lpv
namespace aerolpv {
template <>
struct EnumNames<lpv::SynthesisStatus> {
  static constexpr std::string_view kWhat = "synthesis status";
  static constexpr std::array<std::pair<lpv::SynthesisStatus, std::string_view>, 4> kNames{{
      {lpv::SynthesisStatus::kVerified, "verified"}, {lpv::SynthesisStatus::kNotVerified, "not_verified"},
      {lpv::SynthesisStatus::kInfeasible, "infeasible"}, {lpv::SynthesisStatus::kSolverFailure, "solver_failure"}}};
};
}  // namespace aerolpv
namespace aerolpv::lpv {
std::string_view to_string(SynthesisStatus status);

/// Closed-loop check at one node.
struct NodeVerification {
  int node = 0;
  std::string point;
  bool stable = false;
  double max_real_pole = 0.0;     ///< of the frozen closed loop
  double min_damping = 0.0;
  double hinf_norm = 0.0;         ///< frozen closed loop, +inf if unstable
  /// Largest eigenvalue of the closed-loop bounded-real-lemma matrix with the
  /// reconstructed Lyapunov matrix, over the rate vertices, and that matrix's
  /// Frobenius norm. `lmi_holds`: eigenvalue <= 1e-8 x norm (see docs/lpv.md
  /// on conditioning; a strictly negative eigenvalue is a full certificate).
  double worst_lmi_eigenvalue = 0.0;
  double lmi_scale = 0.0;
  bool lmi_holds = false;
};

struct SynthesisResult {
  SynthesisStatus status = SynthesisStatus::kSolverFailure;
  std::string message;
  bool rate_bounded = false;
  double gamma_optimal = 0.0;    ///< stage-1 optimum
  double gamma = 0.0;            ///< the bound the controller is verified for ((1 + backoff) gamma_optimal)
  double worst_nodal_norm = 0.0; ///< max over nodes of the frozen closed-loop H-infinity norm
  /// The controller: inputs = measurements (or plant states for state
  /// feedback), outputs = controls. Scheduled on the plant's parameters, and,
  /// when it depends on the parameter rates, on one more parameter per
  /// rate-bounded parameter (`<name>_rate`, gridded at its two rate bounds;
  /// the controller is affine in the rate, so linear interpolation is exact).
  GriddedLpvSystem controller;
  bool controller_depends_on_rate = false;
  std::vector<NodeVerification> verification;
  sdp::SdpSummary stage1, stage2;
  int reconstruction_sdps = 0;
  double assembly_time_s = 0.0, solve_time_s = 0.0, reconstruction_time_s = 0.0,
         verification_time_s = 0.0;

  bool ok() const { return status == SynthesisStatus::kVerified; }
  std::string BriefReport() const;
  std::string FullReport() const;
  /// Status, gammas, per-node verification, stage summaries and times (the
  /// controller itself is written with lpv/lpv_system_file.h).
  nlohmann::json to_json() const;
};

SynthesisResult synthesize_state_feedback(const GriddedLpvSystem& plant,
                                          const SynthesisChannels& channels,
                                          const SynthesisOptions& options = {});

SynthesisResult synthesize_output_feedback(const GriddedLpvSystem& plant,
                                           const SynthesisChannels& channels,
                                           const SynthesisOptions& options = {});

/// Lower linear fractional transformation: the plant's `controls` driven by
/// the controller's outputs, its `measurements` feeding the controller; the
/// result maps the plant's other inputs to its other outputs. With a
/// rate-dependent controller, `rate` selects the rate vector (zero: the
/// frozen-parameter loop). Throws InputError if the grids differ.
GriddedLpvSystem close_loop(const GriddedLpvSystem& plant, const GriddedLpvSystem& controller,
                            const SynthesisChannels& channels,
                            const Eigen::VectorXd& rate = Eigen::VectorXd());

}  // namespace aerolpv::lpv

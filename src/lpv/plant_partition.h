// SPDX-License-Identifier: Apache-2.0
// Internal: a plant node split into the d/u inputs and e/y outputs of the
// synthesis problem, and the closed loop with a controller.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "aerolpv/lpv/gridded_lpv_system.h"
#include "aerolpv/lpv/lpv_synthesis.h"
#include "aerolpv/lti/state_space.h"

namespace aerolpv::lpv::internal {

/// The closed-loop certificate "holds" when the largest eigenvalue of the
/// bounded-real-lemma matrix is at most this times its Frobenius norm: the
/// reconstructed controller and Lyapunov matrix carry relative errors of
/// about eps * cond(I - Y X), which for near-optimal designs reaches 1e12.
inline constexpr double kCertificateTolerance = 1e-8;

struct PartitionedPlant {
  Eigen::MatrixXd A, B1, B2, C1, C2, D11, D12, D21, D22;
};

/// Channel indices resolved against the plant's names.
struct ChannelIndices {
  std::vector<int> d, u, e, y;
};

/// Resolves and checks the channel names (each known, none used twice, d/u
/// and e/y disjoint); `need_measurements` for output feedback.
ChannelIndices resolve_channels(const GriddedLpvSystem& plant, const SynthesisChannels& ch,
                                bool need_measurements, const std::string& what);

PartitionedPlant partition(const lti::StateSpace& s, const ChannelIndices& idx);

/// InputError naming the node unless D12 has full column rank, and (output
/// feedback) D21 full row rank and D22 = 0.
void check_regularity(const PartitionedPlant& p, const GriddedLpvSystem& plant, int node,
                      bool output_feedback, const std::string& what);

/// The closed loop of a partitioned plant with a controller (Ak, Bk, Ck, Dk)
/// from d to e (D22 handled); Ak may be 0x0 (static gain on y).
lti::StateSpace close_partitioned(const PartitionedPlant& p, const Eigen::MatrixXd& Ak,
                                  const Eigen::MatrixXd& Bk, const Eigen::MatrixXd& Ck,
                                  const Eigen::MatrixXd& Dk);

/// Bounded-real-lemma matrix of a system with Lyapunov matrix P and its rate dP.
Eigen::MatrixXd brl_matrix(const lti::StateSpace& s, const Eigen::MatrixXd& P,
                           const Eigen::MatrixXd& dP, double gamma);

/// The controller at plant node `node` and rate vector `rate` (multilinear
/// in the controller's rate parameters, if any).
lti::StateSpace controller_at(const GriddedLpvSystem& controller, int num_plant_nodes, int node,
                              const std::vector<int>& rate_params, const GriddedLpvSystem& plant,
                              const Eigen::VectorXd& rate);

/// Frozen-parameter checks (stability, damping, H-infinity norm) of a closed loop.
void frozen_checks(const lti::StateSpace& closed_loop, NodeVerification* v);

/// Finishes one node's verification (`worst_lmi_eigenvalue`, `lmi_scale`
/// and the frozen checks filled in): the relative certificate test and the
/// frozen-loop norm against r.gamma; appends it to r.verification.
void record_verification(SynthesisResult& r, NodeVerification nv);

/// Sets r.status and r.message from r.verification.
void conclude_verification(SynthesisResult& r);

}  // namespace aerolpv::lpv::internal

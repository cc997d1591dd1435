// SPDX-License-Identifier: Apache-2.0
/// @file
/// Classical gain scheduling of independently designed LTI controllers: one
/// controller per grid node, put into a common kind of realization so that
/// interpolating their matrices between nodes is meaningful.
///
/// A dynamic controller's state coordinates are arbitrary, and two nodes'
/// synthesis gives unrelated coordinates, so interpolating the matrices as
/// they come out of synthesis mixes unrelated states. Each nodal controller
/// is therefore put into its balanced realization with the sign convention
/// of lti/realization.h, which is unique for distinct Hankel singular values
/// and changes continuously with the controller where they stay distinct
/// (the practice of e.g. Rugh & Shamma 2000, sec. 3). A nodal controller that
/// is not stable has no balanced realization; it is then kept as designed and
/// the schedule says so.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "aerolpv/lpv/gridded_lpv_system.h"

namespace aerolpv::control {

struct PointwiseSchedule {
  lpv::GriddedLpvSystem controller;
  /// Per node: its Hankel singular values (empty for a masked node or one
  /// kept as designed).
  std::vector<Eigen::VectorXd> hankel_singular_values;
  int nodes_balanced = 0;
  int nodes_kept_as_designed = 0;
  std::string note;  ///< what was kept as designed and why, empty when all balanced
};

/// `nodal[k]` is the controller at node `k` of `parameters`' grid (first
/// parameter fastest); masked nodes (`mask[k] == false`) may hold any system
/// of the right size. The result has the parameters (rate bounds kept) and
/// the mask.
PointwiseSchedule schedule_pointwise(const std::vector<lpv::SchedulingParameter>& parameters,
                                     const std::vector<lti::StateSpace>& nodal, const std::vector<bool>& mask);

}  // namespace aerolpv::control

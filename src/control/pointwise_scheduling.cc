// SPDX-License-Identifier: Apache-2.0
// Classical gain scheduling by balanced realizations (control/pointwise_scheduling.h).

#include "aerolpv/control/pointwise_scheduling.h"

#include <fmt/format.h>

#include "aerolpv/core/error.h"
#include "aerolpv/lti/realization.h"

namespace aerolpv::control {

PointwiseSchedule schedule_pointwise(const std::vector<lpv::SchedulingParameter>& parameters,
                                     const std::vector<lti::StateSpace>& nodal, const std::vector<bool>& mask) {
  PointwiseSchedule s;
  std::vector<lti::StateSpace> nodes;
  nodes.reserve(nodal.size());
  s.hankel_singular_values.resize(nodal.size());
  std::vector<std::string> kept;
  for (std::size_t k = 0; k < nodal.size(); ++k) {
    const bool active = mask.empty() || mask[k];
    if (!active) {
      nodes.push_back(nodal[k]);
      continue;
    }
    try {
      lti::BalancedRealization b = lti::balanced_realization(nodal[k], fmt::format("node {}", k));
      s.hankel_singular_values[k] = b.hankel_singular_values;
      nodes.push_back(std::move(b.system));
      ++s.nodes_balanced;
    } catch (const InputError& e) {
      nodes.push_back(nodal[k]);
      kept.push_back(e.what());
      ++s.nodes_kept_as_designed;
    }
  }
  if (!kept.empty()) {
    s.note = fmt::format("{} node(s) kept as designed (no balanced realization): {}", kept.size(), kept.front());
  }
  // Align the state signs of neighbouring nodes: the per-node rule (largest
  // entry of each B row positive) can flip a state between neighbours when
  // two entries of a row are close; flip state i of node k when its B row and
  // C column point against those of the neighbour it is aligned to (the
  // previous node in the first parameter, else the one before in the second).
  const int n0 = parameters.empty() ? 1 : static_cast<int>(parameters.front().grid.size());
  std::vector<bool> aligned(nodes.size(), false);
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    if (s.hankel_singular_values[k].size() == 0) continue;
    int ref = -1;
    const int ik = static_cast<int>(k);
    if (ik % n0 > 0 && aligned[k - 1]) ref = ik - 1;
    else if (ik >= n0 && aligned[k - n0]) ref = ik - n0;
    aligned[k] = true;
    if (ref < 0) continue;
    lti::StateSpace& a = nodes[k];
    const lti::StateSpace& r = nodes[ref];
    for (Eigen::Index i = 0; i < a.A.rows(); ++i) {
      const double dot = a.B.row(i).dot(r.B.row(i)) + a.C.col(i).dot(r.C.col(i));
      if (dot < 0) {
        a.A.row(i) *= -1.0;
        a.A.col(i) *= -1.0;
        a.B.row(i) *= -1.0;
        a.C.col(i) *= -1.0;
      }
    }
  }
  s.controller = lpv::GriddedLpvSystem(parameters, std::move(nodes), mask);
  return s;
}

}  // namespace aerolpv::control

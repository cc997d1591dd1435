// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/lpv/lpv_from_export.h"

#include <string>
#include <vector>

#include "aerolpv/lpv/lpv_system_file.h"
#include "aerolpv/model/state.h"

namespace aerolpv::lpv {

GriddedLpvSystem lpv_system_from_export(const LpvExport& e, const ExportRateBounds& rates) {
  e.Validate();
  std::vector<SchedulingParameter> params = {
      {"alpha", "rad", e.alpha_rad, rates[0].first, rates[0].second},
      {"speed", "m/s", e.speed_m_s, rates[1].first, rates[1].second},
      {"altitude", "m", e.altitude_m, rates[2].first, rates[2].second}};
  std::vector<std::string> states, inputs;
  for (auto n : kStateNames) states.emplace_back(n);
  for (auto n : kInputNames) inputs.emplace_back(n);
  std::vector<lti::StateSpace> nodes;
  nodes.reserve(e.size());
  std::vector<bool> mask(e.size(), true);
  for (size_t p = 0; p < e.size(); ++p) {
    mask[p] = e.mask.empty() || e.mask[p] != 0;
    Eigen::MatrixXd A = e.a[p], B = e.b[p];
    if (!mask[p]) {  // a masked point may hold NaN: keep the node finite, it is never used
      if (!A.allFinite()) A.setZero();
      if (!B.allFinite()) B.setZero();
    }
    nodes.push_back(lti::make_state_space(A, B, Eigen::MatrixXd::Identity(kNumStates, kNumStates),
                                          Eigen::MatrixXd::Zero(kNumStates, kNumInputs), states, inputs, states));
  }
  return GriddedLpvSystem(std::move(params), std::move(nodes), std::move(mask));
}

GriddedLpvSystem read_lpv_system(const std::filesystem::path& path, const ExportRateBounds& rates) {
  return lpv_system_from_export(read_lpv_export(path), rates);
}

GriddedLpvSystem load_lpv_system(const std::filesystem::path& path) {
  if (is_lpv_system_file(path)) return read_lpv_system_file(path);
  return read_lpv_system(path);
}

}  // namespace aerolpv::lpv

// SPDX-License-Identifier: Apache-2.0
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "aerolpv/core/error.h"
#include "aerolpv/core/json_number.h"
#include "aerolpv/lpv/lpv_synthesis.h"
#include "lmi_terms.h"
#include "plant_partition.h"

namespace aerolpv::lpv {

std::string_view to_string(SynthesisStatus status) { return enum_name(status); }

std::string SynthesisResult::BriefReport() const {
  return fmt::format("LPV synthesis ({}): {}, gamma {:.6g} (optimum {:.6g}), worst nodal closed-loop "
                     "norm {:.6g}, {} nodes verified, time {:.1f} ms", rate_bounded ? "rate-bounded" : "rate-unbounded",
                     to_string(status), gamma, gamma_optimal, worst_nodal_norm, verification.size(),
                     1e3 * (assembly_time_s + solve_time_s + reconstruction_time_s + verification_time_s));
}

std::string SynthesisResult::FullReport() const {
  std::string s = BriefReport() + "\n" + message + "\n";
  s += fmt::format("time: assembly {:.2f} ms, SDP {:.2f} ms, controller reconstruction {:.2f} ms "
                   "({} SDPs), verification {:.2f} ms\n", 1e3 * assembly_time_s, 1e3 * solve_time_s,
                   1e3 * reconstruction_time_s, reconstruction_sdps, 1e3 * verification_time_s);
  s += "stage 1: " + stage1.BriefReport() + "\n";
  if (stage2.status != sdp::SdpStatus::kNotSolved) s += "stage 2 (back-off): " + stage2.BriefReport() + "\n";
  s += "node  point                                  stable  max Re(pole)  min damping  H-inf norm  LMI eig\n";
  for (const auto& v : verification) {
    s += fmt::format("{:>4}  {:<38} {:>6}  {:>12.4g}  {:>11.4f}  {:>10.5g}  {:>9.2e}{}\n", v.node, v.point,
                     v.stable ? "yes" : "NO", v.max_real_pole, v.min_damping, v.hinf_norm,
                     v.worst_lmi_eigenvalue, v.lmi_holds ? "" : "  FAILS");
  }
  return s;
}

nlohmann::json SynthesisResult::to_json() const {
  nlohmann::json nodes = nlohmann::json::array();
  for (const auto& v : verification) {
    nodes.push_back({{"node", v.node}, {"point", v.point}, {"stable", v.stable},
                     {"max_real_pole", json_number(v.max_real_pole)}, {"min_damping", json_number(v.min_damping)},
                     {"hinf_norm", json_number(v.hinf_norm)},
                     {"worst_lmi_eigenvalue", json_number(v.worst_lmi_eigenvalue)},
                     {"lmi_scale", json_number(v.lmi_scale)}, {"lmi_holds", v.lmi_holds}});
  }
  const bool found = status == SynthesisStatus::kVerified || status == SynthesisStatus::kNotVerified;
  nlohmann::json j = {{"status", std::string(to_string(status))}, {"message", message},
                      {"rate_bounded", rate_bounded},
                      {"gamma", found ? json_number(gamma) : nullptr},
                      {"gamma_optimal", found ? json_number(gamma_optimal) : nullptr},
                      {"worst_nodal_norm", found ? json_number(worst_nodal_norm) : nullptr},
                      {"controller_states", controller.num_states()},
                      {"controller_depends_on_rate", controller_depends_on_rate},
                      {"verification", nodes}, {"stage1", stage1.to_json()},
                      {"reconstruction_sdps", reconstruction_sdps},
                      {"assembly_time_s", assembly_time_s}, {"solve_time_s", solve_time_s},
                      {"reconstruction_time_s", reconstruction_time_s}, {"verification_time_s", verification_time_s}};
  if (stage2.status != sdp::SdpStatus::kNotSolved) j["stage2"] = stage2.to_json();
  return j;
}

GriddedLpvSystem close_loop(const GriddedLpvSystem& plant, const GriddedLpvSystem& controller,
                            const SynthesisChannels& channels, const Eigen::VectorXd& rate) {
  const std::string what = "close_loop";
  const auto idx = internal::resolve_channels(plant, channels, !channels.measurements.empty(), what);
  const bool state_feedback = channels.measurements.empty();
  std::vector<int> rate_params;
  for (int q = plant.num_parameters(); q < controller.num_parameters(); ++q) {
    rate_params.push_back(plant.parameter_index(
        controller.parameters()[q].name.substr(0, controller.parameters()[q].name.size() - 5)));
  }
  int plant_nodes = plant.num_nodes();
  if (controller.num_nodes() != plant_nodes * (1 << rate_params.size())) {
    throw InputError(fmt::format("{}: the controller has {} nodes, the plant {}", what,
                                 controller.num_nodes(), plant_nodes));
  }
  std::vector<lti::StateSpace> nodes;
  for (int k = 0; k < plant_nodes; ++k) {
    auto p = internal::partition(plant.node(k), idx);
    if (state_feedback) {
      p.C2 = Eigen::MatrixXd::Identity(plant.num_states(), plant.num_states());
      p.D21 = Eigen::MatrixXd::Zero(plant.num_states(), p.B1.cols());
      p.D22 = Eigen::MatrixXd::Zero(plant.num_states(), p.B2.cols());
    }
    const lti::StateSpace K = internal::controller_at(controller, plant_nodes, k, rate_params, plant, rate);
    lti::StateSpace cl = internal::close_partitioned(p, K.A, K.B, K.C, K.D);
    cl.input_names = channels.disturbances;
    cl.output_names = channels.errors;
    for (int i = 0; i < plant.num_states(); ++i) cl.state_names[i] = plant.state_names()[i];
    for (int i = 0; i < K.num_states(); ++i) cl.state_names[plant.num_states() + i] = K.state_names[i];
    nodes.push_back(std::move(cl));
  }
  return GriddedLpvSystem(plant.parameters(), std::move(nodes), plant.mask());
}

}  // namespace aerolpv::lpv

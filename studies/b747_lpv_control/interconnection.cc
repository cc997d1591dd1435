// SPDX-License-Identifier: Apache-2.0
// The weighted interconnection of the 747 study (interconnection.h).

#include "b747_lpv_control/interconnection.h"

#include <nlohmann/json.hpp>

#include "aerolpv/core/units.h"

namespace aerolpv::studies::b747_control {

nlohmann::json WeightOptions::to_json() const {
  return {{"gamma_bandwidth_rad_s", gamma_bandwidth_rad_s},
          {"speed_bandwidth_rad_s", speed_bandwidth_rad_s},
          {"sensitivity_peak", sensitivity_peak},
          {"gamma_command_deg", gamma_command_rad * units::kRadToDeg},
          {"speed_command_m_s", speed_command_m_s},
          {"gamma_error_deg", gamma_error_rad() * units::kRadToDeg},
          {"speed_error_m_s", speed_error_m_s()},
          {"elevator_activity_deg", elevator_activity_rad * units::kRadToDeg},
          {"thrust_activity_kn", thrust_activity_kn},
          {"elevator_disturbance_deg", elevator_disturbance_rad * units::kRadToDeg},
          {"thrust_disturbance_kn", thrust_disturbance_kn},
          {"q_noise_deg_s", q_noise_rad_s * units::kRadToDeg},
          {"gamma_noise_deg", gamma_noise_rad * units::kRadToDeg},
          {"speed_noise_m_s", speed_noise_m_s},
          {"integrator_noise", integrator_noise}};
}

lpv::SynthesisChannels study_channels() {
  lpv::SynthesisChannels c;
  c.disturbances = {"r_gamma", "r_speed", "d_elevator", "d_thrust", "n_q", "n_gamma", "n_speed", "n_xi_gamma", "n_xi_speed"};
  c.controls = {"elevator_cmd", "thrust_cmd"};
  c.errors = {"z_gamma", "z_speed", "z_elevator", "z_thrust"};
  c.measurements = {"xi_gamma_meas", "xi_speed_meas", "e_gamma_meas", "e_speed_meas", "q_meas"};
  return c;
}

namespace {

lti::StateSpace first_order_lag(double tau, const std::string& in, const std::string& out, const std::string& state) {
  return lti::make_state_space(Eigen::MatrixXd::Constant(1, 1, -1.0 / tau), Eigen::MatrixXd::Constant(1, 1, 1.0 / tau),
                               Eigen::MatrixXd::Constant(1, 1, 1.0), Eigen::MatrixXd::Zero(1, 1), {state}, {in}, {out});
}

lti::StateSpace integrator(const std::string& in, const std::string& out) {
  return lti::make_state_space(Eigen::MatrixXd::Zero(1, 1), Eigen::MatrixXd::Constant(1, 1, 1.0),
                               Eigen::MatrixXd::Constant(1, 1, 1.0), Eigen::MatrixXd::Zero(1, 1), {out}, {in}, {out});
}

struct Pieces {
  std::vector<lti::StateSpace> blocks;
  std::vector<lti::Summation> sums;
  std::vector<std::string> inputs, outputs;
};

Pieces pieces(const Actuators& act, const WeightOptions& w) {
  Pieces p;
  p.blocks.push_back(first_order_lag(act.elevator.time_constant_s, "elevator_cmd", "elevator_servo", "elevator_servo"));
  p.blocks.push_back(first_order_lag(act.engine.time_constant_s, "thrust_cmd", "thrust_engine", "thrust_engine"));
  p.blocks.push_back(integrator("e_gamma_meas", "xi_gamma"));
  p.blocks.push_back(integrator("e_speed_meas", "xi_speed"));
  using T = std::vector<std::pair<std::string, double>>;
  p.sums = {
      {"elevator", T{{"elevator_servo", 1.0}, {"d_elevator", w.elevator_disturbance_rad}}},
      {"thrust_kn", T{{"thrust_engine", 1.0}, {"d_thrust", w.thrust_disturbance_kn}}},
      {"e_gamma", T{{"r_gamma", w.gamma_command_rad}, {"gamma", -1.0}}},
      {"e_speed", T{{"r_speed", w.speed_command_m_s}, {"speed", -1.0}}},
      {"e_gamma_meas", T{{"e_gamma", 1.0}, {"n_gamma", -w.gamma_noise_rad}}},
      {"e_speed_meas", T{{"e_speed", 1.0}, {"n_speed", -w.speed_noise_m_s}}},
      {"q_meas", T{{"q", 1.0}, {"n_q", w.q_noise_rad_s}}},
      {"xi_gamma_meas", T{{"xi_gamma", 1.0}, {"n_xi_gamma", w.integrator_noise}}},
      {"xi_speed_meas", T{{"xi_speed", 1.0}, {"n_xi_speed", w.integrator_noise}}},
      {"z_gamma", T{{"e_gamma", 1.0 / w.gamma_error_rad()}, {"xi_gamma", w.gamma_bandwidth_rad_s / w.gamma_error_rad()}}},
      {"z_speed", T{{"e_speed", 1.0 / w.speed_error_m_s()}, {"xi_speed", w.speed_bandwidth_rad_s / w.speed_error_m_s()}}},
      {"z_elevator", T{{"elevator_cmd", 1.0 / w.elevator_activity_rad}}},
      {"z_thrust", T{{"thrust_cmd", 1.0 / w.thrust_activity_kn}}},
  };
  const lpv::SynthesisChannels c = study_channels();
  p.inputs = c.disturbances;
  p.inputs.insert(p.inputs.end(), c.controls.begin(), c.controls.end());
  p.outputs = c.errors;
  p.outputs.insert(p.outputs.end(), c.measurements.begin(), c.measurements.end());
  return p;
}

}  // namespace

lti::StateSpace generalized_plant_node(const lti::StateSpace& aircraft, const Actuators& actuators,
                                       const WeightOptions& weights) {
  Pieces p = pieces(actuators, weights);
  std::vector<lti::StateSpace> blocks = {aircraft};
  blocks.insert(blocks.end(), p.blocks.begin(), p.blocks.end());
  return lti::connect(blocks, p.sums, p.inputs, p.outputs);
}

lpv::GriddedLpvSystem generalized_plant(const DesignModel& design, const Actuators& actuators,
                                        const WeightOptions& weights) {
  return design.aircraft.map([&](const lti::StateSpace& s, int) {
    return generalized_plant_node(s, actuators, weights);
  });
}

}  // namespace aerolpv::studies::b747_control

// SPDX-License-Identifier: Apache-2.0
/// @file
/// The weighted H-infinity interconnection of the 747 study: track commanded
/// flight-path angle and airspeed with elevator and thrust, with integral
/// action, actuators, input disturbances sized at the paper's deflections and
/// sensor noise at the stated levels.
///
/// Per node of the design plant (design_model.h), with `e_gamma = gamma_c -
/// gamma`, `e_V = V_c - V` and the flight computer's integrators
/// `xi' = e_meas` of the measured errors:
///
/// \f[ z_\gamma = \frac{e_\gamma + \omega_\gamma \xi_\gamma}{E_\gamma},\quad
///     z_V = \frac{e_V + \omega_V \xi_V}{E_V},\quad
///     z_{\delta} = \frac{\delta_{e,c}}{U_\delta},\quad z_T = \frac{T_c}{U_T}. \f]
///
/// Each error weight is a PI weight `(s + omega)/(E s)`: below `omega` it
/// rises as an integrator (zero steady-state error), above it is flat at
/// `1/E`, so the closed-loop tracking bandwidth is about `omega` when gamma
/// is near 1. Exogenous inputs (all unit-scaled): the commands `r_gamma`
/// (`R_gamma` rad), `r_speed` (`R_V` m/s), input disturbances `d_elevator`,
/// `d_thrust` (the paper's deflections 1 and 3: 0.5 deg, 40 kN per engine),
/// noise on `q, gamma, V` (the design's noise weights) and a small
/// fictitious noise on the integrator outputs (so that `D21` has full row
/// rank). Measurements: `xi_gamma, xi_speed, e_gamma_meas, e_speed_meas,
/// q_meas`; controls `elevator_cmd` (rad), `thrust_cmd` (kN per engine).
#pragma once

#include <nlohmann/json_fwd.hpp>

#include "aerolpv/lpv/lpv_synthesis.h"
#include "b747_lpv_control/design_model.h"

namespace aerolpv::studies::b747_control {

struct WeightOptions {
  /// omega of the PI error weights: the tracking bandwidth is about
  /// omega / sensitivity_peak.
  double gamma_bandwidth_rad_s = 1.0;
  double speed_bandwidth_rad_s = 0.3;
  /// The allowed peak of the sensitivity (M): `E = M R`, so that the
  /// unavoidable `|S| -> 1` at high frequency costs `1/M`.
  double sensitivity_peak = 2.0;
  double gamma_command_rad = 1.0 * 3.14159265358979323846 / 180.0;  ///< R_gamma
  double speed_command_m_s = 5.0;        ///< R_V
  double elevator_activity_rad = 10.0 * 3.14159265358979323846 / 180.0;  ///< U_delta
  double thrust_activity_kn = 40.0;      ///< U_T, per engine
  double elevator_disturbance_rad = 0.5 * 3.14159265358979323846 / 180.0;  ///< deflection 1
  double thrust_disturbance_kn = 40.0;   ///< deflection 3
  /// Noise weights of the design: larger than the sensor noise of
  /// SensorNoise (10x on q, 5x on gamma), to keep the elevator loop's
  /// bandwidth well below the servo's and to cover what the design model
  /// leaves out (sampling, structural modes).
  double q_noise_rad_s = 1.0 * 3.14159265358979323846 / 180.0;
  double gamma_noise_rad = 0.5 * 3.14159265358979323846 / 180.0;
  double speed_noise_m_s = 0.5;
  double integrator_noise = 1e-3;        ///< fictitious, on xi (rad s, m)
  double gamma_error_rad() const { return sensitivity_peak * gamma_command_rad; }
  double speed_error_m_s() const { return sensitivity_peak * speed_command_m_s; }
  nlohmann::json to_json() const;
};

/// The names of the interconnection's channels.
lpv::SynthesisChannels study_channels();

/// The generalized plant at every node of `design.aircraft`.
lpv::GriddedLpvSystem generalized_plant(const DesignModel& design, const Actuators& actuators,
                                        const WeightOptions& weights);

/// The generalized plant of one design-plant node (for the single-point designs).
lti::StateSpace generalized_plant_node(const lti::StateSpace& aircraft, const Actuators& actuators,
                                       const WeightOptions& weights);

}  // namespace aerolpv::studies::b747_control

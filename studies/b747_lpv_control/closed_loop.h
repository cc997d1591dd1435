// SPDX-License-Identifier: Apache-2.0
/// @file
/// Flying a controller of the study on the nonlinear 747: the sampled flight
/// computer (control/sampled_controller.h, scheduled on the measured V and h
/// and their rates), the elevator servo and the engines with their position
/// and rate limits (control/actuator.h), noisy sensors, the outer altitude
/// loop, and the scenario's commands and disturbances.
///
/// One sample of the flight computer (period `sample_time_s`):
/// 1. measure `q, gamma, V, h` (sensor noise, seeded: deterministic) and the
///    rates `V', h'` (ideal accelerometer and vertical speed);
/// 2. commands: `V_c(t)` from the scenario; `gamma_c` from the altitude
///    capture loop `gamma_c = sat((omega_h / V)(h_c(t) - h))` with speed
///    protection (AltitudeLoop), rate-limited, or the scenario's own
///    `gamma_c(t)`;
/// 3. the controller's measurements `[xi_gamma, xi_V, e_gamma, e_V, q]`,
///    where the integrators `xi' = e` (forward Euler) stop while the
///    actuator they mainly drive is saturated (xi_gamma: elevator, xi_V:
///    thrust), a plain conditional-integration anti-windup;
/// 4. `delta_e,c = u_1`, `T_c = T_trim(V, h) + 1000 u_2` per engine, with
///    `T_trim` the level-flight trim thrust interpolated on the design grid
///    (the same feed-forward for all four designs), clipped to idle and
///    maximum thrust at the current Mach and altitude.
/// Between samples the aircraft, servo and engines are integrated by RK4
/// (`substeps` steps per sample) with the commands held.
///
/// A run ends early, as "lost control", when alpha leaves the aerodynamic
/// data range, |theta| > 45 deg, V leaves [100, 330] m/s or h the
/// atmosphere's range.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include "aerolpv/control/sampled_controller.h"
#include "aerolpv/sim/signals.h"
#include "b747_lpv_control/design_model.h"
#include "b747_lpv_control/designs.h"

namespace aerolpv::studies::b747_control {

/// The aircraft's parameters that a scenario may change (not scheduled by
/// any controller): mass, pitch inertia and cg.
struct AircraftVariant {
  std::string name = "nominal";
  double mass_kg = 0.0;    ///< 0: the data set's
  double iyy_kg_m2 = 0.0;  ///< 0: the data set's scaled with the mass
  double xcg_mac = 0.0;    ///< 0: the data set's
};
Aircraft apply_variant(const Aircraft& nominal, const AircraftVariant& v);

struct Scenario {
  std::string name;
  std::string description;
  double duration_s = 60.0;
  double initial_speed_m_s = 203.0;    ///< level trim there, elevator 0
  double initial_altitude_m = 7000.0;
  std::function<double(double t)> speed_command_m_s;
  /// Altitude target of the capture loop; empty: `gamma_command_rad` is flown.
  std::function<double(double t)> altitude_target_m;
  std::function<double(double t)> gamma_command_rad;
  InputSignals disturbances;  ///< added at the surfaces and engines (Table 1 deflections)
  AircraftVariant variant;
  unsigned noise_seed = 1;
};

struct AltitudeLoop {
  double bandwidth_rad_s = 0.1;          ///< omega_h
  double gamma_limit_rad = 1.5 * 3.14159265358979323846 / 180.0;
  /// Speed protection: the climb or descent gradient fades linearly to zero
  /// as the speed error grows from `speed_protection_start_m_s` to twice
  /// that (too slow in a climb, too fast in a descent), so that a
  /// thrust-limited aircraft gives up the gradient rather than its speed.
  double speed_protection_start_m_s = 5.0;
  double gamma_rate_limit_rad_s = 0.5 * 3.14159265358979323846 / 180.0;
};

struct ClosedLoopOptions {
  double sample_time_s = 0.02;  ///< 50 Hz flight computer
  int substeps = 1;             ///< RK4 steps per sample
  SensorNoise noise;
  bool sensor_noise = true;
  AltitudeLoop altitude;
  int record_every = 5;         ///< samples between recorded rows (0: record nothing)
};

enum class RunStatus { kCompleted, kLostControl, kTrimFailed };
std::string_view to_string(RunStatus status);

struct RunMetrics {
  double ise_gamma_deg2_s = 0.0;   ///< integral of (gamma_c - gamma)^2
  double ise_speed_m2_s = 0.0;     ///< integral of (V_c - V)^2, m^2/s
  double peak_gamma_error_deg = 0.0;
  double peak_speed_error_m_s = 0.0;
  double final_altitude_error_m = 0.0;   ///< |h_c - h| at the end (capture runs)
  double rms_elevator_rate_deg_s = 0.0;  ///< control activity
  double peak_elevator_deg = 0.0;        ///< |delta_e| largest
  double rms_thrust_rate_kn_s = 0.0;     ///< per engine
  double time_elevator_position_limited_s = 0.0;
  double time_elevator_rate_limited_s = 0.0;
  double time_thrust_at_max_s = 0.0;
  double time_thrust_at_idle_s = 0.0;
  /// Whether the run settled: completed, and over its last 20 s
  /// |gamma error| < 0.25 deg and |speed error| < 1 m/s.
  bool settled = false;
  /// The flight path against the design envelope (whatever the controller):
  long samples_outside_grid = 0, samples_speed_rate_exceeded = 0, samples_climb_rate_exceeded = 0;
  double max_abs_speed_rate_m_s2 = 0.0, max_abs_climb_rate_m_s = 0.0;
};

struct ClosedLoopRun {
  std::string scenario;
  DesignKind design = DesignKind::kLti;
  RunStatus status = RunStatus::kCompleted;
  std::string message;
  double end_time_s = 0.0;
  RunMetrics metrics;
  control::SchedulingViolations violations;  ///< as the controller saw them
  std::vector<std::string> parameter_names;
  /// Recorded rows: t, V, h, gamma, gamma_c, V_c, alpha, q, theta, elevator,
  /// elevator_cmd, thrust, thrust_cmd, stabilizer (SI; degrees in CSV).
  std::vector<std::array<double, 14>> rows;
  nlohmann::json to_json() const;  ///< deterministic: no rows, no times
};

/// The trim-thrust feed-forward and limits shared by every design.
struct FeedForward {
  std::vector<double> speed_m_s, altitude_m;
  std::vector<double> thrust_n;  ///< per node, speed fastest
  double at(double speed, double altitude) const;
};
FeedForward trim_feed_forward(const DesignModel& design);

/// Flies `design` through `scenario` on the nonlinear model.
ClosedLoopRun fly(const Aircraft& nominal, const AeroOptions& aero, const Actuators& actuators,
                  const DesignModel& design_model, const ControllerDesign& design, const Scenario& scenario,
                  const ClosedLoopOptions& options = {});

}  // namespace aerolpv::studies::b747_control

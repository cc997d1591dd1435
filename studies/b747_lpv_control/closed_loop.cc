// SPDX-License-Identifier: Apache-2.0
// The nonlinear closed loop of the 747 study (closed_loop.h).

#include "b747_lpv_control/closed_loop.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "aerolpv/atmosphere/isa.h"
#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/model/longitudinal_dynamics.h"

namespace aerolpv::studies::b747_control {

using units::kDegToRad;
using units::kRadToDeg;

std::string_view to_string(RunStatus status) {
  switch (status) {
    case RunStatus::kCompleted: return "completed";
    case RunStatus::kLostControl: return "lost_control";
    case RunStatus::kTrimFailed: return "trim_failed";
  }
  return "unknown";
}

Aircraft apply_variant(const Aircraft& nominal, const AircraftVariant& v) {
  Aircraft a = nominal;
  if (v.mass_kg > 0.0) {
    a.params.mass_kg = v.mass_kg;
    a.params.iyy_kg_m2 = v.iyy_kg_m2 > 0.0 ? v.iyy_kg_m2 : nominal.params.iyy_kg_m2 * v.mass_kg / nominal.params.mass_kg;
  } else if (v.iyy_kg_m2 > 0.0) {
    a.params.iyy_kg_m2 = v.iyy_kg_m2;
  }
  if (v.xcg_mac > 0.0) a.params.xcg_mac = v.xcg_mac;
  return a;
}

double FeedForward::at(double v, double h) const {
  const GridCell cv = grid_cell(speed_m_s, v), ch = grid_cell(altitude_m, h);
  const int i = cv.lo, j = ch.lo;
  const double tv = cv.t, th = ch.t;
  const int n = static_cast<int>(speed_m_s.size());
  return (1 - tv) * (1 - th) * thrust_n[i + n * j] + tv * (1 - th) * thrust_n[i + 1 + n * j] +
         (1 - tv) * th * thrust_n[i + n * (j + 1)] + tv * th * thrust_n[i + 1 + n * (j + 1)];
}

FeedForward trim_feed_forward(const DesignModel& dm) {
  FeedForward f;
  f.speed_m_s = dm.envelope.speed_m_s;
  f.altitude_m = dm.envelope.altitude_m;
  for (const auto& n : dm.nodes) f.thrust_n.push_back(n.trim.controls.thrust_n);  // converged, even if not acceptable
  return f;
}

nlohmann::json ClosedLoopRun::to_json() const {
  const RunMetrics& m = metrics;
  return {{"scenario", scenario},
          {"design", std::string(to_string(design))},
          {"status", std::string(to_string(status))},
          {"message", message},
          {"end_time_s", end_time_s},
          {"settled", m.settled},
          {"ise_gamma_deg2_s", m.ise_gamma_deg2_s},
          {"ise_speed_m2_s", m.ise_speed_m2_s},
          {"peak_gamma_error_deg", m.peak_gamma_error_deg},
          {"peak_speed_error_m_s", m.peak_speed_error_m_s},
          {"final_altitude_error_m", m.final_altitude_error_m},
          {"rms_elevator_rate_deg_s", m.rms_elevator_rate_deg_s},
          {"peak_elevator_deg", m.peak_elevator_deg},
          {"rms_thrust_rate_kn_s", m.rms_thrust_rate_kn_s},
          {"time_elevator_position_limited_s", m.time_elevator_position_limited_s},
          {"time_elevator_rate_limited_s", m.time_elevator_rate_limited_s},
          {"time_thrust_at_max_s", m.time_thrust_at_max_s},
          {"time_thrust_at_idle_s", m.time_thrust_at_idle_s},
          {"envelope", {{"samples_outside_grid", m.samples_outside_grid},
                        {"samples_speed_rate_exceeded", m.samples_speed_rate_exceeded},
                        {"samples_climb_rate_exceeded", m.samples_climb_rate_exceeded},
                        {"max_abs_speed_rate_m_s2", m.max_abs_speed_rate_m_s2},
                        {"max_abs_climb_rate_m_s", m.max_abs_climb_rate_m_s}}},
          {"controller_scheduling", violations.to_json(parameter_names)}};
}

namespace {

// Deterministic standard normal numbers (Box-Muller on mt19937, whose output
// sequence the standard fixes; std::normal_distribution's is not).
class Gaussian {
 public:
  explicit Gaussian(unsigned seed) : gen_(seed) {}
  double operator()() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = (static_cast<double>(gen_()) + 1.0) / 4294967297.0;
    const double u2 = static_cast<double>(gen_()) / 4294967296.0;
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2.0 * units::kPi * u2);
    has_spare_ = true;
    return r * std::cos(2.0 * units::kPi * u2);
  }

 private:
  std::mt19937 gen_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

using Augmented = Eigen::Matrix<double, 7, 1>;  // x (5), elevator servo, engine thrust

struct Plant {
  const Aircraft& ac;
  const AeroOptions& aero;
  const Actuators& act;
  double stabilizer_rad = 0.0;
  Augmented rhs(const Augmented& z, double elevator_cmd, double thrust_cmd, const InputVectord& dist,
                control::ActuatorActivity* elev_activity = nullptr) const {
    StateVectord x = z.head<5>();
    InputVectord u;
    u(InputIndex::kElevator) = z(5) + dist(InputIndex::kElevator);
    u(InputIndex::kStabilizer) = stabilizer_rad + dist(InputIndex::kStabilizer);
    u(InputIndex::kThrust) = z(6) + dist(InputIndex::kThrust);
    Augmented d;
    d.head<5>() = longitudinal_derivatives<double>(ac, aero, x, u);
    d(5) = control::actuator_rate(act.elevator, z(5), elevator_cmd, elev_activity);
    d(6) = (thrust_cmd - z(6)) / act.engine.time_constant_s;  // thrust_cmd already clipped to idle/max
    return d;
  }
};

}  // namespace

ClosedLoopRun fly(const Aircraft& nominal, const AeroOptions& aero, const Actuators& actuators,
                  const DesignModel& dm, const ControllerDesign& design, const Scenario& sc,
                  const ClosedLoopOptions& opt) {
  if (!(opt.sample_time_s > 0.0) || opt.substeps < 1) {
    throw InputError(fmt::format("closed loop: sample time {} s and substeps {} must be > 0", opt.sample_time_s, opt.substeps));
  }
  if (!sc.speed_command_m_s || (!sc.altitude_target_m && !sc.gamma_command_rad)) {
    throw InputError(fmt::format("scenario '{}': needs a speed command and an altitude target or a gamma command", sc.name));
  }
  ClosedLoopRun run;
  run.scenario = sc.name;
  run.design = design.kind;
  const Aircraft ac = apply_variant(nominal, sc.variant);
  const TrimResult trim = trim_conventional(ac, aero, sc.initial_speed_m_s, sc.initial_altitude_m, 0.0,
                                            FixedEffector::kElevator, 0.0);
  if (!trim.acceptable) {
    run.status = RunStatus::kTrimFailed;
    run.message = fmt::format("initial trim at {} m/s, {} m ({}): {}", sc.initial_speed_m_s, sc.initial_altitude_m,
                              sc.variant.name, trim.message);
    return run;
  }
  control::SampledLpvController K(design.controller, opt.sample_time_s);
  run.parameter_names = K.parameter_names();
  const FeedForward ff = trim_feed_forward(dm);
  Plant plant{ac, aero, actuators, trim.controls.stabilizer_rad};
  Augmented z;
  z.head<5>() = trim.state.to_vector();
  z(5) = trim.controls.elevator_rad;
  z(6) = trim.controls.thrust_n;
  const double dt = opt.sample_time_s;
  const long samples = static_cast<long>(std::llround(sc.duration_s / dt));
  Gaussian noise(sc.noise_seed);
  const double noise_on = opt.sensor_noise ? 1.0 : 0.0;
  double xi_gamma = 0.0, xi_speed = 0.0;
  double gamma_cmd_prev = trim.gamma_rad;
  bool elev_saturated = false, thrust_saturated = false;
  double prev_elevator = z(5), prev_thrust = z(6);
  RunMetrics& m = run.metrics;
  double sum_elev_rate2 = 0.0, sum_thrust_rate2 = 0.0;
  double settle_gamma = 0.0, settle_speed = 0.0;
  const double settle_window_s = 20.0;
  const auto& env = dm.envelope;
  const double t_end = static_cast<double>(samples) * dt;
  Eigen::VectorXd rho(K.parameter_names().size()), rho_rate(K.parameter_names().size()), y(5);
  std::vector<int> param_kind;  // 0 speed, 1 altitude
  for (const auto& n : K.parameter_names()) param_kind.push_back(n == "altitude" ? 1 : 0);
  run.status = RunStatus::kCompleted;
  long k = 0;
  for (; k < samples; ++k) {
    const double t = static_cast<double>(k) * dt;
    const StateVectord x = z.head<5>();
    const double V = x(StateIndex::kSpeed), h = x(StateIndex::kAltitude);
    const double gamma = x(StateIndex::kPitch) - x(StateIndex::kAlpha);
    // loss of control
    if (!x.allFinite() || x(StateIndex::kAlpha) < ac.limits.alpha_min_rad || x(StateIndex::kAlpha) > ac.limits.alpha_max_rad ||
        std::abs(x(StateIndex::kPitch)) > 45.0 * kDegToRad || V < 100.0 || V > 330.0 || h < ac.limits.altitude_min_m ||
        h > ac.limits.altitude_max_m) {
      run.status = RunStatus::kLostControl;
      run.message = fmt::format("lost control at t = {:.2f} s: alpha {:.2f} deg, theta {:.2f} deg, V {:.1f} m/s, h {:.0f} m",
                                t, x(StateIndex::kAlpha) * kRadToDeg, x(StateIndex::kPitch) * kRadToDeg, V, h);
      break;
    }
    // sensors
    const double q_m = x(StateIndex::kPitchRate) + noise_on * opt.noise.q_rad_s * noise();
    const double gamma_m = gamma + noise_on * opt.noise.gamma_rad * noise();
    const double V_m = V + noise_on * opt.noise.speed_m_s * noise();
    const double h_m = h + noise_on * opt.noise.altitude_m * noise();
    const InputVectord dist = sc.disturbances.increment_at(t);
    // the aircraft's derivative does not depend on the new commands (the
    // actuators are states): it is RK4's first stage and gives the measured rates
    const Augmented k1 = plant.rhs(z, z(5), z(6), dist);
    const double V_rate = k1(StateIndex::kSpeed), h_rate = k1(StateIndex::kAltitude);
    // commands
    const double V_c = sc.speed_command_m_s(t);
    double gamma_c;
    if (sc.altitude_target_m) {
      double want = std::clamp(opt.altitude.bandwidth_rad_s / std::max(V_m, 50.0) * (sc.altitude_target_m(t) - h_m),
                               -opt.altitude.gamma_limit_rad, opt.altitude.gamma_limit_rad);
      const double s0 = opt.altitude.speed_protection_start_m_s;
      const double deficit = want > 0 ? V_c - V_m : V_m - V_c;  // too slow climbing, too fast descending
      want *= std::clamp(1.0 - (deficit - s0) / s0, 0.0, 1.0);
      const double step = opt.altitude.gamma_rate_limit_rad_s * dt;
      gamma_c = std::clamp(want, gamma_cmd_prev - step, gamma_cmd_prev + step);
    } else {
      gamma_c = sc.gamma_command_rad(t);
    }
    gamma_cmd_prev = gamma_c;
    const double e_gamma = gamma_c - gamma_m, e_speed = V_c - V_m;
    // controller
    for (std::size_t p = 0; p < param_kind.size(); ++p) {
      rho(p) = param_kind[p] == 1 ? h_m : V_m;
      rho_rate(p) = param_kind[p] == 1 ? h_rate : V_rate;
    }
    y << xi_gamma, xi_speed, e_gamma, e_speed, q_m;
    const Eigen::VectorXd u = K.step(t, rho, rho_rate, y);
    if (!elev_saturated) xi_gamma += dt * e_gamma;
    if (!thrust_saturated) xi_speed += dt * e_speed;
    const double elevator_cmd = u(0);
    const double a = isa(h).speed_of_sound_m_s;
    const ThrustLimits tl = thrust_limits(ac, V / a, h);
    const double thrust_raw = ff.at(V_m, h_m) + kThrustScaleN * u(1);
    const double thrust_cmd = std::clamp(thrust_raw, tl.idle_n, tl.max_n);
    elev_saturated = elevator_cmd < actuators.elevator.position_min || elevator_cmd > actuators.elevator.position_max;
    thrust_saturated = thrust_raw != thrust_cmd;
    // metrics
    const double eg_true = gamma_c - gamma, ev_true = V_c - V;
    m.ise_gamma_deg2_s += dt * std::pow(eg_true * kRadToDeg, 2);
    m.ise_speed_m2_s += dt * ev_true * ev_true;
    m.peak_gamma_error_deg = std::max(m.peak_gamma_error_deg, std::abs(eg_true) * kRadToDeg);
    m.peak_speed_error_m_s = std::max(m.peak_speed_error_m_s, std::abs(ev_true));
    if (t >= t_end - settle_window_s) {
      settle_gamma = std::max(settle_gamma, std::abs(eg_true) * kRadToDeg);
      settle_speed = std::max(settle_speed, std::abs(ev_true));
    }
    m.peak_elevator_deg = std::max(m.peak_elevator_deg, std::abs(z(5)) * kRadToDeg);
    if (k > 0) {
      sum_elev_rate2 += std::pow((z(5) - prev_elevator) / dt * kRadToDeg, 2);
      sum_thrust_rate2 += std::pow((z(6) - prev_thrust) / dt / 1000.0, 2);
    }
    prev_elevator = z(5);
    prev_thrust = z(6);
    control::ActuatorActivity act;
    (void)control::actuator_rate(actuators.elevator, z(5), elevator_cmd, &act);
    m.time_elevator_position_limited_s += act.position_limited ? dt : 0.0;
    m.time_elevator_rate_limited_s += act.rate_limited ? dt : 0.0;
    m.time_thrust_at_max_s += thrust_raw > tl.max_n ? dt : 0.0;
    m.time_thrust_at_idle_s += thrust_raw < tl.idle_n ? dt : 0.0;
    const bool outside = V < env.speed_m_s.front() || V > env.speed_m_s.back() || h < env.altitude_m.front() ||
                         h > env.altitude_m.back();
    m.samples_outside_grid += outside;
    m.samples_speed_rate_exceeded += std::abs(V_rate) > env.speed_rate_bound_m_s2;
    m.samples_climb_rate_exceeded += std::abs(h_rate) > env.climb_rate_bound_m_s;
    m.max_abs_speed_rate_m_s2 = std::max(m.max_abs_speed_rate_m_s2, std::abs(V_rate));
    m.max_abs_climb_rate_m_s = std::max(m.max_abs_climb_rate_m_s, std::abs(h_rate));
    if (opt.record_every > 0 && k % opt.record_every == 0) {
      run.rows.push_back({t, V, h, gamma, gamma_c, V_c, x(StateIndex::kAlpha), x(StateIndex::kPitchRate),
                          x(StateIndex::kPitch), z(5) + dist(InputIndex::kElevator), elevator_cmd,
                          z(6) + dist(InputIndex::kThrust), thrust_cmd,
                          plant.stabilizer_rad + dist(InputIndex::kStabilizer)});
    }
    // integrate one sample
    const double hstep = dt / opt.substeps;
    for (int s = 0; s < opt.substeps; ++s) {
      const double ts = t + s * hstep;
      const InputVectord d2 = sc.disturbances.increment_at(ts + 0.5 * hstep);
      Augmented k1s = k1;
      if (s > 0) {
        k1s = plant.rhs(z, elevator_cmd, thrust_cmd, sc.disturbances.increment_at(ts));
      } else {
        // only the actuator rows see the new commands
        k1s(5) = control::actuator_rate(actuators.elevator, z(5), elevator_cmd);
        k1s(6) = (thrust_cmd - z(6)) / actuators.engine.time_constant_s;
      }
      const Augmented k2 = plant.rhs(z + 0.5 * hstep * k1s, elevator_cmd, thrust_cmd, d2);
      const Augmented k3 = plant.rhs(z + 0.5 * hstep * k2, elevator_cmd, thrust_cmd, d2);
      const Augmented k4 = plant.rhs(z + hstep * k3, elevator_cmd, thrust_cmd, sc.disturbances.increment_at(ts + hstep));
      z += hstep / 6.0 * (k1s + 2.0 * k2 + 2.0 * k3 + k4);
    }
  }
  run.end_time_s = static_cast<double>(k) * dt;
  const double n_rates = std::max<double>(1.0, static_cast<double>(k) - 1.0);
  m.rms_elevator_rate_deg_s = std::sqrt(sum_elev_rate2 / n_rates);
  m.rms_thrust_rate_kn_s = std::sqrt(sum_thrust_rate2 / n_rates);
  if (sc.altitude_target_m) m.final_altitude_error_m = std::abs(sc.altitude_target_m(run.end_time_s) - z(StateIndex::kAltitude));
  m.settled = run.status == RunStatus::kCompleted && settle_gamma < 0.25 && settle_speed < 1.0;
  run.violations = K.violations();
  if (run.status == RunStatus::kCompleted) {
    run.message = fmt::format("completed {:.0f} s{}", run.end_time_s, m.settled ? ", settled" : ", not settled in the last 20 s");
  }
  return run;
}

}  // namespace aerolpv::studies::b747_control

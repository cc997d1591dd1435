// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/trim/trim.h"

#include "aerolpv/model/display_units.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include <Eigen/LU>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "aerolpv/atmosphere/isa.h"
#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/core/validate.h"
#include "aerolpv/model/longitudinal_dynamics.h"
#include "aerolpv/core/json_number.h"
#include "trim_solver.h"

namespace aerolpv {
namespace {

using units::kDegToRad;
using units::kRadToDeg;
using trim_internal::GuessList;
using trim_internal::PhysicsEstimate;
using trim_internal::SolveOutcome;
using trim_internal::TrimProblem;

constexpr double kMaxGammaRad = 30.0 * kDegToRad;
constexpr double kMinLoadFactor = -1.0;
constexpr double kMaxLoadFactor = 4.0;

/// Throws InputError unless lo <= value <= hi, with the angles shown in
/// degrees rounded for reading (no 3.0000000000000004).
void require_angle_in_range(std::string_view name, double value_rad, double lo_rad, double hi_rad) {
  require_finite(name, value_rad);
  if (value_rad < lo_rad || value_rad > hi_rad) {
    throw InputError(fmt::format("{} = {:.6g} deg is outside the allowed range [{:.6g}, {:.6g}] deg", name,
                                 value_rad * kRadToDeg, lo_rad * kRadToDeg, hi_rad * kRadToDeg));
  }
}

void require_effector_value(const Aircraft& ac, FixedEffector fixed, double value_rad) {
  const AircraftLimits& l = ac.limits;
  if (!ac.effectors.stabilizer) {
    if (fixed == FixedEffector::kElevator) {
      throw InputError(fmt::format("{} has no stabilizer, so it cannot trim with the elevator held: hold the "
                                   "stabilizer (fixed effector 'stabilizer', at 0) and the elevator trims",
                                   ac.params.name));
    }
    if (value_rad != 0.0) {
      throw InputError(fmt::format("{} has no stabilizer: the fixed stabilizer must be 0, not {:.6g} deg",
                                   ac.params.name, value_rad * kRadToDeg));
    }
    return;
  }
  if (fixed == FixedEffector::kElevator) {
    require_angle_in_range("fixed elevator", value_rad, l.elevator_min_rad, l.elevator_max_rad);
  } else {
    require_angle_in_range("fixed stabilizer", value_rad, l.stabilizer_min_rad, l.stabilizer_max_rad);
  }
}

/// The alpha-free problem (conventional, climb, pull-up) and its guesses.
TrimResult solve_alpha_free(const Aircraft& ac, const AeroOptions& aero, double speed_m_s,
                            double altitude_m, double gamma_rad, double pitch_rate_rad_s,
                            FixedEffector fixed, double fixed_value_rad, TrimMode mode,
                            const TrimOptions& options) {
  TrimProblem prob;
  prob.speed_m_s = speed_m_s;
  prob.altitude_m = altitude_m;
  prob.gamma_rad = gamma_rad;
  prob.pitch_rate_rad_s = pitch_rate_rad_s;
  prob.alpha_free = true;
  prob.fixed = fixed;
  prob.fixed_value_rad = fixed_value_rad;
  prob.thrust_scale_n = trim_internal::thrust_scale(ac);
  prob.alpha_lo_rad = ac.limits.alpha_min_rad;
  prob.alpha_hi_rad = ac.limits.alpha_max_rad;

  std::optional<Eigen::Vector3d> warm;
  if (options.initial_alpha_rad || options.initial_guess) {
    const Input u0 = options.initial_guess.value_or(Input{});
    Eigen::Vector3d w = trim_internal::unknowns_of(prob, options.initial_alpha_rad.value_or(0.0), u0);
    if (!options.initial_alpha_rad || !options.initial_guess) {
      // Complete a partial warm start from the physics estimate.
      const double n = pull_up_load_factor(pitch_rate_rad_s, speed_m_s, gamma_rad);
      const PhysicsEstimate est = trim_internal::physics_estimate(ac, speed_m_s, altitude_m, gamma_rad, n);
      if (!options.initial_alpha_rad) w(0) = est.alpha_rad;
      if (!options.initial_guess) w.tail<2>() << 0.0, est.thrust_scaled;
    }
    warm = w;
  }
  auto make_cold = [&] {
    const double n = pull_up_load_factor(pitch_rate_rad_s, speed_m_s, gamma_rad);
    const PhysicsEstimate est = trim_internal::physics_estimate(ac, speed_m_s, altitude_m, gamma_rad, n);
    const double deg = kDegToRad;
    const double t = est.thrust_scaled;
    const double a = est.alpha_rad;
    GuessList guesses;
    for (const Eigen::Vector3d& g :
         {Eigen::Vector3d(a, 0, t), Eigen::Vector3d(a, -3 * deg, t), Eigen::Vector3d(a + 2 * deg, 2 * deg, t),
          Eigen::Vector3d(a - 2 * deg, -6 * deg, t), Eigen::Vector3d(2 * deg, 0, 0.06),
          Eigen::Vector3d(6 * deg, -5 * deg, 0.1), Eigen::Vector3d(10 * deg, -10 * deg, 0.15),
          Eigen::Vector3d(0, 5 * deg, 0.03)}) {
      guesses.push(g);
    }
    return guesses;
  };
  const SolveOutcome o = trim_internal::solve_warm_then_cold(ac, aero, prob, warm ? &*warm : nullptr,
                                                             make_cold, options);
  return trim_internal::finish_result(ac, aero, prob, o, mode);
}

/// The problem at a given alpha (paper, at-alpha) and its warm start.
TrimProblem alpha_given_problem(const Aircraft& ac, double alpha_rad, double speed_m_s, double altitude_m) {
  TrimProblem prob;
  prob.speed_m_s = speed_m_s;
  prob.altitude_m = altitude_m;
  prob.alpha_rad = alpha_rad;
  prob.thrust_scale_n = trim_internal::thrust_scale(ac);
  return prob;
}

std::optional<Eigen::Vector3d> warm_start(const TrimProblem& prob, const TrimOptions& options) {
  if (!options.initial_guess) return std::nullopt;
  return trim_internal::unknowns_of(prob, prob.alpha_rad, *options.initial_guess);
}

}  // namespace

std::string_view to_string(TrimMode mode) { return enum_name(mode); }

std::string_view to_string(FixedEffector effector) { return enum_name(effector); }

double pull_up_pitch_rate(double load_factor, double speed_m_s, double gamma_rad) {
  return units::kStandardGravity * (load_factor - std::cos(gamma_rad)) / speed_m_s;
}

double pull_up_load_factor(double pitch_rate_rad_s, double speed_m_s, double gamma_rad) {
  return std::cos(gamma_rad) + pitch_rate_rad_s * speed_m_s / units::kStandardGravity;
}

void TrimOptions::Validate() const {
  validate_options(*this, "TrimOptions");
  if (initial_guess) {
    require_finite("TrimOptions.initial_guess.elevator_rad", initial_guess->elevator_rad);
    require_finite("TrimOptions.initial_guess.stabilizer_rad", initial_guess->stabilizer_rad);
    require_finite("TrimOptions.initial_guess.thrust_n", initial_guess->thrust_n);
  }
  if (initial_alpha_rad) require_finite("TrimOptions.initial_alpha_rad", *initial_alpha_rad);
}

std::string TrimLimitViolation::describe() const {
  const bool above = value > bound;
  std::string what = limit.substr(0, limit.rfind('_'));  // "load_factor_max" -> "load factor"
  for (char& c : what) c = c == '_' ? ' ' : c;
  std::string kind = above ? "maximum" : "minimum";
  if (limit == "thrust_idle") kind = "idle";
  const int digits = unit == "N" ? 0 : 2;
  return fmt::format("{} {:.{}f} {} {} its {} {:.{}f} {} by {:.{}f} {}", what, value, digits, unit,
                     above ? "above" : "below", kind, bound, digits, unit, excess, digits, unit);
}

Eigen::Vector3d scaled_trim_residual(const Aircraft& ac, const AeroOptions& aero,
                                     const StateVectord& x, const InputVectord& u) {
  const StateVectord f = longitudinal_derivatives<double>(ac, aero, x, u);
  const Eigen::Vector3d s = trim_internal::residual_scales(ac, x(StateIndex::kSpeed));
  return {f(StateIndex::kSpeed) * s(0), f(StateIndex::kAlpha) * s(1), f(StateIndex::kPitchRate) * s(2)};
}

void validate_speed_altitude(const Aircraft& ac, double speed_m_s, double altitude_m) {
  const AircraftLimits& l = ac.limits;
  require_in_range("altitude", altitude_m, l.altitude_min_m, l.altitude_max_m, "m");
  require_positive("speed", speed_m_s, "m/s");
  const double a = isa(altitude_m).speed_of_sound_m_s;
  const double mach = speed_m_s / a;
  if (mach > l.mach_max || mach < l.mach_min) {
    throw InputError(fmt::format(
        "speed = {} m/s is Mach {:.3f} at {} m, outside the data range Mach [{}, {}] ({:.1f} to {:.1f} m/s there)",
        speed_m_s, mach, altitude_m, l.mach_min, l.mach_max, l.mach_min * a, l.mach_max * a));
  }
}

void validate_flight_point(const Aircraft& ac, double alpha_rad, double speed_m_s,
                           double altitude_m) {
  const AircraftLimits& l = ac.limits;
  require_angle_in_range("alpha", alpha_rad, l.alpha_min_rad, l.alpha_max_rad);
  validate_speed_altitude(ac, speed_m_s, altitude_m);
}

void check_trim_limits(const Aircraft& ac, TrimResult& r) {
  const AircraftLimits& l = ac.limits;
  r.violations.clear();
  // `tol`: how far past a bound still counts as on it (reported against the bound).
  auto check = [&](const char* name_min, const char* name_max, double v, double lo, double hi,
                   const char* unit, double tol = 0.0) {
    if (v < lo - tol) r.violations.push_back({name_min, v, lo, lo - v, unit});
    if (v > hi + tol) r.violations.push_back({name_max, v, hi, v - hi, unit});
  };
  check("elevator_min", "elevator_max", r.controls.elevator_rad * kRadToDeg,
        l.elevator_min_rad * kRadToDeg, l.elevator_max_rad * kRadToDeg, "deg");
  check("stabilizer_min", "stabilizer_max", r.controls.stabilizer_rad * kRadToDeg,
        l.stabilizer_min_rad * kRadToDeg, l.stabilizer_max_rad * kRadToDeg, "deg");
  const double mach = r.state.speed_m_s / isa(r.state.altitude_m).speed_of_sound_m_s;
  const ThrustLimits tl = thrust_limits(ac, mach, r.state.altitude_m);
  r.thrust_idle_n = tl.idle_n;
  r.thrust_max_n = tl.max_n;
  check("thrust_idle", "thrust_max", r.controls.thrust_n, tl.idle_n, tl.max_n, "N");
  check("alpha_min", "alpha_max", r.state.alpha_rad * kRadToDeg, l.alpha_min_rad * kRadToDeg,
        l.alpha_max_rad * kRadToDeg, "deg");
  // The structural envelope of every trim mode: an at-alpha trim's n is what
  // the lift gives; a pull-up's given n is checked on input, and its n
  // recomputed from q may differ from it in the last bits (hence 1e-12 g).
  check("load_factor_min", "load_factor_max", r.load_factor, kMinLoadFactor, kMaxLoadFactor, "g", 1e-12);
  r.acceptable = r.converged && r.violations.empty();
}

TrimResult trim_level_flight(const Aircraft& ac, const AeroOptions& aero, double alpha_rad,
                             double speed_m_s, double altitude_m, const TrimOptions& options) {
  options.Validate();
  if (!ac.effectors.stabilizer) {
    throw InputError(fmt::format("the paper's trim solves the elevator, the stabilizer and the thrust at a given "
                                 "alpha; {} has no stabilizer: use the conventional trim (the elevator trims)",
                                 ac.params.name));
  }
  validate_flight_point(ac, alpha_rad, speed_m_s, altitude_m);
  const TrimProblem prob = alpha_given_problem(ac, alpha_rad, speed_m_s, altitude_m);
  // Initial guesses: the warm start; then a thrust from the drag polar and a
  // spread over the control ranges.
  const std::optional<Eigen::Vector3d> warm = warm_start(prob, options);
  auto make_cold = [&] {
    const PhysicsEstimate est = trim_internal::physics_estimate(ac, speed_m_s, altitude_m, 0.0, 1.0);
    const double t0 = std::isfinite(est.thrust_scaled) ? est.thrust_scaled : 0.06;
    const double deg = kDegToRad;
    GuessList guesses;
    for (const Eigen::Vector3d& g :
         {Eigen::Vector3d(0, 0, t0), Eigen::Vector3d(-5 * deg, 2 * deg, t0),
          Eigen::Vector3d(5 * deg, -4 * deg, t0), Eigen::Vector3d(0, -8 * deg, 2 * t0),
          Eigen::Vector3d(-15 * deg, 0, 0.5 * t0), Eigen::Vector3d(10 * deg, -10 * deg, 3 * t0),
          Eigen::Vector3d(0, 0, 0.06), Eigen::Vector3d(0, 0, 0.0)}) {
      guesses.push(g);
    }
    return guesses;
  };
  const SolveOutcome o = trim_internal::solve_warm_then_cold(ac, aero, prob, warm ? &*warm : nullptr,
                                                             make_cold, options);
  return trim_internal::finish_result(ac, aero, prob, o, TrimMode::kPaper);
}

TrimResult trim_at_alpha(const Aircraft& ac, const AeroOptions& aero, double alpha_rad, double speed_m_s,
                         double altitude_m, double stabilizer_rad, const TrimOptions& options) {
  options.Validate();
  validate_flight_point(ac, alpha_rad, speed_m_s, altitude_m);
  require_effector_value(ac, FixedEffector::kStabilizer, stabilizer_rad);
  TrimProblem prob = alpha_given_problem(ac, alpha_rad, speed_m_s, altitude_m);
  prob.q_free = true;
  prob.fixed = FixedEffector::kStabilizer;
  prob.fixed_value_rad = stabilizer_rad;
  const std::optional<Eigen::Vector3d> warm = warm_start(prob, options);
  auto make_cold = [&] {
    // q from the lift the tables give at alpha (n = L / W = 1 + q V / g), the
    // thrust from the drag polar at level flight.
    const PhysicsEstimate est = trim_internal::physics_estimate(ac, speed_m_s, altitude_m, 0.0, 1.0);
    const double t0 = std::isfinite(est.thrust_scaled) ? est.thrust_scaled : 0.06;
    const double n = trim_internal::load_factor_estimate(ac, alpha_rad, speed_m_s, altitude_m);
    const double q0 = std::isfinite(n) ? pull_up_pitch_rate(std::clamp(n, kMinLoadFactor, kMaxLoadFactor), speed_m_s, 0.0)
                                       : 0.0;
    const double deg = kDegToRad;
    GuessList guesses;
    for (const Eigen::Vector3d& g :
         {Eigen::Vector3d(0, q0, t0), Eigen::Vector3d(-3 * deg, q0, t0), Eigen::Vector3d(3 * deg, q0, t0),
          Eigen::Vector3d(-6 * deg, q0, 2 * t0), Eigen::Vector3d(0, 0, t0), Eigen::Vector3d(-10 * deg, q0, t0),
          Eigen::Vector3d(5 * deg, 0, 0.06), Eigen::Vector3d(-15 * deg, 2 * q0, 2 * t0)}) {
      guesses.push(g);
    }
    return guesses;
  };
  const SolveOutcome o = trim_internal::solve_warm_then_cold(ac, aero, prob, warm ? &*warm : nullptr,
                                                             make_cold, options);
  TrimResult r = trim_internal::finish_result(ac, aero, prob, o, TrimMode::kAtAlpha);
  r.fixed_effector = FixedEffector::kStabilizer;
  return r;
}

TrimResult trim_scheduling_point(const Aircraft& ac, const AeroOptions& aero, double alpha_rad,
                                 double speed_m_s, double altitude_m, const TrimOptions& options) {
  if (ac.effectors.stabilizer) return trim_level_flight(ac, aero, alpha_rad, speed_m_s, altitude_m, options);
  return trim_at_alpha(ac, aero, alpha_rad, speed_m_s, altitude_m, 0.0, options);
}

TrimResult trim_conventional(const Aircraft& ac, const AeroOptions& aero, double speed_m_s,
                             double altitude_m, double gamma_rad, FixedEffector fixed,
                             double fixed_value_rad, const TrimOptions& options) {
  options.Validate();
  validate_speed_altitude(ac, speed_m_s, altitude_m);
  require_angle_in_range("gamma", gamma_rad, -kMaxGammaRad, kMaxGammaRad);
  require_effector_value(ac, fixed, fixed_value_rad);
  return solve_alpha_free(ac, aero, speed_m_s, altitude_m, gamma_rad, 0.0, fixed, fixed_value_rad,
                          gamma_rad == 0.0 ? TrimMode::kConventional : TrimMode::kClimb, options);
}

TrimResult trim_level_start(const Aircraft& ac, const AeroOptions& aero, double alpha_rad, double speed_m_s,
                            double altitude_m, const TrimOptions& options) {
  if (ac.effectors.stabilizer) return trim_level_flight(ac, aero, alpha_rad, speed_m_s, altitude_m, options);
  return trim_conventional(ac, aero, speed_m_s, altitude_m, 0.0, FixedEffector::kStabilizer, 0.0, options);
}

TrimResult trim_climb(const Aircraft& ac, const AeroOptions& aero, double speed_m_s,
                      double altitude_m, double gamma_rad, FixedEffector fixed,
                      double fixed_value_rad, const TrimOptions& options) {
  TrimResult r = trim_conventional(ac, aero, speed_m_s, altitude_m, gamma_rad, fixed, fixed_value_rad, options);
  r.mode = TrimMode::kClimb;
  return r;
}

TrimResult trim_pull_up(const Aircraft& ac, const AeroOptions& aero, double speed_m_s,
                        double altitude_m, double gamma_rad, double load_factor,
                        FixedEffector fixed, double fixed_value_rad, const TrimOptions& options) {
  options.Validate();
  validate_speed_altitude(ac, speed_m_s, altitude_m);
  require_angle_in_range("gamma", gamma_rad, -kMaxGammaRad, kMaxGammaRad);
  require_in_range("load factor", load_factor, kMinLoadFactor, kMaxLoadFactor, "g");
  require_effector_value(ac, fixed, fixed_value_rad);
  const double q = pull_up_pitch_rate(load_factor, speed_m_s, gamma_rad);
  TrimResult r = solve_alpha_free(ac, aero, speed_m_s, altitude_m, gamma_rad, q, fixed,
                                  fixed_value_rad, TrimMode::kPullUp, options);
  r.load_factor = load_factor;  // exact, not recomputed from q
  return r;
}

std::string TrimResult::BriefReport() const {
  std::string out = fmt::format("{} trim {}: alpha {:.3f} deg, V {:.2f} m/s, h {:.1f} m, gamma {:.2f} deg, n {:.3f} "
                     "-> elevator {:.4f} deg, stabilizer {:.4f} deg, thrust {:.1f} N/engine "
                     "(residual {:.2e} g, {} iterations)",
                     to_string(mode), acceptable ? "acceptable" : (converged ? "unacceptable" : "FAILED"),
                     state.alpha_rad * kRadToDeg, state.speed_m_s, state.altitude_m,
                     gamma_rad * kRadToDeg, load_factor, controls.elevator_rad * kRadToDeg,
                     controls.stabilizer_rad * kRadToDeg, controls.thrust_n, residual_norm, iterations);
  if (clamped_lookups > 0) {
    out += fmt::format("; outside the data ({} lookups held at a table end, first: {})", clamped_lookups,
                       first_outside.describe());
  }
  return out;
}

std::string TrimResult::FullReport() const {
  std::ostringstream os;
  os << "Trim report\n";
  os << fmt::format("  mode            {}\n", to_string(mode));
  if (fixed_effector) os << fmt::format("  fixed effector  {}\n", to_string(*fixed_effector));
  os << fmt::format("  status          {}\n", message);
  os << fmt::format("  converged       {}\n  acceptable      {}\n", converged, acceptable);
  os << fmt::format("  alpha           {:12.5f} deg\n", state.alpha_rad * kRadToDeg);
  os << fmt::format("  theta           {:12.5f} deg\n", state.theta_rad * kRadToDeg);
  os << fmt::format("  gamma           {:12.5f} deg\n", gamma_rad * kRadToDeg);
  os << fmt::format("  q               {:12.5f} deg/s\n", state.q_rad_s * kRadToDeg);
  os << fmt::format("  load factor     {:12.5f} g\n", load_factor);
  os << fmt::format("  speed           {:12.4f} m/s\n", state.speed_m_s);
  os << fmt::format("  altitude        {:12.2f} m\n", state.altitude_m);
  os << fmt::format("  climb rate      {:12.4f} m/s\n", climb_rate_m_s);
  os << fmt::format("  elevator        {:12.5f} deg\n", controls.elevator_rad * kRadToDeg);
  os << fmt::format("  stabilizer      {:12.5f} deg\n", controls.stabilizer_rad * kRadToDeg);
  os << fmt::format("  thrust/engine   {:12.1f} N  (available {:.1f} .. {:.1f} N)\n", controls.thrust_n,
                    thrust_idle_n, thrust_max_n);
  os << fmt::format("  residual        {:12.3e} g  [V'/g {:.2e}, alpha' V/g {:.2e}, q' Iyy/(m g c) {:.2e}]\n",
                    residual_norm, residual(0), residual(1), residual(2));
  os << fmt::format("  iterations      {:12d}\n  starts          {:12d}\n", iterations, starts);
  if (clamped_lookups > 0) {
    os << fmt::format("  clamped lookups {:12d}  (tables held at their ends: extrapolated)\n", clamped_lookups);
    if (first_outside.found()) os << "  outside data    " << first_outside.describe() << "\n";
  }
  for (const auto& v : violations) os << "  violation       " << v.describe() << "\n";
  return os.str();
}

nlohmann::json TrimResult::to_json() const {
  const auto num = [](double v) { return json_number(v); };
  nlohmann::json j;
  j["mode"] = std::string(to_string(mode));
  j["fixed_effector"] = fixed_effector ? nlohmann::json(std::string(to_string(*fixed_effector))) : nlohmann::json(nullptr);
  j["converged"] = converged;
  j["acceptable"] = acceptable;
  j["message"] = message;
  j.update(state_display_json(state.to_vector()));  // alpha_deg, q_deg_s, speed_m_s, theta_deg, altitude_m
  j.update(input_display_json(controls.to_vector()));  // elevator_deg, stabilizer_deg, thrust_n
  j["gamma_deg"] = num(gamma_rad * kRadToDeg);
  j["load_factor"] = num(load_factor);
  j["climb_rate_m_s"] = num(climb_rate_m_s);
  j["thrust_idle_n"] = num(thrust_idle_n);
  j["thrust_max_n"] = num(thrust_max_n);
  j["residual_norm"] = num(residual_norm);
  j["residual"] = nlohmann::json::array({num(residual(0)), num(residual(1)), num(residual(2))});
  j["iterations"] = iterations;
  j["starts"] = starts;
  j["clamped_lookups"] = clamped_lookups;
  // Only for a trim outside the data, so that the JSON of a trim inside it
  // (every trim of the paper reproduction) keeps its fields.
  if (clamped_lookups > 0) j["outside_data"] = first_outside.to_json();
  nlohmann::json v = nlohmann::json::array();
  for (const auto& x : violations) v.push_back(x.describe());
  j["violations"] = v;
  return j;
}

}  // namespace aerolpv

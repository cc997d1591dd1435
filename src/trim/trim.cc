#include "aerolpv/trim/trim.h"

#include <cmath>
#include <sstream>

#include <Eigen/LU>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "aerolpv/atmosphere/isa.h"
#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/core/validate.h"
#include "aerolpv/model/longitudinal_dynamics.h"

namespace aerolpv {
namespace {

using units::kDegToRad;
using units::kRadToDeg;
using Ad3 = AutoDiffN<3>;

/// Level-flight state at (alpha, V, h): q = 0, theta = alpha.
StateVectord level_state(double alpha, double speed, double altitude) {
  StateVectord x;
  x(StateIndex::kAlpha) = alpha;
  x(StateIndex::kPitchRate) = 0.0;
  x(StateIndex::kSpeed) = speed;
  x(StateIndex::kPitch) = alpha;
  x(StateIndex::kAltitude) = altitude;
  return x;
}

/// Scale factors of the residual rows [V', alpha', q'] to g units.
Eigen::Vector3d residual_scales(const Aircraft& ac, double speed) {
  const double g = units::kStandardGravity;
  const AircraftParams& p = ac.params;
  return {1.0 / g, speed / g, p.iyy_kg_m2 / (p.mass_kg * g * p.mean_chord_m)};
}

/// Unknowns are scaled to order one: controls in rad, thrust in units of
/// the weight per engine.
double thrust_scale(const Aircraft& ac) {
  return ac.params.mass_kg * units::kStandardGravity / ac.params.engines;
}

struct Evaluation {
  Eigen::Vector3d r;
  Eigen::Matrix3d j;  // dr / d(scaled unknowns)
};

Evaluation evaluate(const Aircraft& ac, const AeroOptions& aero, const StateVectord& x,
                    const Eigen::Vector3d& z, double t_scale) {
  StateVector<Ad3> xa;
  for (int i = 0; i < kNumStates; ++i) xa(i) = Ad3(x(i));
  InputVector<Ad3> ua;
  ua(InputIndex::kElevator) = make_variable<Ad3>(z(0), 3, 0);
  ua(InputIndex::kStabilizer) = make_variable<Ad3>(z(1), 3, 1);
  ua(InputIndex::kThrust) = make_variable<Ad3>(z(2), 3, 2) * t_scale;
  const StateVector<Ad3> f = longitudinal_derivatives<Ad3>(ac, aero, xa, ua);
  const Eigen::Vector3d s = residual_scales(ac, x(StateIndex::kSpeed));
  const Ad3 rows[3] = {f(StateIndex::kSpeed), f(StateIndex::kAlpha), f(StateIndex::kPitchRate)};
  Evaluation e;
  for (int i = 0; i < 3; ++i) {
    e.r(i) = rows[i].value() * s(i);
    e.j.row(i) = rows[i].derivatives().transpose() * s(i);
  }
  return e;
}

struct NewtonOutcome {
  Eigen::Vector3d z;
  double norm;
  int iterations;
  bool converged;
};

NewtonOutcome newton(const Aircraft& ac, const AeroOptions& aero, const StateVectord& x,
                     Eigen::Vector3d z, double t_scale, const TrimOptions& opt) {
  Evaluation e = evaluate(ac, aero, x, z, t_scale);
  double norm = e.r.norm();
  int it = 0;
  for (; it < opt.max_iterations && norm > opt.tolerance && std::isfinite(norm); ++it) {
    Eigen::FullPivLU<Eigen::Matrix3d> lu(e.j);
    if (lu.rank() < 3) break;
    const Eigen::Vector3d step = lu.solve(-e.r);
    double lambda = 1.0;
    bool improved = false;
    while (lambda > 1e-6) {
      const Eigen::Vector3d trial = z + lambda * step;
      Evaluation et = evaluate(ac, aero, x, trial, t_scale);
      const double n = et.r.norm();
      if (std::isfinite(n) && n < (1.0 - 1e-4 * lambda) * norm) {
        z = trial;
        e = et;
        norm = n;
        improved = true;
        break;
      }
      lambda *= 0.5;
    }
    if (!improved) break;
  }
  return {z, norm, it, std::isfinite(norm) && norm <= opt.tolerance};
}

}  // namespace

void TrimOptions::Validate() const {
  if (max_iterations < 1) throw InputError(fmt::format("TrimOptions.max_iterations = {} must be >= 1", max_iterations));
  if (!(tolerance > 0.0) || !std::isfinite(tolerance)) throw InputError(fmt::format("TrimOptions.tolerance = {} must be positive", tolerance));
  if (max_restarts < 0) throw InputError(fmt::format("TrimOptions.max_restarts = {} must be >= 0", max_restarts));
  if (initial_guess) {
    require_finite("TrimOptions.initial_guess.elevator_rad", initial_guess->elevator_rad);
    require_finite("TrimOptions.initial_guess.stabilizer_rad", initial_guess->stabilizer_rad);
    require_finite("TrimOptions.initial_guess.thrust_n", initial_guess->thrust_n);
  }
}

std::string TrimLimitViolation::describe() const {
  const bool above = value > bound;
  const std::string what = limit.substr(0, limit.find('_'));
  std::string kind = above ? "maximum" : "minimum";
  if (limit == "thrust_idle") kind = "idle";
  const int digits = unit == "N" ? 0 : 2;
  return fmt::format("{} {:.{}f} {} {} its {} {:.{}f} {} by {:.{}f} {}", what, value, digits, unit,
                     above ? "above" : "below", kind, bound, digits, unit, excess, digits, unit);
}

Eigen::Vector3d scaled_trim_residual(const Aircraft& ac, const AeroOptions& aero,
                                     const StateVectord& x, const InputVectord& u) {
  const StateVectord f = longitudinal_derivatives<double>(ac, aero, x, u);
  const Eigen::Vector3d s = residual_scales(ac, x(StateIndex::kSpeed));
  return {f(StateIndex::kSpeed) * s(0), f(StateIndex::kAlpha) * s(1), f(StateIndex::kPitchRate) * s(2)};
}

void validate_flight_point(const Aircraft& ac, double alpha_rad, double speed_m_s,
                           double altitude_m) {
  const AircraftLimits& l = ac.limits;
  require_in_range("alpha", alpha_rad * kRadToDeg, l.alpha_min_rad * kRadToDeg,
                   l.alpha_max_rad * kRadToDeg, "deg");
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

void check_trim_limits(const Aircraft& ac, TrimResult& r) {
  const AircraftLimits& l = ac.limits;
  r.violations.clear();
  auto check = [&](const char* name_min, const char* name_max, double v, double lo, double hi,
                   const char* unit) {
    if (v < lo) r.violations.push_back({name_min, v, lo, lo - v, unit});
    if (v > hi) r.violations.push_back({name_max, v, hi, v - hi, unit});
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
  r.acceptable = r.converged && r.violations.empty();
}

TrimResult trim_level_flight(const Aircraft& ac, const AeroOptions& aero, double alpha_rad,
                             double speed_m_s, double altitude_m, const TrimOptions& options) {
  options.Validate();
  validate_flight_point(ac, alpha_rad, speed_m_s, altitude_m);
  const StateVectord x = level_state(alpha_rad, speed_m_s, altitude_m);
  const double t_scale = thrust_scale(ac);

  // Initial guesses: the warm start, then a spread over the control ranges.
  std::vector<Eigen::Vector3d> guesses;
  if (options.initial_guess) {
    guesses.emplace_back(options.initial_guess->elevator_rad, options.initial_guess->stabilizer_rad,
                         options.initial_guess->thrust_n / t_scale);
  }
  const double t0 = 0.06;  // thrust per engine / (weight per engine): L/D of about 16
  const double deg = kDegToRad;
  for (const Eigen::Vector3d& g :
       {Eigen::Vector3d(0, 0, t0), Eigen::Vector3d(-5 * deg, 2 * deg, t0),
        Eigen::Vector3d(5 * deg, -4 * deg, t0), Eigen::Vector3d(0, -8 * deg, 2 * t0),
        Eigen::Vector3d(-15 * deg, 0, 0.5 * t0), Eigen::Vector3d(10 * deg, -10 * deg, 3 * t0),
        Eigen::Vector3d(0, 0, 0.0)}) {
    guesses.push_back(g);
  }
  const size_t max_starts = std::min(guesses.size(), static_cast<size_t>(options.max_restarts) + 1);

  TrimResult result;
  NewtonOutcome best{guesses[0], INFINITY, 0, false};
  for (size_t k = 0; k < max_starts; ++k) {
    const NewtonOutcome o = newton(ac, aero, x, guesses[k], t_scale, options);
    result.starts = static_cast<int>(k) + 1;
    if (!(o.norm >= best.norm)) best = o;  // also replaces a NaN best
    if (o.converged) break;
  }
  result.state = State::from_vector(x);
  result.controls = {best.z(0), best.z(1), best.z(2) * t_scale};
  result.residual_norm = best.norm;
  result.iterations = best.iterations;
  result.converged = best.converged;
  check_trim_limits(ac, result);
  if (!result.converged) {
    result.message = std::isfinite(best.norm)
                         ? fmt::format("did not converge: residual {:.3e} g after {} starts", best.norm, result.starts)
                         : fmt::format("did not converge: residual not finite after {} starts", result.starts);
  } else if (!result.acceptable) {
    result.message = fmt::format("converged outside the limits ({} violated)", result.violations.size());
  } else {
    result.message = "converged inside all limits";
  }
  return result;
}

std::string TrimResult::BriefReport() const {
  return fmt::format("trim {}: alpha {:.3f} deg, V {:.2f} m/s, h {:.1f} m -> elevator {:.4f} deg, "
                     "stabilizer {:.4f} deg, thrust {:.1f} N/engine (residual {:.2e}, {} iterations)",
                     acceptable ? "acceptable" : (converged ? "unacceptable" : "FAILED"),
                     state.alpha_rad * kRadToDeg, state.speed_m_s, state.altitude_m,
                     controls.elevator_rad * kRadToDeg, controls.stabilizer_rad * kRadToDeg,
                     controls.thrust_n, residual_norm, iterations);
}

std::string TrimResult::FullReport() const {
  std::ostringstream os;
  os << "Trim report\n";
  os << fmt::format("  status          {}\n", message);
  os << fmt::format("  converged       {}\n  acceptable      {}\n", converged, acceptable);
  os << fmt::format("  alpha           {:12.5f} deg\n", state.alpha_rad * kRadToDeg);
  os << fmt::format("  theta           {:12.5f} deg\n", state.theta_rad * kRadToDeg);
  os << fmt::format("  speed           {:12.4f} m/s\n", state.speed_m_s);
  os << fmt::format("  altitude        {:12.2f} m\n", state.altitude_m);
  os << fmt::format("  elevator        {:12.5f} deg\n", controls.elevator_rad * kRadToDeg);
  os << fmt::format("  stabilizer      {:12.5f} deg\n", controls.stabilizer_rad * kRadToDeg);
  os << fmt::format("  thrust/engine   {:12.1f} N  (available {:.1f} .. {:.1f} N)\n", controls.thrust_n,
                    thrust_idle_n, thrust_max_n);
  os << fmt::format("  residual        {:12.3e} g\n", residual_norm);
  os << fmt::format("  iterations      {:12d}\n  starts          {:12d}\n", iterations, starts);
  for (const auto& v : violations) os << "  violation       " << v.describe() << "\n";
  return os.str();
}

nlohmann::json TrimResult::to_json() const {
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  nlohmann::json j;
  j["converged"] = converged;
  j["acceptable"] = acceptable;
  j["message"] = message;
  j["alpha_deg"] = num(state.alpha_rad * kRadToDeg);
  j["theta_deg"] = num(state.theta_rad * kRadToDeg);
  j["speed_m_s"] = num(state.speed_m_s);
  j["altitude_m"] = num(state.altitude_m);
  j["q_deg_s"] = num(state.q_rad_s * kRadToDeg);
  j["elevator_deg"] = num(controls.elevator_rad * kRadToDeg);
  j["stabilizer_deg"] = num(controls.stabilizer_rad * kRadToDeg);
  j["thrust_n"] = num(controls.thrust_n);
  j["thrust_idle_n"] = num(thrust_idle_n);
  j["thrust_max_n"] = num(thrust_max_n);
  j["residual_norm"] = num(residual_norm);
  j["iterations"] = iterations;
  j["starts"] = starts;
  nlohmann::json v = nlohmann::json::array();
  for (const auto& x : violations) v.push_back(x.describe());
  j["violations"] = v;
  return j;
}

}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/trim/trim_request.h"

#include <fmt/format.h>

#include "aerolpv/core/error.h"
#include "aerolpv/core/validate.h"

namespace aerolpv {

const std::array<TrimModeInfo, 5>& trim_mode_infos() {
  static const std::array<TrimModeInfo, 5> infos = {{
      {TrimMode::kPaper, "paper",
       "straight and level flight at a given angle of attack (Marcos & Balas, Section 6)",
       "alpha, speed, altitude", "elevator, stabilizer, thrust (q = 0, theta = alpha)"},
      {TrimMode::kConventional, "conventional",
       "straight flight at a given speed, altitude and flight-path angle, one pitch effector fixed",
       "speed, altitude, gamma (default 0), fixed effector and its value",
       "alpha, the other effector, thrust (q = 0, theta = alpha + gamma)"},
      {TrimMode::kClimb, "climb",
       "steady climb (gamma > 0) or descent (gamma < 0) at constant speed, one pitch effector fixed",
       "speed, altitude, gamma, fixed effector and its value",
       "alpha, the other effector, thrust; reports h' = V sin(gamma)"},
      {TrimMode::kPullUp, "pull-up",
       "bottom of a pull-up (n > cos gamma) or top of a push-over (n < cos gamma): steady pitch rate",
       "speed, altitude, gamma, load factor n or pitch rate q, fixed effector and its value",
       "alpha, the other effector, thrust (q = g (n - cos gamma) / V, q' = 0, alpha' = 0)"},
      {TrimMode::kAtAlpha, "at-alpha",
       "pull-up, level flight or push-over at a given angle of attack, speed and altitude, stabilizer fixed "
       "(the scheduling trim of an aircraft without a stabilizer)",
       "alpha, speed, altitude, the stabilizer value (0 without one)",
       "elevator, pitch rate q, thrust (gamma = 0, theta = alpha; reports n = 1 + q V / g)"},
  }};
  return infos;
}

const TrimModeInfo& trim_mode_info(TrimMode mode) {
  for (const TrimModeInfo& info : trim_mode_infos()) {
    if (info.mode == mode) return info;
  }
  throw InputError(fmt::format("trim mode {} is not a known mode", static_cast<int>(mode)));
}

TrimMode parse_trim_mode(std::string_view name) { return parse_enum<TrimMode>(name); }

FixedEffector parse_fixed_effector(std::string_view name) { return parse_enum<FixedEffector>(name); }

TrimResult trim(const Aircraft& ac, const AeroOptions& aero, const TrimRequest& r,
                const TrimOptions& options) {
  switch (r.mode) {
    case TrimMode::kPaper:
      return trim_level_flight(ac, aero, r.alpha_rad, r.speed_m_s, r.altitude_m, options);
    case TrimMode::kConventional:
      return trim_conventional(ac, aero, r.speed_m_s, r.altitude_m, r.gamma_rad, r.fixed,
                               r.fixed_value_rad, options);
    case TrimMode::kClimb:
      return trim_climb(ac, aero, r.speed_m_s, r.altitude_m, r.gamma_rad, r.fixed,
                        r.fixed_value_rad, options);
    case TrimMode::kAtAlpha:
      // The stabilizer is held (at the fixed value, or 0 when the request
      // names the elevator with the value 0: the defaults); the elevator trims.
      if (r.fixed == FixedEffector::kElevator && r.fixed_value_rad != 0.0) {
        throw InputError("the at-alpha trim holds the stabilizer and the elevator trims: give the fixed effector "
                         "'stabilizer' and its value");
      }
      return trim_at_alpha(ac, aero, r.alpha_rad, r.speed_m_s, r.altitude_m,
                           r.fixed == FixedEffector::kStabilizer ? r.fixed_value_rad : 0.0, options);
    case TrimMode::kPullUp: {
      double n = r.load_factor;
      if (r.pitch_rate_rad_s) {
        require_finite("pitch rate", *r.pitch_rate_rad_s);
        require_positive("speed", r.speed_m_s, "m/s");
        n = pull_up_load_factor(*r.pitch_rate_rad_s, r.speed_m_s, r.gamma_rad);
      }
      TrimResult result = trim_pull_up(ac, aero, r.speed_m_s, r.altitude_m, r.gamma_rad, n, r.fixed,
                                       r.fixed_value_rad, options);
      return result;
    }
  }
  throw InputError(fmt::format("TrimRequest.mode = {} is not a known trim mode", static_cast<int>(r.mode)));
}

}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
/// @file
/// How the states and inputs are shown to people: one table of names with
/// their unit (`alpha_deg`), the unit, and the factor from SI. Every front
/// end takes its names and conversions from here: the JSON summaries of
/// `simulate`, `compare`, `trim` and the reproduction, the simulation CSV,
/// and the Python result's columns. Inside, everything stays SI
/// (model/state.h).
#pragma once

#include <array>
#include <string_view>

#include <nlohmann/json.hpp>

#include "aerolpv/core/units.h"
#include "aerolpv/model/state.h"

namespace aerolpv {

/// One state or input as shown: `value_shown = value_si * from_si`.
struct DisplayQuantity {
  std::string_view name;  ///< with the unit, e.g. `alpha_deg`, `thrust_n`
  std::string_view unit;  ///< e.g. `deg`, `deg/s`, `m/s`, `N`
  double from_si = 1.0;   ///< SI to the shown unit
};

/// The states in StateIndex order.
inline constexpr std::array<DisplayQuantity, kNumStates> kStateDisplay{{
    {"alpha_deg", "deg", units::kRadToDeg},
    {"q_deg_s", "deg/s", units::kRadToDeg},
    {"speed_m_s", "m/s", 1.0},
    {"theta_deg", "deg", units::kRadToDeg},
    {"altitude_m", "m", 1.0},
}};

/// The inputs in InputIndex order (thrust per engine).
inline constexpr std::array<DisplayQuantity, kNumInputs> kInputDisplay{{
    {"elevator_deg", "deg", units::kRadToDeg},
    {"stabilizer_deg", "deg", units::kRadToDeg},
    {"thrust_n", "N", 1.0},
}};

/// A state as `{alpha_deg, q_deg_s, speed_m_s, theta_deg, altitude_m}`; a
/// non-finite value is null (never printed as a number).
nlohmann::json state_display_json(const StateVectord& x);
/// Inputs as `{elevator_deg, stabilizer_deg, thrust_n}`; non-finite as null.
nlohmann::json input_display_json(const InputVectord& u);

}  // namespace aerolpv

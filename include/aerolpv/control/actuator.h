// SPDX-License-Identifier: Apache-2.0
/// @file
/// First-order actuators with position and rate limits (an elevator servo,
/// an engine's thrust response): the nonlinear law used in simulation and the
/// linear model used in design, from one description.
///
/// \f[ \dot\delta = \mathrm{sat}_{\pm r}\!\Big(\frac{\mathrm{sat}_{[\delta_{min},
///     \delta_{max}]}(\delta_c) - \delta}{\tau}\Big), \qquad
///     \text{linear: } \frac{\delta}{\delta_c} = \frac{1}{\tau s + 1}. \f]
///
/// The position limits act on the command (the servo never drives past a
/// stop); the state then stays inside the limits when it starts there.
#pragma once

#include <limits>
#include <string>

#include "aerolpv/lti/state_space.h"

namespace aerolpv::control {

struct FirstOrderActuator {
  std::string name;                 ///< e.g. `elevator`
  std::string unit;                 ///< of the position, e.g. `rad`
  double time_constant_s = 0.1;     ///< tau > 0
  double position_min = -std::numeric_limits<double>::infinity();
  double position_max = std::numeric_limits<double>::infinity();
  double rate_limit = std::numeric_limits<double>::infinity();  ///< |d delta/dt| <= rate_limit, unit/s

  /// Throws InputError naming the actuator unless tau > 0, min < max and the
  /// rate limit > 0.
  void validate() const;
};

/// What one evaluation of the nonlinear law hit.
struct ActuatorActivity {
  bool position_limited = false;  ///< the command was outside the position limits
  bool rate_limited = false;      ///< the rate was clipped
};

/// d(position)/dt under `command`; fills `activity` when given.
double actuator_rate(const FirstOrderActuator& a, double position, double command,
                     ActuatorActivity* activity = nullptr);

/// The linear model `1/(tau s + 1)` (limits inactive): input `<name>_cmd`,
/// output `<name>`, state `<name>_act`.
lti::StateSpace linear_actuator(const FirstOrderActuator& a);

}  // namespace aerolpv::control

// SPDX-License-Identifier: Apache-2.0
// First-order actuators with position and rate limits (control/actuator.h).

#include "aerolpv/control/actuator.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "aerolpv/core/error.h"

namespace aerolpv::control {

void FirstOrderActuator::validate() const {
  if (!(time_constant_s > 0.0) || !std::isfinite(time_constant_s)) {
    throw InputError(fmt::format("actuator '{}': time constant {} s must be a finite number > 0", name, time_constant_s));
  }
  if (!(position_min < position_max)) {
    throw InputError(fmt::format("actuator '{}': position limits [{}, {}] {} must have min < max", name,
                                 position_min, position_max, unit));
  }
  if (!(rate_limit > 0.0)) {
    throw InputError(fmt::format("actuator '{}': rate limit {} {}/s must be > 0", name, rate_limit, unit));
  }
}

double actuator_rate(const FirstOrderActuator& a, double position, double command, ActuatorActivity* activity) {
  const double c = std::clamp(command, a.position_min, a.position_max);
  const double r = (c - position) / a.time_constant_s;
  const double rl = std::clamp(r, -a.rate_limit, a.rate_limit);
  if (activity != nullptr) {
    activity->position_limited = c != command;
    activity->rate_limited = rl != r;
  }
  return rl;
}

lti::StateSpace linear_actuator(const FirstOrderActuator& a) {
  a.validate();
  const double p = 1.0 / a.time_constant_s;
  return lti::make_state_space(Eigen::MatrixXd::Constant(1, 1, -p), Eigen::MatrixXd::Constant(1, 1, p),
                               Eigen::MatrixXd::Constant(1, 1, 1.0), Eigen::MatrixXd::Zero(1, 1),
                               {a.name + "_act"}, {a.name + "_cmd"}, {a.name});
}

}  // namespace aerolpv::control

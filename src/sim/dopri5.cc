// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/sim/dopri5.h"

#include <fmt/format.h>

#include "aerolpv/core/error.h"
#include "aerolpv/core/validate.h"

namespace aerolpv {

std::string_view to_string(Dopri5Status status) { return enum_name(status); }

void Dopri5Options::Validate() const {
  require_in_range("Dopri5Options::rtol", rtol, 1e-14, 1.0);
  require_positive("Dopri5Options::atol", atol);
  if (!(max_step_s > 0.0)) {  // +inf allowed
    throw InputError(fmt::format("Dopri5Options::max_step_s = {} s must be positive", max_step_s));
  }
  require_positive("Dopri5Options::min_step_s", min_step_s, "s");
  if (!(min_step_s < max_step_s)) {
    throw InputError(fmt::format(
        "Dopri5Options::min_step_s = {} s must be smaller than max_step_s = {} s", min_step_s,
        max_step_s));
  }
  require_finite("Dopri5Options::initial_step_s", initial_step_s);
  if (initial_step_s < 0.0) {
    throw InputError(fmt::format(
        "Dopri5Options::initial_step_s = {} s must be >= 0 (0 = automatic)", initial_step_s));
  }
  if (!(safety > 0.0 && safety < 1.0)) {
    throw InputError(
        fmt::format("Dopri5Options::safety = {} is outside the allowed range (0, 1)", safety));
  }
  if (!(min_factor > 0.0 && min_factor < 1.0)) {
    throw InputError(fmt::format(
        "Dopri5Options::min_factor = {} is outside the allowed range (0, 1)", min_factor));
  }
  if (!(max_factor > 1.0) || !std::isfinite(max_factor)) {
    throw InputError(
        fmt::format("Dopri5Options::max_factor = {} must be a finite number > 1", max_factor));
  }
}

}  // namespace aerolpv

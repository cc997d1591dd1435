// SPDX-License-Identifier: Apache-2.0
/// @file
/// Argument checks that throw `InputError` with the argument's name, its value
/// and the allowed range, so the user knows what to fix.
#pragma once

#include <cmath>
#include <string_view>

#include <fmt/format.h>

#include "aerolpv/core/error.h"

namespace aerolpv {

/// Throws InputError unless `value` is finite.
inline void require_finite(std::string_view name, double value) {
  if (!std::isfinite(value)) {
    throw InputError(fmt::format("{} = {} is not a finite number", name, value));
  }
}

/// Throws InputError unless `lo <= value <= hi` (and finite). `unit` is shown
/// after each number in the message.
inline void require_in_range(std::string_view name, double value, double lo, double hi,
                             std::string_view unit = "") {
  require_finite(name, value);
  if (value < lo || value > hi) {
    throw InputError(fmt::format("{} = {}{}{} is outside the allowed range [{}, {}]{}{}", name,
                                 value, unit.empty() ? "" : " ", unit, lo, hi,
                                 unit.empty() ? "" : " ", unit));
  }
}

/// Throws InputError unless `value > 0` (and finite).
inline void require_positive(std::string_view name, double value, std::string_view unit = "") {
  require_finite(name, value);
  if (!(value > 0.0)) {
    throw InputError(fmt::format("{} = {}{}{} must be positive", name, value,
                                 unit.empty() ? "" : " ", unit));
  }
}

}  // namespace aerolpv

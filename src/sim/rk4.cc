// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/sim/rk4.h"

#include "aerolpv/core/validate.h"

namespace aerolpv {

std::string_view to_string(Rk4Status status) { return enum_name(status); }

void Rk4Options::Validate() const { require_positive("Rk4Options::step_s", step_s, "s"); }

}  // namespace aerolpv

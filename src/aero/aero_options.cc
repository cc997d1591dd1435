// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/aero/aero_options.h"

#include <fmt/format.h>

#include "aerolpv/core/error.h"

namespace aerolpv {

std::string_view to_string(AeroModelKind kind) { return enum_name(kind); }

AeroModelKind parse_aero_model_kind(std::string_view text) { return parse_enum<AeroModelKind>(text); }

}  // namespace aerolpv

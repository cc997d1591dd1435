#include "aerolpv/aero/aero_options.h"

#include <fmt/format.h>

#include "aerolpv/core/error.h"

namespace aerolpv {

std::string_view to_string(AeroModelKind kind) {
  return kind == AeroModelKind::kReduced ? "reduced" : "complete";
}

AeroModelKind parse_aero_model_kind(std::string_view text) {
  if (text == "reduced") return AeroModelKind::kReduced;
  if (text == "complete") return AeroModelKind::kComplete;
  throw InputError(fmt::format("aero model '{}' is unknown (allowed: reduced, complete)", text));
}

}  // namespace aerolpv

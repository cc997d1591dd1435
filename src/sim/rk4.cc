#include "aerolpv/sim/rk4.h"

#include "aerolpv/core/validate.h"

namespace aerolpv {

std::string_view to_string(Rk4Status status) {
  switch (status) {
    case Rk4Status::kOk:
      return "ok";
    case Rk4Status::kNonFinite:
      return "non_finite";
  }
  return "unknown";
}

void Rk4Options::Validate() const { require_positive("Rk4Options::step_s", step_s, "s"); }

}  // namespace aerolpv

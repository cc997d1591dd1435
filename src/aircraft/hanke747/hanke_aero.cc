// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/aircraft/hanke747/hanke_aero.h"

#include <fmt/format.h>

#include "aerolpv/core/error.h"

namespace aerolpv {

const HankeAero& hanke_aero(const Aircraft& ac) {
  const auto* h = dynamic_cast<const HankeAero*>(ac.aero.get());
  if (h == nullptr) {
    throw InputError(fmt::format("{} is not the Hanke 747 (its aerodynamics: {}): the Hanke tables and their "
                                 "corrections do not apply",
                                 ac.params.name, ac.aero ? ac.aero->description() : std::string("none")));
  }
  return *h;
}

}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/linear/breakpoint_report.h"

#include <fmt/format.h>

#include "aerolpv/core/json_number.h"

namespace aerolpv {

std::string breakpoint_report(const std::vector<BreakpointHit>& hits) {
  if (hits.empty()) return "";
  std::string out = "  on a table breakpoint (the derivative there is one-sided):";
  for (size_t i = 0; i < hits.size(); ++i) {
    out += fmt::format("{} {} {} = {:.6g}", i == 0 ? "" : ",", hits[i].table, hits[i].axis, hits[i].value);
  }
  return out + "\n";
}

nlohmann::json breakpoints_json(const std::vector<BreakpointHit>& hits) {
  nlohmann::json out = nlohmann::json::array();
  for (const BreakpointHit& h : hits) {
    out.push_back({{"table", h.table}, {"axis", h.axis}, {"value", json_number(h.value)}});
  }
  return out;
}

}  // namespace aerolpv

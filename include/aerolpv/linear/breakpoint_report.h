// SPDX-License-Identifier: Apache-2.0
/// @file
/// How a linearisation says that it sits on a table breakpoint (tables/table.h,
/// `BreakpointHit`): a line for the text reports and an array for the JSON.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "aerolpv/tables/table.h"

namespace aerolpv {

/// `""` when `hits` is empty, else one line starting with two spaces:
/// `  on a table breakpoint (one-sided derivative): cd_mach mach = 0.8, ...`.
std::string breakpoint_report(const std::vector<BreakpointHit>& hits);

/// `[{"table": ..., "axis": ..., "value": ...}]` (empty array for none).
nlohmann::json breakpoints_json(const std::vector<BreakpointHit>& hits);

}  // namespace aerolpv

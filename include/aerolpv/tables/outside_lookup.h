// SPDX-License-Identifier: Apache-2.0
/// @file
/// The record of one table lookup outside the data: which table, which
/// variable (the axis name, which carries its unit: `alpha_w_deg`, `mach`,
/// JSBSim's `aero/alpha-rad`), the variable's value and the table's range on
/// that axis. A LookupCounter keeps the first one; a simulation, a trim and
/// a quasi-LPV grid report it (docs/validation.md, "Validity").
#pragma once

#include <limits>
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace aerolpv {

struct OutsideLookup {
  std::string table;     ///< table name (empty: no lookup left the data)
  std::string variable;  ///< axis name; empty when only the name is known (a grid, a trim)
  double value = std::numeric_limits<double>::quiet_NaN();  ///< the argument, in the axis' unit
  double lo = std::numeric_limits<double>::quiet_NaN();     ///< first breakpoint of that axis
  double hi = std::numeric_limits<double>::quiet_NaN();     ///< last breakpoint of that axis

  /// Whether a lookup was recorded.
  bool found() const { return !table.empty(); }
  /// `table cm_basic: alpha_w_deg = 27.1 outside [-4, 24]` (without the
  /// variable when it is not known: `table function-substitution grid`).
  std::string describe() const;
  /// `alpha_w_deg = 27.1 outside [-4, 24]`; "" when the variable is not known.
  std::string describe_variable() const;
  /// {"table", "variable", "value", "lo", "hi"}; unknown parts null (never NaN).
  nlohmann::json to_json() const;
};

}  // namespace aerolpv

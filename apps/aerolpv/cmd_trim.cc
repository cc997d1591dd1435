// SPDX-License-Identifier: Apache-2.0
// aerolpv trim: trim in any of the longitudinal modes and print the result.

#include <iostream>

#include <nlohmann/json.hpp>

#include "aerolpv/trim/trim_request.h"
#include "cli_common.h"
#include "trim_point_options.h"

namespace aerolpv::cli {

Command register_trim(CLI::App& app) {
  return register_trim_point_command(
      app, "trim", "Trim the aircraft (default: the paper's mode, level flight at given alpha, V, h)",
      "Print one JSON object instead of the report", [](const TrimPointCall& c) {
        const TrimResult r = trim(c.aircraft, c.aero, c.request);
        if (c.json) {
          nlohmann::json j = r.to_json();
          j["flight"] = flight_json(c.aircraft, c.aero, r);
          print_json_line(j);
        } else {
          std::cout << r.FullReport();
        }
        return 0;  // an unacceptable or unconverged trim is a result, reported in its fields
      });
}

}  // namespace aerolpv::cli

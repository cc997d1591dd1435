// SPDX-License-Identifier: Apache-2.0
// aerolpv derivatives: trim in any straight-flight mode and print the
// stability and control derivatives (linear/stability_derivatives.h).

#include <iostream>

#include <nlohmann/json.hpp>

#include "aerolpv/linear/stability_derivatives.h"
#include "cli_common.h"
#include "trim_point_options.h"

namespace aerolpv::cli {

Command register_derivatives(CLI::App& app) {
  return register_trim_point_command(
      app, "derivatives",
      "Trim (paper, conventional or climb) and print the stability and control derivatives: CL, CD, Cm "
      "(stability axes), Xu ... Mq (body and stability axes), four-state modes",
      "Print one JSON object", [](const TrimPointCall& c) {
        const StabilityDerivatives d = stability_derivatives_at_trim(c.aircraft, c.aero, c.request);
        if (c.json) {
          print_json_line(d.to_json());
        } else {
          std::cout << d.FullReport();
        }
        return 0;
      });
}

}  // namespace aerolpv::cli

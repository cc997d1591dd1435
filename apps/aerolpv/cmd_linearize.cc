// SPDX-License-Identifier: Apache-2.0
// aerolpv linearize: trim in any mode, linearise exactly (AD), report
// A, B, eigenvalues and the identified modes.

#include <iostream>

#include <nlohmann/json.hpp>

#include "aerolpv/linear/linearize.h"
#include "aerolpv/linear/stability_derivatives.h"
#include "cli_common.h"
#include "trim_point_options.h"

namespace aerolpv::cli {

Command register_linearize(CLI::App& app) {
  return register_trim_point_command(
      app, "linearize",
      "Trim (any mode; default: paper at alpha, V, h) and linearise: A (5x5), B (5x3), eigenvalues, modes",
      "Print one JSON object (A, B, states, inputs, eigenvalues, modes)", [](const TrimPointCall& c) {
        const LinearModel lin = linearize_at_trim(c.aircraft, c.aero, c.request);
        if (!c.json) {
          std::cout << lin.FullReport();
          return 0;
        }
        nlohmann::json j = lin.to_json();
        j["flight"] = flight_json(c.aircraft, c.aero, *lin.trim);
        // The four-state (alpha, q, V, theta) modes: A without the altitude, as
        // published data are (eigenvalues equal those of the u, w, q, theta form).
        const Eigen::Matrix4d a4 = lin.a.topLeftCorner<4, 4>();
        const FourStateModes m4 = analyze_four_state_modes(a4);
        nlohmann::json fs = {{"short_period", m4.short_period.to_json()}, {"phugoid", m4.phugoid.to_json()}};
        fs["short_period"].erase("participation");
        fs["phugoid"].erase("participation");
        j["four_state_modes"] = fs;
        print_json_line(j);
        return 0;
      });
}

}  // namespace aerolpv::cli

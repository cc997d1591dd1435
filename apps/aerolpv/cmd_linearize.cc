// aerolpv linearize: trim at (alpha, V, h), linearise exactly (AD), report
// A, B, eigenvalues and the identified modes.

#include <iostream>

#include <nlohmann/json.hpp>

#include "aerolpv/core/units.h"
#include "aerolpv/linear/linearize.h"
#include "cli_common.h"

namespace aerolpv::cli {

Command register_linearize(CLI::App& app) {
  struct Args {
    AircraftOptions aircraft;
    FlightPointOptions point;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "linearize", "Trim at (alpha, V, h) and linearise: A (5x5), B (5x3), eigenvalues, modes");
  args->aircraft.add_to(sub);
  args->point.add_to(sub, true);
  sub->add_flag("--json", args->json, "Print one JSON object (A, B, states, inputs, eigenvalues, modes)");
  auto run = [args]() {
    const auto ac = args->aircraft.load();
    const LinearModel lin = linearize_at_trim(*ac, args->aircraft.aero_options(),
                                              args->point.alpha_deg * units::kDegToRad,
                                              args->point.speed_m_s, args->point.altitude_m);
    if (args->json) {
      print_json_line(lin.to_json());
    } else {
      std::cout << lin.FullReport();
    }
    return 0;
  };
  return {sub, run};
}

}  // namespace aerolpv::cli

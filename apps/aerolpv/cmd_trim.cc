// aerolpv trim: trim at a flight point and print the controls.

#include <iostream>

#include <nlohmann/json.hpp>

#include "aerolpv/core/units.h"
#include "aerolpv/trim/trim.h"
#include "cli_common.h"

namespace aerolpv::cli {

Command register_trim(CLI::App& app) {
  struct Args {
    AircraftOptions aircraft;
    FlightPointOptions point;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "trim", "Trim in level flight at a given (alpha, V, h) (the paper's mode): solve elevator, stabilizer, thrust");
  args->aircraft.add_to(sub);
  args->point.add_to(sub, true);
  sub->add_flag("--json", args->json, "Print one JSON object instead of the report");
  auto run = [args]() {
    const auto ac = args->aircraft.load();
    const TrimResult r = trim_level_flight(*ac, args->aircraft.aero_options(),
                                           args->point.alpha_deg * units::kDegToRad,
                                           args->point.speed_m_s, args->point.altitude_m);
    if (args->json) {
      print_json_line(r.to_json().dump());
    } else {
      std::cout << r.FullReport();
    }
    return 0;  // an unacceptable trim is a result, reported in its fields
  };
  return {sub, run};
}

}  // namespace aerolpv::cli

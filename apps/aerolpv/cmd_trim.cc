// aerolpv trim: trim in any of the longitudinal modes and print the result.

#include <iostream>

#include <nlohmann/json.hpp>

#include "aerolpv/trim/trim_request.h"
#include "cli_common.h"
#include "trim_point_options.h"

namespace aerolpv::cli {

Command register_trim(CLI::App& app) {
  struct Args {
    AircraftOptions aircraft;
    TrimPointOptions point;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "trim", "Trim the aircraft (default: the paper's mode, level flight at given alpha, V, h)");
  args->aircraft.add_to(sub);
  args->point.add_to(sub, "trim");
  sub->add_flag("--json", args->json, "Print one JSON object instead of the report");
  auto run = [args]() {
    const TrimRequest req = args->point.to_request();
    const auto ac = args->aircraft.load();
    const AeroOptions aero = args->aircraft.aero_options();
    const TrimResult r = trim(*ac, aero, req);
    if (args->json) {
      nlohmann::json j = r.to_json();
      j["flight"] = flight_json(*ac, aero, r);
      print_json_line(j);
    } else {
      std::cout << r.FullReport();
    }
    return 0;  // an unacceptable or unconverged trim is a result, reported in its fields
  };
  return {sub, run};
}

}  // namespace aerolpv::cli

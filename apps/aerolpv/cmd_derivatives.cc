// aerolpv derivatives: trim in any straight-flight mode and print the
// stability and control derivatives (linear/stability_derivatives.h).

#include <iostream>

#include <nlohmann/json.hpp>

#include "aerolpv/linear/stability_derivatives.h"
#include "cli_common.h"
#include "trim_point_options.h"

namespace aerolpv::cli {

Command register_derivatives(CLI::App& app) {
  struct Args {
    AircraftOptions aircraft;
    TrimPointOptions point;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "derivatives",
      "Trim (paper, conventional or climb) and print the stability and control derivatives: CL, CD, Cm "
      "(stability axes), Xu ... Mq (body and stability axes), four-state modes");
  args->aircraft.add_to(sub);
  args->point.add_to(sub, "derivatives");
  sub->add_flag("--json", args->json, "Print one JSON object");
  auto run = [args]() {
    const TrimRequest req = args->point.to_request();
    const auto ac = args->aircraft.load();
    const AeroOptions aero = args->aircraft.aero_options();
    const StabilityDerivatives d = stability_derivatives_at_trim(*ac, aero, req);
    if (args->json) {
      print_json_line(d.to_json());
    } else {
      std::cout << d.FullReport();
    }
    return 0;
  };
  return {sub, run};
}

}  // namespace aerolpv::cli

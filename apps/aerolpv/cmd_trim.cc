// aerolpv trim: trim in any of the longitudinal modes and print the result.

#include <iostream>

#include <nlohmann/json.hpp>

#include "aerolpv/core/units.h"
#include "aerolpv/trim/trim_request.h"
#include "cli_common.h"

namespace aerolpv::cli {

Command register_trim(CLI::App& app) {
  struct Args {
    AircraftOptions aircraft;
    std::string mode = "paper";
    double alpha_deg = 2.29, speed_m_s = 203.0, altitude_m = 7000.0;
    double gamma_deg = 0.0, load_factor = 1.0;
    double pitch_rate_deg_s = 0.0;
    std::string fixed = "elevator";
    double fixed_deg = 0.0;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  std::string modes_help = "Trim mode:";
  for (const TrimModeInfo& m : trim_mode_infos()) {
    modes_help += "\n  " + std::string(m.name) + ": " + std::string(m.summary);
  }
  CLI::App* sub = app.add_subcommand(
      "trim", "Trim the aircraft (default: the paper's mode, level flight at given alpha, V, h)");
  args->aircraft.add_to(sub);
  sub->add_option("--mode", args->mode, modes_help)->capture_default_str();
  auto* alpha = sub->add_option("--alpha", args->alpha_deg, "Angle of attack, deg (paper mode)");
  sub->add_option("--speed", args->speed_m_s, "True airspeed, m/s")->required();
  sub->add_option("--altitude", args->altitude_m, "Altitude, m")->required();
  sub->add_option("--gamma", args->gamma_deg, "Flight-path angle, deg (conventional, climb, pull-up)");
  sub->add_option("--load-factor", args->load_factor, "Normal load factor n, g (pull-up)");
  auto* rate = sub->add_option("--pitch-rate", args->pitch_rate_deg_s,
                               "Pitch rate, deg/s (pull-up; instead of --load-factor)");
  sub->add_option("--fixed", args->fixed, "Pitch effector held fixed in alpha-free modes: elevator or stabilizer")
      ->check(CLI::IsMember({"elevator", "stabilizer"}));
  sub->add_option("--fixed-value", args->fixed_deg, "Value of the fixed effector, deg");
  sub->add_flag("--json", args->json, "Print one JSON object instead of the report");
  auto run = [args, alpha, rate]() {
    using units::kDegToRad;
    TrimRequest req;
    req.mode = parse_trim_mode(args->mode);
    if (req.mode == TrimMode::kPaper && alpha->count() == 0) {
      throw InputError("trim --mode paper needs --alpha (deg)");
    }
    req.alpha_rad = args->alpha_deg * kDegToRad;
    req.speed_m_s = args->speed_m_s;
    req.altitude_m = args->altitude_m;
    req.gamma_rad = args->gamma_deg * kDegToRad;
    req.load_factor = args->load_factor;
    if (rate->count() > 0) req.pitch_rate_rad_s = args->pitch_rate_deg_s * kDegToRad;
    req.fixed = parse_fixed_effector(args->fixed);
    req.fixed_value_rad = args->fixed_deg * kDegToRad;
    const auto ac = args->aircraft.load();
    const TrimResult r = trim(*ac, args->aircraft.aero_options(), req);
    if (args->json) {
      print_json_line(r.to_json());
    } else {
      std::cout << r.FullReport();
    }
    return 0;  // an unacceptable or unconverged trim is a result, reported in its fields
  };
  return {sub, run};
}

}  // namespace aerolpv::cli

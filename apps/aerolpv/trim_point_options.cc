// SPDX-License-Identifier: Apache-2.0
#include "trim_point_options.h"

#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "aerolpv/atmosphere/isa.h"
#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/core/json_number.h"
#include "aerolpv/core/validate.h"
#include "aerolpv/model/longitudinal_dynamics.h"

namespace aerolpv::cli {

void TrimPointOptions::add_to(CLI::App* app, const std::string& command) {
  command_ = command;
  std::string modes_help = "Trim mode:";
  for (const TrimModeInfo& m : trim_mode_infos()) {
    modes_help += "\n  " + std::string(m.name) + ": " + std::string(m.summary);
  }
  mode_ = app->add_option("--mode", mode, modes_help + "\n(an aircraft without a stabilizer: conventional)")
              ->capture_default_str();
  alpha_ = app->add_option("--alpha", alpha_deg, "Angle of attack, deg (paper and at-alpha modes)");
  speed_ = app->add_option("--speed", speed_m_s, "True airspeed, m/s (or --mach)");
  mach_ = app->add_option("--mach", mach, "Mach number, ISA speed of sound at --altitude (instead of --speed)");
  app->add_option("--altitude", altitude_m, "Altitude, m")->required();
  app->add_option("--gamma", gamma_deg, "Flight-path angle, deg (conventional, climb, pull-up)");
  app->add_option("--load-factor", load_factor, "Normal load factor n, g (pull-up)");
  rate_ = app->add_option("--pitch-rate", pitch_rate_deg_s, "Pitch rate, deg/s (pull-up; instead of --load-factor)");
  fixed_ = app->add_option("--fixed", fixed,
                           "Pitch effector held fixed in alpha-free modes: elevator or stabilizer (an aircraft "
                           "without a stabilizer: stabilizer)")
               ->check(CLI::IsMember(enum_name_list<FixedEffector>()));
  app->add_option("--fixed-value", fixed_deg, "Value of the fixed effector, deg");
}

TrimRequest TrimPointOptions::to_request(const Aircraft& aircraft) const {
  using units::kDegToRad;
  TrimRequest req;
  const bool no_stabilizer = !aircraft.effectors.stabilizer;
  req.mode = no_stabilizer && mode_->count() == 0 ? TrimMode::kConventional : parse_trim_mode(mode);
  if ((req.mode == TrimMode::kPaper || req.mode == TrimMode::kAtAlpha) && alpha_->count() == 0) {
    throw InputError(fmt::format("{} --mode {} needs --alpha (deg)", command_, to_string(req.mode)));
  }
  const bool has_speed = speed_->count() > 0, has_mach = mach_->count() > 0;
  if (has_speed == has_mach) {
    throw InputError(fmt::format("{} needs exactly one of --speed (m/s) and --mach", command_));
  }
  req.altitude_m = altitude_m;
  if (has_mach) {
    require_finite("--mach", mach);
    require_positive("--mach", mach, "");
    require_finite("--altitude", altitude_m);
    require_in_range("--altitude", altitude_m, -1000.0, 32000.0, "m");
    req.speed_m_s = mach * isa(altitude_m).speed_of_sound_m_s;
  } else {
    req.speed_m_s = speed_m_s;
  }
  req.alpha_rad = alpha_deg * kDegToRad;
  req.gamma_rad = gamma_deg * kDegToRad;
  req.load_factor = load_factor;
  if (rate_->count() > 0) req.pitch_rate_rad_s = pitch_rate_deg_s * kDegToRad;
  const bool holds_stabilizer = no_stabilizer || req.mode == TrimMode::kAtAlpha;
  req.fixed = holds_stabilizer && fixed_->count() == 0 ? FixedEffector::kStabilizer : parse_fixed_effector(fixed);
  req.fixed_value_rad = fixed_deg * kDegToRad;
  return req;
}

nlohmann::json flight_json(const Aircraft& ac, const AeroOptions& aero, const TrimResult& t) {
  FlightQuantities<double> fq;
  longitudinal_derivatives<double>(ac, aero, t.state.to_vector(), t.controls.to_vector(), nullptr, &fq);
  return {{"mach", json_number(fq.mach)},          {"dynamic_pressure_pa", json_number(fq.dynamic_pressure_pa)},
          {"CL", json_number(fq.cl)},              {"CD", json_number(fq.cd)},
          {"Cm", json_number(fq.cm)},              {"load_factor", json_number(fq.load_factor)}};
}

Command register_trim_point_command(CLI::App& app, const std::string& name, const std::string& description,
                                    const std::string& json_help, std::function<int(const TrimPointCall&)> body) {
  struct Args {
    AircraftOptions aircraft;
    TrimPointOptions point;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(name, description);
  args->aircraft.add_to(sub);
  args->point.add_to(sub, name);
  sub->add_flag("--json", args->json, json_help);
  auto run = [args, body = std::move(body)]() {
    const auto ac = args->aircraft.load();
    const TrimRequest req = args->point.to_request(*ac);
    const AeroOptions aero = args->aircraft.aero_options();
    return body(TrimPointCall{*ac, aero, req, args->json});
  };
  return {sub, run};
}

}  // namespace aerolpv::cli

// SPDX-License-Identifier: Apache-2.0
/// @file
/// The command-line options that say where to trim (any trim mode, speed or
/// Mach), shared by `trim`, `linearize` and `derivatives`.
#pragma once

#include <functional>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json_fwd.hpp>

#include "aerolpv/trim/paper_point.h"
#include "aerolpv/trim/trim_request.h"
#include "cli_common.h"

namespace aerolpv::cli {

/// `--mode --alpha --speed | --mach --altitude --gamma --load-factor
/// --pitch-rate --fixed --fixed-value`, in user units (deg, m/s, m).
struct TrimPointOptions {
  std::string mode = "paper";
  double alpha_deg = PaperPoint::kAlphaDeg;
  double speed_m_s = PaperPoint::kSpeed_m_s;
  double mach = 0.0;
  double altitude_m = PaperPoint::kAltitude_m;
  double gamma_deg = 0.0;
  double load_factor = 1.0;
  double pitch_rate_deg_s = 0.0;
  std::string fixed = "elevator";
  double fixed_deg = 0.0;

  /// Adds the options to `app`; `command` names the command in error messages.
  void add_to(CLI::App* app, const std::string& command);
  /// The request in SI for `aircraft`. An aircraft without a stabilizer
  /// (an imported one, usually) defaults to the conventional trim with the
  /// stabilizer held, so the elevator trims. @throws InputError (paper mode
  /// without --alpha, neither or both of --speed and --mach, invalid values).
  TrimRequest to_request(const Aircraft& aircraft) const;

 private:
  std::string command_;
  CLI::Option* mode_ = nullptr;
  CLI::Option* fixed_ = nullptr;
  CLI::Option* alpha_ = nullptr;
  CLI::Option* speed_ = nullptr;
  CLI::Option* mach_ = nullptr;
  CLI::Option* rate_ = nullptr;
};

/// What a trim-point command is given: the aircraft, its aerodynamics, where
/// to trim and whether to print JSON.
struct TrimPointCall {
  const Aircraft& aircraft;
  const AeroOptions& aero;
  const TrimRequest& request;
  bool json;
};

/// Registers a command that takes the aircraft options, the trim point and
/// `--json` (`trim`, `linearize`, `derivatives`): the options are parsed and
/// the aircraft loaded once here, then `body` runs and returns the exit code.
Command register_trim_point_command(CLI::App& app, const std::string& name, const std::string& description,
                                    const std::string& json_help, std::function<int(const TrimPointCall&)> body);

/// `{"mach", "dynamic_pressure_pa", "CL", "CD", "Cm", "load_factor"}` of the
/// model at a trim (Cm about the cg, without thrust), for the `trim` and
/// `linearize` JSON.
nlohmann::json flight_json(const Aircraft& ac, const AeroOptions& aero, const TrimResult& t);

}  // namespace aerolpv::cli

// SPDX-License-Identifier: Apache-2.0
/// @file
/// One entry point for every trim mode, for the command line and Python: a
/// `TrimRequest` (the mode and its flight condition) in, a `TrimResult` out,
/// plus the parsers and help texts of the mode and effector names.
///
/// Units: SI and radians in the request; the CLI converts its degrees at the
/// boundary (`--alpha 2.29` -> `alpha_rad = 2.29 * kDegToRad`).
#pragma once

#include <array>
#include <optional>
#include <string_view>

#include "aerolpv/trim/trim.h"

namespace aerolpv {

/// What to trim. Which fields are used depends on the mode (see
/// trim_mode_infos()); unused fields are ignored.
struct TrimRequest {
  TrimMode mode = TrimMode::kPaper;
  double alpha_rad = 0.0;         ///< paper: given angle of attack, rad
  double speed_m_s = 0.0;         ///< all modes: true airspeed, m/s
  double altitude_m = 0.0;        ///< all modes: altitude, m
  double gamma_rad = 0.0;         ///< conventional, climb, pull-up: flight-path angle, rad
  double load_factor = 1.0;       ///< pull-up: normal load factor n, g
  /// pull-up: pitch rate, rad/s; when set it is used instead of load_factor
  /// (n = cos gamma + q V / g).
  std::optional<double> pitch_rate_rad_s;
  FixedEffector fixed = FixedEffector::kElevator;  ///< alpha-free modes: the effector held fixed
  double fixed_value_rad = 0.0;   ///< alpha-free modes: its value, rad
};

/// Solves `request` with the function of its mode: trim_level_flight,
/// trim_conventional, trim_climb or trim_pull_up.
/// @throws InputError for invalid arguments (see the mode's function);
/// non-convergence and limit violations are reported in the result.
TrimResult trim(const Aircraft& ac, const AeroOptions& aero, const TrimRequest& request,
                const TrimOptions& options = {});

/// Parses a mode name: `paper` (also `level-at-alpha`), `conventional` (also
/// `level`), `climb` (also `descent`), `pull-up` (also `pullup`,
/// `push-over`, `pushover`). Case-sensitive.
/// @throws InputError listing the allowed names.
TrimMode parse_trim_mode(std::string_view name);

/// Parses `elevator` or `stabilizer`. @throws InputError otherwise.
FixedEffector parse_fixed_effector(std::string_view name);

/// A CLI-ready description of one mode.
struct TrimModeInfo {
  TrimMode mode;
  std::string_view name;      ///< the canonical name parse_trim_mode accepts
  std::string_view summary;   ///< one line for `--help`
  std::string_view given;     ///< the request fields the mode uses
  std::string_view solved;    ///< what it solves for
};

/// The five modes in TrimMode order.
const std::array<TrimModeInfo, 5>& trim_mode_infos();

/// The description of `mode`.
const TrimModeInfo& trim_mode_info(TrimMode mode);

}  // namespace aerolpv

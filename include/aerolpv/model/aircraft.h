// SPDX-License-Identifier: Apache-2.0
/// @file
/// The immutable description of one aircraft, for any aircraft: constants
/// (geometry, mass, propulsion, limits), its effectors, and its aerodynamic
/// and engine models behind the generic interfaces of aero/aero_model.h.
/// Loaded once (the Hanke 747 by aircraft/aircraft_loader.h, a JSBSim file by
/// aircraft/jsbsim_loader.h) and shared read-only by every evaluation and
/// thread. Everything here is in SI units and radians.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "aerolpv/aero/aero_model.h"

namespace aerolpv {

/// Geometry, mass and propulsion constants, SI.
struct AircraftParams {
  std::string name;
  double wing_area_m2 = 0.0;          ///< reference area S
  double mean_chord_m = 0.0;          ///< mean aerodynamic chord cbar
  double span_m = 0.0;
  double alpha_w_offset_rad = 0.0;    ///< alpha_w = alpha + offset (wing design plane)
  double moment_reference_mac = 0.25; ///< reference point of the Cm tables, fraction of MAC

  double mass_kg = 0.0;
  double iyy_kg_m2 = 0.0;             ///< pitch moment of inertia, body axes
  double xcg_mac = 0.25;              ///< cg position, fraction of MAC aft of the leading edge

  int engines = 4;
  double thrust_arm_m = 0.0;          ///< thrust line below the cg (nose-up moment for + thrust)
  double thrust_inclination_rad = 0.0;  ///< thrust line tilted nose-up from the body x axis
  double sls_thrust_per_engine_n = 0.0; ///< sea-level static rated thrust, per engine
  /// The aerodynamic moment reference point below the cg (body z, m). The
  /// fore-aft offset is `(xcg_mac - moment_reference_mac) * mean_chord_m`;
  /// zero for the Hanke 747, whose reference is on the cg's waterline.
  double moment_reference_below_cg_m = 0.0;
};

/// Which control effectors the aircraft has. Every aircraft has an elevator
/// and thrust; the stabilizer (pitch trim surface) is optional, and without
/// it the stabilizer input must stay zero.
struct AircraftEffectors {
  bool stabilizer = true;
};

/// Control and envelope limits, SI.
struct AircraftLimits {
  double elevator_min_rad = 0.0, elevator_max_rad = 0.0;
  double stabilizer_min_rad = 0.0, stabilizer_max_rad = 0.0;
  double alpha_min_rad = 0.0, alpha_max_rad = 0.0;  ///< range of the aero data
  double altitude_min_m = 0.0, altitude_max_m = 0.0;
  double mach_min = 0.0, mach_max = 0.0;
};

/// One aircraft: constants, limits, effectors and its models. Immutable after
/// loading.
struct Aircraft {
  AircraftParams params;
  AircraftLimits limits;
  std::string data_dir;  ///< where it was loaded from
  AircraftEffectors effectors;
  /// The aerodynamic coefficients (never null for a loaded aircraft).
  std::shared_ptr<const AeroModel> aero;
  /// The engines' thrust limits (never null for a loaded aircraft).
  std::shared_ptr<const PropulsionModel> propulsion;
  /// What the importer fixed (configuration, properties given a value) and
  /// noticed (lateral coefficients that do not vanish), one line each.
  std::vector<std::string> import_notes;
};

}  // namespace aerolpv

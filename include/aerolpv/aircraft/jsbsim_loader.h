// SPDX-License-Identifier: Apache-2.0
/// @file
/// Loading an aircraft from its JSBSim definition (the `aircraft/NAME/NAME.xml`
/// layout, with its engines in `Engines/`, `engine/` or the repository's
/// `engine/` folder) for the longitudinal rigid-body model: metrics, mass and
/// balance (empty weight, point masses, fuel), the aerodynamic functions and
/// axes compiled into one expression graph (expr/expression_aero.h), and the
/// turbine engines' idle and maximum thrust.
///
/// The aircraft flies in a fixed configuration the user chooses (flaps, gear,
/// speed brake, spoilers, fuel, and the value of any other property the
/// functions read); every property the functions read is either a flight
/// variable, a metric, part of the configuration or an error naming the file
/// and line. The supported subset and the property mapping: docs/aircraft.md.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "aerolpv/expr/expression_aero.h"
#include "aerolpv/model/aircraft.h"

namespace aerolpv {

/// The fixed configuration an imported aircraft flies in.
struct JsbsimConfiguration {
  double flap_norm = 0.0;        ///< fcs/flap-pos-norm (0 = retracted)
  double flap_deg = 0.0;         ///< fcs/flap-pos-deg
  double gear_norm = 0.0;        ///< gear/gear-pos-norm (0 = up)
  double speedbrake_norm = 0.0;  ///< fcs/speedbrake-pos-norm
  double spoiler_norm = 0.0;     ///< fcs/spoiler-pos-norm
  /// Fuel in every tank as a fraction of its capacity; unset: the contents
  /// the file gives.
  std::optional<double> fuel_fraction;
  /// Height of the wing above the ground over the span (aero/h_b-mac-ft and
  /// aero/h_b-cg-ft): the default is far out of ground effect.
  double height_over_span = 100.0;
  /// The value of any other property the functions read (JSBSim names and
  /// units), e.g. {"fcs/mach-hold-norm", 0}.
  std::map<std::string, double> properties;
};

/// Loads the aircraft at `path`: an XML file, or a directory holding
/// `NAME.xml` where NAME is the directory's name.
/// @throws DataError naming the file, the line and the element of the first
/// problem (malformed XML, a missing engine file, an unknown element or
/// property, a cyclic function reference, a bad table, a bad unit).
Aircraft load_jsbsim_aircraft(const std::filesystem::path& path, const JsbsimConfiguration& configuration = {});

/// Whether `path` names a JSBSim aircraft (an .xml file, or a directory with
/// NAME/NAME.xml) rather than an aerolpv data directory (aircraft.json).
bool is_jsbsim_aircraft_path(const std::filesystem::path& path);

/// The expression-graph aerodynamics of an imported aircraft, or null when
/// `ac`'s aerodynamics are not an expression graph (the Hanke 747).
inline const ExpressionAero* expression_aero_of(const Aircraft& ac) {
  return dynamic_cast<const ExpressionAero*>(ac.aero.get());
}

}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
// Internal to the JSBSim importer: JSBSim's standard properties as nodes of
// the flight variables (expr/expression_aero.h), the metrics and the fixed
// configuration. docs/aircraft.md has the table.
#pragma once

#include <optional>
#include <string>

#include "aerolpv/aircraft/jsbsim_loader.h"
#include "aerolpv/expr/graph_builder.h"

namespace aerolpv::jsbsim {

/// What the property mapping needs besides the flight variables, SI.
struct Metrics {
  double wing_area_m2 = 0.0;
  double span_m = 0.0;
  double chord_m = 0.0;
  double wing_incidence_rad = 0.0;
  double htail_area_m2 = 0.0, htail_arm_m = 0.0;
  double vtail_area_m2 = 0.0, vtail_arm_m = 0.0;
  /// The elevator's range (fcs/elevator-pos-rad), rad, for the normalised position.
  double elevator_min_rad = 0.0, elevator_max_rad = 0.0;
};

/// How a property was mapped, for the import notes.
enum class PropertyKind { kFlightVariable, kMetric, kConfiguration, kUserValue };

struct MappedProperty {
  int node;
  PropertyKind kind;
  double value = 0.0;  ///< for metrics, configuration items and user values
};

/// The node of standard property `name`, or nothing when it is not one.
std::optional<MappedProperty> standard_property(expr::GraphBuilder& b, const std::string& name, const Metrics& m,
                                                const JsbsimConfiguration& config);

}  // namespace aerolpv::jsbsim

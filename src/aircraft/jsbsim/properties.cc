// SPDX-License-Identifier: Apache-2.0
#include "properties.h"

#include <functional>
#include <map>

#include "aerolpv/expr/expression_aero.h"
#include "aerolpv/core/units.h"

namespace aerolpv::jsbsim {
namespace {

using expr::GraphBuilder;
using expr::Op;

constexpr double kPsfToPa = units::kLbfToN / units::kFt2ToM2;
constexpr double kSlugToKg = units::kLbfToN / units::kFtToM;
constexpr double kSlugFt3ToKgM3 = kSlugToKg / (units::kFtToM * units::kFtToM * units::kFtToM);

int var(GraphBuilder& b, AeroVariable v) { return b.variable(kAeroVariableNames[static_cast<size_t>(v)]); }
int times(GraphBuilder& b, int x, double c) { return b.op(Op::kProduct, {x, b.constant(c)}); }

/// Properties that are functions of the flight variables.
int flight_property(GraphBuilder& b, const std::string& name, const Metrics& m) {
  using V = AeroVariable;
  if (name == "aero/alpha-rad") return var(b, V::kAlphaRad);
  if (name == "aero/alpha-deg") return times(b, var(b, V::kAlphaRad), units::kRadToDeg);
  if (name == "aero/alpha-wing-rad") return b.op(Op::kSum, {var(b, V::kAlphaRad), b.constant(m.wing_incidence_rad)});
  if (name == "aero/alpha-wing-deg") {
    return times(b, b.op(Op::kSum, {var(b, V::kAlphaRad), b.constant(m.wing_incidence_rad)}), units::kRadToDeg);
  }
  if (name == "aero/alphadot-rad_sec") return var(b, V::kAlphaDotRadS);
  if (name == "aero/alphadot-deg_sec") return times(b, var(b, V::kAlphaDotRadS), units::kRadToDeg);
  if (name == "aero/qbar-psf" || name == "aero/qbarUW-psf" || name == "aero/qbarUV-psf") {
    return times(b, var(b, V::kDynamicPressurePa), 1.0 / kPsfToPa);
  }
  if (name == "aero/ci2vel") {
    return b.op(Op::kQuotient, {b.constant(0.5 * m.chord_m), var(b, V::kSpeedMS)});
  }
  if (name == "aero/bi2vel") {
    return b.op(Op::kQuotient, {b.constant(0.5 * m.span_m), var(b, V::kSpeedMS)});
  }
  if (name == "aero/cl-squared") return b.op(Op::kProduct, {var(b, V::kLiftCoefficient), var(b, V::kLiftCoefficient)});
  if (name == "velocities/mach") return var(b, V::kMach);
  if (name == "velocities/vt-fps") return times(b, var(b, V::kSpeedMS), units::kMToFt);
  if (name == "velocities/vt-mps") return var(b, V::kSpeedMS);
  if (name == "velocities/u-aero-fps") {
    return b.op(Op::kProduct, {var(b, V::kSpeedMS), b.op(Op::kCos, {var(b, V::kAlphaRad)}), b.constant(units::kMToFt)});
  }
  if (name == "velocities/w-aero-fps") {
    return b.op(Op::kProduct, {var(b, V::kSpeedMS), b.op(Op::kSin, {var(b, V::kAlphaRad)}), b.constant(units::kMToFt)});
  }
  if (name == "velocities/ve-kts" || name == "velocities/ve-fps") {
    // Equivalent airspeed: V sqrt(rho / rho_0).
    const int ratio = b.op(Op::kQuotient, {var(b, V::kDensityKgM3), b.constant(1.225)});
    const int ve = b.op(Op::kProduct, {var(b, V::kSpeedMS), b.op(Op::kSqrt, {ratio})});
    return times(b, ve, name == "velocities/ve-kts" ? units::kMsToKt : units::kMToFt);
  }
  if (name == "velocities/q-aero-rad_sec" || name == "velocities/q-rad_sec") return var(b, V::kPitchRateRadS);
  if (name == "atmosphere/rho-slugs_ft3") return times(b, var(b, V::kDensityKgM3), 1.0 / kSlugFt3ToKgM3);
  if (name == "atmosphere/sigma") return times(b, var(b, V::kDensityKgM3), 1.0 / 1.225);
  // A standard day: the density altitude is the altitude.
  if (name == "atmosphere/density-altitude" || name == "position/h-sl-ft" || name == "position/h-agl-ft") {
    return times(b, var(b, V::kAltitudeM), units::kMToFt);
  }
  if (name == "position/h-sl-meters" || name == "position/h-agl-m") return var(b, V::kAltitudeM);
  if (name == "fcs/elevator-pos-rad") return var(b, V::kElevatorRad);
  if (name == "fcs/elevator-pos-deg") return times(b, var(b, V::kElevatorRad), units::kRadToDeg);
  if (name == "fcs/elevator-pos-norm") {
    // JSBSim's aerosurface_scale: each side of zero scaled to its end of the range.
    const int e = var(b, V::kElevatorRad);
    const int up = b.op(Op::kQuotient, {e, b.constant(m.elevator_max_rad)});
    const int down = b.op(Op::kQuotient, {b.op(Op::kNegate, {e}), b.constant(m.elevator_min_rad)});
    return b.op(Op::kIfThen, {b.op(Op::kGreaterEqual, {e, b.constant(0.0)}), up, down});
  }
  if (name == "fcs/mag-elevator-pos-rad") return b.op(Op::kAbs, {var(b, V::kElevatorRad)});
  if (name == "aero/qbar-area") {
    return times(b, var(b, V::kDynamicPressurePa), m.wing_area_m2 / units::kLbfToN);
  }
  if (name == "fcs/stabilizer-pos-rad") return var(b, V::kStabilizerRad);
  if (name == "fcs/stabilizer-pos-deg") return times(b, var(b, V::kStabilizerRad), units::kRadToDeg);
  return -1;
}

/// Properties that are constants of the geometry.
std::optional<double> metric(const std::string& name, const Metrics& m) {
  const double s_ft2 = m.wing_area_m2 / units::kFt2ToM2;
  const double c_ft = m.chord_m * units::kMToFt;
  if (name == "metrics/Sw-sqft") return s_ft2;
  if (name == "metrics/bw-ft") return m.span_m * units::kMToFt;
  if (name == "metrics/cbarw-ft") return c_ft;
  if (name == "metrics/iw-rad") return m.wing_incidence_rad;
  if (name == "metrics/iw-deg") return m.wing_incidence_rad * units::kRadToDeg;
  if (name == "metrics/Sh-sqft") return m.htail_area_m2 / units::kFt2ToM2;
  if (name == "metrics/lh-ft") return m.htail_arm_m * units::kMToFt;
  if (name == "metrics/Sv-sqft") return m.vtail_area_m2 / units::kFt2ToM2;
  if (name == "metrics/lv-ft") return m.vtail_arm_m * units::kMToFt;
  if (name == "metrics/lh-norm") return m.htail_arm_m / m.chord_m;
  if (name == "metrics/lv-norm") return m.vtail_arm_m / m.span_m;
  if (name == "metrics/vbarh-norm") return m.htail_area_m2 * m.htail_arm_m / (m.wing_area_m2 * m.chord_m);
  if (name == "metrics/vbarv-norm") return m.vtail_area_m2 * m.vtail_arm_m / (m.wing_area_m2 * m.span_m);
  return std::nullopt;
}

/// Properties the configuration fixes, and the lateral state (zero in the
/// longitudinal model).
std::optional<double> configuration(const std::string& name, const JsbsimConfiguration& c) {
  if (name == "fcs/flap-pos-norm") return c.flap_norm;
  if (name == "fcs/flap-pos-deg") return c.flap_deg;
  if (name == "gear/gear-pos-norm") return c.gear_norm;
  if (name == "fcs/speedbrake-pos-norm") return c.speedbrake_norm;
  // The angle of a retracted speed brake; an extended one's angle is the
  // aircraft's, given with --set.
  if ((name == "fcs/speedbrake-pos-rad" || name == "fcs/speedbrake-pos-deg") && c.speedbrake_norm == 0.0) return 0.0;
  if (name == "fcs/spoiler-pos-norm") return c.spoiler_norm;
  if (name == "aero/h_b-mac-ft" || name == "aero/h_b-cg-ft") return c.height_over_span;
  if (name == "aero/stall-hyst-norm") return 0.0;
  static const char* const kLateralZero[] = {
      "aero/beta-rad", "aero/beta-deg", "aero/mag-beta-rad", "aero/mag-beta-deg", "aero/betadot-rad_sec",
      "aero/betadot-deg_sec", "velocities/p-aero-rad_sec", "velocities/r-aero-rad_sec", "velocities/p-rad_sec",
      "velocities/r-rad_sec", "velocities/v-aero-fps", "fcs/aileron-pos-rad", "fcs/aileron-pos-deg",
      "fcs/aileron-pos-norm", "fcs/left-aileron-pos-rad", "fcs/left-aileron-pos-deg", "fcs/left-aileron-pos-norm",
      "fcs/right-aileron-pos-rad", "fcs/right-aileron-pos-deg", "fcs/right-aileron-pos-norm", "fcs/rudder-pos-rad",
      "fcs/rudder-pos-deg", "fcs/rudder-pos-norm"};
  for (const char* z : kLateralZero) {
    if (name == z) return 0.0;
  }
  return std::nullopt;
}

}  // namespace

std::optional<MappedProperty> standard_property(GraphBuilder& b, const std::string& name, const Metrics& m,
                                                const JsbsimConfiguration& config) {
  if (const auto it = config.properties.find(name); it != config.properties.end()) {
    return MappedProperty{b.constant(it->second), PropertyKind::kUserValue, it->second};
  }
  if (const int node = flight_property(b, name, m); node >= 0) return MappedProperty{node, PropertyKind::kFlightVariable};
  if (const auto v = metric(name, m)) return MappedProperty{b.constant(*v), PropertyKind::kMetric, *v};
  if (const auto v = configuration(name, config)) {
    return MappedProperty{b.constant(*v), PropertyKind::kConfiguration, *v};
  }
  return std::nullopt;
}

}  // namespace aerolpv::jsbsim

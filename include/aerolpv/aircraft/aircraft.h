// SPDX-License-Identifier: Apache-2.0
/// @file
/// The immutable description of one aircraft: constants (geometry, mass,
/// propulsion, limits) and aerodynamic tables, loaded once from the data files
/// (see aircraft_loader.h) and shared read-only by every evaluation and thread.
///
/// Everything here is in SI units and radians except the tables, which keep
/// their source units (angles in deg, altitude in ft, control derivatives per
/// deg) and are converted where they are looked up (aero/).
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "aerolpv/expr/expression_aero.h"
#include "aerolpv/tables/table.h"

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

/// Idle and maximum thrust per engine as an expression graph of `mach` and
/// `altitude_m` (an imported engine deck), outputs `idle_n` and `max_n`.
struct ThrustGraph {
  expr::Graph graph;
  /// The breakpoint range of each table variable (JSBSim property names).
  std::map<std::string, std::pair<double, double>> ranges;
};

/// Control and envelope limits, SI.
struct AircraftLimits {
  double elevator_min_rad = 0.0, elevator_max_rad = 0.0;
  double stabilizer_min_rad = 0.0, stabilizer_max_rad = 0.0;
  double alpha_min_rad = 0.0, alpha_max_rad = 0.0;  ///< range of the aero data
  double altitude_min_m = 0.0, altitude_max_m = 0.0;
  double mach_min = 0.0, mach_max = 0.0;
};

/// The aerodynamic and engine tables (Hanke CR-114494 build-up, flaps up,
/// gear up). Names follow the paper's terms; see docs/model.md.
struct AeroTables {
  // Reduced model (paper eqs. 23-26) and pitch damping of eq. (22).
  Table2D cl_basic;              ///< CL_basic(alpha_w_deg, mach)
  Table2D cl_q;                  ///< dCL/dqhat (mach, alt_ft), per rad
  Table1D cl_q_cg_factor;        ///< cg factor on cl_q (xcg_pct_mac)
  Table2D cl_elevator_inboard;   ///< dCL/d(delta_EI) (mach, alt_ft), per deg
  Table2D cl_elevator_outboard;  ///< dCL/d(delta_EO) (mach, alt_ft), per deg
  Table2D k_alpha;               ///< K_alpha(alpha_w_deg, flap_deg), used at flap 0
  Table2D cd_mach;               ///< CD(CL_star, mach)
  Table2D cm_basic;              ///< Cm_basic(alpha_w_deg, flap_deg), used at flap 0
  Table2D cm_q;                  ///< dCm/dqhat (mach, alt_ft), per rad
  Table2D cm_stabilizer;         ///< dCm/dsigma (alt_ft, mach), per deg
  Table2D cm_elevator_inboard;   ///< dCm/d(delta_EI) (alt_ft, mach), per deg
  Table2D cm_elevator_outboard;  ///< dCm/d(delta_EO) (alt_ft, mach), per deg
  Table2D cm_alphadot;           ///< dCm/d(alphadot cbar/2V) (mach, alt_ft), per rad
  Table1D cm_alphadot_cg_factor; ///< cg factor on cm_alphadot (xcg_pct_mac)
  // Complete model only.
  Table1D cl_alphadot;           ///< dCL/d(alphadot cbar/2V) (mach), per rad
  Table2D cl_aeroelastic;        ///< dCL (mach, alt_ft)
  Table2D cl_alpha_aeroelastic;  ///< dCL per deg alpha_w (mach, alt_ft)
  Table2D cm_aeroelastic;        ///< dCm (mach, alt_ft)
  Table2D cm_alpha_aeroelastic;  ///< dCm per deg alpha_w (mach, alt_ft)
  Table2D cl_nz;                 ///< dCL per g (mach, alt_ft)
  Table2D cm_nz;                 ///< dCm per g (alt_ft, mach)
  Table2D cl_stabilizer;         ///< dCL/dsigma (mach, alt_ft), per deg
  Table2D cd_stabilizer;         ///< dCD/dsigma (alpha_w_deg, flap_deg), per deg, used at flap 0
  // Engine.
  Table2D max_thrust_fraction;   ///< max thrust / SLS rating (mach, alt_ft)
  Table2D idle_thrust_fraction;  ///< idle thrust / SLS rating (mach, alt_ft)
  // Optional corrections fitted to CR-2144 (see docs/data.md).
  std::optional<Table2D> cd_cruise_correction;  ///< dCD(CL_star, mach)
  std::optional<Table2D> cm_mach_correction;    ///< dCm(alpha_w_deg, mach)
  std::optional<Table2D> cm_mach_slope_correction;  ///< dCm(mach, alt_ft): CR-2144 Cm_M (issue 14)
};

/// One aircraft: constants, limits and its aerodynamic and engine model,
/// either the Hanke tables (`tables`) or compiled expression graphs
/// (`expression_aero`, `thrust`, set by an importer such as
/// aircraft/jsbsim_loader.h). Immutable after loading.
struct Aircraft {
  AircraftParams params;
  AircraftLimits limits;
  AeroTables tables;
  std::string data_dir;  ///< where it was loaded from
  AircraftEffectors effectors;
  /// Set for an aircraft defined by expression graphs; `tables` is then unused.
  std::shared_ptr<const ExpressionAero> expression_aero;
  std::shared_ptr<const ThrustGraph> thrust;
  /// What the importer fixed (configuration, properties given a value) and
  /// noticed (lateral coefficients that do not vanish), one line each.
  std::vector<std::string> import_notes;
};

}  // namespace aerolpv

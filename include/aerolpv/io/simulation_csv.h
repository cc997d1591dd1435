// SPDX-License-Identifier: Apache-2.0
/// @file
/// The CSV form of a simulation: one row per output sample with the five
/// states, the absolute inputs and derived quantities, in user units (deg,
/// deg/s) with the unit in every column name.
///
/// Columns: time_s, alpha_deg, q_deg_s, speed_m_s, theta_deg, altitude_m,
/// elevator_deg, stabilizer_deg, thrust_n, mach, dynamic_pressure_pa, cl, cd,
/// cm, load_factor, gamma_deg. The derived quantities come from the nonlinear
/// model evaluated at the sample's state and input, whichever model was
/// simulated, so columns mean the same thing for every model.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "aerolpv/aero/aero_options.h"
#include "aerolpv/model/aircraft.h"
#include "aerolpv/sim/simulator.h"

namespace aerolpv {

/// The column names, in order.
const std::vector<std::string>& simulation_csv_columns();

/// Writes the header and one row per sample (full double precision).
void write_simulation_csv(const Aircraft& ac, const AeroOptions& aero,
                          const SimulationResult& result, std::ostream& out);

}  // namespace aerolpv

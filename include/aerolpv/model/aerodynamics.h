// SPDX-License-Identifier: Apache-2.0
/// @file
/// The aerodynamic coefficients of any aircraft at a flight condition: the
/// calls the equations of motion, trim and the quasi-LPV builders make, into
/// the aircraft's AeroModel (aero/aero_model.h, which describes the split of
/// lift and moment and the units) and PropulsionModel.
#pragma once

#include "aerolpv/aero/aero_model.h"
#include "aerolpv/model/aircraft.h"

namespace aerolpv {

/// Lift and moment terms at `c`. Lookups outside a table's range are held at
/// the end value and counted in `counter` (if given).
template <class T>
AeroTerms<T> aero_terms(const Aircraft& ac, const AeroOptions& opt, const AeroCondition<T>& c,
                        LookupCounter* counter = nullptr) {
  return ac.aero->terms(ac.params, opt, c, counter);
}

/// The drag coefficient after the lift loop, with the total lift
/// coefficient, the lift without the controls (CL_star), alpha' and n_z it
/// may read.
template <class T>
T drag_after_lift(const Aircraft& ac, const AeroOptions& opt, const AeroCondition<T>& c, const T& cl,
                  const T& cl_star, const T& alpha_dot_rad_s, const T& load_factor, LookupCounter* counter = nullptr) {
  return ac.aero->drag(ac.params, opt, c, DragInputs<T>{cl, cl_star, alpha_dot_rad_s, load_factor}, counter);
}

/// Thrust available per engine at a flight condition (N): idle and maximum.
inline ThrustLimits thrust_limits(const Aircraft& ac, double mach, double altitude_m,
                                  LookupCounter* counter = nullptr) {
  return ac.propulsion->limits(ac.params, mach, altitude_m, counter);
}

}  // namespace aerolpv

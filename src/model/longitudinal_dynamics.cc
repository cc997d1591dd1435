// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/model/longitudinal_dynamics.h"

namespace aerolpv {

ThrustLimits thrust_limits(const Aircraft& ac, double mach, double altitude_m,
                           LookupCounter* counter) {
  const double alt_ft = altitude_m * units::kMToFt;
  const double rating = ac.params.sls_thrust_per_engine_n;
  return {ac.tables.idle_thrust_fraction(mach, alt_ft, counter) * rating,
          ac.tables.max_thrust_fraction(mach, alt_ft, counter) * rating};
}

// Explicit instantiations for the default scalars: values and AD Jacobians.
template StateVector<double> longitudinal_derivatives<double>(
    const Aircraft&, const AeroOptions&, const StateVector<double>&, const InputVector<double>&,
    LookupCounter*, FlightQuantities<double>*);
template StateVector<AutoDiffXd> longitudinal_derivatives<AutoDiffXd>(
    const Aircraft&, const AeroOptions&, const StateVector<AutoDiffXd>&,
    const InputVector<AutoDiffXd>&, LookupCounter*, FlightQuantities<AutoDiffXd>*);

}  // namespace aerolpv

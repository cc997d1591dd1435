// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/model/longitudinal_dynamics.h"

namespace aerolpv {

ThrustLimits thrust_limits(const Aircraft& ac, double mach, double altitude_m,
                           LookupCounter* counter) {
  if (ac.thrust) {
    const expr::Graph& g = ac.thrust->graph;
    std::vector<double> vars(static_cast<size_t>(g.num_variables()), 0.0);
    if (const int i = g.find_variable("mach"); i >= 0) vars[static_cast<size_t>(i)] = mach;
    if (const int i = g.find_variable("altitude_m"); i >= 0) vars[static_cast<size_t>(i)] = altitude_m;
    std::vector<double> v(static_cast<size_t>(g.num_nodes()));
    g.evaluate<double>(vars, v, expr::EvalOptions{counter, Interpolation::kLinear});
    return {v[static_cast<size_t>(g.find_output("idle_n"))], v[static_cast<size_t>(g.find_output("max_n"))]};
  }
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

// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/model/longitudinal_dynamics.h"

namespace aerolpv {

// Explicit instantiations for the default scalars: values and AD Jacobians.
template StateVector<double> longitudinal_derivatives<double>(
    const Aircraft&, const AeroOptions&, const StateVector<double>&, const InputVector<double>&,
    LookupCounter*, FlightQuantities<double>*);
template StateVector<AutoDiffXd> longitudinal_derivatives<AutoDiffXd>(
    const Aircraft&, const AeroOptions&, const StateVector<AutoDiffXd>&,
    const InputVector<AutoDiffXd>&, LookupCounter*, FlightQuantities<AutoDiffXd>*);

}  // namespace aerolpv

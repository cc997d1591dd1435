// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/model/nonlinear_model.h"

namespace aerolpv {

void NonlinearModel::derivatives(double /*t_s*/, const StateVectord& x, const InputVectord& u,
                                 StateVectord& xdot, EvalDiagnostics& diag) const {
  ++diag.rhs_evaluations;
  LookupCounter counter;
  xdot = longitudinal_derivatives<double>(*aircraft_, options_, x, u, &counter);
  diag.record_outside(counter.clamped, counter.first_table, counter.first);
}

}  // namespace aerolpv

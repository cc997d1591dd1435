// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/model/nonlinear_model.h"

namespace aerolpv {

void NonlinearModel::derivatives(double /*t_s*/, const StateVectord& x, const InputVectord& u,
                                 StateVectord& xdot, EvalDiagnostics& diag) const {
  ++diag.rhs_evaluations;
  LookupCounter counter;
  xdot = longitudinal_derivatives<double>(*aircraft_, options_, x, u, &counter);
  if (counter.clamped > 0) {
    if (diag.clamped_lookups == 0) diag.first_clamped_table = counter.first_table;
    diag.clamped_lookups += counter.clamped;
  }
}

}  // namespace aerolpv

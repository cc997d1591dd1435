// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/linear/jacobian.h"

#include "aerolpv/model/longitudinal_dynamics.h"

namespace aerolpv {

ModelJacobians model_jacobians(const Aircraft& ac, const AeroOptions& opt, const StateVectord& x,
                               const InputVectord& u, LookupCounter* counter) {
  return jacobians_of(
      [&](const StateVector<JacobianAd>& xa, const InputVector<JacobianAd>& ua) {
        return longitudinal_derivatives<JacobianAd>(ac, opt, xa, ua, counter);
      },
      x, u);
}

}  // namespace aerolpv

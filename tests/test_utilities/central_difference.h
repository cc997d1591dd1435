// SPDX-License-Identifier: Apache-2.0
/// @file
/// The central finite difference of the equations of motion, shared by the
/// Jacobian tests (tests/model, tests/property).
#pragma once

#include "aerolpv/model/longitudinal_dynamics.h"

namespace aerolpv::test {

/// (f(x + h e_k) - f(x - h e_k)) / 2h along a state (k < 5) or input
/// (k >= 5) direction.
inline StateVectord central_difference(const Aircraft& ac, const AeroOptions& o, const StateVectord& x,
                                       const InputVectord& u, int k, double h) {
  StateVectord xp = x, xm = x;
  InputVectord up = u, um = u;
  if (k < kNumStates) {
    xp(k) += h;
    xm(k) -= h;
  } else {
    up(k - kNumStates) += h;
    um(k - kNumStates) -= h;
  }
  return (longitudinal_derivatives<double>(ac, o, xp, up) - longitudinal_derivatives<double>(ac, o, xm, um)) /
         (2 * h);
}

}  // namespace aerolpv::test

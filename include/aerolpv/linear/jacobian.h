// SPDX-License-Identifier: Apache-2.0
/// @file
/// Exact Jacobians of the nonlinear model by forward-mode automatic
/// differentiation of the same templated equations that give the values.
///
/// `A = df/dx` (5x5) and `B = df/du` (5x3) at any point (trim or not),
/// computed in one AD pass with x and u seeded together (8 directions). With
/// linear table interpolation, at a breakpoint the derivative is the one of
/// the segment the value falls in (the right-hand one); the monotone cubic
/// (AeroOptions::interpolation) is continuously differentiable.
///
/// `jacobians_of` is the one AD kernel: any right-hand side written on the
/// scalar type (the nonlinear model, the quasi-LPV form of eqs. 27-29) gets
/// its value, A and B from it.
#pragma once

#include <Eigen/Core>

#include "aerolpv/aero/aero_options.h"
#include "aerolpv/model/aircraft.h"
#include "aerolpv/core/scalar.h"
#include "aerolpv/model/state.h"

namespace aerolpv {

using StateMatrix = Eigen::Matrix<double, kNumStates, kNumStates>;
using InputMatrix = Eigen::Matrix<double, kNumStates, kNumInputs>;

/// The value and first derivatives of f at (x, u).
struct ModelJacobians {
  StateVectord xdot;  ///< f(x, u)
  StateMatrix a;      ///< df/dx, rows and columns in StateIndex order
  InputMatrix b;      ///< df/du, columns in InputIndex order
};

/// The AD scalar of `jacobians_of`: x and u seeded together.
using JacobianAd = AutoDiffN<kNumStates + kNumInputs>;

/// f, df/dx and df/du at (x, u) of `rhs(x_ad, u_ad)`, a callable taking
/// `StateVector<JacobianAd>` and `InputVector<JacobianAd>` and returning
/// `StateVector<JacobianAd>`: one forward AD pass.
template <class Rhs>
ModelJacobians jacobians_of(const Rhs& rhs, const StateVectord& x, const InputVectord& u) {
  constexpr int kN = kNumStates + kNumInputs;
  StateVector<JacobianAd> xa;
  InputVector<JacobianAd> ua;
  for (int i = 0; i < kNumStates; ++i) xa(i) = make_variable<JacobianAd>(x(i), kN, i);
  for (int j = 0; j < kNumInputs; ++j) ua(j) = make_variable<JacobianAd>(u(j), kN, kNumStates + j);
  const StateVector<JacobianAd> f = rhs(xa, ua);
  ModelJacobians out;
  for (int i = 0; i < kNumStates; ++i) {
    out.xdot(i) = f(i).value();
    out.a.row(i) = f(i).derivatives().template head<kNumStates>().transpose();
    out.b.row(i) = f(i).derivatives().template tail<kNumInputs>().transpose();
  }
  return out;
}

/// f, df/dx and df/du of longitudinal_derivatives at (x, u).
ModelJacobians model_jacobians(const Aircraft& ac, const AeroOptions& opt, const StateVectord& x,
                               const InputVectord& u, LookupCounter* counter = nullptr);

}  // namespace aerolpv

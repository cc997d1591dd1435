/// @file
/// Exact Jacobians of the nonlinear model by forward-mode automatic
/// differentiation of the same templated equations that give the values.
///
/// `A = df/dx` (5x5) and `B = df/du` (5x3) at any point (trim or not),
/// computed in one AD pass with x and u seeded together (8 directions). Table
/// lookups are piecewise linear: at a breakpoint the derivative is the one of
/// the segment the value falls in (the right-hand one).
#pragma once

#include <Eigen/Core>

#include "aerolpv/aero/aero_options.h"
#include "aerolpv/aircraft/aircraft.h"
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

/// f, df/dx and df/du of longitudinal_derivatives at (x, u).
ModelJacobians model_jacobians(const Aircraft& ac, const AeroOptions& opt, const StateVectord& x,
                               const InputVectord& u, LookupCounter* counter = nullptr);

}  // namespace aerolpv

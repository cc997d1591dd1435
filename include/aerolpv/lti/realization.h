// SPDX-License-Identifier: Apache-2.0
/// @file
/// Realizations of LTI systems that are needed to schedule or implement a
/// controller: Lyapunov equations and Gramians, the balanced realization
/// (a coordinate choice that is unique up to state signs, so that
/// independently designed controllers can be interpolated), and the
/// zero-order-hold discretization used by sampled-data implementations.
///
/// \f[ A P + P A^T + B B^T = 0 \;(\text{controllability Gramian}),\qquad
///     A^T Q + Q A + C^T C = 0 \;(\text{observability Gramian}). \f]
///
/// Balanced: `T` with `T P T^T = T^{-T} Q T^{-1} = Sigma` (Hankel singular
/// values, decreasing), by the square-root method (Laub et al. 1987). Each
/// state's sign is then fixed so that the largest-magnitude entry of its row
/// of `B` is positive.
#pragma once

#include <Eigen/Core>

#include "aerolpv/lti/state_space.h"

namespace aerolpv::lti {

/// Solves `A X + X A^T + Q = 0` for X (A Hurwitz, or at least with
/// `lambda_i + lambda_j != 0` for all pairs) by the Bartels-Stewart method on
/// the complex Schur form; InputError when the equation is singular.
Eigen::MatrixXd solve_lyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q);

/// The balanced realization of a stable system with Hankel singular values
/// `hankel_singular_values` (decreasing). InputError naming `context` when
/// the system is not stable or is not minimal (a Hankel singular value below
/// `1e-12` times the largest).
struct BalancedRealization {
  StateSpace system;
  Eigen::VectorXd hankel_singular_values;
};
BalancedRealization balanced_realization(const StateSpace& sys, std::string_view context);

/// Zero-order-hold discretization at sample time `dt_s`:
/// `x[k+1] = Phi x[k] + Gamma u[k]`, `y[k] = C x[k] + D u[k]`, with
/// `[Phi Gamma; 0 I] = exp([A B; 0 0] dt)`. Exact for inputs held constant
/// over each sample. Returned as a StateSpace whose `A`, `B` are `Phi`,
/// `Gamma` (the names are kept).
StateSpace discretize_zoh(const StateSpace& sys, double dt_s);

}  // namespace aerolpv::lti

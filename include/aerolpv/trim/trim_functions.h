// SPDX-License-Identifier: Apache-2.0
/// @file
/// The trim functions of the State Transformation quasi-LPV model (Marcos &
/// Balas, Section 5.2, after Shamma & Cloutier): for the scheduling state
/// `z = [alpha, V, h]`, the equilibrium non-scheduling state `w_eq(z) = [q_eq,
/// theta_eq]` and controls `u_eq(z) = [delta_e, sigma, T_n]` of the
/// scheduling trim at z (trim_scheduling_point: the paper-mode level trim, or
/// for an aircraft without a stabilizer the at-alpha trim with the pitch rate
/// free), with their exact derivatives.
///
/// ## Aircraft without a stabilizer
///
/// The unknowns are then `[delta_e, q, T_n]` (sigma = 0): `w_eq = [q_eq(z),
/// alpha]`, the instantaneous pull-up or push-over equilibrium with load
/// factor n = 1 + q_eq V / g (level flight on the curve where q_eq = 0). The
/// family is not steady in theta: `theta' = q_eq` is `w_dot_eq`, which the
/// State Transformation model adds (zero in paper mode). `dq_eq/dz` comes
/// from the same implicit-function solve.
///
/// ## Derivatives by the implicit-function theorem
///
/// The trim equations are `r(u, z) = 0` with `r` the three rows
/// `[V', alpha', q']` of `f(x(z), u)` and `x(z) = [alpha, q_eq(z), V,
/// theta_eq(z), h]`. Where `dr/du` is invertible,
///
///     du_eq/dz = -(dr/du)^-1 dr/dz          (3 x 3)
///
/// with `dr/du` and `dr/dz` from one forward-mode AD pass (6 directions) of
/// the templated model at the trim point: exact up to the kinks of the
/// piecewise-linear tables (right-hand segment at a breakpoint). `dw_eq/dz`
/// (2 x 3) is differentiated by AD from the definitions `q_eq = 0`,
/// `theta_eq = alpha + gamma_eq` with `gamma_eq = 0`, which gives the paper's
/// eq. (32): `dq_eq/dz = [0 0 0]`, `dtheta_eq/dz = [1 0 0]`.
///
/// ## Cost
///
/// This is evaluated at every right-hand side of the State Transformation and
/// Jacobian models, so: pass the previous `u_eq` as `TrimOptions::initial_guess`
/// (warm start: typically one or two Newton steps), fixed-size Eigen types and
/// AutoDiffN (no heap allocation in the solver). See docs/performance.md.
#pragma once

#include <Eigen/Core>

#include "aerolpv/aero/aero_options.h"
#include "aerolpv/model/aircraft.h"
#include "aerolpv/model/state.h"
#include "aerolpv/trim/trim.h"

namespace aerolpv {

/// SchedulingIndex and NonSchedulingIndex (z = [alpha, V, h], w = [q, theta]) are in model/state.h.

/// The trim functions and their derivatives at one z.
struct TrimFunctionValue {
  TrimResult trim;            ///< the scheduling trim at z (acceptable or not)
  Eigen::Vector2d w_eq = Eigen::Vector2d::Zero();  ///< [q_eq rad/s, theta_eq rad]
  Eigen::Vector3d u_eq = Eigen::Vector3d::Zero();  ///< [elevator rad, stabilizer rad, thrust N/engine] (InputIndex order)
  /// d w_eq / d z, rows NonSchedulingIndex, columns SchedulingIndex (units of w over units of z).
  Eigen::Matrix<double, 2, 3> dw_dz = Eigen::Matrix<double, 2, 3>::Zero();
  /// w' at the trim: [0, q_eq] (exactly zero for a level trim).
  Eigen::Vector2d w_dot_eq = Eigen::Vector2d::Zero();
  /// d u_eq / d z, rows InputIndex, columns SchedulingIndex (e.g. N per m/s for thrust/speed).
  Eigen::Matrix3d du_dz = Eigen::Matrix3d::Zero();
  /// False when the trim did not converge or dr/du is singular there; du_dz
  /// is then zero and must not be used.
  bool derivatives_valid = false;
};

/// `w_eq(z)`, `u_eq(z)` and their derivatives by the implicit-function
/// theorem (see the file comment). A trim that does not converge or is
/// outside the limits is reported in `trim` (never thrown); the values are
/// then those of the best iterate.
/// @param z [alpha rad, V m/s, h m] (SchedulingIndex order), inside the data range
/// @param options warm start: set `initial_guess` to the previous u_eq
/// @throws InputError for non-finite z or z outside the data range.
TrimFunctionValue trim_function(const Aircraft& ac, const AeroOptions& aero,
                                const Eigen::Vector3d& z, const TrimOptions& options = {});

/// The same, writing into `out` (reuses its string and vector storage: the
/// form for inner loops).
void trim_function(const Aircraft& ac, const AeroOptions& aero, const Eigen::Vector3d& z,
                   const TrimOptions& options, TrimFunctionValue& out);

}  // namespace aerolpv

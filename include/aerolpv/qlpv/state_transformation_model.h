// SPDX-License-Identifier: Apache-2.0
/// @file
/// The State Transformation quasi-LPV model (Shamma & Cloutier; Marcos &
/// Balas 2001, eq. 7) of the B747 longitudinal motion (`name() == "state"`).
///
/// ## Derivation
///
/// Split the state into the scheduling states `z = [alpha, V, h]` and the
/// non-scheduling states `w = [q, theta]` (n_z = n_u = 3, as eq. 7 requires).
/// The trim functions `w_eq(z)`, `u_eq(z)` (trim/trim_functions.h, paper-mode
/// trim at z: `q_eq = 0`, `theta_eq = alpha`) make `f(z, w_eq(z), u_eq(z)) = 0`
/// for every `z`.
///
/// After the eq. (31) approximations, made about the equilibrium of the
/// current `z` (`theta_eq = theta_eq(z)`, `q_eq = q_eq(z)`), the dynamics are
/// affine in `(w, u)` for fixed `z` (qlpv/qlpv_form_model.h):
///
/// \f[
///   \dot x = A(z)\,x + B(z)\,u + f(z),\qquad
///   0 = A(z)\,x_{eq}(z) + B(z)\,u_{eq}(z) + f(z)
/// \f]
///
/// (the second line is the trim equation). Subtracting, and noting that the
/// `z` part of `x - x_eq(z)` is `z - z = 0`, so the `z`-columns of `A` never act:
///
/// \f[
///   \dot z = A_{12}(z)\,(w - w_{eq}) + B_1(z)\,(u - u_{eq}),\qquad
///   \dot w = A_{22}(z)\,(w - w_{eq}) + B_2(z)\,(u - u_{eq}),
/// \f]
///
/// exact for the eq. (31) model. `A12` (3x2), `A22` (2x2), `B1` (3x3), `B2`
/// (2x3) are the `(z, w)` rows and `(w, u)` columns of the eq. (31)
/// coefficients. Because (27-30) have the same first derivatives as the exact
/// functions at their expansion point and the form is affine, these
/// coefficients equal the derivatives of the *nonlinear* model at the trim of
/// `z`: we take them by AD of `f` with respect to `(w, u)` at
/// `(z, w_eq(z), u_eq(z))` (linear/jacobian.h). Finally, with
/// `eta_w = w - w_eq(z)`, `eta_w' = w' - (dw_eq/dz) z'` gives eq. (7):
///
/// \f[
///   \dot\eta_w = \big[A_{22} - \tfrac{\partial w_{eq}}{\partial z} A_{12}\big]\eta_w
///              + \big[B_2 - \tfrac{\partial w_{eq}}{\partial z} B_1\big](u - u_{eq}).
/// \f]
///
/// `dw_eq/dz` comes from the trim functions (not hard-coded); for the paper
/// mode it is eq. (32), `[[0 0 0], [1 0 0]]` (tested). The model integrates
/// `[z, w]` at its interface: it evaluates eq. (7) in the transformed
/// coordinates and returns `w' = eta_w' + (dw_eq/dz) z'`.
///
/// ## What is exact
///
///  - At a trim: zero (equal to the nonlinear model).
///  - On the trim manifold `w = w_eq(z)` with any input: equal to the
///    nonlinear model for the reduced aero model (affine in `u`).
///  - Everywhere: equal to the eq. (31) model expanded about the trim of the
///    current `z` (reduced aero model); the error against the nonlinear model
///    is second order in `(theta - alpha)` and `q` (the eq. 27-30 terms).
///  - In exact arithmetic it equals the Jacobian model (jacobian_model.h):
///    both are `A(z)(x - x_eq(z)) + B(z)(u - u_eq(z))` with `z - z_eq(z) = 0`;
///    they differ only in the trim residual term the Jacobian model keeps.
///
/// Trim failures (outside the acceptable trim map) follow
/// trim_failure_policy.h; the paper fed the unacceptable values through.
/// Warm start and threads: as JacobianModel (mutex-guarded cache).
#pragma once

#include <memory>
#include <optional>

#include <Eigen/Core>

#include "aerolpv/aero/aero_options.h"
#include "aerolpv/model/aircraft.h"
#include "aerolpv/model/dynamic_model.h"
#include "aerolpv/qlpv/trim_failure_policy.h"
#include "aerolpv/trim/trim_warm_start.h"
#include "aerolpv/trim/trim_functions.h"

namespace aerolpv {

/// Options of StateTransformationModel.
struct StateTransformationOptions {
  RetrimOptions retrim;  ///< failure policy, criterion, trim solver, warm start
  /// @throws InputError naming the offending field.
  void Validate() const { retrim.Validate(); }
};

/// The partitioned quasi-LPV matrices of eq. (7) at one z.
struct StateTransformationMatrices {
  TrimFunctionValue trim;  ///< w_eq, u_eq, dw_eq/dz at z (or the nearest point of the data range)
  bool outside_data_range = false;
  Eigen::Matrix<double, 3, 2> a12 = Eigen::Matrix<double, 3, 2>::Zero();  ///< dz'/dw (rows SchedulingIndex)
  Eigen::Matrix2d a22 = Eigen::Matrix2d::Zero();                          ///< dw'/dw (rows NonSchedulingIndex)
  Eigen::Matrix3d b1 = Eigen::Matrix3d::Zero();                           ///< dz'/du
  Eigen::Matrix<double, 2, 3> b2 = Eigen::Matrix<double, 2, 3>::Zero();   ///< dw'/du
  /// The eq. (7) matrices of the transformed w-equation.
  Eigen::Matrix2d a22_transformed() const { return a22 - trim.dw_dz * a12; }
  Eigen::Matrix<double, 2, 3> b2_transformed() const { return b2 - trim.dw_dz * b1; }
};

/// The State Transformation model (see the file comment).
class StateTransformationModel final : public DynamicModel {
 public:
  /// @throws InputError for a null aircraft or invalid options.
  StateTransformationModel(std::shared_ptr<const Aircraft> aircraft, AeroOptions aero,
                           StateTransformationOptions options = {});

  std::string name() const override { return "state"; }
  void derivatives(double t_s, const StateVectord& x, const InputVectord& u, StateVectord& xdot,
                   EvalDiagnostics& diag) const override;

  /// The trim functions and eq. (7) matrices at z = [alpha, V, h] (warm-started).
  StateTransformationMatrices matrices_at(const Eigen::Vector3d& z) const;

  /// Forgets the warm start.
  void reset_warm_start() const;

  const StateTransformationOptions& options() const { return options_; }

 private:
  std::shared_ptr<const Aircraft> aircraft_;
  AeroOptions aero_;
  StateTransformationOptions options_;
  TrimWarmStart warm_start_;  ///< used if options_.retrim.warm_start
};

}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
/// @file
/// The quasi-LPV form of the B747 longitudinal model (Marcos & Balas 2001,
/// eq. 31): the nonlinear equations of motion with the two approximations
/// (27-30) that make them affine in the non-scheduling states `w = [q, theta]`
/// and the inputs `u`, for the scheduling states `z = [alpha, V, h]`.
///
/// ## The approximations
///
/// Pitch attitude enters the equations only through gravity and the
/// kinematics, as `cos theta` and `sin theta`; they are replaced by their
/// first-order expansions about `theta_eq` (`dth = theta - theta_eq`):
///
/// \f[
///   \cos\theta \approx \cos\theta_{eq} - \sin\theta_{eq}\,\delta\theta \quad (27),\qquad
///   \sin\theta \approx \sin\theta_{eq} + \cos\theta_{eq}\,\delta\theta \quad (28).
/// \f]
///
/// Every `theta` term of eqs. (14-22) is first expanded into `cos theta`,
/// `sin theta` (e.g. `cos(theta - alpha) = cos theta cos alpha + sin theta sin alpha`
/// in the alpha' equation and `h' = V (sin theta cos alpha - cos theta sin alpha)`),
/// then (27-28) are substituted.
///
/// The drag `CD = CD_Mach(CL*, M)` depends on `q` through `CL*` (the `qhat`
/// term of the lift; in the complete aero model also through the alpha-dot
/// and load-factor lift). Only this dependence is linearised (29-30):
///
/// \f[
///   C_D(\alpha_w, q, M, h) \approx C_D(\alpha_w, q_{eq}, M, h)
///     + \frac{\partial C_D}{\partial q}\Big|_{q_{eq}} (q - q_{eq}),
/// \f]
///
/// with both terms evaluated at the current `(alpha, V, h)` (and controls),
/// and `dCD/dq` taken exactly by forward-mode AD of the drag build-up through
/// `CL*` (a one-direction dual number nested over the model scalar, so that
/// the result is itself differentiable). The lift and moment keep their exact
/// (linear) `q` dependence: "only the drag's q-dependence is linearised".
///
/// ## The matrix form (eq. 31)
///
/// For the paper's reduced aero model the result is exactly affine in
/// `(q, dth, u)` for fixed `z`: `CL` and `Cm` are linear in `qhat`, `delta_e`
/// and `sigma`, `CD` is now linear in `q` and independent of `u`, the thrust
/// enters linearly, and (27-28) are linear in `dth`. Hence
///
/// \f[
///   \dot x = A(z, \theta_{eq})\,[\alpha\;\; q\;\; V\;\; \delta\theta\;\; h]^T
///          + B(z)\,u + f(z, \theta_{eq}, q_{eq}).      \quad (31)
/// \f]
///
/// The split of the pure-`z` part between the `z`-columns of `A` and `f` is
/// not unique (any `A_z(z)` with `f -> f - A_z z` is equally exact). We take
/// the `z`-columns of `A` to be zero and keep every term that multiplies
/// neither `w` nor `u` in `f(z)`: then `A = [0, a_q(z), 0, a_th(z), 0]`,
/// `a_q = dxdot/dq`, `a_th = dxdot/dtheta`, `B = dxdot/du` (exact, by AD, since
/// the form is affine) and `f = xdot(z, q_eq, theta_eq, u_ref) - a_q q_eq - B u_ref`.
/// This is the representation the State Transformation and Function
/// Substitution derivations use (docs/qlpv.md).
///
/// In the complete aero model the lift also depends on `theta` and the
/// thrust through alpha-dot; `CL*` then moves with them and the drag table
/// can change segment, so the matrix form is exact only while `CL*` stays in
/// the drag-table segment it has at `u_ref`. The DynamicModel itself is
/// always the exact statement of (27-30).
///
/// ## Exactness
///
/// At `theta = theta_eq` and `q = q_eq` the form equals the nonlinear model
/// (to rounding). Away from them the error is second order:
/// `O((theta - theta_eq)^2)` from (27-28) and, through the curvature of the
/// drag polar, `O((q - q_eq)^2)` (zero inside one linear segment of the
/// `CD_Mach(CL*)` table).
#pragma once

#include <memory>

#include "aerolpv/aero/aero_options.h"
#include "aerolpv/model/aircraft.h"
#include "aerolpv/core/scalar.h"
#include "aerolpv/linear/jacobian.h"
#include "aerolpv/model/dynamic_model.h"
#include "aerolpv/model/state.h"
#include "aerolpv/tables/table.h"

namespace aerolpv {

/// The eq. (31) right-hand side at `(x, u)` with the approximations made
/// about `theta_eq` (rad) and `q_eq` (rad/s). Templated on the scalar;
/// instantiated for double, AutoDiffXd and AutoDiffN<3>, <5>, <8>.
template <class T>
StateVector<T> qlpv_form_derivatives(const Aircraft& ac, const AeroOptions& opt,
                                     const StateVector<T>& x, const InputVector<T>& u,
                                     double theta_eq_rad, double q_eq_rad_s,
                                     LookupCounter* counter = nullptr);

/// The drag coefficient of the eq. (31) form, `CD(q_eq) + dCD/dq|_{q_eq} (q - q_eq)`,
/// and its two parts, at `(x, u)` (double). For tests and reports.
struct QlpvFormDrag {
  double cd = 0.0;        ///< the linearised drag at q
  double cd_at_q_eq = 0.0;
  double dcd_dq = 0.0;    ///< s/rad
};
QlpvFormDrag qlpv_form_drag(const Aircraft& ac, const AeroOptions& opt, const StateVectord& x,
                            const InputVectord& u, double theta_eq_rad, double q_eq_rad_s);

/// f, df/dx, df/du of the eq. (31) form at (x, u) (one AD pass, 8 directions).
ModelJacobians qlpv_form_jacobians(const Aircraft& ac, const AeroOptions& opt,
                                   const StateVectord& x, const InputVectord& u,
                                   double theta_eq_rad, double q_eq_rad_s,
                                   LookupCounter* counter = nullptr);

/// The explicit matrix form of eq. (31) at one z (see the file comment):
/// `xdot = a [alpha, q, V, theta - theta_eq, h]^T + b u + f`.
struct QlpvFormMatrices {
  StateMatrix a = StateMatrix::Zero();     ///< z-columns zero; q and theta columns a_q, a_th
  InputMatrix b = InputMatrix::Zero();
  StateVectord f = StateVectord::Zero();   ///< the affine term f(z, theta_eq, q_eq)
};

/// A(z, theta_eq), B(z), f(z, theta_eq, q_eq) at `z = [alpha, V, h]`, with the
/// coefficients taken at `w = [q_eq, theta_eq]`, `u = u_ref` (exact for the
/// reduced aero model whatever u_ref; see the file comment for the complete model).
QlpvFormMatrices qlpv_form_matrices(const Aircraft& ac, const AeroOptions& opt,
                                    const Eigen::Vector3d& z, double theta_eq_rad,
                                    double q_eq_rad_s,
                                    const InputVectord& u_ref = InputVectord::Zero());

/// The eq. (31) form as a simulatable model (`name() == "qlpv-form"`).
class QlpvFormModel final : public DynamicModel {
 public:
  /// @param theta_eq_rad, q_eq_rad_s the expansion point of (27-30), finite
  /// @throws InputError for a null aircraft or non-finite expansion point.
  QlpvFormModel(std::shared_ptr<const Aircraft> aircraft, AeroOptions aero, double theta_eq_rad,
                double q_eq_rad_s);

  std::string name() const override { return "qlpv-form"; }
  void derivatives(double t_s, const StateVectord& x, const InputVectord& u, StateVectord& xdot,
                   EvalDiagnostics& diag) const override;

  double theta_eq_rad() const { return theta_eq_rad_; }
  double q_eq_rad_s() const { return q_eq_rad_s_; }
  const Aircraft& aircraft() const { return *aircraft_; }
  const AeroOptions& aero() const { return aero_; }

  /// qlpv_form_matrices at z with this model's expansion point.
  QlpvFormMatrices matrices(const Eigen::Vector3d& z,
                            const InputVectord& u_ref = InputVectord::Zero()) const;

 private:
  std::shared_ptr<const Aircraft> aircraft_;
  AeroOptions aero_;
  double theta_eq_rad_;
  double q_eq_rad_s_;
};

}  // namespace aerolpv

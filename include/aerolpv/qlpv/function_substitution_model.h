// SPDX-License-Identifier: Apache-2.0
/// @file
/// The Function Substitution quasi-LPV model (Marcos & Balas 2001, eqs. 8-13
/// and 33) of the B747 longitudinal motion (`name() == "function"`): one trim
/// point, the eq. (31) model written in deviations from it, and the
/// non-linear part `F(eta_z)` decomposed over an envelope grid into
/// `sum_i f_i(z) eta_zi` by linear programs (function_decomposition.h).
///
/// ## Derivation
///
/// Trim once at `z_eq = (alpha_eq, V_eq, h_eq)` (paper mode): `w_eq = [0,
/// theta_eq = alpha_eq]`, controls `u_eq`. Take the eq. (31) model with its
/// approximations about this trim (`theta_eq`, `q_eq = 0`), which for fixed `z`
/// is affine in `(w, u)`:
///
/// \f[
///   \dot x = g(z) + a_q(z)\,q + a_\theta(z)\,(\theta - \theta_{eq}) + B(z)\,u
/// \f]
///
/// (qlpv_form_model.h). With the deviations (8-10) `eta_z = z - z_eq`,
/// `eta_w = w - w_eq`, `eta_u = u - u_eq` and `eta = x - x_eq`
/// (`eta' = x'`, since `x_eq` is constant):
///
/// \f[
///   \dot\eta = \underbrace{\big[g(z) + a_q(z)\,q_{eq} + B(z)\,u_{eq}\big]}_{F(\eta_z)}
///            + a_q(z)\,\eta_q + a_\theta(z)\,\eta_\theta + B(z)\,\eta_u .
/// \f]
///
/// `F(eta_z)` (12) collects every term that is not linear in `eta` -- the
/// whole dependence on `z` of the dynamics at `(w_eq, u_eq)`. It is exactly
/// `F(eta_z) = f_31(z, w_eq, u_eq) = f(z, w_eq, u_eq)` (the approximations are
/// exact at `theta = theta_eq`, `q = q_eq`), and `F(0) = 0` is the trim
/// equation. Row by row:
///  - alpha', q', V': aerodynamic forces and moment at `(z, q_eq, u_eq)`,
///    thrust `u_eq` and gravity at `theta_eq`, all non-linear in `(alpha, V, h)`
///    (dynamic pressure, Mach, density, table lookups, `sin/cos alpha`);
///  - theta' = q: `F_theta = q_eq = 0` (all `f_i = 0`);
///  - h' = V sin(theta - alpha): `F_h = V sin(theta_eq - alpha)`.
///
/// The terms `a_q eta_q + a_theta eta_theta + B eta_u` are linear in `eta`
/// with `z`-dependent coefficients and stay as they are (evaluated exactly, by
/// AD of the eq. 31 model at the current `z`). Substituting (13/33)
/// `F = f_1(z) eta_alpha + f_2(z) eta_V + f_3(z) eta_h`:
///
/// \f[
///   \dot\eta = \underbrace{\big[f_1\;\; a_q\;\; f_2\;\; a_\theta\;\; f_3\big](z)}_{A(z)}\,\eta
///            + B(z)\,\eta_u ,
/// \f]
///
/// columns in state order `[alpha, q, V, theta, h]`: a model linear in `eta`
/// with `z`-dependent matrices, defined beyond the trim map. The `f_i` come
/// from the LP at every grid point (reference `f_i,eq = dF_r/dz_i` at `z_eq`,
/// by AD) and are interpolated trilinearly between points.
///
/// ## What is exact and what is approximated
///
///  - At grid points the model equals the eq. (31) model about the trim point.
///  - The eq. (31) model itself differs from the nonlinear one by
///    `O((theta - theta_eq)^2)` and `O(q^2)` through the drag (this trim's
///    `theta_eq` is fixed, so large pitch excursions cost accuracy).
///  - Between grid points `sum_i f_i(z) eta_i` interpolates, so `F` is
///    approximated to second order in the grid spacing (exact at the trim).
///  - Outside the grid the `f_i` are held at the boundary (counted as clamped
///    lookups).
#pragma once

#include <memory>

#include "aerolpv/trim/paper_point.h"
#include "aerolpv/aero/aero_options.h"
#include "aerolpv/model/aircraft.h"
#include "aerolpv/core/units.h"
#include "aerolpv/linear/jacobian.h"
#include "aerolpv/model/dynamic_model.h"
#include "aerolpv/qlpv/function_decomposition.h"
#include "aerolpv/trim/trim.h"

namespace aerolpv {

/// Options of FunctionSubstitutionModel. Default trim point: the paper's
/// (alpha 2.29 deg, V 203 m/s, h 7000 m).
struct FunctionSubstitutionOptions {
  double trim_alpha_rad = PaperPoint::kAlphaRad;
  double trim_speed_m_s = PaperPoint::kSpeed_m_s;
  double trim_altitude_m = PaperPoint::kAltitude_m;
  FunctionDecompositionOptions decomposition;  ///< grid, Gamma, LP method
  TrimOptions trim;                            ///< trim solver settings

  /// @throws InputError naming the field (non-finite trim point, Gamma < 0, ...).
  void Validate() const;
};

/// The Function Substitution model (see the file comment).
class FunctionSubstitutionModel final : public DynamicModel {
 public:
  /// Trims, decomposes F on the grid and builds the model.
  /// @throws InputError for a null aircraft or invalid options; if the trim
  ///   point is outside the model's range or does not trim acceptably; if the
  ///   grid does not contain the trim point; if an LP is not solved (naming
  ///   the grid point and the row).
  FunctionSubstitutionModel(std::shared_ptr<const Aircraft> aircraft, AeroOptions aero,
                            FunctionSubstitutionOptions options = {});

  std::string name() const override { return "function"; }
  void derivatives(double t_s, const StateVectord& x, const InputVectord& u, StateVectord& xdot,
                   EvalDiagnostics& diag) const override;

  /// The quasi-LPV matrices at z: `eta' = a eta + b eta_u` (file comment).
  struct Matrices {
    StateMatrix a = StateMatrix::Zero();
    InputMatrix b = InputMatrix::Zero();
    bool clamped = false;  ///< z outside the decomposition grid (f_i held)
  };
  Matrices matrices(const Eigen::Vector3d& z) const;

  /// The exact non-linear part F(eta_z) at z (eq. 12).
  StateVectord nonlinear_part(const Eigen::Vector3d& z) const;
  /// dF/dz at z by AD (rows StateIndex, columns SchedulingIndex).
  DecompositionCoefficients nonlinear_part_jacobian(const Eigen::Vector3d& z) const;

  const TrimResult& trim() const { return trim_; }
  const StateVectord& x_eq() const { return x_eq_; }
  const InputVectord& u_eq() const { return u_eq_; }
  const Eigen::Vector3d& z_eq() const { return z_eq_; }
  const FunctionDecomposition& decomposition() const { return decomposition_; }
  const FunctionDecompositionSummary& summary() const { return summary_; }
  const FunctionSubstitutionOptions& options() const { return options_; }

 private:
  std::shared_ptr<const Aircraft> aircraft_;
  AeroOptions aero_;
  FunctionSubstitutionOptions options_;
  TrimResult trim_;
  StateVectord x_eq_ = StateVectord::Zero();
  InputVectord u_eq_ = InputVectord::Zero();
  Eigen::Vector3d z_eq_ = Eigen::Vector3d::Zero();
  double theta_eq_ = 0.0;
  double q_eq_ = 0.0;
  FunctionDecomposition decomposition_;
  FunctionDecompositionSummary summary_;
};

}  // namespace aerolpv

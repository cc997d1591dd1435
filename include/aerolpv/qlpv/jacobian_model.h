// SPDX-License-Identifier: Apache-2.0
/// @file
/// The Jacobian quasi-LPV model the paper's way (Marcos & Balas 2001,
/// Section 5.1): at every right-hand-side evaluation, re-trim at the current
/// scheduling point `z = (alpha, V, h)`, linearise there, and evaluate the
/// first-order Taylor expansion about that trim (`name() == "jacobian"`).
///
/// ## What this model is
///
/// For the current state `x = [alpha, q, V, theta, h]`:
///  1. Trim in paper mode at `z = (alpha, V, h)`: `q_eq = 0`, `theta_eq = alpha`
///     and controls `u_eq(z)` with `f(x_eq, u_eq) = 0`, where
///     `x_eq(z) = [alpha, 0, V, alpha, h]` (trim/trim.h; warm-started from the
///     previous trim).
///  2. Linearise the nonlinear model there by AD:
///     `A(z) = df/dx`, `B(z) = df/du` at `(x_eq(z), u_eq(z))` (linear/jacobian.h).
///  3. Return
///
/// \f[
///   \dot x = f(x_{eq}, u_{eq}) + A(z)\,(x - x_{eq}(z)) + B(z)\,(u - u_{eq}(z)).
/// \f]
///
/// Because the trim is at the current `z`, the deviation `x - x_eq` is
/// `[0, q, 0, theta - alpha, 0]`: only the `q` and `theta` columns of `A`
/// act (the alpha, V and h deviations are zero by construction). The first
/// term is the trim residual (zero to the solver tolerance when the trim
/// converged; kept so that the expression stays the Taylor expansion about
/// the point actually used when it did not).
///
/// Consequences, all tested: at a trim the model equals the nonlinear model;
/// on the trim manifold (`q = 0`, `theta = alpha`) it is `B(z)(u - u_eq(z))`,
/// which for the paper's reduced aero model (affine in `u`) equals the
/// nonlinear model exactly; off the manifold the error is second order in
/// `(q, theta - alpha)`. In exact arithmetic it coincides with the State
/// Transformation model (state_transformation_model.h) -- the paper's Table 3
/// also finds the two nearly equal.
///
/// Outside the acceptable trim map the trim fails; see trim_failure_policy.h.
/// A point outside the model's data range is trimmed at the nearest point of
/// the range (and counted as a failure).
///
/// ## Warm start and threads
///
/// The previous trim controls are kept in a small mutable cache guarded by a
/// mutex, so one model object may be shared, but a simulation gets the
/// warm-start benefit only when it is the sole user. The cache affects only
/// the solver's starting point, never the result beyond the trim tolerance.
/// Call reset_warm_start() before a new simulation for bit-reproducible runs.
#pragma once

#include <memory>
#include <optional>

#include "aerolpv/aero/aero_options.h"
#include "aerolpv/model/aircraft.h"
#include "aerolpv/linear/jacobian.h"
#include "aerolpv/model/dynamic_model.h"
#include "aerolpv/qlpv/trim_failure_policy.h"
#include "aerolpv/trim/trim_warm_start.h"
#include "aerolpv/trim/trim.h"

namespace aerolpv {

/// Options of JacobianModel.
struct JacobianModelOptions {
  RetrimOptions retrim;  ///< failure policy, criterion, trim solver, warm start
  /// @throws InputError naming the offending field.
  void Validate() const { retrim.Validate(); }
};

/// The re-trimming Jacobian model (see the file comment).
class JacobianModel final : public DynamicModel {
 public:
  /// @throws InputError for a null aircraft or invalid options.
  JacobianModel(std::shared_ptr<const Aircraft> aircraft, AeroOptions aero,
                JacobianModelOptions options = {});

  std::string name() const override { return "jacobian"; }
  void derivatives(double t_s, const StateVectord& x, const InputVectord& u, StateVectord& xdot,
                   EvalDiagnostics& diag) const override;

  /// The trim and linearisation the model uses at `z = [alpha, V, h]`.
  struct Linearization {
    TrimResult trim;           ///< at z (or at the nearest point of the data range)
    bool outside_data_range = false;
    StateVectord x_eq = StateVectord::Zero();
    InputVectord u_eq = InputVectord::Zero();
    ModelJacobians jacobians;  ///< f(x_eq, u_eq), A, B
  };
  /// Trims (warm-started) and linearises at z.
  Linearization linearization_at(const Eigen::Vector3d& z) const;

  /// Forgets the warm start (the next trim starts from the solver's guesses).
  void reset_warm_start() const;

  const JacobianModelOptions& options() const { return options_; }

 private:
  std::shared_ptr<const Aircraft> aircraft_;
  AeroOptions aero_;
  JacobianModelOptions options_;
  TrimWarmStart warm_start_;  ///< used if options_.retrim.warm_start
};

}  // namespace aerolpv

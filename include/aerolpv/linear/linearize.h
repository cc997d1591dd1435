// SPDX-License-Identifier: Apache-2.0
/// @file
/// First-order Taylor expansion of the nonlinear B747 model at any point, and
/// the linear model at a paper-mode trim: `A`, `B`, the operating point, the
/// affine term, names/units, eigenvalues and the identified modes.
///
/// ## Derivation
///
/// With `f` the nonlinear right-hand side of model/longitudinal_dynamics.h,
/// expanding about an operating point `(x0, u0)`:
///
/// \f[
///   \dot x = f(x_0, u_0) + A\,(x - x_0) + B\,(u - u_0) + O(|x - x_0|^2 + |u - u_0|^2),
///   \qquad A = \frac{\partial f}{\partial x}\Big|_{x_0,u_0},\quad
///          B = \frac{\partial f}{\partial u}\Big|_{x_0,u_0}.
/// \f]
///
/// `xdot0 = f(x0, u0)` is the affine term: zero at an equilibrium (a trim),
/// non-zero elsewhere and always reported (the Drake
/// `FirstOrderTaylorApproximation` contract, not an equilibrium-only
/// `Linearize`). `A` and `B` come from one forward-mode AD pass of the same
/// templated equations that give the values (linear/jacobian.h): exact, no
/// finite differences. Table lookups are piecewise linear, so at a breakpoint
/// the derivative is that of the segment the value falls in.
///
/// In deviation variables `dx = x - x0`, `du = u - u0` the model is
/// `dx' = A dx + B du + xdot0`. The eigenvalues of `A` and the modes
/// (short period, phugoid, height mode) are computed in linear/modes.h.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "aerolpv/aero/aero_options.h"
#include "aerolpv/model/aircraft.h"
#include "aerolpv/linear/jacobian.h"
#include "aerolpv/linear/modes.h"
#include "aerolpv/model/state.h"
#include "aerolpv/trim/trim.h"
#include "aerolpv/trim/trim_request.h"

namespace aerolpv {

/// A linear(ised) model `dx' = A dx + B du + xdot0` about `(x0, u0)`.
/// Rows/columns in StateIndex / InputIndex order, SI units (rad, rad/s, m/s,
/// rad, m; rad, rad, N per engine).
struct LinearModel {
  StateMatrix a = StateMatrix::Zero();      ///< df/dx at (x0, u0)
  InputMatrix b = InputMatrix::Zero();      ///< df/du at (x0, u0)
  StateVectord x0 = StateVectord::Zero();   ///< operating state
  StateVectord xdot0 = StateVectord::Zero();  ///< f(x0, u0): zero at an equilibrium
  InputVectord u0 = InputVectord::Zero();   ///< operating input (absolute)
  /// The trim the point came from (linearize_at_trim only).
  std::optional<TrimResult> trim;
  /// Table lookups outside the data range at (x0, u0) (values held: extrapolated).
  long clamped_lookups = 0;
  /// Table arguments that sit on a breakpoint where the table's derivative
  /// has a kink (every breakpoint with linear interpolation, the data's ends
  /// with the monotone cubic): there A and B hold the one-sided slope of the
  /// segment the lookup picked, and a nearby point can differ by the jump.
  std::vector<BreakpointHit> on_breakpoints;

  /// Machine names and SI units of the states and inputs, in index order.
  static const std::array<std::string_view, kNumStates>& state_names() { return kStateNames; }
  static const std::array<std::string_view, kNumStates>& state_units() { return kStateUnits; }
  static const std::array<std::string_view, kNumInputs>& input_names() { return kInputNames; }
  static const std::array<std::string_view, kNumInputs>& input_units() { return kInputUnits; }

  /// The trim residual scaled to g units, `[V'/g, alpha' V/g, q' Iyy/(m g cbar)]`
  /// as in trim.h, is below `tolerance_g` and theta', h' are below
  /// `tolerance_g * g` (rad/s, m/s) -- i.e. (x0, u0) is an equilibrium.
  bool is_equilibrium(const Aircraft& ac, double tolerance_g = 1e-8) const;

  /// Eigenvalues of A and the identified modes (linear/modes.h).
  ModalAnalysis modes() const { return analyze_modes(a); }

  /// Multi-line report: point, A, B, affine term, eigenvalues and modes.
  std::string FullReport() const;

  /// JSON object: `"A"` (5 rows of 5), `"B"` (5 rows of 3), `"states"`,
  /// `"inputs"` (names), `"units"` ({"states": [...], "inputs": [...]}),
  /// `"x0"`, `"u0"`, `"xdot0"` (arrays, SI), `"eigenvalues"` ([{"re","im"}]),
  /// `"modes"` (modes.h), `"clamped_lookups"`, `"on_breakpoints"`
  /// ([{"table", "axis", "value"}]) and `"trim"` (TrimResult JSON or
  /// null). Non-finite numbers are written as null.
  nlohmann::json to_json() const;
};

/// First-order Taylor expansion of the nonlinear model at any `(x, u)`
/// (trim or not; the affine term is `xdot0`).
/// @param x state (SI, StateIndex order), finite, speed > 0
/// @param u absolute input (rad, rad, N per engine), finite
/// @throws InputError for a non-finite component or a non-positive speed.
LinearModel linearize(const Aircraft& ac, const AeroOptions& aero, const StateVectord& x,
                      const InputVectord& u);

/// Trims in paper mode at `(alpha, V, h)` (trim.h) and linearises there.
/// A trim that does not converge or violates a limit is not an exception:
/// the model is built at the best iterate and `trim` says what happened
/// (`xdot0` is then the non-zero residual).
/// @throws InputError if `(alpha, V, h)` is outside the model's range (trim.h).
LinearModel linearize_at_trim(const Aircraft& ac, const AeroOptions& aero, double alpha_rad,
                              double speed_m_s, double altitude_m,
                              const TrimOptions& options = {});

/// Trims with `request` (any mode, trim/trim_request.h) and linearises there;
/// a failed trim is reported in `trim`, as above.
/// @throws InputError for invalid trim arguments.
LinearModel linearize_at_trim(const Aircraft& ac, const AeroOptions& aero, const TrimRequest& request,
                              const TrimOptions& options = {});

}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
/// @file
/// Stability and control derivatives of the nonlinear B747 model at a point
/// (normally a trim of any mode): non-dimensional CL, CD, Cm derivatives in
/// stability axes and dimensional X, Z, M derivatives in body and stability
/// axes, with the four-state (u, w, q, theta) model and modes they give.
///
/// They are exact derivatives of the same templated code as the equations of
/// motion (aero/aero_model.h, model/longitudinal_dynamics.h), by
/// forward-mode AD; no finite differences. Build-up terms can be switched off
/// one at a time in AeroOptions to see what each contributes.
///
/// ## Conventions (Etkin & Reid; CR-2144 Section IX)
///
/// * Non-dimensional: CL and CD are lift and drag (perpendicular and parallel
///   to the velocity), Cm the pitching moment about the cg (no thrust). Angles
///   per rad; `q_hat = q cbar / (2V)`, `alpha_dot_hat = alpha' cbar / (2V)`;
///   `mach` is per unit Mach at constant altitude and `u_hat = M d/dM` is per
///   unit `u / V0` (Etkin's C_Lu). The load factor in the inertia-relief terms
///   follows the lift (n_z = q S CL / (m g)), so every derivative includes
///   the relief the model applies; switch `load_factor_terms` off to see it.
/// * Dimensional: forces per unit mass and moment per unit Iyy, SI:
///   `Xu = (1/m) dX/du` (1/s), `Xw` (1/s), `Zwdot` (-), `Zq` (m/s per rad/s),
///   `Mu`, `Mw` (1/(m s)), `Mwdot` (1/m), `Mq` (1/s); controls per rad
///   (elevator, stabilizer) and per N of thrust per engine. X, Z include the
///   thrust (constant per engine, so it only enters the thrust column), not
///   the weight (the theta terms of the four-state model carry gravity).
///   Body axes: x along the fuselage reference; stability axes: x along the
///   trimmed velocity (body axes rotated by alpha0).
/// * Four-state model, x = (du, dw, dq, dtheta) in the chosen axes, q0 = 0:
///
///       du' = Xu du + Xw dw + Xudot du' + Xwdot dw' + (Xq - w0) dq - g cos(theta0) dtheta
///       dw' = Zu du + Zw dw + Zudot du' + Zwdot dw' + (Zq + u0) dq - g sin(theta0) dtheta
///       dq' = Mu du + Mw dw + Mudot du' + Mwdot dw' + Mq dq,     dtheta' = dq
///
///   (the u' terms vanish in stability axes, where this is Etkin's form).
///
///   It is the model's Jacobian with the altitude left out (tested).
#pragma once

#include <array>
#include <complex>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include "aerolpv/core/enum_names.h"
#include "aerolpv/aero/aero_options.h"
#include "aerolpv/model/aircraft.h"
#include "aerolpv/linear/modes.h"
#include "aerolpv/model/state.h"
#include "aerolpv/trim/trim.h"
#include "aerolpv/trim/trim_request.h"

namespace aerolpv {

/// A coefficient and its first derivatives (see the file comment for units).
struct CoefficientDerivatives {
  double value = 0.0;
  double alpha = 0.0;           ///< per rad
  double mach = 0.0;            ///< per unit Mach, constant altitude
  double u_hat = 0.0;           ///< per unit u/V0: mach * d/dMach
  double q_hat = 0.0;           ///< per rad of q cbar/(2V)
  double alpha_dot_hat = 0.0;   ///< per rad of alpha' cbar/(2V)
  double elevator = 0.0;        ///< per rad
  double stabilizer = 0.0;      ///< per rad
};

/// CL, CD and Cm with their derivatives, stability axes.
struct NondimensionalDerivatives {
  CoefficientDerivatives cl;
  CoefficientDerivatives cd;
  CoefficientDerivatives cm;  ///< about the cg
};

/// Which axes the dimensional derivatives are in.
enum class DerivativeAxes {
  kBody,       ///< x along the fuselage reference line
  kStability,  ///< x along the trimmed velocity
};

template <>
struct EnumNames<DerivativeAxes> {
  static constexpr std::string_view kWhat = "derivative axes";
  static constexpr std::array<std::pair<DerivativeAxes, std::string_view>, 2> kNames{{
      {DerivativeAxes::kBody, "body"}, {DerivativeAxes::kStability, "stability"}}};
};

/// "body" or "stability".
std::string_view to_string(DerivativeAxes axes);

/// Dimensional derivatives in one set of axes (file comment): forces per
/// unit mass, moment per Iyy, SI.
struct DimensionalDerivatives {
  DerivativeAxes axes = DerivativeAxes::kBody;
  double u0_m_s = 0.0;      ///< trimmed velocity along x of these axes
  double w0_m_s = 0.0;      ///< and along z (0 in stability axes)
  double theta0_rad = 0.0;  ///< pitch angle of x of these axes above the horizon
  double xu = 0.0, xw = 0.0, xwdot = 0.0, xq = 0.0;
  double zu = 0.0, zw = 0.0, zwdot = 0.0, zq = 0.0;
  double mu = 0.0, mw = 0.0, mwdot = 0.0, mq = 0.0;
  /// u' derivatives: alpha' = (u w' - w u') / V^2, so they are -(w0/u0) times
  /// the w' ones; zero in stability axes, small in body axes.
  double xudot = 0.0, zudot = 0.0, mudot = 0.0;
  double x_elevator = 0.0, z_elevator = 0.0, m_elevator = 0.0;        ///< per rad
  double x_stabilizer = 0.0, z_stabilizer = 0.0, m_stabilizer = 0.0;  ///< per rad
  double x_thrust = 0.0, z_thrust = 0.0, m_thrust = 0.0;              ///< per N per engine

  /// The four-state matrix A (x = du, dw, dq, dtheta) of the file comment.
  Eigen::Matrix4d four_state_a() const;
  /// Its input matrix B (columns elevator, stabilizer, thrust).
  Eigen::Matrix<double, 4, 3> four_state_b() const;
};

/// Short period and phugoid of a four-state (u, w, q, theta) model. The two
/// faster eigenvalues are the short period, the two slower the phugoid
/// (complex pairs kept together); characteristics as in modes.h (two real
/// roots: omega_n = sqrt(l1 l2), zeta = -(l1 + l2) / (2 omega_n) when l1 l2 > 0).
/// `participation` is not computed (left zero) for these.
struct FourStateModes {
  ModeInfo short_period;
  ModeInfo phugoid;
  std::vector<std::complex<double>> eigenvalues;  ///< decreasing modulus
};

/// Modes of a four-state matrix. @throws InputError for a non-finite entry.
FourStateModes analyze_four_state_modes(const Eigen::Matrix4d& a);

/// The flight condition the derivatives were taken at.
struct DerivativePoint {
  double alpha_rad = 0.0;
  double speed_m_s = 0.0;
  double altitude_m = 0.0;
  double theta_rad = 0.0;
  double mach = 0.0;
  double dynamic_pressure_pa = 0.0;
  double load_factor = 0.0;  ///< n_z = L / (m g)
};

/// Everything `stability_derivatives` computes.
struct StabilityDerivatives {
  AeroOptions aero;  ///< the model (and switched-off terms) they belong to
  DerivativePoint point;
  NondimensionalDerivatives nondimensional;
  DimensionalDerivatives body;
  DimensionalDerivatives stability;
  FourStateModes four_state_modes;  ///< of body.four_state_a() (same in either axes)
  std::optional<TrimResult> trim;   ///< the trim the point came from (trim overload only)
  long clamped_lookups = 0;         ///< table lookups held at a table's end
  /// Table arguments on a breakpoint where the derivative has a kink
  /// (tables/table.h): the derivatives there are one-sided.
  std::vector<BreakpointHit> on_breakpoints;

  /// JSON object (SI; names as the fields, non-finite numbers as null).
  nlohmann::json to_json() const;
  /// A readable table.
  std::string FullReport() const;
};

/// Derivatives at the state `x` (SI, StateIndex order, q must be 0) and
/// absolute input `u`. The point need not be a trim, but the four-state
/// model is only meaningful at one.
/// @throws InputError for a non-finite component, speed <= 0 or q != 0.
StabilityDerivatives stability_derivatives(const Aircraft& ac, const AeroOptions& aero,
                                           const StateVectord& x, const InputVectord& u);

/// Trims with `request` (any mode, trim/trim_request.h) and takes the
/// derivatives there. A trim that fails or violates a limit is reported in
/// `trim`, not thrown; a pull-up (q != 0) is rejected.
/// @throws InputError for invalid trim arguments or a pull-up request.
StabilityDerivatives stability_derivatives_at_trim(const Aircraft& ac, const AeroOptions& aero,
                                                   const TrimRequest& request,
                                                   const TrimOptions& options = {});

}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/qlpv/function_substitution_model.h"

#include <cmath>

#include <fmt/format.h>

#include "aerolpv/core/error.h"
#include "aerolpv/core/scalar.h"
#include "aerolpv/core/validate.h"
#include "aerolpv/qlpv/qlpv_form_model.h"
#include "aerolpv/qlpv/trim_failure_policy.h"
#include "qlpv_internal.h"

namespace aerolpv {
namespace {
/// |q| below which an at-alpha trim counts as level flight, rad/s (the trim
/// tolerance gives ~1e-12).
constexpr double kLevelPitchRateTolerance_rad_s = 1e-8;
}  // namespace
namespace {

using S = StateIndex;
constexpr int kZState[3] = {S::kAlpha, S::kSpeed, S::kAltitude};

}  // namespace

void FunctionSubstitutionOptions::Validate() const {
  require_finite("FunctionSubstitutionOptions.trim_alpha_rad", trim_alpha_rad);
  require_finite("FunctionSubstitutionOptions.trim_speed_m_s", trim_speed_m_s);
  require_finite("FunctionSubstitutionOptions.trim_altitude_m", trim_altitude_m);
  decomposition.Validate();
  trim.Validate();
}

FunctionSubstitutionModel::FunctionSubstitutionModel(std::shared_ptr<const Aircraft> aircraft, AeroOptions aero,
                                                     FunctionSubstitutionOptions options)
    : aircraft_(std::move(aircraft)), aero_(aero), options_(std::move(options)) {
  if (!aircraft_) throw InputError("FunctionSubstitutionModel: the aircraft is null");
  options_.Validate();
  trim_ = trim_scheduling_point(*aircraft_, aero_, options_.trim_alpha_rad, options_.trim_speed_m_s,
                                options_.trim_altitude_m, options_.trim);
  if (trim_.converged && std::abs(trim_.state.q_rad_s) > kLevelPitchRateTolerance_rad_s) {
    // Without a stabilizer the trim at (alpha, V, h) pulls up or pushes over;
    // the model is built about an equilibrium, the level trim at (V, h).
    const TrimResult level = trim_conventional(*aircraft_, aero_, options_.trim_speed_m_s, options_.trim_altitude_m,
                                               0.0, FixedEffector::kStabilizer, 0.0, options_.trim);
    const std::string hint = level.converged ? fmt::format("; the level trim at this V and h has alpha {:.6f} deg",
                                                           level.state.alpha_rad * units::kRadToDeg)
                                             : std::string("; there is no level trim at this V and h");
    throw InputError(fmt::format(
        "function substitution: the trim point (alpha {:.3f} deg, V {} m/s, h {} m) is not an equilibrium: {} "
        "has no stabilizer and trims there only in a pull-up or push-over (n = {:.4f} g), but the model needs "
        "level flight{}",
        options_.trim_alpha_rad * units::kRadToDeg, options_.trim_speed_m_s, options_.trim_altitude_m,
        aircraft_->params.name, trim_.load_factor, hint));
  }
  if (!trim_.acceptable) {
    throw InputError(fmt::format(
        "function substitution: the trim point (alpha {:.3f} deg, V {} m/s, h {} m) does not trim acceptably: {}",
        options_.trim_alpha_rad * units::kRadToDeg, options_.trim_speed_m_s, options_.trim_altitude_m,
        trim_failure_reason(trim_)));
  }
  x_eq_ = trim_.state.to_vector();
  u_eq_ = trim_.controls.to_vector();
  z_eq_ = qlpv_internal::scheduling_of(x_eq_);
  theta_eq_ = x_eq_(S::kPitch);
  q_eq_ = x_eq_(S::kPitchRate);

  const DecompositionCoefficients f_eq = nonlinear_part_jacobian(z_eq_);
  decomposition_ = decompose_function([this](const Eigen::Vector3d& z) { return nonlinear_part(z); }, z_eq_, f_eq,
                                      options_.decomposition, summary_);
  if (!summary_.ok()) {
    throw InputError("function substitution: the decomposition failed, no model built: " + summary_.message);
  }
}

StateVectord FunctionSubstitutionModel::nonlinear_part(const Eigen::Vector3d& z) const {
  const StateVectord x = qlpv_internal::state_of(z, Eigen::Vector2d(q_eq_, theta_eq_));
  return qlpv_form_derivatives<double>(*aircraft_, aero_, x, u_eq_, theta_eq_, q_eq_);
}

DecompositionCoefficients FunctionSubstitutionModel::nonlinear_part_jacobian(const Eigen::Vector3d& z) const {
  using Ad = AutoDiffN<3>;
  StateVector<Ad> x;
  for (int i = 0; i < 3; ++i) x(kZState[i]) = make_variable<Ad>(z(i), 3, i);
  x(S::kPitchRate) = Ad(q_eq_);
  x(S::kPitch) = Ad(theta_eq_);
  InputVector<Ad> u;
  for (int j = 0; j < kNumInputs; ++j) u(j) = Ad(u_eq_(j));
  const StateVector<Ad> f = qlpv_form_derivatives<Ad>(*aircraft_, aero_, x, u, theta_eq_, q_eq_);
  DecompositionCoefficients out;
  for (int r = 0; r < kNumStates; ++r) out.row(r) = f(r).derivatives().transpose();
  return out;
}

FunctionSubstitutionModel::Matrices FunctionSubstitutionModel::matrices(const Eigen::Vector3d& z) const {
  Matrices m;
  const DecompositionCoefficients fz = decomposition_.interpolate(z, &m.clamped);
  const QlpvFormMatrices form = qlpv_form_matrices(*aircraft_, aero_, z, theta_eq_, q_eq_, u_eq_);
  for (int i = 0; i < 3; ++i) m.a.col(kZState[i]) = fz.col(i);
  m.a.col(S::kPitchRate) = form.a.col(S::kPitchRate);
  m.a.col(S::kPitch) = form.a.col(S::kPitch);
  m.b = form.b;
  return m;
}

void FunctionSubstitutionModel::derivatives(double /*t_s*/, const StateVectord& x, const InputVectord& u,
                                            StateVectord& xdot, EvalDiagnostics& diag) const {
  ++diag.rhs_evaluations;
  const Matrices m = matrices(qlpv_internal::scheduling_of(x));
  xdot = m.a * (x - x_eq_) + m.b * (u - u_eq_);
  if (m.clamped) qlpv_internal::record_clamp("function-substitution grid", diag);
}

}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/qlpv/state_transformation_model.h"

#include "aerolpv/core/error.h"
#include "aerolpv/linear/jacobian.h"
#include "qlpv_internal.h"

namespace aerolpv {
namespace {

using S = StateIndex;
using Z = SchedulingIndex;
using W = NonSchedulingIndex;

/// State index of each scheduling / non-scheduling component.
constexpr int kZState[3] = {S::kAlpha, S::kSpeed, S::kAltitude};
constexpr int kWState[2] = {S::kPitchRate, S::kPitch};

}  // namespace

StateTransformationModel::StateTransformationModel(std::shared_ptr<const Aircraft> aircraft,
                                                   AeroOptions aero,
                                                   StateTransformationOptions options)
    : aircraft_(std::move(aircraft)), aero_(aero), options_(std::move(options)) {
  if (!aircraft_) throw InputError("StateTransformationModel: the aircraft is null");
  options_.Validate();
}

void StateTransformationModel::reset_warm_start() const { warm_start_.reset(); }

StateTransformationMatrices StateTransformationModel::matrices_at(const Eigen::Vector3d& z) const {
  StateTransformationMatrices out;
  const bool warm = options_.retrim.warm_start;
  const TrimOptions trim_options = warm ? warm_start_.apply(options_.retrim.trim) : options_.retrim.trim;
  bool clamped = false;
  const Eigen::Vector3d zc = clamp_to_data_range(*aircraft_, z, clamped);
  out.outside_data_range = clamped;
  trim_function(*aircraft_, aero_, zc, trim_options, out.trim);
  if (warm) warm_start_.remember(out.trim.trim.converged, out.trim.trim.controls);
  // Coefficients of the (affine) eq. (31) model about the trim of z: the
  // derivatives of f with respect to (w, u) there.
  const StateVectord x_eq = qlpv_internal::state_of(zc, out.trim.w_eq);
  const ModelJacobians j = model_jacobians(*aircraft_, aero_, x_eq, out.trim.u_eq);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 2; ++c) out.a12(r, c) = j.a(kZState[r], kWState[c]);
    out.b1.row(r) = j.b.row(kZState[r]);
  }
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 2; ++c) out.a22(r, c) = j.a(kWState[r], kWState[c]);
    out.b2.row(r) = j.b.row(kWState[r]);
  }
  return out;
}

void StateTransformationModel::derivatives(double t_s, const StateVectord& x, const InputVectord& u,
                                           StateVectord& xdot, EvalDiagnostics& diag) const {
  ++diag.rhs_evaluations;
  const Eigen::Vector3d z = qlpv_internal::scheduling_of(x);
  const StateTransformationMatrices m = matrices_at(z);
  const Eigen::Vector2d eta_w = qlpv_internal::non_scheduling_of(x) - m.trim.w_eq;
  const Eigen::Vector3d eta_u = u - m.trim.u_eq;
  // Eq. (7), with the family's own w' (theta' = q_eq of the pull-up trim of an
  // aircraft without a stabilizer; zero for a level trim).
  const Eigen::Vector3d z_dot = m.a12 * eta_w + m.b1 * eta_u;
  const Eigen::Vector2d eta_w_dot = m.trim.w_dot_eq + (m.a22_transformed() * eta_w + m.b2_transformed() * eta_u);
  // Back to the interface coordinates: w' = eta_w' + (dw_eq/dz) z'.
  const Eigen::Vector2d w_dot = eta_w_dot + m.trim.dw_dz * z_dot;
  xdot(S::kAlpha) = z_dot(Z::kAlpha);
  xdot(S::kSpeed) = z_dot(Z::kSpeed);
  xdot(S::kAltitude) = z_dot(Z::kAltitude);
  xdot(S::kPitchRate) = w_dot(W::kPitchRate);
  xdot(S::kPitch) = w_dot(W::kPitch);

  qlpv_internal::record_trim_clamps(m.trim.trim, diag);
  if (m.outside_data_range) {
    record_trim_failure(options_.retrim.policy, t_s, z,
                        "outside the model's data range (trimmed at the nearest point of the range)", diag);
  } else if (is_trim_failure(m.trim.trim, options_.retrim.criterion)) {
    record_trim_failure(options_.retrim.policy, t_s, z, trim_failure_reason(m.trim.trim), diag);
  }
  if (diag.stop_requested) qlpv_internal::make_finite(xdot);
}

}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/qlpv/jacobian_model.h"

#include "aerolpv/core/error.h"
#include "qlpv_internal.h"

namespace aerolpv {

JacobianModel::JacobianModel(std::shared_ptr<const Aircraft> aircraft, AeroOptions aero,
                             JacobianModelOptions options)
    : aircraft_(std::move(aircraft)), aero_(aero), options_(std::move(options)) {
  if (!aircraft_) throw InputError("JacobianModel: the aircraft is null");
  options_.Validate();
}

void JacobianModel::reset_warm_start() const { warm_start_.reset(); }

JacobianModel::Linearization JacobianModel::linearization_at(const Eigen::Vector3d& z) const {
  Linearization out;
  const bool warm = options_.retrim.warm_start;
  const TrimOptions trim_options = warm ? warm_start_.apply(options_.retrim.trim) : options_.retrim.trim;
  bool clamped = false;
  const Eigen::Vector3d zc = clamp_to_data_range(*aircraft_, z, clamped);
  out.outside_data_range = clamped;
  out.trim = trim_scheduling_point(*aircraft_, aero_, zc(0), zc(1), zc(2), trim_options);
  if (warm) warm_start_.remember(out.trim.converged, out.trim.controls);
  out.x_eq = out.trim.state.to_vector();
  out.u_eq = out.trim.controls.to_vector();
  out.jacobians = model_jacobians(*aircraft_, aero_, out.x_eq, out.u_eq);
  return out;
}

void JacobianModel::derivatives(double t_s, const StateVectord& x, const InputVectord& u,
                                StateVectord& xdot, EvalDiagnostics& diag) const {
  ++diag.rhs_evaluations;
  const Eigen::Vector3d z = qlpv_internal::scheduling_of(x);
  const Linearization lin = linearization_at(z);
  const ModelJacobians& j = lin.jacobians;
  xdot = j.xdot + j.a * (x - lin.x_eq) + j.b * (u - lin.u_eq);
  qlpv_internal::record_trim_clamps(lin.trim, diag);
  if (lin.outside_data_range) {
    record_trim_failure(options_.retrim.policy, t_s, z,
                        "outside the model's data range (trimmed at the nearest point of the range)", diag);
  } else if (is_trim_failure(lin.trim, options_.retrim.criterion)) {
    record_trim_failure(options_.retrim.policy, t_s, z, trim_failure_reason(lin.trim), diag);
  }
  if (diag.stop_requested) qlpv_internal::make_finite(xdot);
}

}  // namespace aerolpv

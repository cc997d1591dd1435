// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/trim/trim_functions.h"

#include <Eigen/LU>

#include "aerolpv/core/scalar.h"
#include "aerolpv/model/longitudinal_dynamics.h"
#include "trim_solver.h"

namespace aerolpv {
namespace {

/// The definitions of the paper-mode equilibrium non-scheduling state:
/// level flight, q_eq = 0 and theta_eq = alpha + gamma_eq with gamma_eq = 0.
template <class T>
Eigen::Matrix<T, 2, 1> equilibrium_w(const Eigen::Matrix<T, 3, 1>& z) {
  const double gamma_eq = 0.0;
  Eigen::Matrix<T, 2, 1> w;
  w(NonSchedulingIndex::kPitchRate) = 0.0 * z(SchedulingIndex::kAlpha);
  w(NonSchedulingIndex::kPitch) = z(SchedulingIndex::kAlpha) + gamma_eq;
  return w;
}

}  // namespace

void trim_function(const Aircraft& ac, const AeroOptions& aero, const Eigen::Vector3d& z,
                   const TrimOptions& options, TrimFunctionValue& out) {
  using Ad6 = AutoDiffN<6>;
  using Ad3 = AutoDiffN<3>;
  out.trim = trim_scheduling_point(ac, aero, z(SchedulingIndex::kAlpha), z(SchedulingIndex::kSpeed),
                                   z(SchedulingIndex::kAltitude), options);
  // Without a stabilizer the family's pitch rate is the second unknown.
  const bool q_free = out.trim.mode == TrimMode::kAtAlpha;

  // w_eq and its derivative from the definitions, by AD.
  Eigen::Matrix<Ad3, 3, 1> za;
  for (int i = 0; i < 3; ++i) za(i) = make_variable<Ad3>(z(i), 3, i);
  const Eigen::Matrix<Ad3, 2, 1> wa = equilibrium_w(za);
  for (int i = 0; i < 2; ++i) {
    out.w_eq(i) = wa(i).value();
    out.dw_dz.row(i) = wa(i).derivatives().transpose();
  }
  out.u_eq = out.trim.controls.to_vector();
  const double q_eq = q_free ? out.trim.state.q_rad_s : 0.0;
  if (q_free) out.w_eq(NonSchedulingIndex::kPitchRate) += q_eq;
  out.w_dot_eq.setZero();
  out.w_dot_eq(NonSchedulingIndex::kPitch) = q_eq;  // theta' = q

  // Implicit-function theorem on r(u, z) = [V', alpha', q'] = 0: one AD pass
  // with u (thrust scaled to order one) in directions 0-2 and z in 3-5.
  const double ts = trim_internal::thrust_scale(ac);
  Eigen::Matrix<Ad6, 3, 1> zz;
  for (int i = 0; i < 3; ++i) zz(i) = make_variable<Ad6>(z(i), 6, 3 + i);
  const Eigen::Matrix<Ad6, 2, 1> w6 = equilibrium_w(zz);
  StateVector<Ad6> x;
  x(StateIndex::kAlpha) = zz(SchedulingIndex::kAlpha);
  x(StateIndex::kPitchRate) = w6(NonSchedulingIndex::kPitchRate);
  x(StateIndex::kSpeed) = zz(SchedulingIndex::kSpeed);
  x(StateIndex::kPitch) = w6(NonSchedulingIndex::kPitch);
  x(StateIndex::kAltitude) = zz(SchedulingIndex::kAltitude);
  InputVector<Ad6> u;
  u(InputIndex::kElevator) = make_variable<Ad6>(out.u_eq(InputIndex::kElevator), 6, 0);
  if (q_free) {
    x(StateIndex::kPitchRate) += make_variable<Ad6>(q_eq, 6, 1);
    u(InputIndex::kStabilizer) = Ad6(out.u_eq(InputIndex::kStabilizer));
  } else {
    u(InputIndex::kStabilizer) = make_variable<Ad6>(out.u_eq(InputIndex::kStabilizer), 6, 1);
  }
  u(InputIndex::kThrust) = make_variable<Ad6>(out.u_eq(InputIndex::kThrust) / ts, 6, 2) * ts;
  const StateVector<Ad6> f = longitudinal_derivatives<Ad6>(ac, aero, x, u);
  const int rows[3] = {StateIndex::kSpeed, StateIndex::kAlpha, StateIndex::kPitchRate};
  Eigen::Matrix3d dr_du, dr_dz;
  for (int i = 0; i < 3; ++i) {
    dr_du.row(i) = f(rows[i]).derivatives().head<3>().transpose();
    dr_dz.row(i) = f(rows[i]).derivatives().tail<3>().transpose();
  }
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(dr_du);
  out.derivatives_valid = out.trim.converged && lu.rank() == 3;
  if (out.derivatives_valid) {
    out.du_dz = -lu.solve(dr_dz);
    out.du_dz.row(InputIndex::kThrust) *= ts;
    if (q_free) {
      // q_eq(z) is the second unknown; the stabilizer is held.
      out.dw_dz.row(NonSchedulingIndex::kPitchRate) += out.du_dz.row(InputIndex::kStabilizer);
      out.du_dz.row(InputIndex::kStabilizer).setZero();
    }
    out.derivatives_valid = out.du_dz.allFinite();
  }
  if (!out.derivatives_valid) out.du_dz.setZero();
}

TrimFunctionValue trim_function(const Aircraft& ac, const AeroOptions& aero,
                                const Eigen::Vector3d& z, const TrimOptions& options) {
  TrimFunctionValue out;
  trim_function(ac, aero, z, options, out);
  return out;
}

}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/qlpv/qlpv_form_model.h"

#include <cmath>
#include <type_traits>

#include <fmt/format.h>

#include "aerolpv/model/aerodynamics.h"
#include "aerolpv/atmosphere/isa.h"
#include "aerolpv/model/longitudinal_dynamics.h"
#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/core/validate.h"
#include "qlpv_internal.h"
#include "aerolpv/core/tangent.h"

namespace aerolpv {
namespace {

using ad::Tangent;

/// (27-28): cos and sin of theta affine in dtheta = theta - theta_eq; the
/// flight-path terms are cos(theta - alpha), sin(theta - alpha) expanded with
/// them. Everything else in the equations of motion is exact
/// (model/longitudinal_dynamics.h, longitudinal_derivatives_with).
struct Eq27Attitude {
  double theta_eq;
  template <class T>
  AttitudeTerms<T> operator()(const T& theta, const T& alpha) const {
    using std::cos;
    using std::sin;
    const T dth = theta - theta_eq;
    const T cth = std::cos(theta_eq) - std::sin(theta_eq) * dth;
    const T sth = std::sin(theta_eq) + std::cos(theta_eq) * dth;
    const T ca = cos(alpha), sa = sin(alpha);
    return {cth, sth, cth * ca + sth * sa, sth * ca - cth * sa};
  }
};

/// (29-30): the drag at q_eq and its q-derivative there, as one dual number
/// (value, derivative), computed by pushing q = q_eq + 1 epsilon through the
/// same lift build-up (aero_terms, solve_lift) and drag tables as the
/// nonlinear model; every other argument is held.
template <class T>
Tangent<T> drag_at_q_eq(const DragContext<T>& c, double q_eq, LookupCounter* counter) {
  using D = Tangent<T>;
  using ad::constant;
  const AeroCondition<T>& k = c.condition;
  const D q(make_constant<T>(q_eq), make_constant<T>(1.0));
  const AeroCondition<D> cond{constant(k.alpha_rad), q, constant(k.speed_m_s), constant(k.altitude_m),
                              constant(k.mach), constant(k.elevator_rad), constant(k.stabilizer_rad),
                              constant(k.density_kg_m3)};
  const AeroTerms<D> at = aero_terms(c.aircraft, c.options, cond, nullptr);
  const LiftSolution<D> lift =
      solve_lift<D>(c.aircraft.params, at, q, cond.speed_m_s, constant(c.qs), constant(c.sin_alpha),
                    constant(c.cos_alpha), constant(c.thrust_total), constant(c.cos_gamma));
  const D cl_star = lift.cl - at.cl_controls;
  return drag_after_lift(c.aircraft, c.options, cond, lift.cl, cl_star, lift.alpha_dot_rad_s, lift.load_factor,
                         counter);
}

/// CD(q_eq) + dCD/dq|_{q_eq} (q - q_eq), keeping the two parts when asked.
struct Eq29Drag {
  double q_eq;
  QlpvFormDrag* parts = nullptr;  ///< receives the parts (double only)
  template <class T>
  T operator()(const DragContext<T>& c, LookupCounter* counter) const {
    const Tangent<T> cd_eq = drag_at_q_eq<T>(c, q_eq, counter);
    const T cd = cd_eq.v + cd_eq.d * (c.condition.q_rad_s - q_eq);
    if constexpr (std::is_same_v<T, double>) {
      if (parts) *parts = {cd, cd_eq.v, cd_eq.d};
    }
    return cd;
  }
};

}  // namespace

template <class T>
StateVector<T> qlpv_form_derivatives(const Aircraft& ac, const AeroOptions& opt,
                                     const StateVector<T>& x, const InputVector<T>& u,
                                     double theta_eq, double q_eq, LookupCounter* counter) {
  return longitudinal_derivatives_with(ac, opt, x, u, Eq27Attitude{theta_eq}, Eq29Drag{q_eq}, counter);
}

template StateVector<double> qlpv_form_derivatives<double>(const Aircraft&, const AeroOptions&,
                                                           const StateVector<double>&,
                                                           const InputVector<double>&, double,
                                                           double, LookupCounter*);
template StateVector<AutoDiffXd> qlpv_form_derivatives<AutoDiffXd>(
    const Aircraft&, const AeroOptions&, const StateVector<AutoDiffXd>&,
    const InputVector<AutoDiffXd>&, double, double, LookupCounter*);
template StateVector<AutoDiffN<3>> qlpv_form_derivatives<AutoDiffN<3>>(
    const Aircraft&, const AeroOptions&, const StateVector<AutoDiffN<3>>&,
    const InputVector<AutoDiffN<3>>&, double, double, LookupCounter*);
template StateVector<AutoDiffN<5>> qlpv_form_derivatives<AutoDiffN<5>>(
    const Aircraft&, const AeroOptions&, const StateVector<AutoDiffN<5>>&,
    const InputVector<AutoDiffN<5>>&, double, double, LookupCounter*);
template StateVector<AutoDiffN<8>> qlpv_form_derivatives<AutoDiffN<8>>(
    const Aircraft&, const AeroOptions&, const StateVector<AutoDiffN<8>>&,
    const InputVector<AutoDiffN<8>>&, double, double, LookupCounter*);

QlpvFormDrag qlpv_form_drag(const Aircraft& ac, const AeroOptions& opt, const StateVectord& x,
                            const InputVectord& u, double theta_eq, double q_eq) {
  QlpvFormDrag parts;
  (void)longitudinal_derivatives_with(ac, opt, x, u, Eq27Attitude{theta_eq}, Eq29Drag{q_eq, &parts});
  return parts;
}

ModelJacobians qlpv_form_jacobians(const Aircraft& ac, const AeroOptions& opt,
                                   const StateVectord& x, const InputVectord& u, double theta_eq,
                                   double q_eq, LookupCounter* counter) {
  return jacobians_of(
      [&](const StateVector<JacobianAd>& xa, const InputVector<JacobianAd>& ua) {
        return qlpv_form_derivatives<JacobianAd>(ac, opt, xa, ua, theta_eq, q_eq, counter);
      },
      x, u);
}

QlpvFormMatrices qlpv_form_matrices(const Aircraft& ac, const AeroOptions& opt,
                                    const Eigen::Vector3d& z, double theta_eq, double q_eq,
                                    const InputVectord& u_ref) {
  // Seed (q, theta, u) only: 5 directions.
  constexpr int kN = 2 + kNumInputs;
  using Ad = AutoDiffN<kN>;
  StateVector<Ad> xa;
  xa(StateIndex::kAlpha) = Ad(z(SchedulingIndex::kAlpha));
  xa(StateIndex::kSpeed) = Ad(z(SchedulingIndex::kSpeed));
  xa(StateIndex::kAltitude) = Ad(z(SchedulingIndex::kAltitude));
  xa(StateIndex::kPitchRate) = make_variable<Ad>(q_eq, kN, 0);
  xa(StateIndex::kPitch) = make_variable<Ad>(theta_eq, kN, 1);
  InputVector<Ad> ua;
  for (int j = 0; j < kNumInputs; ++j) ua(j) = make_variable<Ad>(u_ref(j), kN, 2 + j);
  const StateVector<Ad> f = qlpv_form_derivatives<Ad>(ac, opt, xa, ua, theta_eq, q_eq, nullptr);
  QlpvFormMatrices out;
  for (int i = 0; i < kNumStates; ++i) {
    out.a(i, StateIndex::kPitchRate) = f(i).derivatives()(0);
    out.a(i, StateIndex::kPitch) = f(i).derivatives()(1);
    for (int j = 0; j < kNumInputs; ++j) out.b(i, j) = f(i).derivatives()(2 + j);
    out.f(i) = f(i).value() - out.a(i, StateIndex::kPitchRate) * q_eq - out.b.row(i).dot(u_ref);
  }
  return out;
}

QlpvFormModel::QlpvFormModel(std::shared_ptr<const Aircraft> aircraft, AeroOptions aero,
                             double theta_eq_rad, double q_eq_rad_s)
    : aircraft_(std::move(aircraft)), aero_(aero), theta_eq_rad_(theta_eq_rad), q_eq_rad_s_(q_eq_rad_s) {
  if (!aircraft_) throw InputError("QlpvFormModel: the aircraft is null");
  require_finite("QlpvFormModel theta_eq (rad)", theta_eq_rad);
  require_finite("QlpvFormModel q_eq (rad/s)", q_eq_rad_s);
}

void QlpvFormModel::derivatives(double /*t_s*/, const StateVectord& x, const InputVectord& u,
                                StateVectord& xdot, EvalDiagnostics& diag) const {
  ++diag.rhs_evaluations;
  LookupCounter counter;
  xdot = qlpv_form_derivatives<double>(*aircraft_, aero_, x, u, theta_eq_rad_, q_eq_rad_s_, &counter);
  qlpv_internal::record_clamps(counter, diag);
}

QlpvFormMatrices QlpvFormModel::matrices(const Eigen::Vector3d& z, const InputVectord& u_ref) const {
  return qlpv_form_matrices(*aircraft_, aero_, z, theta_eq_rad_, q_eq_rad_s_, u_ref);
}

}  // namespace aerolpv

#include "aerolpv/qlpv/qlpv_form_model.h"

#include <cmath>

#include <fmt/format.h>

#include "aerolpv/aero/aero_coefficients.h"
#include "aerolpv/atmosphere/isa.h"
#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/core/validate.h"
#include "qlpv_internal.h"
#include "tangent.h"

namespace aerolpv {
namespace {

using qlpv_internal::Tangent;

/// The lift closed form of model/longitudinal_dynamics.h (alpha-dot and load
/// factor terms solved exactly), for any scalar S:
///   alpha' = P - Q CL,  CL = (CL_static + dCL/dalphadot P) / (1 + dCL/dalphadot Q - dCL/dnz qS/(m g)).
template <class S>
struct Lift {
  S cl;
  S alpha_dot;
  S nz;
};

template <class S>
Lift<S> solve_lift(const AircraftParams& p, const AeroTerms<S>& at, const S& q, const S& speed,
                   const S& qs, const S& sa, const S& ca, const S& thrust_total,
                   const S& cos_gamma) {
  const double g = units::kStandardGravity;
  const double m = p.mass_kg;
  const double ceps = std::cos(p.thrust_inclination_rad), seps = std::sin(p.thrust_inclination_rad);
  const S big_p = q + (-thrust_total * (sa * ceps + ca * seps) + m * g * cos_gamma) / (m * speed);
  const S big_q = qs / (m * speed);
  const S cl = (at.cl_static + at.dcl_dalphadot * big_p) /
               (1.0 + at.dcl_dalphadot * big_q - at.dcl_dnz * qs / (m * g));
  return {cl, big_p - big_q * cl, qs * cl / (m * g)};
}

/// The eq. (29-30) drag: CD at q_eq and dCD/dq there, as one dual number
/// (value, derivative) computed by pushing q = q_eq + 1 * epsilon through the
/// lift build-up and the drag table.
template <class T>
Tangent<T> drag_at_q_eq(const Aircraft& ac, const AeroOptions& opt, const T& alpha,
                        const T& speed, const T& altitude, const T& mach, const T& qs,
                        const T& sa, const T& ca, const T& thrust_total, const T& cos_gamma,
                        const InputVector<T>& u, double q_eq, LookupCounter* counter) {
  using D = Tangent<T>;
  using qlpv_internal::constant;
  const D q(make_constant<T>(q_eq), make_constant<T>(1.0));
  const AeroCondition<D> cond{constant(alpha), q, constant(speed), constant(altitude),
                              constant(mach), constant<T>(u(InputIndex::kElevator)),
                              constant<T>(u(InputIndex::kStabilizer))};
  const AeroTerms<D> at = aero_terms(ac, opt, cond, nullptr);
  const Lift<D> lift = solve_lift<D>(ac.params, at, q, constant(speed), constant(qs), constant(sa),
                                     constant(ca), constant(thrust_total), constant(cos_gamma));
  const D cl_star = lift.cl - at.cl_controls;
  return drag_coefficient(ac, opt, cl_star, constant(mach), constant(alpha),
                          constant<T>(u(InputIndex::kStabilizer)), counter);
}

}  // namespace

template <class T>
StateVector<T> qlpv_form_derivatives(const Aircraft& ac, const AeroOptions& opt,
                                     const StateVector<T>& x, const InputVector<T>& u,
                                     double theta_eq, double q_eq, LookupCounter* counter) {
  using std::cos;
  using std::sin;
  using S = StateIndex;
  using I = InputIndex;
  const AircraftParams& p = ac.params;
  const double g = units::kStandardGravity;
  const double m = p.mass_kg;

  const T& alpha = x(S::kAlpha);
  const T& q = x(S::kPitchRate);
  const T& speed = x(S::kSpeed);
  const T& theta = x(S::kPitch);
  const T& altitude = x(S::kAltitude);

  const AtmosphereState<T> atm = isa(altitude);
  const T qbar = 0.5 * atm.density_kg_m3 * speed * speed;
  const T mach = speed / atm.speed_of_sound_m_s;
  const T qs = qbar * p.wing_area_m2;
  const T ca = cos(alpha), sa = sin(alpha);
  const double ceps = std::cos(p.thrust_inclination_rad), seps = std::sin(p.thrust_inclination_rad);
  const T thrust_total = static_cast<double>(p.engines) * u(I::kThrust);

  // (27-28): cos/sin theta affine in dth = theta - theta_eq.
  const T dth = theta - theta_eq;
  const T cth = std::cos(theta_eq) - std::sin(theta_eq) * dth;
  const T sth = std::sin(theta_eq) + std::cos(theta_eq) * dth;
  // cos(theta - alpha) and sin(theta - alpha) expanded, then (27-28) inserted.
  const T cos_gamma = cth * ca + sth * sa;
  const T sin_gamma = sth * ca - cth * sa;

  // Lift and moment terms: exact in q.
  const AeroCondition<T> cond{alpha, q, speed, altitude, mach, u(I::kElevator), u(I::kStabilizer)};
  const AeroTerms<T> at = aero_terms(ac, opt, cond, counter);
  const Lift<T> lift = solve_lift<T>(p, at, q, speed, qs, sa, ca, thrust_total, cos_gamma);

  // (29-30): drag linear in q about q_eq.
  const Tangent<T> cd_eq = drag_at_q_eq<T>(ac, opt, alpha, speed, altitude, mach, qs, sa, ca,
                                           thrust_total, cos_gamma, u, q_eq, counter);
  const T cd = cd_eq.v + cd_eq.d * (q - q_eq);

  const T& cl = lift.cl;
  const T fx = -qs * (cd * ca - cl * sa) + thrust_total * ceps - m * g * sth;
  const T fz = -qs * (cd * sa + cl * ca) - thrust_total * seps + m * g * cth;
  const T cn = cl * ca + cd * sa;
  const T cm_ref = at.cm_static + at.dcm_dalphadot * lift.alpha_dot + at.dcm_dnz * lift.nz;
  const T cm_aero = cm_ref + cn * (p.xcg_mac - p.moment_reference_mac);
  const T my = qs * p.mean_chord_m * cm_aero + thrust_total * p.thrust_arm_m;

  StateVector<T> xdot;
  xdot(S::kAlpha) = (-fx * sa + fz * ca) / (m * speed) + q;
  xdot(S::kPitchRate) = my / p.iyy_kg_m2;
  xdot(S::kSpeed) = (fx * ca + fz * sa) / m;
  xdot(S::kPitch) = q;
  xdot(S::kAltitude) = speed * sin_gamma;
  return xdot;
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
  const AircraftParams& p = ac.params;
  const double alpha = x(StateIndex::kAlpha), speed = x(StateIndex::kSpeed);
  const double altitude = x(StateIndex::kAltitude);
  const AtmosphereState<double> atm = isa(altitude);
  const double qs = 0.5 * atm.density_kg_m3 * speed * speed * p.wing_area_m2;
  const double mach = speed / atm.speed_of_sound_m_s;
  const double dth = x(StateIndex::kPitch) - theta_eq;
  const double cth = std::cos(theta_eq) - std::sin(theta_eq) * dth;
  const double sth = std::sin(theta_eq) + std::cos(theta_eq) * dth;
  const double cos_gamma = cth * std::cos(alpha) + sth * std::sin(alpha);
  const double thrust_total = static_cast<double>(p.engines) * u(InputIndex::kThrust);
  const Tangent<double> d =
      drag_at_q_eq<double>(ac, opt, alpha, speed, altitude, mach, qs, std::sin(alpha),
                           std::cos(alpha), thrust_total, cos_gamma, u, q_eq, nullptr);
  return {d.v + d.d * (x(StateIndex::kPitchRate) - q_eq), d.v, d.d};
}

ModelJacobians qlpv_form_jacobians(const Aircraft& ac, const AeroOptions& opt,
                                   const StateVectord& x, const InputVectord& u, double theta_eq,
                                   double q_eq, LookupCounter* counter) {
  constexpr int kN = kNumStates + kNumInputs;
  using Ad = AutoDiffN<kN>;
  StateVector<Ad> xa;
  InputVector<Ad> ua;
  for (int i = 0; i < kNumStates; ++i) xa(i) = make_variable<Ad>(x(i), kN, i);
  for (int j = 0; j < kNumInputs; ++j) ua(j) = make_variable<Ad>(u(j), kN, kNumStates + j);
  const StateVector<Ad> f = qlpv_form_derivatives<Ad>(ac, opt, xa, ua, theta_eq, q_eq, counter);
  ModelJacobians out;
  for (int i = 0; i < kNumStates; ++i) {
    out.xdot(i) = f(i).value();
    out.a.row(i) = f(i).derivatives().head<kNumStates>().transpose();
    out.b.row(i) = f(i).derivatives().tail<kNumInputs>().transpose();
  }
  return out;
}

QlpvFormMatrices qlpv_form_matrices(const Aircraft& ac, const AeroOptions& opt,
                                    const Eigen::Vector3d& z, double theta_eq, double q_eq,
                                    const InputVectord& u_ref) {
  // Seed (q, theta, u) only: 5 directions.
  constexpr int kN = 2 + kNumInputs;
  using Ad = AutoDiffN<kN>;
  StateVector<Ad> xa;
  xa(StateIndex::kAlpha) = Ad(z(0));
  xa(StateIndex::kSpeed) = Ad(z(1));
  xa(StateIndex::kAltitude) = Ad(z(2));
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

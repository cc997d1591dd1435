// SPDX-License-Identifier: Apache-2.0
/// @file
/// The nonlinear longitudinal equations of motion of the B747 (Marcos & Balas
/// 2001, eqs. 14-22), written once and templated on the scalar type, so that
/// the same code gives values (double) and exact Jacobians (AD).
///
/// Body axes, x forward, z down, no wind, flat non-rotating Earth:
///
///     Fx = -qbar S (CD cos a - CL sin a) + N T cos(eps) - m g sin(th)      (20)
///     Fz = -qbar S (CD sin a + CL cos a) - N T sin(eps) + m g cos(th)      (21)
///     V'     = (Fx cos a + Fz sin a) / m                                  (14)
///     alpha' = (-Fx sin a + Fz cos a) / (m V) + q                         (15)
///     q'     = My / Iyy                                                   (16)
///     theta' = q                                                          (17)
///     h'     = V sin(theta - alpha)                                       (18-19)
///     My = qbar S cbar [Cm_0.25 + CN (x_cg - x_ref)] + N T z_T            (22)
///
/// with CN = CL cos a + CD sin a, T the thrust per engine, eps the thrust-line
/// inclination (nose-up) and z_T the thrust moment arm (thrust line below the
/// cg: + thrust pitches the nose up). The lift and moment depend on alpha'
/// and, in the complete model, on the load factor n_z = L / (m g); both are
/// linear in them, so the loop is solved in closed form (docs/model.md).
#pragma once

#include "aerolpv/model/aerodynamics.h"
#include "aerolpv/atmosphere/isa.h"
#include "aerolpv/model/state.h"

namespace aerolpv {

/// Quantities derived on the way to the state derivative (for output and
/// for the quasi-LPV builders).
template <class T>
struct FlightQuantities {
  T mach;
  T dynamic_pressure_pa;
  T cl;                ///< total lift coefficient
  T cd;                ///< total drag coefficient
  T cl_star;           ///< lift without control terms (drag-table argument)
  T cm;                ///< aerodynamic pitching moment coefficient about the cg (no thrust)
  T alpha_dot_rad_s;
  T load_factor;       ///< n_z = L / (m g)
  T flight_path_rad;   ///< gamma = theta - alpha
  T density_kg_m3;
};

/// cos and sin of the pitch attitude theta and of the flight-path angle
/// gamma = theta - alpha, as the equations of motion use them.
template <class T>
struct AttitudeTerms {
  T cos_theta;
  T sin_theta;
  T cos_gamma;
  T sin_gamma;
};

/// The exact attitude terms (the nonlinear model).
struct ExactAttitude {
  template <class T>
  AttitudeTerms<T> operator()(const T& theta, const T& alpha) const {
    using std::cos;
    using std::sin;
    const T gamma = theta - alpha;
    return {cos(theta), sin(theta), cos(gamma), sin(gamma)};
  }
};

/// The lift of the closed-form alpha-dot / load-factor loop (docs/model.md):
///
///     alpha' = P - Q CL,   P = q + (-N T sin(a + eps) + m g cos(gamma)) / (m V),   Q = qbar S / (m V)
///     CL = (CL_static + dCL/dalphadot P) / (1 + dCL/dalphadot Q - dCL/dnz qbar S / (m g))
///     n_z = qbar S CL / (m g)
template <class T>
struct LiftSolution {
  T cl;
  T alpha_dot_rad_s;
  T load_factor;
};

template <class T>
LiftSolution<T> solve_lift(const AircraftParams& p, const AeroTerms<T>& at, const T& q, const T& speed,
                           const T& qs, const T& sin_alpha, const T& cos_alpha, const T& thrust_total,
                           const T& cos_gamma) {
  const double g = units::kStandardGravity;
  const double m = p.mass_kg;
  const double ceps = std::cos(p.thrust_inclination_rad), seps = std::sin(p.thrust_inclination_rad);
  const T big_p = q + (-thrust_total * (sin_alpha * ceps + cos_alpha * seps) + m * g * cos_gamma) / (m * speed);
  const T big_q = qs / (m * speed);
  const T cl = (at.cl_static + at.dcl_dalphadot * big_p) /
               (1.0 + at.dcl_dalphadot * big_q - at.dcl_dnz * qs / (m * g));
  return {cl, big_p - big_q * cl, qs * cl / (m * g)};
}

/// Pitching-moment coefficient about the cg (no thrust) from the aero terms,
/// the lift and drag, alpha' and n_z: the bracket of eq. (22),
/// `Cm_0.25 + CN (x_cg - x_ref)` with `CN = CL cos a + CD sin a`.
template <class T>
T moment_coefficient_about_cg(const AircraftParams& p, const AeroTerms<T>& at, const T& cl, const T& cd,
                              const T& sin_alpha, const T& cos_alpha, const T& alpha_dot_rad_s,
                              const T& load_factor) {
  const T cn = cl * cos_alpha + cd * sin_alpha;
  const T cm_ref = at.cm_static + at.dcm_dalphadot * alpha_dot_rad_s + at.dcm_dnz * load_factor;
  if (p.moment_reference_below_cg_m == 0.0) return cm_ref + cn * (p.xcg_mac - p.moment_reference_mac);
  // The axial force CA = CD cos a - CL sin a acts at the reference point
  // below the cg too: a reference below the cg pitches the nose down with drag.
  const T ca = cd * cos_alpha - cl * sin_alpha;
  return cm_ref + cn * (p.xcg_mac - p.moment_reference_mac) - ca * (p.moment_reference_below_cg_m / p.mean_chord_m);
}

/// What the drag model is given: the flight condition and the quantities the
/// equations of motion have computed before the drag.
template <class T>
struct DragContext {
  const Aircraft& aircraft;
  const AeroOptions& options;
  const AeroCondition<T>& condition;
  const T& qs;            ///< qbar S, N
  const T& sin_alpha;
  const T& cos_alpha;
  const T& thrust_total;  ///< N (all engines)
  const T& cos_gamma;     ///< as given by the attitude terms
  const T& cl_star;       ///< lift without the control terms (the drag-table argument)
  const T& cl;            ///< the total lift coefficient
  const T& alpha_dot_rad_s;
  const T& load_factor;
};

/// The exact drag (the nonlinear model): the drag tables at CL_star.
struct ExactDrag {
  template <class T>
  T operator()(const DragContext<T>& c, LookupCounter* counter) const {
    return drag_after_lift(c.aircraft, c.options, c.condition, c.cl, c.cl_star, c.alpha_dot_rad_s, c.load_factor,
                           counter);
  }
};

/// The equations of motion (eqs. 14-22) with the two places where the
/// quasi-LPV form of eqs. (27-31) approximates them passed in:
/// `attitude(theta, alpha)` gives the AttitudeTerms and `drag(context,
/// counter)` the drag coefficient. With ExactAttitude and ExactDrag this is
/// the nonlinear model (longitudinal_derivatives); qlpv/qlpv_form_model.cc
/// passes the eq. (27-30) approximations. Every other term is this code.
template <class T, class AttitudeFn, class DragFn>
StateVector<T> longitudinal_derivatives_with(const Aircraft& ac, const AeroOptions& opt,
                                             const StateVector<T>& x, const InputVector<T>& u,
                                             const AttitudeFn& attitude, const DragFn& drag,
                                             LookupCounter* counter = nullptr,
                                             FlightQuantities<T>* quantities = nullptr) {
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
  const T& thrust = u(I::kThrust);

  const AtmosphereState<T> atm = isa(altitude);
  const T qbar = 0.5 * atm.density_kg_m3 * speed * speed;
  const T mach = speed / atm.speed_of_sound_m_s;
  const T qs = qbar * p.wing_area_m2;
  const T ca = cos(alpha), sa = sin(alpha);
  const AttitudeTerms<T> att = attitude(theta, alpha);
  const double ceps = std::cos(p.thrust_inclination_rad), seps = std::sin(p.thrust_inclination_rad);
  const T thrust_total = static_cast<double>(p.engines) * thrust;

  const AeroCondition<T> cond{alpha, q, speed, altitude, mach, u(I::kElevator), u(I::kStabilizer), atm.density_kg_m3};
  const AeroTerms<T> at = aero_terms(ac, opt, cond, counter);

  // alpha' = P - Q CL (eq. 15 with the aerodynamic part written via CL);
  // CL = CL_static + dCL/dalphadot alpha' + dCL/dnz n_z, n_z = qS CL / (m g).
  const LiftSolution<T> lift = solve_lift(p, at, q, speed, qs, sa, ca, thrust_total, att.cos_gamma);
  const T& cl = lift.cl;
  const T cl_star = cl - at.cl_controls;
  const T cd = drag(DragContext<T>{ac, opt, cond, qs, sa, ca, thrust_total, att.cos_gamma, cl_star, cl,
                                   lift.alpha_dot_rad_s, lift.load_factor},
                    counter);

  const T fx = -qs * (cd * ca - cl * sa) + thrust_total * ceps - m * g * att.sin_theta;
  const T fz = -qs * (cd * sa + cl * ca) - thrust_total * seps + m * g * att.cos_theta;

  const T cm_aero =
      moment_coefficient_about_cg(p, at, cl, cd, sa, ca, lift.alpha_dot_rad_s, lift.load_factor);
  const T my = qs * p.mean_chord_m * cm_aero + thrust_total * p.thrust_arm_m;

  StateVector<T> xdot;
  xdot(S::kAlpha) = (-fx * sa + fz * ca) / (m * speed) + q;
  xdot(S::kPitchRate) = my / p.iyy_kg_m2;
  xdot(S::kSpeed) = (fx * ca + fz * sa) / m;
  xdot(S::kPitch) = q;
  xdot(S::kAltitude) = speed * att.sin_gamma;

  if (quantities) {
    quantities->mach = mach;
    quantities->dynamic_pressure_pa = qbar;
    quantities->cl = cl;
    quantities->cd = cd;
    quantities->cl_star = cl_star;
    quantities->cm = cm_aero;
    quantities->alpha_dot_rad_s = lift.alpha_dot_rad_s;
    quantities->load_factor = lift.load_factor;
    quantities->flight_path_rad = theta - alpha;
    quantities->density_kg_m3 = atm.density_kg_m3;
  }
  return xdot;
}

/// State derivative `xdot = f(x, u)` of the nonlinear model.
/// `x` in SI (see state.h), `u` absolute controls (rad, rad, N per engine).
/// Lookups outside the data range are counted in `counter`; `quantities`
/// (optional) receives the derived quantities.
template <class T>
StateVector<T> longitudinal_derivatives(const Aircraft& ac, const AeroOptions& opt,
                                        const StateVector<T>& x, const InputVector<T>& u,
                                        LookupCounter* counter = nullptr,
                                        FlightQuantities<T>* quantities = nullptr) {
  return longitudinal_derivatives_with(ac, opt, x, u, ExactAttitude{}, ExactDrag{}, counter, quantities);
}

/// Thrust available per engine at a flight condition: thrust_limits() of
/// model/aerodynamics.h.

}  // namespace aerolpv

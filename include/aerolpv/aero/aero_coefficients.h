// SPDX-License-Identifier: Apache-2.0
/// @file
/// The aerodynamic coefficient build-up of the B747 (Hanke CR-114494 tables),
/// written once and templated on the scalar type.
///
/// Lift and pitching moment depend on the angle-of-attack rate and (complete
/// model) on the load factor, which themselves depend on the lift. To keep
/// that loop exact and explicit, this file returns the coefficients split as
///
///     CL = CL_static + dCL_dalphadot * alphadot + dCL_dnz * n_z
///     Cm = Cm_static + dCm_dalphadot * alphadot + dCm_dnz * n_z
///
/// (alphadot in rad/s, n_z in g) and the equations of motion
/// (model/longitudinal_dynamics.h) solve the loop in closed form. Drag is
/// `CD = CD_Mach(CL_star, M) [+ corrections] [+ dCD/dsigma sigma]`, with
/// CL_star the lift without the control terms (paper eq. 26).
///
/// Units: angles in rad and rates in rad/s at this interface; the tables are
/// in deg / ft and converted here. Moments are about 0.25 MAC (the transfer
/// to the cg is done in the equations of motion).
#pragma once

#include "aerolpv/aero/aero_options.h"
#include "aerolpv/aircraft/aircraft.h"
#include "aerolpv/core/scalar.h"
#include "aerolpv/core/units.h"

namespace aerolpv {

/// Where the coefficients are evaluated.
template <class T>
struct AeroCondition {
  T alpha_rad;
  T q_rad_s;
  T speed_m_s;
  T altitude_m;
  T mach;
  T elevator_rad;
  T stabilizer_rad;
};

/// The coefficients, split as described in the file comment.
template <class T>
struct AeroTerms {
  T cl_static;        ///< CL without the alphadot and n_z terms (includes controls)
  T cl_controls;      ///< the control part of cl_static (excluded from CL_star)
  T dcl_dalphadot;    ///< s/rad: CL per rad/s of alphadot
  T dcl_dnz;          ///< CL per g
  T cm_static;        ///< Cm about 0.25 MAC without the alphadot and n_z terms
  T dcm_dalphadot;    ///< s/rad
  T dcm_dnz;          ///< per g
};

/// The flight variables of an expression-graph model at `c` (the late ones zero).
template <class T>
std::vector<T> expression_variables(const ExpressionAero& m, const AeroCondition<T>& c) {
  return m.variables(c.alpha_rad, c.q_rad_s, c.speed_m_s, c.altitude_m, c.mach, c.elevator_rad, c.stabilizer_rad);
}

/// One value per node of the model's graph, before evaluation.
template <class T>
std::vector<T> expression_workspace(const ExpressionAero& m, const AeroCondition<T>& c) {
  return std::vector<T>(static_cast<size_t>(m.graph().num_nodes()), make_constant<T>(0.0) * c.mach);
}

/// The lift and moment terms of an expression-graph model (expression_aero.h).
template <class T>
AeroTerms<T> expression_aero_terms(const ExpressionAero& m, const AeroOptions& opt, const AeroCondition<T>& c,
                                   LookupCounter* counter) {
  const std::vector<T> vars = expression_variables(m, c);
  std::vector<T> v = expression_workspace(m, c);
  m.graph().evaluate<T>(vars, v, m.terms_schedule(), expr::EvalOptions{counter, opt.interpolation});
  auto out = [&](AeroOutput o) { return v[static_cast<size_t>(m.output_node(o))]; };
  T cm_static = out(AeroOutput::kCmStatic);
  T dcm_dalphadot = out(AeroOutput::kDcmDalphadot);
  T dcl_dalphadot = out(AeroOutput::kDclDalphadot);
  if (!opt.alpha_dot_terms) {
    dcm_dalphadot = make_constant<T>(0.0) * c.mach;
    dcl_dalphadot = make_constant<T>(0.0) * c.mach;
  }
  return {out(AeroOutput::kClStatic), out(AeroOutput::kClControls), dcl_dalphadot, out(AeroOutput::kDclDnz),
          cm_static, dcm_dalphadot, out(AeroOutput::kDcmDnz)};
}

/// Lift and moment terms at `c`. Lookups outside a table's range are held at
/// the end value and counted in `counter` (if given).
template <class T>
AeroTerms<T> aero_terms(const Aircraft& ac, const AeroOptions& opt, const AeroCondition<T>& c,
                        LookupCounter* counter = nullptr) {
  if (ac.expression_aero) return expression_aero_terms(*ac.expression_aero, opt, c, counter);
  using units::kMToFt;
  using units::kRadToDeg;
  const AeroTables& tb = ac.tables;
  const AircraftParams& p = ac.params;
  const Interpolation im = opt.interpolation;
  const T alpha_w_deg = (c.alpha_rad + p.alpha_w_offset_rad) * kRadToDeg;
  const T alt_ft = c.altitude_m * kMToFt;
  const T& m = c.mach;
  const T zero_flap = make_constant<T>(0.0);
  const T xcg_pct = make_constant<T>(p.xcg_mac * 100.0);
  const T half_chord_over_v = (0.5 * p.mean_chord_m) / c.speed_m_s;  // s
  const T qhat = c.q_rad_s * half_chord_over_v;
  const T elevator_deg = c.elevator_rad * kRadToDeg;
  const T stabilizer_deg = c.stabilizer_rad * kRadToDeg;
  const T k_alpha = tb.k_alpha(alpha_w_deg, zero_flap, counter, im);

  // Lift, paper eq. (23).
  const T cl_basic = tb.cl_basic(alpha_w_deg, m, counter, im);
  const T cl_q = tb.cl_q(m, alt_ft, counter, im) * tb.cl_q_cg_factor(xcg_pct, counter, im);
  const T cl_elevator =
      tb.cl_elevator_inboard(m, alt_ft, counter, im) + tb.cl_elevator_outboard(m, alt_ft, counter, im);
  T cl_controls = k_alpha * cl_elevator * elevator_deg;
  T cl_static = cl_basic + cl_q * qhat + cl_controls;

  // Pitching moment about 0.25 MAC, paper eq. (25), and the alphadot damping
  // of eq. (22).
  T cm_basic = tb.cm_basic(alpha_w_deg, zero_flap, counter, im);
  if (opt.cm_mach_correction && tb.cm_mach_correction) {
    cm_basic += (*tb.cm_mach_correction)(alpha_w_deg, m, counter, im);
  }
  if (opt.cm_mach_slope_correction && tb.cm_mach_slope_correction) {
    cm_basic += (*tb.cm_mach_slope_correction)(m, alt_ft, counter, im);
  }
  const T cm_q = tb.cm_q(m, alt_ft, counter, im);
  const T cm_stabilizer = tb.cm_stabilizer(alt_ft, m, counter, im);
  const T cm_elevator =
      tb.cm_elevator_inboard(alt_ft, m, counter, im) + tb.cm_elevator_outboard(alt_ft, m, counter, im);
  T cm_static = cm_basic + cm_q * qhat + k_alpha * cm_stabilizer * stabilizer_deg +
                k_alpha * cm_elevator * elevator_deg;
  T dcm_dalphadot = tb.cm_alphadot(m, alt_ft, counter, im) *
                    tb.cm_alphadot_cg_factor(xcg_pct, counter, im) * half_chord_over_v;
  if (!opt.alpha_dot_terms) dcm_dalphadot = make_constant<T>(0.0) * m;

  T dcl_dalphadot = make_constant<T>(0.0) * m;
  T dcl_dnz = make_constant<T>(0.0) * m;
  T dcm_dnz = make_constant<T>(0.0) * m;
  if (opt.model == AeroModelKind::kComplete) {
    // Aeroelastic increments, stabilizer lift, alphadot lift, inertia relief.
    // Each term can be switched off (AeroOptions); with all on, this is the
    // published build-up, evaluated in the same order as before the switches.
    const T cl_stab = opt.stabilizer_lift
                          ? T(k_alpha * tb.cl_stabilizer(m, alt_ft, counter, im) * stabilizer_deg)
                          : T(make_constant<T>(0.0) * m);
    cl_controls += cl_stab;
    if (opt.aeroelastic_increments) {
      cl_static += tb.cl_aeroelastic(m, alt_ft, counter, im) +
                   tb.cl_alpha_aeroelastic(m, alt_ft, counter, im) * alpha_w_deg + cl_stab;
      cm_static += tb.cm_aeroelastic(m, alt_ft, counter, im) +
                   tb.cm_alpha_aeroelastic(m, alt_ft, counter, im) * alpha_w_deg;
    } else {
      cl_static += cl_stab;
    }
    if (opt.alpha_dot_terms) dcl_dalphadot = tb.cl_alphadot(m, counter, im) * half_chord_over_v;
    if (opt.load_factor_terms) {
      dcl_dnz = tb.cl_nz(m, alt_ft, counter, im);
      dcm_dnz = tb.cm_nz(alt_ft, m, counter, im);
    }
  }
  return {cl_static, cl_controls, dcl_dalphadot, dcl_dnz, cm_static, dcm_dalphadot, dcm_dnz};
}

/// Drag coefficient, paper eq. (24): `CD_Mach(CL_star, M)`, plus the cruise
/// correction when enabled and, in the complete model, the stabilizer drag
/// `dCD/dsigma(alpha_w) * sigma_deg`.
template <class T>
T drag_coefficient(const Aircraft& ac, const AeroOptions& opt, const T& cl_star, const T& mach,
                   const T& alpha_rad, const T& stabilizer_rad, LookupCounter* counter = nullptr) {
  using units::kRadToDeg;
  const AeroTables& tb = ac.tables;
  const Interpolation im = opt.interpolation;
  T cd = tb.cd_mach(cl_star, mach, counter, im);
  if (opt.cruise_drag_correction && tb.cd_cruise_correction) {
    cd += (*tb.cd_cruise_correction)(cl_star, mach, counter, im);
  }
  if (opt.model == AeroModelKind::kComplete && opt.stabilizer_drag) {
    const T alpha_w_deg = (alpha_rad + ac.params.alpha_w_offset_rad) * kRadToDeg;
    cd += tb.cd_stabilizer(alpha_w_deg, make_constant<T>(0.0), counter, im) * (stabilizer_rad * kRadToDeg);
  }
  return cd;
}

/// The drag coefficient after the lift loop, for any aircraft: the Hanke
/// tables at CL_star (drag_coefficient), or the expression model's drag with
/// the total lift coefficient, alpha' and n_z it may read.
template <class T>
T drag_after_lift(const Aircraft& ac, const AeroOptions& opt, const AeroCondition<T>& c, const T& cl,
                  const T& cl_star, const T& alpha_dot_rad_s, const T& load_factor, LookupCounter* counter = nullptr) {
  if (!ac.expression_aero) {
    return drag_coefficient(ac, opt, cl_star, c.mach, c.alpha_rad, c.stabilizer_rad, counter);
  }
  const ExpressionAero& m = *ac.expression_aero;
  std::vector<T> vars = expression_variables(m, c);
  m.set_late(vars, AeroVariable::kAlphaDotRadS, opt.alpha_dot_terms ? alpha_dot_rad_s : T(alpha_dot_rad_s * 0.0));
  m.set_late(vars, AeroVariable::kLoadFactor, load_factor);
  m.set_late(vars, AeroVariable::kLiftCoefficient, cl);
  std::vector<T> v = expression_workspace(m, c);
  // The nodes the drag shares with the terms were counted by aero_terms.
  m.graph().evaluate<T>(vars, v, m.drag_inputs_schedule(), expr::EvalOptions{nullptr, opt.interpolation});
  m.graph().evaluate<T>(vars, v, m.drag_schedule(), expr::EvalOptions{counter, opt.interpolation});
  return v[static_cast<size_t>(m.output_node(AeroOutput::kCd))];
}

}  // namespace aerolpv

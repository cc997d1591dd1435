// SPDX-License-Identifier: Apache-2.0
/// @file
/// The Boeing 747-100/200 of Marcos & Balas (2001): the Hanke CR-114494
/// aerodynamic and engine tables and their coefficient build-up, written once
/// and templated on the scalar type, behind the generic AeroModel and
/// PropulsionModel interfaces (aero/aero_model.h). Loaded from the data
/// directory by aircraft/aircraft_loader.h; nothing below aircraft/ knows it.
///
/// The tables keep their source units (angles in deg, altitude in ft,
/// control derivatives per deg) and are converted here. Moments are about
/// 0.25 MAC (the transfer to the cg is done in the equations of motion).
/// Drag is the paper's eq. (24): `CD_Mach(CL_star, M)`, plus the cruise
/// correction when enabled and, in the complete model, the stabilizer drag.
#pragma once

#include <optional>
#include <string>

#include "aerolpv/aero/aero_model.h"
#include "aerolpv/core/units.h"
#include "aerolpv/model/aircraft.h"
#include "aerolpv/tables/table.h"

namespace aerolpv {

/// The aerodynamic and engine tables (Hanke CR-114494 build-up, flaps up,
/// gear up). Names follow the paper's terms; see docs/model.md.
struct AeroTables {
  // Reduced model (paper eqs. 23-26) and pitch damping of eq. (22).
  Table2D cl_basic;              ///< CL_basic(alpha_w_deg, mach)
  Table2D cl_q;                  ///< dCL/dqhat (mach, alt_ft), per rad
  Table1D cl_q_cg_factor;        ///< cg factor on cl_q (xcg_pct_mac)
  Table2D cl_elevator_inboard;   ///< dCL/d(delta_EI) (mach, alt_ft), per deg
  Table2D cl_elevator_outboard;  ///< dCL/d(delta_EO) (mach, alt_ft), per deg
  Table2D k_alpha;               ///< K_alpha(alpha_w_deg, flap_deg), used at flap 0
  Table2D cd_mach;               ///< CD(CL_star, mach)
  Table2D cm_basic;              ///< Cm_basic(alpha_w_deg, flap_deg), used at flap 0
  Table2D cm_q;                  ///< dCm/dqhat (mach, alt_ft), per rad
  Table2D cm_stabilizer;         ///< dCm/dsigma (alt_ft, mach), per deg
  Table2D cm_elevator_inboard;   ///< dCm/d(delta_EI) (alt_ft, mach), per deg
  Table2D cm_elevator_outboard;  ///< dCm/d(delta_EO) (alt_ft, mach), per deg
  Table2D cm_alphadot;           ///< dCm/d(alphadot cbar/2V) (mach, alt_ft), per rad
  Table1D cm_alphadot_cg_factor; ///< cg factor on cm_alphadot (xcg_pct_mac)
  // Complete model only.
  Table1D cl_alphadot;           ///< dCL/d(alphadot cbar/2V) (mach), per rad
  Table2D cl_aeroelastic;        ///< dCL (mach, alt_ft)
  Table2D cl_alpha_aeroelastic;  ///< dCL per deg alpha_w (mach, alt_ft)
  Table2D cm_aeroelastic;        ///< dCm (mach, alt_ft)
  Table2D cm_alpha_aeroelastic;  ///< dCm per deg alpha_w (mach, alt_ft)
  Table2D cl_nz;                 ///< dCL per g (mach, alt_ft)
  Table2D cm_nz;                 ///< dCm per g (alt_ft, mach)
  Table2D cl_stabilizer;         ///< dCL/dsigma (mach, alt_ft), per deg
  Table2D cd_stabilizer;         ///< dCD/dsigma (alpha_w_deg, flap_deg), per deg, used at flap 0
  // Engine.
  Table2D max_thrust_fraction;   ///< max thrust / SLS rating (mach, alt_ft)
  Table2D idle_thrust_fraction;  ///< idle thrust / SLS rating (mach, alt_ft)
  // Optional corrections fitted to CR-2144 (see docs/data.md).
  std::optional<Table2D> cd_cruise_correction;  ///< dCD(CL_star, mach)
  std::optional<Table2D> cm_mach_correction;    ///< dCm(alpha_w_deg, mach)
  std::optional<Table2D> cm_mach_slope_correction;  ///< dCm(mach, alt_ft): CR-2144 Cm_M (issue 14)
};

/// The Hanke build-up (paper eqs. 22-26 and the complete model), see the file
/// comment. Lookups outside a table's range are held at the end value and
/// counted in the LookupCounter (if given).
class HankeAero final : public AeroModelFor<HankeAero> {
 public:
  explicit HankeAero(AeroTables tables) : tables_(std::move(tables)) {}

  const AeroTables& tables() const { return tables_; }
  std::string description() const override { return "Hanke CR-114494 tables (Boeing 747-100/200)"; }
  bool defined_by_file() const override { return false; }
  bool has_cruise_drag_correction() const override { return tables_.cd_cruise_correction.has_value(); }
  bool has_cm_mach_correction() const override { return tables_.cm_mach_correction.has_value(); }
  bool has_cm_mach_slope_correction() const override { return tables_.cm_mach_slope_correction.has_value(); }

  /// Lift and moment terms at `c`.
  template <class T>
  AeroTerms<T> terms_t(const AircraftParams& p, const AeroOptions& opt, const AeroCondition<T>& c,
                       LookupCounter* counter) const {
  using units::kMToFt;
  using units::kRadToDeg;
  const AeroTables& tb = tables_;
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

  /// The drag coefficient after the lift loop: the paper's eq. (24) at CL_star.
  template <class T>
  T drag_t(const AircraftParams& p, const AeroOptions& opt, const AeroCondition<T>& c, const DragInputs<T>& in,
           LookupCounter* counter) const {
    return drag_coefficient(p, opt, in.cl_star, c.mach, c.alpha_rad, c.stabilizer_rad, counter);
  }

  /// Drag coefficient, paper eq. (24): `CD_Mach(CL_star, M)`, plus the cruise
  /// correction when enabled and, in the complete model, the stabilizer drag
  /// `dCD/dsigma(alpha_w) * sigma_deg`.
  template <class T>
  T drag_coefficient(const AircraftParams& p, const AeroOptions& opt, const T& cl_star, const T& mach,
                     const T& alpha_rad, const T& stabilizer_rad, LookupCounter* counter = nullptr) const {
  using units::kRadToDeg;
  const AeroTables& tb = tables_;
  const Interpolation im = opt.interpolation;
  T cd = tb.cd_mach(cl_star, mach, counter, im);
  if (opt.cruise_drag_correction && tb.cd_cruise_correction) {
    cd += (*tb.cd_cruise_correction)(cl_star, mach, counter, im);
  }
  if (opt.model == AeroModelKind::kComplete && opt.stabilizer_drag) {
    const T alpha_w_deg = (alpha_rad + p.alpha_w_offset_rad) * kRadToDeg;
    cd += tb.cd_stabilizer(alpha_w_deg, make_constant<T>(0.0), counter, im) * (stabilizer_rad * kRadToDeg);
  }
  return cd;
}

  double lift_estimate(const AircraftParams& p, const AeroCondition<double>& c) const override {
    return tables_.cl_basic(c.alpha_rad * units::kRadToDeg + p.alpha_w_offset_rad * units::kRadToDeg, c.mach);
  }
  double drag_estimate(const AircraftParams&, const AeroCondition<double>& c, double cl, double) const override {
    return tables_.cd_mach(cl, c.mach);
  }

 private:
  AeroTables tables_;
};

/// The engine lapse tables times the sea-level static rating.
class HankeThrust final : public PropulsionModel {
 public:
  explicit HankeThrust(std::shared_ptr<const HankeAero> aero) : aero_(std::move(aero)) {}
  ThrustLimits limits(const AircraftParams& p, double mach, double altitude_m, LookupCounter* counter) const override {
    const double alt_ft = altitude_m * units::kMToFt;
    const double rating = p.sls_thrust_per_engine_n;
    return {aero_->tables().idle_thrust_fraction(mach, alt_ft, counter) * rating,
            aero_->tables().max_thrust_fraction(mach, alt_ft, counter) * rating};
  }

 private:
  std::shared_ptr<const HankeAero> aero_;
};

/// The Hanke model of `ac`. @throws InputError when `ac` is not the Hanke 747
/// (an imported aircraft), naming it.
const HankeAero& hanke_aero(const Aircraft& ac);
/// Its tables.
inline const AeroTables& hanke_tables(const Aircraft& ac) { return hanke_aero(ac).tables(); }

}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
// Dynamics against NASA CR-2144 (FC3-FC10, clean, flexible airplane): the
// published short period and phugoid are built from the digitised
// derivative-vs-Mach sheets (pp. 220-222) with the standard four-state
// stability-axis model, and compared with the four-state modes of the
// complete model trimmed at each Table IX-3 condition (weight, cg, Iyy,
// elevator 0). The bounds asserted are the issue-14 targets where they are
// met and the measured shortfall where not (docs/validation.md, "Dynamics").
// Run with --gtest_also_run_disabled_tests
// --gtest_filter=Cr2144Dynamics.DISABLED_PrintTables to print the rows.

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "aerolpv/atmosphere/isa.h"
#include "aerolpv/core/units.h"
#include "aerolpv/linear/stability_derivatives.h"
#include "aerolpv/trim/trim.h"
#include "test_utilities/b747.h"
#include "test_utilities/cr2144.h"

namespace aerolpv {
namespace {

using namespace units;

/// CR-2144 Fig. IX-6, trimmed CD at 40,000 ft (data/b747/cr2144), linear in Mach.
double fig_ix6_cd(double mach) {
  static const double m[] = {0.70, 0.72, 0.78, 0.80, 0.82, 0.85, 0.88, 0.90, 0.92};
  static const double cd[] = {0.0747, 0.0691, 0.0459, 0.0439, 0.0427, 0.0418, 0.0424, 0.0427, 0.0431};
  if (mach <= m[0]) return cd[0];
  for (int i = 1; i < 9; ++i) {
    if (mach <= m[i]) return cd[i - 1] + (mach - m[i - 1]) / (m[i] - m[i - 1]) * (cd[i] - cd[i - 1]);
  }
  return cd[8];
}

struct Row {
  test::Cr2144Condition fc;
  FourStateModes published, ours;
  NondimensionalDerivatives model;
  double cl0 = 0.0, cd0_published = 0.0;
  double cm_alpha_published = 0.0;
  double alpha_deg = 0.0;  ///< our trim alpha (body axis)
  bool drag_from_model = false;
};

Aircraft aircraft_for(const test::Cr2144Condition& c) {
  Aircraft ac = *test::b747();
  ac.params.mass_kg = c.weight_lb * kLbToKg;
  ac.params.iyy_kg_m2 = c.iy_slug_ft2 * kSlugFt2ToKgM2;
  ac.params.xcg_mac = c.cg_mac;
  return ac;
}

/// The published four-state model of condition `c` from the sheets, with
/// the two derivatives the sheets lack (CL_q, CL_alphadot) and, at SL and
/// 20,000 ft, the trimmed CD taken from `model`.
Row build(const test::Cr2144Condition& c, const AeroOptions& aero) {
  static const test::Cr2144MachSheets sheets;
  Row row;
  row.fc = c;
  const Aircraft ac = aircraft_for(c);
  const double h = c.h_ft * kFtToM;
  const double v = c.mach * isa(h).speed_of_sound_m_s;
  const TrimResult t = trim_conventional(ac, aero, v, h, 0.0, FixedEffector::kElevator, 0.0);
  EXPECT_TRUE(t.converged) << "FC" << c.fc;
  const StabilityDerivatives ours = stability_derivatives(ac, aero, t.state.to_vector(), t.controls.to_vector());
  row.ours = ours.four_state_modes;
  row.alpha_deg = t.state.alpha_rad * kRadToDeg;
  row.model = ours.nondimensional;
  // What the sheets lack comes from the complete model as published (the
  // same reference for every variant).
  AeroOptions reference_aero;
  reference_aero.model = AeroModelKind::kComplete;
  const TrimResult tr = trim_conventional(ac, reference_aero, v, h, 0.0, FixedEffector::kElevator, 0.0);
  const StabilityDerivatives ref =
      stability_derivatives(ac, reference_aero, tr.state.to_vector(), tr.controls.to_vector());

  const std::string alt = test::cr2144_altitude_label(c.h_ft);
  auto sheet = [&](const char* q) { return sheets.has(q, alt) ? sheets.value(q, alt, c.mach) : 0.0; };
  const AircraftParams& p = ac.params;
  const double qbar = 0.5 * isa(h).density_kg_m3 * v * v;
  const double qs = qbar * p.wing_area_m2, m = p.mass_kg, iyy = p.iyy_kg_m2, cbar = p.mean_chord_m;
  const double cl0 = m * kStandardGravity / qs;
  row.drag_from_model = alt != "40K";
  const double cd0 = row.drag_from_model ? ref.nondimensional.cd.value : fig_ix6_cd(c.mach);
  row.cl0 = cl0;
  row.cd0_published = cd0;
  const double cl_a = sheet("cl_alpha"), cd_a = sheet("cd_alpha"), cm_a = sheet("cm_alpha");
  const double cm_ad = sheet("cm_alpha_dot"), cm_q = sheet("cm_q");
  const double cl_m = sheet("cl_m"), cd_m = sheet("cd_m"), cm_m = sheet("cm_m");
  row.cm_alpha_published = cm_a;
  const double cl_q = ref.nondimensional.cl.q_hat, cl_ad = ref.nondimensional.cl.alpha_dot_hat;
  const double k = qs / (m * v), c2v = cbar / (2.0 * v), km = qs * cbar / iyy;
  DimensionalDerivatives d;  // stability axes, level flight
  d.axes = DerivativeAxes::kStability;
  d.u0_m_s = v;
  d.w0_m_s = 0.0;
  d.theta0_rad = 0.0;
  d.xu = -k * (2.0 * cd0 + c.mach * cd_m);
  d.xw = k * (cl0 - cd_a);
  d.zu = -k * (2.0 * cl0 + c.mach * cl_m);
  d.zw = -k * (cl_a + cd0);
  d.zwdot = -k * c2v * cl_ad;
  d.zq = -k * v * c2v * cl_q;
  d.mu = km * c.mach * cm_m / v;
  d.mw = km * cm_a / v;
  d.mwdot = km * c2v * cm_ad / v;
  d.mq = km * c2v * cm_q;
  row.published = analyze_four_state_modes(d.four_state_a());
  return row;
}

double rel(double ours, double published) { return (ours - published) / published; }

std::string pct(double ours, double published) {
  return std::isfinite(ours) ? fmt::format("{:+.0f} %", 100 * rel(ours, published)) : "-";
}

std::string mode_text(const ModeInfo& m, int digits) {
  if (!m.oscillatory) {
    return fmt::format("real {:.4f}, {:.4f}", m.eigenvalues[0].real(), m.eigenvalues[1].real());
  }
  return fmt::format("{:.{}f} / {:.{}f}", m.natural_frequency_rad_s, digits, m.damping_ratio, digits);
}

void print(const Row& r) {
  const ModeInfo &sp = r.ours.short_period, &ph = r.ours.phugoid;
  const ModeInfo &psp = r.published.short_period, &pph = r.published.phugoid;
  std::cout << fmt::format(
      "| {} | {:.0f} | {:.2f} | {} | {} | {} / {} | {} | {} | {} / {} | {:.3f} / {:.3f} | {:.2f} / {:.2f} |\n", r.fc.fc,
      r.fc.h_ft, r.fc.mach, mode_text(psp, 3), mode_text(sp, 3), pct(sp.natural_frequency_rad_s, psp.natural_frequency_rad_s),
      pct(sp.damping_ratio, psp.damping_ratio), mode_text(pph, 4), mode_text(ph, 4),
      // A phugoid split into real roots has no frequency or damping to compare
      // (modes.h reports sqrt(-l1 l2) for opposite signs; not a pair's omega_n).
      ph.oscillatory ? pct(ph.natural_frequency_rad_s, pph.natural_frequency_rad_s) : "-",
      ph.oscillatory ? pct(ph.damping_ratio, pph.damping_ratio) : "-",
      r.cm_alpha_published, r.model.cm.alpha, r.fc.alpha_deg, r.alpha_deg);
}

AeroOptions as_published() {
  AeroOptions o;
  o.model = AeroModelKind::kComplete;
  return o;
}

/// The configuration docs/validation.md recommends for dynamics: the complete
/// model with the three CR-2144 corrections and without the load-factor terms.
AeroOptions cr2144_configuration() { return AeroOptions::cr2144_configuration(); }

AeroOptions cr2144_configuration_cubic() {
  AeroOptions o = cr2144_configuration();
  o.interpolation = Interpolation::kMonotoneCubic;
  return o;
}

void print_table(const char* title, const AeroOptions& aero) {
  std::cout << title << "\n| FC | h (ft) | Mach | SP published wn / zeta | SP ours | diff wn / zeta | PH published wn / zeta | "
               "PH ours | diff wn / zeta | Cm_alpha published / ours | trim alpha published / ours (deg) |\n"
               "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const test::Cr2144Condition& c : test::cr2144_clean_conditions()) print(build(c, aero));
}

// Out of the suite (issue 28): it prints the tables docs/validation.md quotes
// and asserts nothing itself; the values it prints are asserted by the other
// Cr2144Dynamics tests. Run it by hand:
//   aerolpv_tests --gtest_also_run_disabled_tests --gtest_filter=Cr2144Dynamics.DISABLED_PrintTables
// no assertion: a printout for the docs, disabled (run by hand, above).
TEST(Cr2144Dynamics, DISABLED_PrintTables) {
  print_table("complete model as published", as_published());
  AeroOptions v = as_published();
  v.load_factor_terms = false;
  print_table("complete, no load-factor terms", v);
  v = as_published();
  v.cruise_drag_correction = v.cm_mach_correction = true;
  print_table("complete, drag and Cm(alpha, M) corrections", v);
  print_table("CR-2144 configuration", cr2144_configuration());
  print_table("CR-2144 configuration, monotone-cubic interpolation", cr2144_configuration_cubic());
  print_table("reduced model", AeroOptions{});
}

/// The published short period of FC9 is Etkin & Reid's textbook 747 case
/// (40,000 ft, M 0.80): the construction from the sheets reproduces it.
TEST(Cr2144Dynamics, PublishedModesFromTheSheetsMatchTheTextbookAtFc9) {
  bool found = false;
  for (const test::Cr2144Condition& c : test::cr2144_clean_conditions()) {
    if (c.fc != 9) continue;
    found = true;
    const Row r = build(c, as_published());
    EXPECT_NEAR(r.published.short_period.natural_frequency_rad_s, 0.96, 0.02);
    EXPECT_NEAR(r.published.short_period.damping_ratio, 0.38, 0.02);
    EXPECT_NEAR(r.published.phugoid.natural_frequency_rad_s, 0.069, 0.003);
    EXPECT_NEAR(r.published.phugoid.damping_ratio, 0.050, 0.005);
  }
  EXPECT_TRUE(found) << "FC9 is missing from the CR-2144 clean conditions";
}

/// Relative error of ours against published, or NaN if ours is not a pair.
double err_wn(const ModeInfo& ours, const ModeInfo& published) {
  return ours.oscillatory ? rel(ours.natural_frequency_rad_s, published.natural_frequency_rad_s) : std::nan("");
}
double err_zeta(const ModeInfo& ours, const ModeInfo& published) {
  return ours.oscillatory ? rel(ours.damping_ratio, published.damping_ratio) : std::nan("");
}

// The cause of the short-period gap: the load-factor (inertia-relief) terms,
// fed by n_z = L / (m g), stiffen Cm_alpha; CR-2144's flexible Cm_alpha and
// CL_alpha are those of the model without them.
TEST(Cr2144Dynamics, LoadFactorTermsMakeCmAlphaTooStiff) {
  AeroOptions off = as_published();
  off.load_factor_terms = false;
  for (const test::Cr2144Condition& c : test::cr2144_clean_conditions()) {
    if (c.fc == 8 || c.fc == 10) continue;  // Cm_basic / Cm(M) limits there (below)
    const Row with = build(c, as_published()), without = build(c, off);
    const double pub = with.cm_alpha_published;
    EXPECT_GT(rel(with.model.cm.alpha, pub), 0.14) << "FC" << c.fc;  // too stiff by 15-77 %
    EXPECT_LT(std::abs(rel(without.model.cm.alpha, pub)), 0.15) << "FC" << c.fc;
  }
}

// The complete model as published: the shortfall issue 14 reported,
// measured here (docs/validation.md, first table).
TEST(Cr2144Dynamics, AsPublishedShortPeriodTooFastAtHighDynamicPressure) {
  for (const test::Cr2144Condition& c : test::cr2144_clean_conditions()) {
    const Row r = build(c, as_published());
    const double e = err_wn(r.ours.short_period, r.published.short_period);
    if (c.fc == 4) { EXPECT_NEAR(e, 0.25, 0.02); }
    if (c.fc == 7) { EXPECT_NEAR(e, 0.22, 0.02); }
    if (c.fc == 9) { EXPECT_NEAR(err_zeta(r.ours.phugoid, r.published.phugoid), 1.99, 0.10); }
    if (c.fc == 10) { EXPECT_FALSE(r.ours.phugoid.oscillatory); }
  }
}

// The recommended configuration against the issue-14 targets: met where
// stated, the documented shortfall asserted where not.
TEST(Cr2144Dynamics, Cr2144ConfigurationTargets) {
  for (const test::Cr2144Condition& c : test::cr2144_clean_conditions()) {
    const Row r = build(c, cr2144_configuration());
    const ModeInfo &sp = r.ours.short_period, &psp = r.published.short_period;
    const ModeInfo &ph = r.ours.phugoid, &pph = r.published.phugoid;
    SCOPED_TRACE(fmt::format("FC{}", c.fc));
    ASSERT_TRUE(sp.oscillatory);
    if (c.fc == 8) {
      // Cm_basic flattens above alpha_w 9 deg (FC8 trims at 9.4): Cm_alpha -0.46 against -1.16.
      EXPECT_NEAR(err_wn(sp, psp), -0.33, 0.02);
      EXPECT_NEAR(err_zeta(sp, psp), 0.43, 0.03);
    } else {
      EXPECT_LT(std::abs(err_wn(sp, psp)), 0.10);
      if (c.fc == 10) {
        EXPECT_NEAR(err_zeta(sp, psp), -0.14, 0.02);
      } else {
        EXPECT_LT(std::abs(err_zeta(sp, psp)), 0.10);
      }
    }
    switch (c.fc) {
      case 4:
      case 7:  // near-critical published phugoids (omega 0.040 / 0.021) split into real roots
        EXPECT_FALSE(ph.oscillatory);
        break;
      case 5:  // zeta 0.024 against 0.035
        EXPECT_LT(std::abs(err_wn(ph, pph)), 0.10);
        EXPECT_NEAR(err_zeta(ph, pph), -0.32, 0.04);
        break;
      case 9:  // CD_M 0.25 against 0.026: X_u 2.3 times too large
        EXPECT_LT(std::abs(err_wn(ph, pph)), 0.10);
        EXPECT_NEAR(err_zeta(ph, pph), 1.53, 0.10);
        break;
      case 10:
        EXPECT_NEAR(err_wn(ph, pph), -0.16, 0.03);
        EXPECT_NEAR(err_zeta(ph, pph), -0.45, 0.05);
        break;
      default:  // FC3, FC6, FC8: every target met
        EXPECT_LT(std::abs(err_wn(ph, pph)), 0.10);
        EXPECT_LT(std::abs(err_zeta(ph, pph)), 0.25);
    }
  }
}

// The monotone-cubic option on the CR-2144 configuration (docs/validation.md,
// "Smooth interpolation"): the short period and trim barely move (the Cm and
// CL slopes change little), the phugoid moves a lot, because the Cm_M
// correction was fitted to the Mach slopes of the linear cells.
TEST(Cr2144Dynamics, MonotoneCubicOnTheCr2144Configuration) {
  for (const test::Cr2144Condition& c : test::cr2144_clean_conditions()) {
    const Row r = build(c, cr2144_configuration_cubic());
    const ModeInfo &sp = r.ours.short_period, &psp = r.published.short_period;
    const ModeInfo &ph = r.ours.phugoid, &pph = r.published.phugoid;
    SCOPED_TRACE(fmt::format("FC{}", c.fc));
    ASSERT_TRUE(sp.oscillatory);
    if (c.fc == 8) {
      EXPECT_NEAR(err_wn(sp, psp), -0.35, 0.03);  // Cm_basic above alpha_w 9 deg, as with linear
    } else {
      EXPECT_LT(std::abs(err_wn(sp, psp)), 0.10);
      EXPECT_LT(std::abs(err_zeta(sp, psp)), 0.10);  // FC10 too (-9 %, linear -14 %)
    }
    switch (c.fc) {
      case 4:  // a pair again (linear: real roots), 25 % slow
        ASSERT_TRUE(ph.oscillatory);
        EXPECT_NEAR(err_wn(ph, pph), -0.25, 0.03);
        break;
      case 7:  // still split
        EXPECT_FALSE(ph.oscillatory);
        break;
      case 9:  // zeta 0.027 against 0.051 (linear 0.128)
        EXPECT_NEAR(err_zeta(ph, pph), -0.46, 0.05);
        break;
      default:
        break;
    }
  }
}

}  // namespace
}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
// The optional CR-2144 corrections (data/b747/corrections, tools/fit_corrections.py,
// docs/data.md): they load, they are zero where documented, with them on the
// C++ model matches the CR-2144 reference files within the documented fit
// error, and with them off the model is the raw Hanke build-up.
//
// The references are the CR-2144 CSV files themselves (read here), and the
// trims are the C++ trim, so this checks the fit independently of the Python
// re-implementation of the model in the fitting script.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "aerolpv/aircraft/hanke747/hanke_aero.h"
#include "aerolpv/model/aerodynamics.h"
#include "aerolpv/atmosphere/isa.h"
#include "aerolpv/core/units.h"
#include "aerolpv/model/longitudinal_dynamics.h"
#include "aerolpv/trim/trim.h"
#include "test_utilities/b747.h"

namespace aerolpv {
namespace {

using units::kDegToRad;
using units::kFtToM;
using units::kRadToDeg;

// Documented fit quality (docs/data.md, "Corrections"; fit_report.json),
// rounded up: the tolerances the corrected model must meet.
constexpr double kDragMaxError = 0.0015;   // trimmed CD at 40 kft vs Fig. IX-6, max |error|
constexpr double kDragRmsError = 0.0010;   // ... RMS over the 9 points
constexpr double kCmAlphaMaxError = 0.05;  // Cm_alpha per rad vs CR-2144, 20K/40K, M >= 0.75
constexpr double kAlphaWRefDeg = 5.0;      // alpha_w at which dCm = 0 for every Mach
constexpr double kFitWeightLb = 636636.0;  // CR-2144 Section IX heavy weight (Fig. IX-6)

std::filesystem::path data_file(const std::string& relative) {
  return std::filesystem::path(AEROLPV_TEST_DATA_DIR) / "b747" / relative;
}

/// Rows of a small CSV file (comment lines `#` and the header skipped).
std::vector<std::vector<std::string>> csv_rows(const std::filesystem::path& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::vector<std::vector<std::string>> rows;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

struct MachValue {
  double mach;
  double value;
};

/// Fig. IX-6: trimmed CD vs Mach at 40,000 ft.
std::vector<MachValue> figure_ix6() {
  std::vector<MachValue> out;
  for (const auto& r : csv_rows(data_file("cr2144/figure_IX6_trim_CD_vs_mach_40000ft.csv"))) {
    out.push_back({std::stod(r.at(0)), std::stod(r.at(1))});
  }
  return out;
}

/// CR-2144 digitised derivative `quantity` at `altitude` ("SL", "20K", "40K").
std::vector<MachValue> cr2144_curve(const std::string& quantity, const std::string& altitude) {
  std::vector<MachValue> out;
  for (const auto& r : csv_rows(data_file("cr2144/cr2144_p220_222_mach_derivatives_digitised.csv"))) {
    if (r.at(0) == quantity && r.at(1) == altitude) out.push_back({std::stod(r.at(2)), std::stod(r.at(3))});
  }
  return out;
}

/// The B747 at the CR-2144 heavy weight.
Aircraft heavy_b747() {
  Aircraft ac = *test::b747();
  ac.params.mass_kg = kFitWeightLb * units::kLbToKg;
  return ac;
}

AeroOptions options(AeroModelKind model, bool drag, bool cm) {
  AeroOptions o;
  o.model = model;
  o.cruise_drag_correction = drag;
  o.cm_mach_correction = cm;
  return o;
}

/// Level flight trimmed with the stabilizer (elevator zero), through the C++
/// paper-mode trim: bisection on alpha for the zero of its trimmed elevator.
struct StabilizerTrim {
  TrimResult trim;
  FlightQuantities<double> q;
};

StabilizerTrim stabilizer_trim(const Aircraft& ac, const AeroOptions& opt, double speed,
                               double altitude) {
  auto elevator = [&](double alpha) {
    const TrimResult r = trim_level_flight(ac, opt, alpha, speed, altitude);
    EXPECT_TRUE(r.converged) << r.message;
    return r;
  };
  // The trimmed elevator changes sign once over this alpha range. (It falls
  // with alpha in the reduced model; in the complete model the stabilizer
  // also lifts, and the fixed-alpha trim, nearly singular in (elevator,
  // stabilizer), has it rise steeply instead.)
  double lo = -3.0 * kDegToRad, hi = 14.0 * kDegToRad;
  const double sign_lo = std::copysign(1.0, elevator(lo).controls.elevator_rad);
  EXPECT_LT(sign_lo * elevator(hi).controls.elevator_rad, 0.0) << "no elevator-zero trim in range";
  for (int i = 0; i < 60 && hi - lo > 1e-11; ++i) {
    const double mid = 0.5 * (lo + hi);
    (sign_lo * elevator(mid).controls.elevator_rad > 0.0 ? lo : hi) = mid;
  }
  StabilizerTrim out{elevator(0.5 * (lo + hi)), {}};
  longitudinal_derivatives<double>(ac, opt, out.trim.state.to_vector(), out.trim.controls.to_vector(),
                                   nullptr, &out.q);
  EXPECT_NEAR(out.trim.controls.elevator_rad * kRadToDeg, 0.0, 1e-6);
  return out;
}

double speed_at(double mach, double altitude_m) { return mach * isa(altitude_m).speed_of_sound_m_s; }

/// Static Cm_alpha (per rad) about 0.25 MAC at a trim: central difference of
/// aero_terms' Cm (no alphadot and n_z terms) over alpha +-1 deg, as the fit.
double cm_alpha(const Aircraft& ac, const AeroOptions& opt, const StabilizerTrim& t) {
  const State& s = t.trim.state;
  auto cm = [&](double alpha) {
    const AeroCondition<double> c{alpha,
                                  0.0,
                                  s.speed_m_s,
                                  s.altitude_m,
                                  t.q.mach,
                                  t.trim.controls.elevator_rad,
                                  t.trim.controls.stabilizer_rad,
                                  isa(s.altitude_m).density_kg_m3};
    return aero_terms(ac, opt, c).cm_static;
  };
  const double h = 1.0 * kDegToRad;
  return (cm(s.alpha_rad + h) - cm(s.alpha_rad - h)) / (2.0 * h);
}

// ------------------------------------------------------------------ loading

TEST(AeroCorrectionsLoad, BothTablesLoadFromAircraftJson) {
  const Aircraft& ac = *test::b747();
  ASSERT_TRUE(hanke_tables(ac).cd_cruise_correction.has_value());
  ASSERT_TRUE(hanke_tables(ac).cm_mach_correction.has_value());
  const Table2D& dcd = *hanke_tables(ac).cd_cruise_correction;
  const Table2D& dcm = *hanke_tables(ac).cm_mach_correction;
  EXPECT_EQ(dcd.row_axis().name, "CL_star");
  EXPECT_EQ(dcd.col_axis().name, "mach");
  EXPECT_EQ(dcm.row_axis().name, "alpha_w_deg");
  EXPECT_EQ(dcm.col_axis().name, "mach");
  // The correction grids span the base tables they correct.
  const Table2D& cd = hanke_tables(ac).cd_mach;
  EXPECT_EQ(dcd.row_axis().breakpoints.front(), cd.row_axis().breakpoints.front());
  EXPECT_EQ(dcd.row_axis().breakpoints.back(), cd.row_axis().breakpoints.back());
  EXPECT_EQ(dcd.col_axis().breakpoints.front(), cd.col_axis().breakpoints.front());
  EXPECT_EQ(dcd.col_axis().breakpoints.back(), cd.col_axis().breakpoints.back());
  EXPECT_LE(dcm.row_axis().breakpoints.front(), -5.0);
  EXPECT_GE(dcm.row_axis().breakpoints.back(), 25.0);
  EXPECT_GE(dcm.col_axis().breakpoints.back(), ac.limits.mach_max);
}

// ------------------------------------------------------------------ zero where documented

TEST(AeroCorrectionsZero, DragCorrectionIsZeroWhereTheTableIsKept) {
  const Table2D& dcd = *hanke_tables(*test::b747()).cd_cruise_correction;
  // CL* <= 0.6 at M <= 0.7 (SL and 20 kft cruise, the paper's envelope at
  // moderate CL*), CL* <= 0.2 at every Mach, and the table end CL* = 1.3.
  for (int j = 0; j <= 14; ++j) {
    const double m = j / 20.0;
    for (int i = 0; i <= 12; ++i) EXPECT_EQ(dcd(i / 20.0, m), 0.0) << i / 20.0 << " " << m;
  }
  for (int j = 0; j <= 97; ++j) {
    const double m = j / 100.0;
    EXPECT_EQ(dcd(0.1, m), 0.0) << m;
    EXPECT_EQ(dcd(0.2, m), 0.0) << m;
    EXPECT_EQ(dcd(1.3, m), 0.0) << m;
  }
  // It only removes drag, and it is smooth: no node step above 0.02.
  for (double v : dcd.values()) EXPECT_LE(v, 0.0);
  for (double m = 0.0; m <= 0.92; m += 0.01) {
    for (double cl = 0.0; cl <= 1.3; cl += 0.01) EXPECT_GE(dcd(cl, m), -0.035);
  }
}

TEST(AeroCorrectionsZero, CorrectedDragPolarIsPhysical) {
  // base + correction: CD non-decreasing in CL* above 0.2 and, from M 0.7,
  // non-decreasing in Mach (drag rise), on a fine grid.
  const Aircraft& ac = *test::b747();
  const Table2D& cd = hanke_tables(ac).cd_mach;
  const Table2D& dcd = *hanke_tables(ac).cd_cruise_correction;
  auto total = [&](double cl, double m) { return cd(cl, m) + dcd(cl, m); };
  for (double m = 0.0; m <= 0.92 + 1e-9; m += 0.01) {
    for (double cl = 0.2; cl < 1.3; cl += 0.01) {
      EXPECT_GE(total(cl + 0.01, m), total(cl, m) - 2e-5) << cl << " " << m;
      EXPECT_GT(total(cl, m), 0.015);
    }
  }
  for (double cl = 0.0; cl <= 1.3; cl += 0.02) {
    for (double m = 0.7; m < 0.92; m += 0.005) {
      EXPECT_GE(total(cl, m + 0.005), total(cl, m) - 2e-5) << cl << " " << m;
    }
  }
}

TEST(AeroCorrectionsZero, CmCorrectionIsZeroBelowMach075AndAtTheReferenceAlpha) {
  const Table2D& dcm = *hanke_tables(*test::b747()).cm_mach_correction;
  for (int i = 0; i <= 60; ++i) {
    const double aw = -5.0 + 0.5 * i;
    for (int j = 0; j <= 15; ++j) EXPECT_EQ(dcm(aw, j / 20.0), 0.0) << aw << " " << j / 20.0;
  }
  for (int j = 0; j <= 97; ++j) EXPECT_NEAR(dcm(kAlphaWRefDeg, j / 100.0), 0.0, 1e-12) << j / 100.0;
  // Linear in alpha_w (dCm = dCm_alpha(M) (alpha_w - ref)) and stabilizing above M 0.84.
  for (double m : {0.85, 0.88, 0.9, 0.95}) {
    const double slope = dcm(6.0, m) - dcm(5.0, m);
    EXPECT_LT(slope, 0.0) << m;
    for (double aw = -5.0; aw < 25.0; aw += 1.0) {
      EXPECT_NEAR(dcm(aw + 1.0, m) - dcm(aw, m), slope, 1e-5) << aw << " " << m;
    }
  }
}

// ------------------------------------------------------------------ off = raw tables

TEST(AeroCorrectionsOff, ModelIsTheRawBuildUpWhenSwitchedOff) {
  const Aircraft& ac = *test::b747();
  Aircraft bare = ac;
  AeroTables raw_tables = hanke_tables(ac);
  raw_tables.cd_cruise_correction.reset();
  raw_tables.cm_mach_correction.reset();
  const auto raw_aero = std::make_shared<const HankeAero>(std::move(raw_tables));
  bare.aero = raw_aero;
  bare.propulsion = std::make_shared<const HankeThrust>(raw_aero);
  for (AeroModelKind kind : {AeroModelKind::kReduced, AeroModelKind::kComplete}) {
    const AeroOptions off = options(kind, false, false);
    const AeroOptions on = options(kind, true, true);
    for (double h : {0.0, 7000.0, 12192.0}) {
      for (double m : {0.3, 0.65, 0.8, 0.88, 0.92}) {
        for (double a_deg : {-2.0, 2.29, 6.0, 12.0}) {
          const double v = speed_at(m, h);
          StateVectord x;
          x << a_deg * kDegToRad, 0.01, v, a_deg * kDegToRad, h;
          InputVectord u;
          u << -1.0 * kDegToRad, 0.5 * kDegToRad, 60000.0;
          FlightQuantities<double> q1, q2, q3;
          const StateVectord f1 = longitudinal_derivatives<double>(ac, off, x, u, nullptr, &q1);
          const StateVectord f2 = longitudinal_derivatives<double>(bare, off, x, u, nullptr, &q2);
          const StateVectord f3 = longitudinal_derivatives<double>(bare, on, x, u, nullptr, &q3);
          EXPECT_EQ(f1, f2);
          EXPECT_EQ(f1, f3);  // switched on but absent: nothing added
          EXPECT_EQ(q1.cd, q2.cd);
          EXPECT_EQ(q1.cm, q2.cm);
          // Off: the drag is the raw Hanke table (plus, complete model, the stabilizer drag).
          double raw = hanke_tables(ac).cd_mach(q1.cl_star, q1.mach);
          if (kind == AeroModelKind::kComplete) {
            raw += hanke_tables(ac).cd_stabilizer(a_deg + 2.0, 0.0) * 0.5;
          }
          EXPECT_NEAR(q1.cd, raw, 1e-12);
        }
      }
    }
  }
  // Off, the reduced model's Cm at zero rate and controls is the raw Cm_basic.
  const AeroCondition<double> c{3.0 * kDegToRad, 0.0, 265.0, 12192.0, 0.9, 0.0, 0.0, isa(12192.0).density_kg_m3};
  EXPECT_NEAR(aero_terms(ac, options(AeroModelKind::kReduced, false, false), c).cm_static,
              hanke_tables(ac).cm_basic(5.0, 0.0), 1e-14);
}

TEST(AeroCorrectionsOff, EachSwitchAddsExactlyItsTable) {
  const Aircraft& ac = *test::b747();
  const double cl_star = 0.55, m = 0.88, alpha = 1.0 * kDegToRad;
  const AeroOptions base = options(AeroModelKind::kReduced, false, false);
  const double cd0 = hanke_aero(ac).drag_coefficient(ac.params, base, cl_star, m, alpha, 0.0);
  const double cd1 = hanke_aero(ac).drag_coefficient(ac.params, options(AeroModelKind::kReduced, true, false), cl_star, m, alpha, 0.0);
  EXPECT_NEAR(cd1 - cd0, (*hanke_tables(ac).cd_cruise_correction)(cl_star, m), 1e-15);
  EXPECT_LT(cd1, cd0);
  const AeroCondition<double> c{alpha, 0.0, 260.0, 12192.0, m, 0.0, 0.0, isa(12192.0).density_kg_m3};
  const double cm0 = aero_terms(ac, base, c).cm_static;
  const double cm1 = aero_terms(ac, options(AeroModelKind::kReduced, false, true), c).cm_static;
  EXPECT_NEAR(cm1 - cm0, (*hanke_tables(ac).cm_mach_correction)(3.0, m), 1e-15);
}

// ------------------------------------------------------------------ fit against CR-2144

TEST(AeroCorrectionsDrag, TrimmedDragAt40000ftMatchesFigureIX6) {
  const Aircraft ac = heavy_b747();
  const double h = 40000.0 * kFtToM;
  const std::vector<MachValue> fig = figure_ix6();
  ASSERT_EQ(fig.size(), 9u);
  for (AeroModelKind kind : {AeroModelKind::kReduced, AeroModelKind::kComplete}) {
    double sum2_on = 0.0, max_off = 0.0;
    for (const MachValue& p : fig) {
      const double v = speed_at(p.mach, h);
      const StabilizerTrim on = stabilizer_trim(ac, options(kind, true, false), v, h);
      const StabilizerTrim off = stabilizer_trim(ac, options(kind, false, false), v, h);
      const double e_on = on.q.cd - p.value;
      EXPECT_LE(std::abs(e_on), kDragMaxError)
          << to_string(kind) << " M " << p.mach << ": CD " << on.q.cd << " vs Fig. IX-6 " << p.value;
      sum2_on += e_on * e_on;
      max_off = std::max(max_off, off.q.cd - p.value);
    }
    EXPECT_LE(std::sqrt(sum2_on / static_cast<double>(fig.size())), kDragRmsError) << to_string(kind);
    // Without the correction the known weakness shows: 0.02 too much drag.
    EXPECT_GT(max_off, 0.018) << to_string(kind);
  }
}

TEST(AeroCorrectionsDrag, SeaLevelAnd20kftCruiseDragUnchanged) {
  // CR-2144 FC3, FC4, FC6 (SL M 0.45 / 0.65, 20 kft M 0.65): CL* <= 0.6 at M <= 0.7.
  const Aircraft ac = heavy_b747();
  for (auto [h_ft, m] : {std::pair{0.0, 0.45}, std::pair{0.0, 0.65}, std::pair{20000.0, 0.65}}) {
    const double h = h_ft * kFtToM;
    const StabilizerTrim on = stabilizer_trim(ac, options(AeroModelKind::kReduced, true, true), speed_at(m, h), h);
    const StabilizerTrim off = stabilizer_trim(ac, options(AeroModelKind::kReduced, false, false), speed_at(m, h), h);
    EXPECT_EQ(on.q.cd, off.q.cd) << h_ft << " ft M " << m;
    EXPECT_EQ(on.trim.controls.stabilizer_rad, off.trim.controls.stabilizer_rad);
    EXPECT_GT(on.q.cd, 0.015);
    EXPECT_LT(on.q.cd, 0.025);
  }
}

TEST(AeroCorrectionsCm, CmAlphaMatchesCr2144At40kAnd20kFt) {
  // Fitted for the complete build-up (the flexible airplane, as CR-2144), M >= 0.75.
  const Aircraft ac = heavy_b747();
  const AeroOptions on = options(AeroModelKind::kComplete, true, true);
  const AeroOptions off = options(AeroModelKind::kComplete, true, false);
  for (auto [alt, h_ft] : {std::pair{"40K", 40000.0}, std::pair{"20K", 20000.0}}) {
    const double h = h_ft * kFtToM;
    int n = 0;
    double worst_off = 0.0;
    for (const MachValue& p : cr2144_curve("cm_alpha", alt)) {
      if (p.mach < 0.75) continue;
      const StabilizerTrim t_on = stabilizer_trim(ac, on, speed_at(p.mach, h), h);
      const double e_on = cm_alpha(ac, on, t_on) - p.value;
      EXPECT_LE(std::abs(e_on), kCmAlphaMaxError) << alt << " M " << p.mach << ": Cm_alpha "
                                                  << cm_alpha(ac, on, t_on) << " vs CR-2144 " << p.value;
      const StabilizerTrim t_off = stabilizer_trim(ac, off, speed_at(p.mach, h), h);
      worst_off = std::max(worst_off, std::abs(cm_alpha(ac, off, t_off) - p.value));
      ++n;
    }
    EXPECT_GE(n, 5) << alt;
    // Without it, the missing Mach stiffening: about 0.6-0.7 per rad at M 0.9.
    EXPECT_GT(worst_off, 0.5) << alt;
  }
}

TEST(AeroCorrectionsCm, CmAlphaUnchangedAtSeaLevel) {
  const Aircraft ac = heavy_b747();
  const AeroOptions on = options(AeroModelKind::kComplete, true, true);
  const AeroOptions off = options(AeroModelKind::kComplete, false, false);
  for (const MachValue& p : cr2144_curve("cm_alpha", "SL")) {
    if (p.mach < 0.4) continue;  // level flight at 636,636 lb needs alpha_w > 9 deg below M 0.4
    const StabilizerTrim a = stabilizer_trim(ac, on, speed_at(p.mach, 0.0), 0.0);
    const StabilizerTrim b = stabilizer_trim(ac, off, speed_at(p.mach, 0.0), 0.0);
    EXPECT_DOUBLE_EQ(cm_alpha(ac, on, a), cm_alpha(ac, off, b)) << p.mach;
    EXPECT_NEAR(cm_alpha(ac, off, b), p.value, 0.05) << p.mach;  // the complete build-up agrees here
  }
}

// ------------------------------------------------------------------ the paper's trim point

TEST(AeroCorrections, PaperPointTrimIsUnchanged) {
  // alpha 2.29 deg, 203 m/s, 7000 m (M 0.65, CL* 0.48): both corrections are
  // exactly zero there, so the default (off) loses nothing at the paper point.
  const Aircraft& ac = *test::b747();
  const TrimResult ref = trim_level_flight(ac, AeroOptions{}, 2.29 * kDegToRad, 203.0, 7000.0);
  ASSERT_TRUE(ref.converged);
  for (auto [drag, cm] : {std::pair{true, false}, std::pair{false, true}, std::pair{true, true}}) {
    const TrimResult r =
        trim_level_flight(ac, options(AeroModelKind::kReduced, drag, cm), 2.29 * kDegToRad, 203.0, 7000.0);
    ASSERT_TRUE(r.converged);
    EXPECT_NEAR(r.controls.elevator_rad, ref.controls.elevator_rad, 1e-12);
    EXPECT_NEAR(r.controls.stabilizer_rad, ref.controls.stabilizer_rad, 1e-12);
    EXPECT_NEAR(r.controls.thrust_n, ref.controls.thrust_n, 1e-6);
  }
}

}  // namespace
}  // namespace aerolpv

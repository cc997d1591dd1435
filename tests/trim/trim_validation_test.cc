// SPDX-License-Identifier: Apache-2.0
// Validation against NASA CR-2144 Table IX-3 (FC3-FC10, clean): the
// conventional trim (level flight, elevator 0, stabilizer free) at each
// published flight condition and weight, with the reduced and the complete
// aerodynamic models.
//
// Two kinds of test (issue 28):
// * TrimValidation.*: the model against the literature -- CR-2144's published
//   alphas and the fact that the airplane flew each condition (its trim is
//   inside the thrust limit), the paper's trim alpha -- with the target bound
//   at every FC and each miss asserted as a KNOWN FAILURE of its documented
//   size (so that a fix, or a worse miss, shows), never a widened bound;
// * TrimValidationDocFreshness.*: the tables of docs/validation.md, which
//   these tests print, recomputed and compared with the document (0.01 deg),
//   so the document cannot rot. They check the document, not the model. Run
//   them with --gtest_filter=TrimValidationDocFreshness* to print the rows in
//   the document's format.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "aerolpv/atmosphere/isa.h"
#include "aerolpv/core/units.h"
#include "aerolpv/trim/trim.h"
#include "test_utilities/b747.h"

namespace aerolpv {
namespace {

using namespace units;

const std::filesystem::path kRepo = std::filesystem::path(AEROLPV_TEST_DATA_DIR).parent_path();

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string item;
  while (std::getline(ss, item, sep)) out.push_back(item);
  return out;
}

std::string strip(std::string s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '`')) s.erase(s.begin());
  while (!s.empty() && (s.back() == ' ' || s.back() == '`')) s.pop_back();
  return s;
}

struct FlightCondition {
  int fc;
  double h_ft, mach, alpha_deg, weight_lb, cg_mac, iy_slug_ft2;
};

std::vector<FlightCondition> clean_conditions() {
  std::ifstream in(kRepo / "data/b747/cr2144/table_IX3_flight_conditions.csv");
  EXPECT_TRUE(in.good());
  std::string line;
  std::map<std::string, size_t> col;
  std::vector<FlightCondition> out;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> f = split(line, ',');
    if (col.empty()) {
      for (size_t i = 0; i < f.size(); ++i) col[f[i]] = i;
      continue;
    }
    if (f[col.at("config")] != "clean") continue;
    out.push_back({std::stoi(f[col.at("FC")]), std::stod(f[col.at("h_ft")]), std::stod(f[col.at("mach")]),
                   std::stod(f[col.at("alpha_deg")]), std::stod(f[col.at("W_lb")]), std::stod(f[col.at("cg_mac")]),
                   std::stod(f[col.at("Iy")])});
  }
  return out;
}

struct Computed {
  TrimResult reduced, complete;
  double speed_m_s;
};

/// The conventional trim of FC `c` with the reduced and complete models;
/// `corrected` adds both CR-2144 fits (cruise drag dCD(CL*, M), Cm(M)).
Computed compute(const FlightCondition& c, bool corrected = false) {
  Aircraft ac = *test::b747();
  ac.params.mass_kg = c.weight_lb * kLbToKg;
  ac.params.iyy_kg_m2 = c.iy_slug_ft2 * kSlugFt2ToKgM2;
  ac.params.xcg_mac = c.cg_mac;
  const double h = c.h_ft * kFtToM;
  const double v = c.mach * isa(h).speed_of_sound_m_s;
  AeroOptions reduced, complete;
  complete.model = AeroModelKind::kComplete;
  for (AeroOptions* o : {&reduced, &complete}) {
    o->cruise_drag_correction = corrected;
    o->cm_mach_correction = corrected;
  }
  return {trim_conventional(ac, reduced, v, h, 0.0, FixedEffector::kElevator, 0.0),
          trim_conventional(ac, complete, v, h, 0.0, FixedEffector::kElevator, 0.0), v};
}

/// Rows of a machine-checked table of docs/validation.md (between
/// `<!-- NAME:begin -->` and `<!-- NAME:end -->`), by FC.
std::map<int, std::vector<std::string>> documented_rows(const std::string& name = "cr2144-trim-table") {
  std::ifstream in(kRepo / "docs/validation.md");
  EXPECT_TRUE(in.good()) << "docs/validation.md is missing";
  std::string line;
  bool inside = false;
  std::map<int, std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    if (line.find("<!-- " + name + ":begin -->") != std::string::npos) inside = true;
    if (line.find("<!-- " + name + ":end -->") != std::string::npos) inside = false;
    if (!inside || line.size() < 2 || line[0] != '|') continue;
    std::vector<std::string> cells = split(line.substr(1), '|');
    for (std::string& s : cells) s = strip(s);
    if (cells.empty() || cells[0].empty() || !std::isdigit(static_cast<unsigned char>(cells[0][0]))) continue;
    rows[std::stoi(cells[0])] = cells;
  }
  return rows;
}

std::string violation_text(const TrimResult& r) {
  if (!r.converged) return "not converged";
  if (r.acceptable) return "acceptable";
  std::string s;
  for (const TrimLimitViolation& v : r.violations) s += (s.empty() ? "" : "; ") + v.describe();
  return s;
}

TEST(TrimValidationDocFreshness, Cr2144TableIX3TableIsUpToDate) {
  const std::vector<FlightCondition> fcs = clean_conditions();
  ASSERT_EQ(fcs.size(), 8u);
  const auto rows = documented_rows();
  // Column order of the documented table.
  enum Col { kFc, kAlt, kMach, kSpeed, kPublished, kReduced, kReducedDiff, kComplete, kCompleteDiff, kStab, kThrust, kStatus };
  std::cout << "| FC | h (ft) | Mach | V (m/s) | published alpha (deg) | reduced alpha (deg) | diff (deg) | "
               "complete alpha (deg) | diff (deg) | stabilizer red./compl. (deg) | thrust red./max (kN/engine) | "
               "reduced model trim |\n";
  for (const FlightCondition& c : fcs) {
    const Computed r = compute(c);
    ASSERT_TRUE(r.reduced.converged) << r.reduced.FullReport();
    ASSERT_TRUE(r.complete.converged) << r.complete.FullReport();
    const double a_red = r.reduced.state.alpha_rad * kRadToDeg;
    const double a_cpl = r.complete.state.alpha_rad * kRadToDeg;
    std::cout << fmt::format("| {} | {:.0f} | {:.2f} | {:.2f} | {:.2f} | {:.3f} | {:+.3f} | {:.3f} | {:+.3f} | "
                             "{:.2f} / {:.2f} | {:.1f} / {:.1f} | {} |\n",
                             c.fc, c.h_ft, c.mach, r.speed_m_s, c.alpha_deg, a_red, a_red - c.alpha_deg, a_cpl,
                             a_cpl - c.alpha_deg, r.reduced.controls.stabilizer_rad * kRadToDeg,
                             r.complete.controls.stabilizer_rad * kRadToDeg, r.reduced.controls.thrust_n / 1000.0,
                             r.reduced.thrust_max_n / 1000.0, violation_text(r.reduced));
    const auto it = rows.find(c.fc);
    if (it == rows.end() || it->second.size() <= static_cast<size_t>(kStatus)) {
      ADD_FAILURE() << "FC" << c.fc << " is not (complete) in the table of docs/validation.md";
      continue;
    }
    const std::vector<std::string>& row = it->second;
    EXPECT_NEAR(std::stod(row[kPublished]), c.alpha_deg, 1e-9) << "FC" << c.fc;
    EXPECT_NEAR(std::stod(row[kReduced]), a_red, 0.01) << "FC" << c.fc << " reduced alpha";
    EXPECT_NEAR(std::stod(row[kComplete]), a_cpl, 0.01) << "FC" << c.fc << " complete alpha";
    EXPECT_NEAR(std::stod(row[kReducedDiff]), a_red - c.alpha_deg, 0.01) << "FC" << c.fc;
    EXPECT_NEAR(std::stod(row[kCompleteDiff]), a_cpl - c.alpha_deg, 0.01) << "FC" << c.fc;
    EXPECT_EQ(row[kStatus].rfind("acceptable", 0) == 0, r.reduced.acceptable) << "FC" << c.fc << ": " << row[kStatus];
  }
}

// The model against the published CR-2144 alphas (the CSV of Table IX-3, not
// the doc's table), with the bounds docs/validation.md states in its
// "Result" paragraph: the 0.5 deg target met at FC7, FC10 (reduced) and
// FC7-FC10 (complete); the complete model's misses at FC3, FC4, FC6 under
// 0.56 deg, its worst (FC5) under 0.94 deg; the reduced model's worst
// (FC5) under 1.74 deg; the mean differences -0.96 (reduced) and -0.37 deg
// (complete), RMS 1.05 and 0.52 deg, each to 0.01 deg.
TEST(TrimValidation, ModelAgainstCr2144WithinTheStatedBounds) {
  const std::vector<FlightCondition> fcs = clean_conditions();
  ASSERT_EQ(fcs.size(), 8u);
  double sum_red = 0, sum_cpl = 0, sq_red = 0, sq_cpl = 0, worst_red = 0, worst_cpl = 0;
  for (const FlightCondition& c : fcs) {
    const Computed r = compute(c);
    ASSERT_TRUE(r.reduced.converged && r.complete.converged) << "FC" << c.fc;
    const double d_red = r.reduced.state.alpha_rad * kRadToDeg - c.alpha_deg;
    const double d_cpl = r.complete.state.alpha_rad * kRadToDeg - c.alpha_deg;
    sum_red += d_red;
    sum_cpl += d_cpl;
    sq_red += d_red * d_red;
    sq_cpl += d_cpl * d_cpl;
    worst_red = std::max(worst_red, std::abs(d_red));
    worst_cpl = std::max(worst_cpl, std::abs(d_cpl));
    if (c.fc == 7 || c.fc == 10) {
      EXPECT_LE(std::abs(d_red), 0.5) << "FC" << c.fc << " reduced";
    }
    if (c.fc >= 7) {
      EXPECT_LE(std::abs(d_cpl), 0.5) << "FC" << c.fc << " complete";
    }
    if (c.fc == 3 || c.fc == 4 || c.fc == 6) {
      EXPECT_LE(std::abs(d_cpl), 0.56) << "FC" << c.fc << " complete";
    }
  }
  const double n = static_cast<double>(fcs.size());
  EXPECT_LE(worst_cpl, 0.94);
  EXPECT_LE(worst_red, 1.74);
  EXPECT_NEAR(sum_red / n, -0.96, 0.01);
  EXPECT_NEAR(sum_cpl / n, -0.37, 0.01);
  EXPECT_NEAR(std::sqrt(sq_red / n), 1.05, 0.01);
  EXPECT_NEAR(std::sqrt(sq_cpl / n), 0.52, 0.01);
}

TEST(TrimValidationDocFreshness, Cr2144CorrectedTableIsUpToDate) {
  const std::vector<FlightCondition> fcs = clean_conditions();
  const auto rows = documented_rows("cr2144-trim-corrected-table");
  enum Col { kFc, kPublished, kReduced, kReducedDiff, kComplete, kCompleteDiff, kThrustReduced, kThrustComplete, kThrustMax };
  std::cout << "| FC | published alpha (deg) | reduced alpha (deg) | diff (deg) | complete alpha (deg) | diff (deg) | "
               "thrust reduced (kN) | thrust complete (kN) | max thrust (kN) |\n";
  for (const FlightCondition& c : fcs) {
    const Computed r = compute(c, true);
    ASSERT_TRUE(r.reduced.converged && r.complete.converged);
    const double a_red = r.reduced.state.alpha_rad * kRadToDeg;
    const double a_cpl = r.complete.state.alpha_rad * kRadToDeg;
    std::cout << fmt::format("| {} | {:.2f} | {:.3f} | {:+.3f} | {:.3f} | {:+.3f} | {:.1f} | {:.1f} | {:.1f} |\n", c.fc,
                             c.alpha_deg, a_red, a_red - c.alpha_deg, a_cpl, a_cpl - c.alpha_deg,
                             r.reduced.controls.thrust_n / 1000.0, r.complete.controls.thrust_n / 1000.0,
                             r.reduced.thrust_max_n / 1000.0);
    const auto it = rows.find(c.fc);
    if (it == rows.end() || it->second.size() <= static_cast<size_t>(kThrustMax)) {
      ADD_FAILURE() << "FC" << c.fc << " is not (complete) in the corrected table of docs/validation.md";
      continue;
    }
    const std::vector<std::string>& row = it->second;
    EXPECT_NEAR(std::stod(row[kPublished]), c.alpha_deg, 1e-9) << "FC" << c.fc;
    EXPECT_NEAR(std::stod(row[kReduced]), a_red, 0.01) << "FC" << c.fc;
    EXPECT_NEAR(std::stod(row[kComplete]), a_cpl, 0.01) << "FC" << c.fc;
    EXPECT_NEAR(std::stod(row[kReducedDiff]), a_red - c.alpha_deg, 0.01) << "FC" << c.fc;
    EXPECT_NEAR(std::stod(row[kCompleteDiff]), a_cpl - c.alpha_deg, 0.01) << "FC" << c.fc;
    EXPECT_NEAR(std::stod(row[kThrustReduced]), r.reduced.controls.thrust_n / 1000.0, 0.1) << "FC" << c.fc;
    EXPECT_NEAR(std::stod(row[kThrustComplete]), r.complete.controls.thrust_n / 1000.0, 0.1) << "FC" << c.fc;
    EXPECT_NEAR(std::stod(row[kThrustMax]), r.reduced.thrust_max_n / 1000.0, 0.1) << "FC" << c.fc;
  }
}

TEST(TrimValidationDocFreshness, PaperPointWeightTableIsUpToDate) {
  // Conventional trim (elevator 0, stabilizer free) at the paper's 203 m/s and
  // 7000 m for a sweep of weights: the weight at which alpha = 2.29 deg is the
  // one FTLAB747 would have needed (docs/model.md, "Default weight").
  const auto rows = documented_rows("paper-point-weight-table");
  std::cout << "| weight (lb) | alpha (deg) | stabilizer (deg) | thrust (kN/engine) |\n";
  for (const double w_lb : {636636.0, 650000.0, 660000.0, 670000.0, 673000.0, 675000.0, 676000.0, 680000.0, 700000.0}) {
    Aircraft ac = *test::b747();
    ac.params.mass_kg = w_lb * kLbToKg;
    const TrimResult r = trim_conventional(ac, AeroOptions{}, 203.0, 7000.0, 0.0, FixedEffector::kElevator, 0.0);
    ASSERT_TRUE(r.converged);
    const double a = r.state.alpha_rad * kRadToDeg;
    std::cout << fmt::format("| {:.0f} | {:.3f} | {:.3f} | {:.2f} |\n", w_lb, a, r.controls.stabilizer_rad * kRadToDeg,
                             r.controls.thrust_n / 1000.0);
    const int key = static_cast<int>(w_lb);
    const auto it = rows.find(key);
    if (it == rows.end() || it->second.size() < 4) {
      ADD_FAILURE() << "weight " << key << " lb is not in the weight table of docs/validation.md";
      continue;
    }
    EXPECT_NEAR(std::stod(it->second[1]), a, 0.01) << w_lb;
    EXPECT_NEAR(std::stod(it->second[2]), r.controls.stabilizer_rad * kRadToDeg, 0.01) << w_lb;
    EXPECT_NEAR(std::stod(it->second[3]), r.controls.thrust_n / 1000.0, 0.01) << w_lb;
  }
}

// The literature bound at every FC: CR-2144 Table IX-3's trimmed alpha
// within the 0.5 deg target (docs/validation.md), for the reduced and the
// complete model as published. Where the model misses it, the miss is a
// KNOWN FAILURE, asserted to exist (|diff| > 0.5 deg) and to have its
// documented size (docs/validation.md, first table, +-0.02 deg), so that a
// fix or a worse miss is noticed. Causes: docs/validation.md, "Why the
// target is not met".
TEST(TrimValidation, EveryFcAgainstTheCr2144AlphaWithKnownFailures) {
  constexpr double kTargetDeg = 0.5;  // issue 14's target, docs/validation.md
  // Documented misses (model alpha - published alpha, deg).
  const std::map<int, double> reduced_misses = {{3, -1.041}, {4, -0.820}, {5, -1.729}, {6, -1.061},
                                                {8, -1.144}, {9, -1.127}};
  const std::map<int, double> complete_misses = {{3, -0.554}, {4, -0.539}, {5, -0.931}, {6, -0.548}};
  const std::vector<FlightCondition> fcs = clean_conditions();
  ASSERT_EQ(fcs.size(), 8u);
  int met = 0, known = 0;
  for (const FlightCondition& c : fcs) {
    const Computed r = compute(c);
    ASSERT_TRUE(r.reduced.converged && r.complete.converged) << "FC" << c.fc;
    const double d[2] = {r.reduced.state.alpha_rad * kRadToDeg - c.alpha_deg,
                         r.complete.state.alpha_rad * kRadToDeg - c.alpha_deg};
    const std::map<int, double>* misses[2] = {&reduced_misses, &complete_misses};
    const char* names[2] = {"reduced", "complete"};
    for (int m = 0; m < 2; ++m) {
      const auto it = misses[m]->find(c.fc);
      if (it == misses[m]->end()) {
        EXPECT_LE(std::abs(d[m]), kTargetDeg) << "FC" << c.fc << " " << names[m];
        ++met;
      } else {
        EXPECT_GT(std::abs(d[m]), kTargetDeg) << "KNOWN FAILURE fixed? FC" << c.fc << " " << names[m]
                                              << ": update docs/validation.md and this list";
        EXPECT_NEAR(d[m], it->second, 0.02) << "FC" << c.fc << " " << names[m] << " (documented miss)";
        std::printf("[KNOWN FAILURE] FC%d %s model: alpha %+.3f deg from CR-2144 (target +-%.1f)\n", c.fc,
                    names[m], d[m], kTargetDeg);
        ++known;
      }
    }
  }
  EXPECT_EQ(met, 6);  // reduced FC7, FC10; complete FC7-FC10
  EXPECT_EQ(known, 10);
}

// CR-2144's airplane flew every condition, so its trim needs no more thrust
// than the engines give. The reduced model as published needs more at
// 40,000 ft (FC8-FC10, the drag table's known weakness, docs/validation.md
// item 3): KNOWN FAILURES, asserted with their documented excess (+-0.5 kN);
// with the CR-2144 cruise-drag correction FC9 is inside the limit, FC8 and
// FC10 still miss.
TEST(TrimValidation, EveryFcIsInsideTheThrustLimitWithKnownFailures) {
  const std::map<int, double> excess_kn = {{8, 28.925}, {9, 14.650}, {10, 13.401}};
  const std::map<int, double> corrected_excess_kn = {{8, 62.2 - 50.6}, {10, 59.4 - 58.4}};
  for (const bool corrected : {false, true}) {
    const std::map<int, double>& known = corrected ? corrected_excess_kn : excess_kn;
    for (const FlightCondition& c : clean_conditions()) {
      const Computed r = compute(c, corrected);
      ASSERT_TRUE(r.reduced.converged) << "FC" << c.fc;
      const double over_kn = (r.reduced.controls.thrust_n - r.reduced.thrust_max_n) / 1000.0;
      const std::string what = fmt::format("FC{} reduced{}", c.fc, corrected ? ", corrected" : "");
      const auto it = known.find(c.fc);
      if (it == known.end()) {
        EXPECT_LE(over_kn, 0.0) << what;
        EXPECT_TRUE(r.reduced.acceptable) << what << ": " << violation_text(r.reduced);
      } else {
        EXPECT_GT(over_kn, 0.0) << "KNOWN FAILURE fixed? " << what;
        EXPECT_NEAR(over_kn, it->second, 0.5) << what << " (documented excess)";
        EXPECT_FALSE(r.reduced.acceptable) << what;
        std::printf("[KNOWN FAILURE] %s: thrust %.1f kN per engine above the maximum\n", what.c_str(), over_kn);
      }
    }
  }
}

// The paper's trim point (Marcos & Balas 2001, Table 1: alpha 2.29 deg at
// 203 m/s, 7000 m): at the built-in default weight the conventional trim
// (elevator 0) gives that alpha to 0.02 deg (the paper quotes 2.29; ours is
// the table's 2.280), and alpha grows linearly with the weight (CL = W / (q S)
// with a linear lift curve there): every weight of the sweep within 0.01 deg
// of the straight line through the end points.
TEST(TrimValidation, PaperTrimAlphaAtTheDefaultWeight) {
  const Aircraft ac = *test::b747();
  const TrimResult r = trim_conventional(ac, AeroOptions{}, 203.0, 7000.0, 0.0, FixedEffector::kElevator, 0.0);
  ASSERT_TRUE(r.converged);
  EXPECT_TRUE(r.acceptable) << violation_text(r);
  EXPECT_NEAR(r.state.alpha_rad * kRadToDeg, 2.29, 0.02);
  auto alpha_at = [&](double w_lb) {
    Aircraft a = ac;
    a.params.mass_kg = w_lb * kLbToKg;
    const TrimResult t = trim_conventional(a, AeroOptions{}, 203.0, 7000.0, 0.0, FixedEffector::kElevator, 0.0);
    EXPECT_TRUE(t.converged) << w_lb;
    return t.state.alpha_rad * kRadToDeg;
  };
  const double w0 = 636636.0, w1 = 700000.0, a0 = alpha_at(w0), a1 = alpha_at(w1);
  EXPECT_GT(a1, a0);
  for (const double w : {650000.0, 660000.0, 670000.0, 675000.0, 680000.0}) {
    EXPECT_NEAR(alpha_at(w), a0 + (a1 - a0) * (w - w0) / (w1 - w0), 0.01) << w;
  }
}

}  // namespace
}  // namespace aerolpv

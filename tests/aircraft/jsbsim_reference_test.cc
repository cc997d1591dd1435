// SPDX-License-Identifier: Apache-2.0
// aerolpv's import of five JSBSim jets (data/jsbsim) against JSBSim's own
// numbers on the same files (tests/fixtures/jsbsim_reference, made by
// tools/jsbsim_reference with JSBSim 0b688c80): mass and balance, the
// aerodynamic forces and moment at JSBSim's own flight variables, and FGTrim's
// level-flight trims. The differences removed from the comparison, and those
// that remain, are in tools/jsbsim_reference/README.md and docs/aircraft.md.
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "aircraft/jsbsim_reference_jets.h"
#include "aerolpv/aircraft/jsbsim_loader.h"
#include "aerolpv/atmosphere/isa.h"
#include "aerolpv/expr/expression_aero.h"
#include "aerolpv/model/aerodynamics.h"
#include "aerolpv/core/units.h"
#include "aerolpv/model/longitudinal_dynamics.h"
#include "aerolpv/trim/trim_request.h"

namespace aerolpv {
namespace {

namespace fs = std::filesystem;
constexpr double kPsfToPa = units::kLbfToN / units::kFt2ToM2;
constexpr double kSlugFt3ToKgM3 = (units::kLbfToN / units::kFtToM) / (units::kFtToM * units::kFtToM * units::kFtToM);

/// A CSV file with a header, read as numbers (and text where not numeric).
struct Csv {
  std::vector<std::map<std::string, std::string>> rows;
  double num(size_t r, const std::string& col) const {
    const auto it = rows.at(r).find(col);
    if (it == rows.at(r).end()) throw std::runtime_error("no column " + col);
    return std::stod(it->second);
  }
  const std::string& text(size_t r, const std::string& col) const { return rows.at(r).at(col); }
};

Csv read_reference_csv(const fs::path& p) {
  std::ifstream in(p);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) header.push_back(cell);
  }
  Csv csv;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::stringstream ss(line);
    std::string cell;
    std::map<std::string, std::string> row;
    for (size_t k = 0; std::getline(ss, cell, ','); ++k) {
      if (k < header.size()) row[header[k]] = cell;
    }
    csv.rows.push_back(std::move(row));
  }
  return csv;
}

using Jet = test::ReferenceJet;
const std::vector<Jet>& jets() { return test::reference_jets(); }

fs::path jet_file(const std::string& jet) { return fs::path(AEROLPV_TEST_DATA_DIR) / "jsbsim" / jet / (jet + ".xml"); }
fs::path reference_fixture(const std::string& jet, const char* file) {
  return fs::path(AEROLPV_TEST_FIXTURE_DIR) / "jsbsim_reference" / jet / file;
}

Aircraft load(const Jet& jet, double fuel_fraction) {
  JsbsimConfiguration c;
  c.fuel_fraction = fuel_fraction;
  c.properties = jet.given;
  return load_jsbsim_aircraft(jet_file(jet.name), c);
}

/// Every node of `m`'s graph at condition `c` with the late variables given,
/// by the plain evaluation of the whole graph in node order (Graph::evaluate
/// without a schedule), with the dynamic pressure and density from the ISA
/// at c's altitude.
template <class T>
std::vector<T> whole_graph(const ExpressionAero& m, const AeroCondition<T>& c, const T& alpha_dot, const T& nz,
                           const T& cl) {
  const expr::Graph& g = m.graph();
  std::vector<T> vars(static_cast<size_t>(g.num_variables()), make_constant<T>(0.0) * c.mach);
  auto set = [&](AeroVariable v, const T& x) {
    if (const int i = m.variable_index(v); i >= 0) vars[static_cast<size_t>(i)] = x;
  };
  const AtmosphereState<T> atm = isa(c.altitude_m);
  set(AeroVariable::kAlphaRad, c.alpha_rad);
  set(AeroVariable::kPitchRateRadS, c.q_rad_s);
  set(AeroVariable::kSpeedMS, c.speed_m_s);
  set(AeroVariable::kAltitudeM, c.altitude_m);
  set(AeroVariable::kMach, c.mach);
  set(AeroVariable::kDynamicPressurePa, T(0.5 * atm.density_kg_m3 * c.speed_m_s * c.speed_m_s));
  set(AeroVariable::kDensityKgM3, atm.density_kg_m3);
  set(AeroVariable::kElevatorRad, c.elevator_rad);
  set(AeroVariable::kStabilizerRad, c.stabilizer_rad);
  set(AeroVariable::kAlphaDotRadS, alpha_dot);
  set(AeroVariable::kLoadFactor, nz);
  set(AeroVariable::kLiftCoefficient, cl);
  std::vector<T> v(static_cast<size_t>(g.num_nodes()), make_constant<T>(0.0) * c.mach);
  g.evaluate<T>(vars, v);
  return v;
}

// The model's evaluation (its schedules, constants written without dispatch,
// the stack workspace and the density handed in) gives bit for bit the
// values and AD derivatives of evaluating the whole graph plainly, for every
// jet, in and outside its data, with fixed-size and dynamic-size AD.
template <class Ad>
void expect_scheduled_equals_whole_graph() {
  for (const Jet& jet : jets()) {
    const Aircraft ac = load(jet, 0.5);
    const ExpressionAero& m = *expression_aero_of(ac);
    for (const auto& [alpha_deg, speed, h, elevator_deg] :
         {std::tuple{2.5, 230.0, 10000.0, -3.0}, std::tuple{-8.0, 120.0, 500.0, 5.0},
          std::tuple{40.0, 300.0, 14000.0, -20.0}}) {
      const std::string at = std::string(jet.name) + " alpha " + std::to_string(alpha_deg);
      const double mach = speed / isa(h).speed_of_sound_m_s;
      const Ad alpha = make_variable<Ad>(alpha_deg * units::kDegToRad, 3, 0);
      const Ad elevator = make_variable<Ad>(elevator_deg * units::kDegToRad, 3, 1);
      const Ad q = make_variable<Ad>(0.01, 3, 2);
      const AeroCondition<Ad> c{alpha, q, Ad(speed), Ad(h), Ad(mach), elevator, Ad(0.0), Ad(isa(h).density_kg_m3)};
      const Ad alpha_dot = 0.02 * alpha, nz = 1.0 + 0.1 * q, cl = 0.3 + alpha;
      const std::vector<Ad> v = whole_graph<Ad>(m, c, alpha_dot, nz, cl);
      auto node = [&](AeroOutput o) { return v[static_cast<size_t>(m.output_node(o))]; };
      auto same = [&](const Ad& x, const Ad& y, const char* what) {
        EXPECT_EQ(x.value(), y.value()) << at << " " << what;
        ASSERT_EQ(x.derivatives().size(), y.derivatives().size()) << at << " " << what;
        for (Eigen::Index k = 0; k < x.derivatives().size(); ++k) {
          EXPECT_EQ(x.derivatives()(k), y.derivatives()(k)) << at << " " << what << " d" << k;
        }
      };
      const AeroTerms<Ad> t = aero_terms(ac, AeroOptions{}, c);
      same(t.cl_static, node(AeroOutput::kClStatic), "cl_static");
      same(t.dcl_dalphadot, node(AeroOutput::kDclDalphadot), "dcl_dalphadot");
      same(t.cm_static, node(AeroOutput::kCmStatic), "cm_static");
      same(t.dcm_dalphadot, node(AeroOutput::kDcmDalphadot), "dcm_dalphadot");
      same(drag_after_lift(ac, AeroOptions{}, c, cl, cl, alpha_dot, nz), node(AeroOutput::kCd), "cd");
      // The values alone, and the trim's lift estimate (q and controls zero).
      const AeroCondition<double> cd{value_of(alpha), 0.0, speed, h, mach, 0.0, 0.0, isa(h).density_kg_m3};
      const std::vector<double> vd = whole_graph<double>(m, cd, 0.0, 1.0, 0.5);
      EXPECT_EQ(m.lift_estimate(ac.params, cd), vd[static_cast<size_t>(m.output_node(AeroOutput::kClStatic))]) << at;
      EXPECT_EQ(m.drag_estimate(ac.params, cd, 0.5, 1.0), vd[static_cast<size_t>(m.output_node(AeroOutput::kCd))]) << at;
    }
  }
}

TEST(JsbsimReference, ScheduledEvaluationEqualsTheWholeGraphBitForBit) {
  expect_scheduled_equals_whole_graph<AutoDiffN<3>>();
  expect_scheduled_equals_whole_graph<AutoDiffXd>();
}

TEST(JsbsimReference, MassAndBalanceMatchJsbsim) {
  for (const Jet& jet : jets()) {
    const Csv t = read_reference_csv(reference_fixture(jet.name, "trim.csv"));
    ASSERT_EQ(t.rows.size(), 4u) << jet.name;
    for (size_t r = 0; r < t.rows.size(); ++r) {
      const Aircraft ac = load(jet, t.num(r, "set_fuel_fraction"));
      const std::string at = std::string(jet.name) + " " + t.text(r, "point");
      // In pounds: JSBSim's own slug and kg factors differ from the exact
      // pound in the eighth digit.
      EXPECT_NEAR(ac.params.mass_kg / units::kLbToKg, t.num(r, "weight_lbs"), 1e-9 * t.num(r, "weight_lbs")) << at;
      EXPECT_NEAR(ac.params.iyy_kg_m2 / units::kSlugFt2ToKgM2, t.num(r, "iyy_slug_ft2"),
                  1e-9 * t.num(r, "iyy_slug_ft2"))
          << at;
      // The cg enters as the moment arms about it; the file's AERORP is fixed.
      EXPECT_GT(ac.params.mean_chord_m, 0.0);
    }
  }
}

TEST(JsbsimReference, AerodynamicGraphGivesJsbsimsForcesAtJsbsimsFlightVariables) {
  for (const Jet& jet : jets()) {
    const Csv p = read_reference_csv(reference_fixture(jet.name, "points.csv"));
    const Csv t = read_reference_csv(reference_fixture(jet.name, "trim.csv"));
    ASSERT_GE(p.rows.size(), 20u) << jet.name;
    std::map<std::string, Aircraft> at_point;  // each trim point's fuel, so its cg
    for (size_t r = 0; r < t.rows.size(); ++r) at_point.emplace(t.text(r, "point"), load(jet, t.num(r, "set_fuel_fraction")));
    for (size_t r = 0; r < p.rows.size(); ++r) {
      const Aircraft& ac = at_point.at(p.text(r, "point"));
      const ExpressionAero& m = *expression_aero_of(ac);
      const expr::Graph& g = m.graph();
      const double s_ft2 = ac.params.wing_area_m2 / units::kFt2ToM2;
      const double c_ft = ac.params.mean_chord_m * units::kMToFt;
      std::vector<double> vars(static_cast<size_t>(g.num_variables()), 0.0);
      auto set = [&](AeroVariable v, double x) {
        if (const int i = m.variable_index(v); i >= 0) vars[static_cast<size_t>(i)] = x;
      };
      const double qbar_psf = p.num(r, "qbar_psf"), alphadot = p.num(r, "alphadot_rad_s");
      set(AeroVariable::kAlphaRad, p.num(r, "alpha_rad"));
      set(AeroVariable::kPitchRateRadS, p.num(r, "q_aero_rad_s"));
      set(AeroVariable::kSpeedMS, p.num(r, "vt_mps"));
      set(AeroVariable::kAltitudeM, p.num(r, "h_sl_ft") * units::kFtToM);
      set(AeroVariable::kMach, p.num(r, "mach"));
      set(AeroVariable::kDynamicPressurePa, qbar_psf * kPsfToPa);
      set(AeroVariable::kDensityKgM3, p.num(r, "rho_slug_ft3") * kSlugFt3ToKgM3);
      set(AeroVariable::kElevatorRad, p.num(r, "elevator_pos_rad"));
      set(AeroVariable::kAlphaDotRadS, alphadot);
      set(AeroVariable::kLiftCoefficient, std::sqrt(p.num(r, "aero/cl-squared")));
      std::vector<double> v(static_cast<size_t>(g.num_nodes()));
      g.evaluate<double>(vars, v);
      auto out = [&](AeroOutput o) { return v[static_cast<size_t>(m.output_node(o))]; };
      const double qs = qbar_psf * s_ft2;
      const double lift = (out(AeroOutput::kClStatic) + out(AeroOutput::kDclDalphadot) * alphadot) * qs;
      const double drag = out(AeroOutput::kCd) * qs;
      // The moment about the cg, as the equations of motion transfer it from
      // the reference point (JSBSim's moments/pitch-stab-aero-lbsft is the
      // aerodynamic moment about the cg).
      const AeroTerms<double> terms{out(AeroOutput::kClStatic), out(AeroOutput::kClControls),
                                    out(AeroOutput::kDclDalphadot), out(AeroOutput::kDclDnz),
                                    out(AeroOutput::kCmStatic), out(AeroOutput::kDcmDalphadot),
                                    out(AeroOutput::kDcmDnz)};
      const double alpha = p.num(r, "alpha_rad");
      const double cm_cg = moment_coefficient_about_cg(ac.params, terms, lift / qs, drag / qs, std::sin(alpha),
                                                       std::cos(alpha), alphadot, 0.0);
      const double moment = cm_cg * qs * c_ft;
      // 12 significant digits in the CSV; the force scale is qbar S.
      const std::string at = std::string(jet.name) + " " + p.text(r, "point") + " " + p.text(r, "perturbation");
      EXPECT_NEAR(lift, p.num(r, "forces/fwz-aero-lbs"), 1e-9 * qs) << at;
      EXPECT_NEAR(drag, p.num(r, "forces/fwx-aero-lbs"), 1e-9 * qs) << at;
      EXPECT_NEAR(moment, p.num(r, "moments/pitch-stab-aero-lbsft"), 1e-9 * qs * c_ft) << at;
    }
  }
}

// FGTrim's level trims (tLongitudinal) against aerolpv's conventional trim
// (the elevator trims; these aircraft have no stabilizer) at the same speed,
// altitude and fuel, within issue 23's bounds: alpha 0.05 deg, elevator
// 0.1 deg, thrust 1 %.
TEST(JsbsimReference, LevelTrimsMatchFgtrim) {
  for (const Jet& jet : jets()) {
    const Csv t = read_reference_csv(reference_fixture(jet.name, "trim.csv"));
    for (size_t r = 0; r < t.rows.size(); ++r) {
      const Aircraft ac = load(jet, t.num(r, "set_fuel_fraction"));
      TrimRequest req;
      req.mode = TrimMode::kConventional;
      req.fixed = FixedEffector::kStabilizer;
      req.speed_m_s = t.num(r, "vt_mps");
      req.altitude_m = t.num(r, "h_sl_ft") * units::kFtToM;
      const TrimResult tr = trim(ac, AeroOptions{}, req);
      const std::string at = std::string(jet.name) + " " + t.text(r, "point");
      ASSERT_TRUE(tr.converged) << at << ": " << tr.message;
      EXPECT_NEAR(tr.state.alpha_rad * units::kRadToDeg, t.num(r, "alpha_deg"), 0.05) << at;
      EXPECT_NEAR(tr.controls.elevator_rad * units::kRadToDeg, t.num(r, "elevator_pos_deg"), 0.1) << at;
      EXPECT_NEAR(tr.controls.thrust_n, t.num(r, "thrust_N_0"), 0.01 * t.num(r, "thrust_N_0")) << at;
    }
  }
}

}  // namespace
}  // namespace aerolpv

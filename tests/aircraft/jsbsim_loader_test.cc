// SPDX-License-Identifier: Apache-2.0
// The JSBSim importer on a small aircraft written by the tests: mass and
// balance, the compiled aerodynamics and engine against the same numbers
// computed by hand, the equations of motion's AD Jacobian against central
// differences, a trim checked against a force balance written out here, and
// every kind of bad file giving one message with its file and line.
#include <algorithm>
#include <cmath>
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "aerolpv/model/aerodynamics.h"
#include "aerolpv/aircraft/jsbsim_loader.h"
#include "aerolpv/atmosphere/isa.h"
#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/linear/jacobian.h"
#include "aerolpv/model/longitudinal_dynamics.h"
#include "aerolpv/trim/trim_request.h"
#include "aircraft/jsbsim_toy_aircraft.h"
#include "reliability/cli_process.h"
#include "test_utilities/central_difference.h"

namespace aerolpv {
namespace {

using test::ScratchDir;
constexpr double kIn = 0.0254;

Aircraft load_toy(const JsbsimConfiguration& c = {}) {
  ScratchDir dir("jsbsim_toy");
  return load_jsbsim_aircraft(test::write_toy_aircraft(dir.path()), c);
}

/// The message of the DataError loading `xml` (or `engine`) raises.
std::string jsbsim_load_error(const std::string& xml, const std::string& engine = test::toy_engine_xml()) {
  ScratchDir dir("jsbsim_bad");
  const auto path = test::write_toy_aircraft(dir.path(), xml, engine);
  try {
    (void)load_jsbsim_aircraft(path);
  } catch (const DataError& e) {
    return e.what();
  }
  return "no error";
}

std::string with_replaced(std::string s, const std::string& from, const std::string& to) {
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

/// 1-based line of the first occurrence of `what` in `text`.
int line_of(const std::string& text, const std::string& what) {
  const size_t at = text.find(what);
  return static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n')) + 1;
}

double kmach(double m) {  // the toy's 1-D Mach table, written out
  if (m <= 0.5) return 1.0 + 0.1 * m / 0.5;
  if (m <= 0.9) return 1.1 + 0.2 * (m - 0.5) / 0.4;
  return 1.3;
}
double cl_alpha_table(double a) {
  if (a <= 0.0) return -1.0 + 1.2 * (a + 0.2) / 0.2;
  if (a <= 0.2) return 0.2 + 1.3 * a / 0.2;
  return 1.5 + 0.4 * (a - 0.2) / 0.2;
}

TEST(JsbsimLoader, MassAndBalanceAsJsbsimCombinesThem) {
  const Aircraft ac = load_toy();
  const double lb = units::kLbToKg;
  const double m[3] = {50000 * lb, 1000 * lb, 10000 * lb};
  const double x[3] = {510 * kIn, 300 * kIn, 520 * kIn}, z[3] = {-10 * kIn, 0.0, -20 * kIn};
  const double mass = m[0] + m[1] + m[2];
  const double xcg = (m[0] * x[0] + m[1] * x[1] + m[2] * x[2]) / mass;
  const double zcg = (m[0] * z[0] + m[1] * z[1] + m[2] * z[2]) / mass;
  double iyy = 1.0e6 * units::kSlugFt2ToKgM2;
  for (int k = 0; k < 3; ++k) iyy += m[k] * ((x[k] - xcg) * (x[k] - xcg) + (z[k] - zcg) * (z[k] - zcg));
  EXPECT_NEAR(ac.params.mass_kg, mass, 1e-9 * mass);
  EXPECT_NEAR(ac.params.iyy_kg_m2, iyy, 1e-9 * iyy);
  const double chord = 10 * units::kFtToM;
  EXPECT_NEAR(ac.params.xcg_mac - ac.params.moment_reference_mac, (xcg - 500 * kIn) / chord, 1e-12);
  EXPECT_NEAR(ac.params.moment_reference_below_cg_m, zcg - 0.0, 1e-12);
  EXPECT_NEAR(ac.params.wing_area_m2, 1000 * units::kFt2ToM2, 1e-9);
  EXPECT_EQ(ac.params.engines, 2);
  const double dx = xcg - 400 * kIn, dz = zcg + 50 * kIn, p = 2.0 * units::kDegToRad;
  EXPECT_NEAR(ac.params.thrust_arm_m, dz * std::cos(p) + dx * std::sin(p), 1e-12);
  EXPECT_NEAR(ac.params.thrust_inclination_rad, p, 1e-15);
  // A fuel fraction replaces the tank contents.
  JsbsimConfiguration full;
  full.fuel_fraction = 1.0;
  EXPECT_NEAR(load_toy(full).params.mass_kg, mass + 10000 * lb, 1e-9 * mass);
}

TEST(JsbsimLoader, LimitsComeFromTheFlightControlsAndTheTables) {
  const Aircraft ac = load_toy();
  EXPECT_DOUBLE_EQ(ac.limits.elevator_min_rad, -0.35);
  EXPECT_DOUBLE_EQ(ac.limits.elevator_max_rad, 0.3);
  EXPECT_DOUBLE_EQ(ac.limits.alpha_min_rad, -0.2);
  EXPECT_DOUBLE_EQ(ac.limits.alpha_max_rad, 0.4);
  EXPECT_DOUBLE_EQ(ac.limits.mach_max, 0.9);  // the lift's Mach table, narrower than the engine's
  EXPECT_NEAR(ac.limits.altitude_max_m, 40000 * units::kFtToM, 1e-9);
  EXPECT_FALSE(ac.effectors.stabilizer);
}

TEST(JsbsimLoader, AerodynamicCoefficientsMatchTheFileWrittenOut) {
  const Aircraft ac = load_toy();
  const AeroOptions opt;
  for (double alpha : {-0.25, -0.1, 0.05, 0.2, 0.33}) {
    for (double speed : {120.0, 230.0}) {
      const double h = 5000.0, q = 0.02, elevator = -0.05;
      const double mach = speed / isa(h).speed_of_sound_m_s;
      const AeroTerms<double> t = aero_terms(ac, opt, AeroCondition<double>{alpha, q, speed, h, mach, elevator, 0.0, isa(h).density_kg_m3});
      const double ci2vel = 0.5 * 10 * units::kFtToM / speed;
      const double a = std::clamp(alpha, -0.2, 0.4);
      EXPECT_NEAR(t.cl_static, kmach(mach) * cl_alpha_table(a) + 0.4 * elevator, 1e-12) << alpha;
      EXPECT_NEAR(t.dcl_dalphadot, 2.0 * ci2vel, 1e-14);
      EXPECT_EQ(t.dcl_dnz, 0.0);
      EXPECT_EQ(t.cl_controls, 0.0);
      EXPECT_NEAR(t.cm_static, -0.5 * alpha - 1.2 * elevator - 15 * ci2vel * q, 1e-12);
      EXPECT_NEAR(t.dcm_dalphadot, -6 * ci2vel, 1e-14);
      const double cl = 0.7;
      const AeroCondition<double> c{alpha, q, speed, h, mach, elevator, 0.0, isa(h).density_kg_m3};
      EXPECT_NEAR(drag_after_lift(ac, opt, c, cl, cl, 0.01, 1.0), 0.02 + 0.05 * cl * cl, 1e-14);
    }
  }
}

TEST(JsbsimLoader, OutsideTheTablesIsCountedWithTheTable) {
  const Aircraft ac = load_toy();
  LookupCounter counter;
  const double speed = 150.0, h = 3000.0;
  (void)aero_terms(ac, AeroOptions{}, AeroCondition<double>{0.6, 0.0, speed, h, speed / isa(h).speed_of_sound_m_s, 0.0, 0.0,
                                                          isa(h).density_kg_m3},
                   &counter);
  EXPECT_EQ(counter.clamped, 1);
  EXPECT_NE(counter.first_table.find("CLalpha"), std::string::npos) << counter.first_table;
}

TEST(JsbsimLoader, TurbineThrustLimitsFollowJsbsimsFormula) {
  const Aircraft ac = load_toy();
  const ThrustLimits t = thrust_limits(ac, 0.5, 20000 * units::kFtToM);
  const double idle = 0.25 * (0.05 + 0.10 + 0.0 + 0.04), mil = 0.25 * (1.0 + 0.30 + 1.10 + 0.35);
  const double f = 20000 * units::kLbfToN;
  EXPECT_NEAR(t.idle_n, f * idle * 0.96, 1e-9 * f);
  EXPECT_NEAR(t.max_n, (f * idle + (f - f * idle) * mil) * 0.96, 1e-9 * f);
}

TEST(JsbsimLoader, AutoDiffJacobianMatchesCentralDifferences) {
  const Aircraft ac = load_toy();
  const AeroOptions opt;
  StateVectord x;
  x << 0.07, 0.01, 180.0, 0.09, 4000.0;
  InputVectord u;
  u << -0.03, 0.0, 30000.0;
  const ModelJacobians j = model_jacobians(ac, opt, x, u);
  for (int k = 0; k < kNumStates + kNumInputs; ++k) {
    const double h = 1e-6 * std::max(1.0, k < kNumStates ? std::abs(x(k)) : std::abs(u(k - kNumStates)));
    const StateVectord fd = test::central_difference(ac, opt, x, u, k, h);
    const Eigen::VectorXd ad = k < kNumStates ? Eigen::VectorXd(j.a.col(k)) : Eigen::VectorXd(j.b.col(k - kNumStates));
    for (int i = 0; i < kNumStates; ++i) {
      EXPECT_NEAR(ad(i), fd(i), 1e-6 * std::max(1.0, std::abs(fd(i)))) << "row " << i << " column " << k;
    }
  }
}

TEST(JsbsimLoader, LevelTrimBalancesTheForcesWrittenOutByHand) {
  const Aircraft ac = load_toy();
  TrimRequest req;
  req.mode = TrimMode::kConventional;
  req.fixed = FixedEffector::kStabilizer;
  req.speed_m_s = 170.0;
  req.altitude_m = 3000.0;
  const TrimResult tr = trim(ac, AeroOptions{}, req);
  ASSERT_TRUE(tr.converged) << tr.message;
  const double alpha = tr.state.alpha_rad, e = tr.controls.elevator_rad, thrust = tr.controls.thrust_n;
  EXPECT_EQ(tr.controls.stabilizer_rad, 0.0);
  const AtmosphereState<double> atm = isa(req.altitude_m);
  const double v = req.speed_m_s, qs = 0.5 * atm.density_kg_m3 * v * v * ac.params.wing_area_m2;
  const double cl = kmach(v / atm.speed_of_sound_m_s) * cl_alpha_table(alpha) + 0.4 * e;
  const double cd = 0.02 + 0.05 * cl * cl;
  const double eps = 2.0 * units::kDegToRad, w = ac.params.mass_kg * units::kStandardGravity;
  // Level flight, gamma = 0, theta = alpha: wind-axis force balance.
  EXPECT_NEAR(qs * cl + 2 * thrust * std::sin(alpha + eps), w, 1e-6 * w);
  EXPECT_NEAR(2 * thrust * std::cos(alpha + eps), qs * cd, 1e-6 * qs * cd);
  // Moments about the cg: Cm + (dx CN - dz CA) / c, and the thrust.
  const double chord = ac.params.mean_chord_m;
  const double dx = (ac.params.xcg_mac - ac.params.moment_reference_mac) * chord;
  const double dz = ac.params.moment_reference_below_cg_m;
  const double cn = cl * std::cos(alpha) + cd * std::sin(alpha), ca = cd * std::cos(alpha) - cl * std::sin(alpha);
  const double cm = -0.5 * alpha - 1.2 * e + (dx * cn - dz * ca) / chord;
  EXPECT_NEAR(qs * chord * cm + 2 * thrust * ac.params.thrust_arm_m, 0.0, 1e-6 * qs * chord);
}

TEST(JsbsimLoader, ATrimModeNeedingTheStabilizerRefusesWithOneLine) {
  const Aircraft ac = load_toy();
  TrimRequest req;
  req.speed_m_s = 170.0;
  req.altitude_m = 3000.0;
  req.alpha_rad = 0.05;
  // The paper's trim (elevator, stabilizer and thrust at a given alpha), and
  // the conventional trim holding the elevator (the stabilizer trims).
  for (TrimMode mode : {TrimMode::kPaper, TrimMode::kConventional}) {
    req.mode = mode;
    req.fixed = FixedEffector::kElevator;
    try {
      (void)trim(ac, AeroOptions{}, req);
      FAIL() << "a trim needing the stabilizer did not refuse for an aircraft without one";
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("toyjet has no stabilizer"), std::string::npos) << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    }
  }
}

TEST(JsbsimLoader, LateralAxesThatDoNotVanishAreReported) {
  const Aircraft quiet = load_toy();
  for (const std::string& n : quiet.import_notes) EXPECT_EQ(n.find("axis"), std::string::npos) << n;
  ScratchDir dir("jsbsim_side");
  const std::string xml =
      with_replaced(test::toy_aircraft_xml(), "<property>aero/beta-rad</property>", "<value> 0.01 </value>");
  const Aircraft loud = load_jsbsim_aircraft(test::write_toy_aircraft(dir.path(), xml));
  const bool reported = std::any_of(loud.import_notes.begin(), loud.import_notes.end(),
                                    [](const std::string& n) { return n.find("axis SIDE") != std::string::npos; });
  EXPECT_TRUE(reported);
}

TEST(JsbsimLoader, UnknownPropertyNamesFileAndLineAndCanBeGivenAValue) {
  const std::string xml = with_replaced(test::toy_aircraft_xml(), "gear/gear-pos-norm", "fcs/wing-sweep-deg");
  const std::string msg = jsbsim_load_error(xml);
  EXPECT_NE(msg.find(fmt::format("toyjet.xml:{}:", line_of(xml, "fcs/wing-sweep-deg"))), std::string::npos) << msg;
  EXPECT_NE(msg.find("unknown property 'fcs/wing-sweep-deg'"), std::string::npos) << msg;
  ScratchDir dir("jsbsim_given");
  JsbsimConfiguration c;
  c.properties["fcs/wing-sweep-deg"] = 0.0;
  EXPECT_NO_THROW((void)load_jsbsim_aircraft(test::write_toy_aircraft(dir.path(), xml), c));
}

struct BadCase {
  const char* name;
  std::string aircraft;
  std::string engine;
  const char* expected;
  const char* marker;  ///< text on the line the message must name ("" = any line)
};

TEST(JsbsimLoader, EveryKindOfBadFileGivesOneLineWithFileAndLine) {
  const std::string ac = test::toy_aircraft_xml(), eng = test::toy_engine_xml();
  const std::string cyclic = with_replaced(
      with_replaced(ac, "<axis name=\"LIFT\">",
               "<function name=\"aero/function/a\"><property>aero/function/b</property></function>\n"
               "    <function name=\"aero/function/b\"><property>aero/function/a</property></function>\n"
               "    <axis name=\"LIFT\">"),
      "<value> 0.4 </value>", "<property>aero/function/a</property>");
  const std::vector<BadCase> cases = {
      {"malformed", with_replaced(ac, "</metrics>", "</metric>"), eng, "malformed XML", ""},
      {"missing engine", with_replaced(ac, "<engine file=\"toyfan\">", "<engine file=\"nofan\">"), eng,
       "engine file 'nofan' not found", "nofan"},
      {"unknown element", with_replaced(ac, "<value> 0.02 </value>", "<frobnicate> <value> 0.02 </value> </frobnicate>"),
       eng, "is not a supported function element", "frobnicate"},
      {"cyclic", cyclic, eng, "cyclic function reference", ""},
      {"non-monotone", with_replaced(ac, "0.2   1.5", "-0.1   1.5"), eng, "breakpoints must increase", "-0.1   1.5"},
      {"NaN", with_replaced(ac, "<value> 2.0 </value>", "<value> nan </value>"), eng, "not a finite number", "nan"},
      {"missing value", ac, with_replaced(eng, "1.0  0.00   0.04", "1.0  0.00"), "row has 2 numbers, expected 3",
       "1.0  0.00\n"},
      {"absurd unit", with_replaced(ac, "<wingarea unit=\"FT2\">", "<wingarea unit=\"FURLONG2\">"), eng,
       "unit 'FURLONG2' is not a area unit", "FURLONG2"},
      {"piston", ac, with_replaced(with_replaced(eng, "<turbine_engine", "<piston_engine"), "</turbine_engine>", "</piston_engine>"),
       "aerolpv supports turbine engines only", ""},
      {"alpha-dot in a table", with_replaced(ac, "<independentVar>aero/alpha-rad</independentVar>",
                                        "<independentVar>aero/alphadot-rad_sec</independentVar>"),
       eng, "needs that dependence affine", ""},
  };
  for (const BadCase& c : cases) {
    const std::string msg = jsbsim_load_error(c.aircraft, c.engine);
    EXPECT_NE(msg.find(c.expected), std::string::npos) << c.name << ": " << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << c.name << ": " << msg;
    // file:line: in front.
    EXPECT_TRUE(std::regex_search(msg, std::regex(R"(\.xml:[0-9]+: )"))) << c.name << ": " << msg;
    if (std::string(c.marker).size() > 0) {
      const std::string& text = std::string(c.name) == "missing value" ? c.engine : c.aircraft;
      const int line = line_of(text, c.marker);
      EXPECT_NE(msg.find(fmt::format(".xml:{}:", line)), std::string::npos) << c.name << " (line " << line << "): " << msg;
    }
  }
}

}  // namespace
}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
// Validity made visible (issue 23, section 4): the first lookup outside the
// data is recorded in detail (table, variable, value, range), a simulation
// reports when the state left the data (status completed_outside_data, or
// left_data with SimulationOptions::stop_on_leaving_data), and the -20 deg
// stabilizer step run of the issue says so. The times are checked against
// independent values: an analytic ramp, an input step, and the run's own
// samples. docs/validation.md, "Validity".
#include <cmath>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "aerolpv/core/units.h"
#include "aerolpv/model/dynamic_model.h"
#include "aerolpv/model/longitudinal_dynamics.h"
#include "aerolpv/pipeline/trimmed_simulation.h"
#include "aerolpv/sim/signals.h"
#include "aerolpv/sim/simulator.h"
#include "aerolpv/tables/table.h"
#include "aerolpv/tables/table3d.h"
#include "aerolpv/trim/trim.h"
#include "reliability/cli_process.h"
#include "test_utilities/b747.h"
#include "test_utilities/temp_dir.h"

namespace aerolpv::test {
namespace {

using ::testing::HasSubstr;
using units::kDegToRad;
using units::kRadToDeg;

// ------------------------------------------------------------ LookupCounter

TEST(ValidityLookupCounter, FirstRecordNamesTableVariableValueAndRange) {
  const Table1D t1("cl_test", Axis{"alpha_deg", {-4.0, 0.0, 10.0}}, {0.0, 0.4, 1.2});
  LookupCounter c;
  EXPECT_DOUBLE_EQ(t1(5.0, &c), 0.8);  // inside: not recorded
  EXPECT_EQ(c.clamped, 0);
  EXPECT_FALSE(c.first.found());
  EXPECT_DOUBLE_EQ(t1(12.5, &c), 1.2);  // above: held at the end
  EXPECT_DOUBLE_EQ(t1(-7.0, &c), 0.0);  // below: counted, not recorded again
  EXPECT_EQ(c.clamped, 2);
  EXPECT_EQ(c.first_table, "cl_test");
  EXPECT_EQ(c.first.table, "cl_test");
  EXPECT_EQ(c.first.variable, "alpha_deg");
  EXPECT_EQ(c.first.value, 12.5);
  EXPECT_EQ(c.first.lo, -4.0);
  EXPECT_EQ(c.first.hi, 10.0);
  EXPECT_EQ(c.first.describe(), "table cl_test: alpha_deg = 12.5 outside [-4, 10]");

  // 2-D: the axis that is outside is named (the columns here).
  const Table2D t2("cd_test", Axis{"cl", {0.0, 1.0}}, Axis{"mach", {0.2, 0.5, 0.9}},
                   {1.0, 2.0, 3.0, 4.0, 5.0, 6.0});
  LookupCounter c2;
  (void)t2(0.5, 0.3, &c2);
  EXPECT_EQ(c2.clamped, 0);
  (void)t2(0.5, 0.95, &c2);
  ASSERT_EQ(c2.clamped, 1);
  EXPECT_EQ(c2.first.variable, "mach");
  EXPECT_EQ(c2.first.value, 0.95);
  EXPECT_EQ(c2.first.lo, 0.2);
  EXPECT_EQ(c2.first.hi, 0.9);
  // 3-D: the layer axis.
  const Table3D t3("w_test", Axis{"h_ft", {0.0, 10000.0}}, {t2, t2});
  LookupCounter c3;
  (void)t3(0.5, 0.3, -50.0, &c3);
  ASSERT_EQ(c3.clamped, 1);
  EXPECT_EQ(c3.first.table, "w_test");
  EXPECT_EQ(c3.first.variable, "h_ft");
  EXPECT_EQ(c3.first.value, -50.0);
  EXPECT_EQ(c3.first.hi, 10000.0);

  // JSON: numbers, and null (never NaN) for what is not known.
  const nlohmann::json j = c.first.to_json();
  EXPECT_EQ(j.at("variable"), "alpha_deg");
  EXPECT_EQ(j.at("value").get<double>(), 12.5);
  OutsideLookup by_name;
  by_name.table = "some grid";
  EXPECT_TRUE(by_name.to_json().at("value").is_null());
  EXPECT_EQ(by_name.describe(), "table some grid");
}

// ------------------------------------------------------------ a ramp into a table's end

// alpha' = rate, the other states still; every evaluation looks alpha up in
// a table on [lo, hi] rad (and the stabilizer in a second one on [-0.1, 0.1]
// rad), so the state leaves the data when alpha passes hi: at
// t = (hi - alpha0) / rate.
class ValidityRampModel : public DynamicModel {
 public:
  std::string name() const override { return "toy-ramp"; }
  void derivatives(double, const StateVectord& x, const InputVectord& u, StateVectord& xdot,
                   EvalDiagnostics& diag) const override {
    LookupCounter counter;
    (void)alpha_table(x(StateIndex::kAlpha), &counter);
    (void)stab_table(u(InputIndex::kStabilizer), &counter);
    diag.record_outside(counter.clamped, counter.first_table, counter.first);
    xdot = StateVectord::Zero();
    xdot(StateIndex::kAlpha) = rate;
  }
  double rate = 0.1;
  Table1D alpha_table{"ramp_table", Axis{"alpha_rad", {-1.0, 0.0, 0.5}}, {0.0, 1.0, 2.0}};
  Table1D stab_table{"stab_table", Axis{"stabilizer_rad", {-0.1, 0.1}}, {0.0, 1.0}};
};

TEST(ValiditySimulation, RampLeavesTheTableAtTheAnalyticTime) {
  const ValidityRampModel m;
  const double t_exit = (0.5 - 0.0) / m.rate;  // 5 s
  for (const IntegratorKind kind : {IntegratorKind::kDopri5, IntegratorKind::kRk4}) {
    SimulationOptions o;
    o.integrator = kind;
    o.duration_s = 8.0;
    o.max_step_s = 0.01;
    o.fixed_step_s = 0.01;
    const SimulationResult r = simulate(m, StateVectord::Zero(), InputVectord::Zero(), {}, o);
    const SimulationSummary& s = r.summary;
    ASSERT_EQ(s.status, SimulationStatus::kCompletedOutsideData) << s.FullReport();
    EXPECT_TRUE(s.completed());
    ASSERT_TRUE(s.left_data());
    // The first accepted state outside, after the last one inside: the exact
    // time lies between them, and the steps are 0.01 s.
    // (RK4's sum of 500 steps of 0.01 s reaches alpha = 0.5 + 1 ulp-ish at
    // t = 5 s: outside by rounding, and so the reported time is 5 s there.)
    EXPECT_GE(s.data_exit_time_s, t_exit - 1e-9) << to_string(kind);
    EXPECT_LT(s.data_exit_inside_time_s, t_exit) << to_string(kind);
    EXPECT_LE(s.data_exit_time_s - s.data_exit_inside_time_s, 0.01 + 1e-12);
    EXPECT_EQ(s.data_exit.table, "ramp_table");
    EXPECT_EQ(s.data_exit.variable, "alpha_rad");
    EXPECT_EQ(s.data_exit.lo, -1.0);
    EXPECT_EQ(s.data_exit.hi, 0.5);
    // The value is the state's at that time (the ramp is integrated exactly).
    EXPECT_NEAR(s.data_exit.value, m.rate * s.data_exit_time_s, 1e-9);
    EXPECT_GT(s.data_exit.value, 0.5);
    EXPECT_THAT(s.BriefReport(), HasSubstr("left the data of table ramp_table at t = "));
    // The value is printed with the digits that tell it from the bound.
    EXPECT_THAT(s.BriefReport(), HasSubstr("alpha_rad = 0.50"));
    EXPECT_THAT(s.FullReport(), HasSubstr("outside [-1, 0.5]"));
    const nlohmann::json j = s.to_json();
    EXPECT_EQ(j.at("status"), "completed_outside_data");
    EXPECT_EQ(j.at("left_data").at("table"), "ramp_table");
    EXPECT_EQ(j.at("left_data").at("time_s").get<double>(), s.data_exit_time_s);
    EXPECT_EQ(j.at("left_data").at("hi").get<double>(), 0.5);
    EXPECT_EQ(j.dump().find("NaN"), std::string::npos);
    EXPECT_EQ(r.time_s.back(), 8.0);

    // Stopped there: the run ends at the exit, with the samples up to it.
    o.stop_on_leaving_data = true;
    const SimulationResult stopped = simulate(m, StateVectord::Zero(), InputVectord::Zero(), {}, o);
    const SimulationSummary& ss = stopped.summary;
    EXPECT_EQ(ss.status, SimulationStatus::kLeftData) << ss.FullReport();
    EXPECT_FALSE(ss.completed());
    EXPECT_EQ(ss.final_time_s, s.data_exit_time_s);
    EXPECT_EQ(ss.data_exit_time_s, s.data_exit_time_s);
    EXPECT_LE(stopped.time_s.back(), ss.final_time_s);
    EXPECT_GT(stopped.time_s.back(), ss.final_time_s - 0.1 - 1e-12);  // 10 Hz samples up to there
    EXPECT_THAT(ss.message, HasSubstr("left the data of table ramp_table"));
    EXPECT_EQ(ss.to_json().at("status"), "left_data");
    EXPECT_EQ(ss.to_json().at("options").at("stop_on_leaving_data"), true);
  }
}

TEST(ValiditySimulation, AnInputStepLeavesTheDataAtTheStepTime) {
  const ValidityRampModel m;
  InputSignals in;
  in.stabilizer.push_back(Signal::Step(2.0, -0.2));  // from 0 to -0.2 rad, below -0.1
  SimulationOptions o;
  o.duration_s = 3.0;
  const SimulationResult r = simulate(m, StateVectord::Zero(), InputVectord::Zero(), in, o);
  const SimulationSummary& s = r.summary;
  ASSERT_TRUE(s.left_data()) << s.FullReport();
  EXPECT_EQ(s.status, SimulationStatus::kCompletedOutsideData);
  EXPECT_EQ(s.data_exit_time_s, 2.0);  // at the segment's start, exactly
  EXPECT_EQ(s.data_exit_inside_time_s, 2.0);
  EXPECT_EQ(s.data_exit.variable, "stabilizer_rad");
  EXPECT_EQ(s.data_exit.value, -0.2);
  EXPECT_EQ(s.data_exit.lo, -0.1);

  // Inside the data all along: completed, nothing recorded, JSON null.
  const SimulationResult clean = simulate(m, StateVectord::Zero(), InputVectord::Zero(), {}, o);
  EXPECT_EQ(clean.summary.status, SimulationStatus::kCompleted);
  EXPECT_FALSE(clean.summary.left_data());
  EXPECT_TRUE(std::isnan(clean.summary.data_exit_time_s));
  EXPECT_TRUE(clean.summary.to_json().at("left_data").is_null());
  EXPECT_EQ(clean.summary.BriefReport().find("left the data"), std::string::npos);

  // Outside from the start: left at t = 0; stopped at once with the option.
  StateVectord x0 = StateVectord::Zero();
  x0(StateIndex::kAlpha) = 0.7;
  o.stop_on_leaving_data = true;
  const SimulationResult at_once = simulate(m, x0, InputVectord::Zero(), {}, o);
  EXPECT_EQ(at_once.summary.status, SimulationStatus::kLeftData);
  EXPECT_EQ(at_once.summary.data_exit_time_s, 0.0);
  EXPECT_EQ(at_once.summary.final_time_s, 0.0);
  EXPECT_EQ(at_once.time_s.size(), 1u);
}

// ------------------------------------------------------------ the -20 deg stabilizer step

// The run of issue 23: from the paper's trim (alpha 2.29 deg, 203 m/s,
// 7000 m), a -20 deg stabilizer step at t = 1 s, 600 s. Before this change
// it "completed" with alpha in the thousands of degrees.
TrimmedSimulation stabilizer_step_run(bool stop) {
  TrimmedSimulationOptions o;
  o.start = FlightPoint{2.29 * kDegToRad, 203.0, 7000.0};
  o.unacceptable_start = UnacceptableStart::kAccept;
  o.sim.duration_s = 600.0;
  o.sim.stop_on_leaving_data = stop;
  return run_trimmed_simulation(b747(), AeroOptions{}, o, parse_input_specs({"stabilizer=step:1:-20"}, "."));
}

TEST(ValidityStabilizerStep, TheRunReportsWhenItLeftTheData) {
  const TrimmedSimulation run = stabilizer_step_run(false);
  const SimulationSummary& s = run.result.summary;
  ASSERT_EQ(s.status, SimulationStatus::kCompletedOutsideData) << s.FullReport();
  ASSERT_TRUE(s.left_data());
  EXPECT_GT(s.clamped_lookups, 0);
  EXPECT_GT(s.data_exit_time_s, 1.0);  // after the step
  EXPECT_LE(s.data_exit_inside_time_s, s.data_exit_time_s);
  // Checked against the samples: the first table left is the drag table
  // CD(CL*, M), by its CL* axis (lift without the control terms; the
  // elevator and stabilizer lift is negative here, so CL* > CL). CL* at each
  // sample, from the model's own flight quantities, crosses the axis' end
  // between the last sample inside and the first outside, an interval that
  // must overlap the reported one (inside_time_s, time_s].
  ASSERT_EQ(s.data_exit.table, "cd_mach") << s.DataExitReport();
  ASSERT_EQ(s.data_exit.variable, "CL_star") << s.DataExitReport();
  const double lo = s.data_exit.lo, hi = s.data_exit.hi;
  ASSERT_TRUE(std::isfinite(lo) && std::isfinite(hi));
  double t_last_inside = 0.0, t_first_outside = NAN;
  for (size_t k = 0; k < run.result.time_s.size(); ++k) {
    FlightQuantities<double> q{};
    (void)longitudinal_derivatives<double>(*b747(), AeroOptions{}, run.result.states[k], run.result.inputs[k],
                                           nullptr, &q);
    const double a = q.cl_star;
    if (a < lo || a > hi) {
      t_first_outside = run.result.time_s[k];
      break;
    }
    t_last_inside = run.result.time_s[k];
  }
  ASSERT_TRUE(std::isfinite(t_first_outside)) << "the samples never leave [" << lo << ", " << hi << "]";
  EXPECT_LT(s.data_exit_inside_time_s, t_first_outside);
  EXPECT_GT(s.data_exit_time_s, t_last_inside);
  EXPECT_LE(t_first_outside - t_last_inside, 0.1 + 1e-9);  // neighbouring 10 Hz samples
  // The state at the exit is known from the samples only to the sample
  // spacing; the integrator's bracket is narrower.
  EXPECT_LE(s.data_exit_time_s - s.data_exit_inside_time_s, t_first_outside - t_last_inside);
  // And the recorded value sits just beyond the end it crossed.
  EXPECT_TRUE(s.data_exit.value > hi || s.data_exit.value < lo);
}

TEST(ValidityStabilizerStep, TheStopOptionStopsItThere) {
  const TrimmedSimulation full = stabilizer_step_run(false);
  const TrimmedSimulation stopped = stabilizer_step_run(true);
  const SimulationSummary& s = stopped.result.summary;
  EXPECT_EQ(s.status, SimulationStatus::kLeftData) << s.FullReport();
  EXPECT_EQ(s.final_time_s, full.result.summary.data_exit_time_s);
  EXPECT_EQ(s.data_exit.table, full.result.summary.data_exit.table);
  EXPECT_EQ(s.data_exit.value, full.result.summary.data_exit.value);
  // The same trajectory up to there: the samples agree bit for bit.
  ASSERT_LE(stopped.result.states.size(), full.result.states.size());
  ASSERT_GT(stopped.result.states.size(), 1u);
  EXPECT_EQ(stopped.result.states.back(), full.result.states[stopped.result.states.size() - 1]);
  EXPECT_LE(stopped.result.time_s.back(), s.final_time_s);
}

TEST(ValidityStabilizerStep, TheCliPrintsTheLineAndTheJsonHasTheFields) {
  aerolpv::testing::TempDir dir("validity_cli");
  const std::vector<std::string> args{"simulate", "--alpha", "2.29", "--speed", "203", "--altitude", "7000",
                                      "--input", "stabilizer=step:1:-20", "--duration", "600", "--out", "x.csv"};
  const CliResult text = run_cli(args, dir.path());
  ASSERT_EQ(text.code, 0) << text.err;  // completed (outside the data): exit 0
  EXPECT_THAT(text.err, HasSubstr("completed_outside_data"));
  EXPECT_THAT(text.err, HasSubstr("left the data of table "));
  EXPECT_THAT(text.err, HasSubstr(" outside ["));

  std::vector<std::string> json_args = args;
  json_args.push_back("--json");
  const CliResult js = run_cli(json_args, dir.path());
  ASSERT_EQ(js.code, 0) << js.err;
  const nlohmann::json j = nlohmann::json::parse(js.out);
  EXPECT_EQ(j.at("status"), "completed_outside_data");
  EXPECT_EQ(j.at("completed"), true);
  const nlohmann::json& e = j.at("left_data");
  for (const char* k : {"table", "variable"}) EXPECT_TRUE(e.at(k).is_string()) << k;
  for (const char* k : {"value", "lo", "hi", "time_s", "inside_time_s"}) EXPECT_TRUE(e.at(k).is_number()) << k;

  json_args.push_back("--stop-on-leaving-data");
  const CliResult st = run_cli(json_args, dir.path());
  EXPECT_EQ(st.code, 1) << st.err;  // did not complete
  const nlohmann::json js2 = nlohmann::json::parse(st.out);
  EXPECT_EQ(js2.at("status"), "left_data");
  EXPECT_EQ(js2.at("final_time_s").get<double>(), e.at("time_s").get<double>());
  EXPECT_EQ(js2.at("left_data").at("table"), e.at("table"));
}

// ------------------------------------------------------------ trims

TEST(ValidityTrim, ATrimOutsideTheDataNamesTheFirstLookup) {
  // Inside: no record, and the JSON has no "outside_data".
  const TrimResult in = trim_level_flight(*b747(), AeroOptions{}, 2.29 * kDegToRad, 203.0, 7000.0);
  ASSERT_EQ(in.clamped_lookups, 0);
  EXPECT_FALSE(in.first_outside.found());
  EXPECT_FALSE(in.to_json().contains("outside_data"));
  // alpha 22 deg at 120 m/s, 3000 m: the lift coefficient is beyond the
  // drag table's CL* axis (it ends at 1.3).
  const TrimResult out = trim_level_flight(*b747(), AeroOptions{}, 22.0 * kDegToRad, 120.0, 3000.0);
  ASSERT_GT(out.clamped_lookups, 0) << out.FullReport();
  ASSERT_TRUE(out.first_outside.found());
  EXPECT_EQ(out.first_outside.table, "cd_mach");
  EXPECT_EQ(out.first_outside.variable, "CL_star");
  EXPECT_EQ(out.first_outside.hi, 1.3);
  // The value is the trim's CL*, from the model's flight quantities there.
  FlightQuantities<double> q{};
  (void)longitudinal_derivatives<double>(*b747(), AeroOptions{}, out.state.to_vector(), out.controls.to_vector(),
                                         nullptr, &q);
  EXPECT_EQ(out.first_outside.value, q.cl_star);
  EXPECT_GT(q.cl_star, 1.3);
  EXPECT_THAT(out.BriefReport(), HasSubstr("outside the data"));
  EXPECT_THAT(out.FullReport(), HasSubstr(out.first_outside.describe()));
  EXPECT_EQ(out.to_json().at("outside_data").at("table"), out.first_outside.table);
}

}  // namespace
}  // namespace aerolpv::test

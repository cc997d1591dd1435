// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/sim/simulator.h"

#include <atomic>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"

namespace aerolpv {
namespace {

using ::testing::HasSubstr;
constexpr double kInf = std::numeric_limits<double>::infinity();

// A first-order lag per state, all driven by the same combination of inputs:
//   x_i' = (gain_i * w(u) - x_i) / tau_i,  w(u) = elevator + 2 stabilizer + 1e-5 thrust.
// Hooks make it stop, go non-finite, cancel or report diagnostics at set times.
class LagModel : public DynamicModel {
 public:
  LagModel() {
    tau << 0.5, 1.0, 2.0, 3.0, 4.0;
    gain << 1.0, 2.0, -1.0, 0.5, 3.0;
  }
  std::string name() const override { return "toy-lag"; }

  static double drive(const InputVectord& u) {
    return u(InputIndex::kElevator) + 2.0 * u(InputIndex::kStabilizer) +
           1e-5 * u(InputIndex::kThrust);
  }

  void derivatives(double t, const StateVectord& x, const InputVectord& u, StateVectord& xdot,
                   EvalDiagnostics& diag) const override {
    ++calls;
    if (record) seen.emplace_back(t, drive(u));
    xdot = (gain * drive(u) - x).cwiseQuotient(tau);
    if (t > stop_after_s) {
      diag.stop_requested = true;
      diag.stop_message = fmt::format("toy stop at t = {} s", t);
    }
    if (t > nan_after_s) xdot(2) = std::numeric_limits<double>::quiet_NaN();
    if (t > cancel_after_s && cancel != nullptr) cancel->store(true);
    if (t > clamp_after_s) {
      ++diag.clamped_lookups;
      if (diag.first_clamped_table.empty()) diag.first_clamped_table = "CL_alpha";
      if (diag.trim_failures == 0) diag.first_trim_failure_time_s = t;
      ++diag.trim_failures;
    }
  }

  StateVectord tau, gain;
  bool record = false;
  double stop_after_s = kInf, nan_after_s = kInf, cancel_after_s = kInf, clamp_after_s = kInf;
  std::atomic<bool>* cancel = nullptr;
  mutable long calls = 0;
  mutable std::vector<std::pair<double, double>> seen;  // (t, drive)
};

// Analytic solution of LagModel from the steady state for drive w0 under a
// piecewise-constant drive that changes by edges[j].second at edges[j].first.
StateVectord lag_exact(const LagModel& m, double w0,
                       const std::vector<std::pair<double, double>>& edges, double t) {
  StateVectord x;
  for (int i = 0; i < kNumStates; ++i) {
    double w = w0;
    for (const auto& [te, dw] : edges) {
      if (t >= te) w += dw * (1.0 - std::exp(-(t - te) / m.tau(i)));
    }
    x(i) = m.gain(i) * w;
  }
  return x;
}

InputVectord trim_input() {
  InputVectord u;
  u(InputIndex::kElevator) = 0.01;
  u(InputIndex::kStabilizer) = -0.02;
  u(InputIndex::kThrust) = 50000.0;
  return u;
}

StateVectord steady_state(const LagModel& m, const InputVectord& u) {
  return m.gain * LagModel::drive(u);
}

SimulationOptions tight(IntegratorKind kind = IntegratorKind::kDopri5) {
  SimulationOptions o;
  o.integrator = kind;
  o.rtol = 1e-11;
  o.atol = 1e-13;
  o.fixed_step_s = 0.005;
  return o;
}

double max_error_vs_exact(const SimulationResult& r, const LagModel& m, double w0,
                          const std::vector<std::pair<double, double>>& edges) {
  double err = 0.0;
  for (std::size_t k = 0; k < r.time_s.size(); ++k) {
    err = std::max(err, (r.states[k] - lag_exact(m, w0, edges, r.time_s[k])).cwiseAbs().maxCoeff());
  }
  return err;
}

TEST(SimToyModel, SampleTimesAreExactMultiplesAndIncludeBothEnds) {
  const LagModel m;
  SimulationOptions o;
  o.duration_s = 3.05;
  o.output_rate_hz = 10.0;
  const SimulationResult r = simulate(m, steady_state(m, trim_input()), trim_input(), {}, o);
  ASSERT_EQ(r.summary.status, SimulationStatus::kCompleted) << r.summary.FullReport();
  ASSERT_EQ(r.time_s.size(), 32u);  // 0, 0.1, ..., 3.0, 3.05
  for (std::size_t k = 0; k + 1 < r.time_s.size(); ++k) {
    EXPECT_EQ(r.time_s[k], static_cast<double>(k) / 10.0) << k;
  }
  EXPECT_EQ(r.time_s.back(), 3.05);
  EXPECT_EQ(r.states.size(), r.time_s.size());
  EXPECT_EQ(r.inputs.size(), r.time_s.size());
  EXPECT_EQ(r.summary.output_samples, 32);
  EXPECT_EQ(r.summary.final_time_s, 3.05);
  EXPECT_EQ(r.summary.segments, 1);

  o.duration_s = 2.0;
  const SimulationResult r2 = simulate(m, steady_state(m, trim_input()), trim_input(), {}, o);
  ASSERT_EQ(r2.time_s.size(), 21u);
  EXPECT_EQ(r2.time_s.back(), 2.0);
}

TEST(SimToyModel, StepResponseMatchesAnalyticSolution) {
  const LagModel m;
  const InputVectord u0 = trim_input();
  InputSignals in;
  in.elevator.push_back(Signal::Step(2.0, 0.05));
  SimulationOptions o = tight();
  o.duration_s = 10.0;
  const SimulationResult r = simulate(m, steady_state(m, u0), u0, in, o);
  ASSERT_EQ(r.summary.status, SimulationStatus::kCompleted) << r.summary.FullReport();
  EXPECT_EQ(r.summary.segments, 2);
  EXPECT_LT(max_error_vs_exact(r, m, LagModel::drive(u0), {{2.0, 0.05}}), 1e-8);

  // The sample at the step shows the new input and the (continuous) state.
  ASSERT_EQ(r.time_s[20], 2.0);
  EXPECT_DOUBLE_EQ(r.inputs[20](InputIndex::kElevator), 0.01 + 0.05);
  EXPECT_DOUBLE_EQ(r.inputs[19](InputIndex::kElevator), 0.01);
  EXPECT_LT((r.states[20] - steady_state(m, u0)).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_DOUBLE_EQ(r.inputs[25](InputIndex::kThrust), 50000.0);
}

TEST(SimToyModel, IntegratorRestartsExactlyAtDiscontinuities) {
  for (const IntegratorKind kind : {IntegratorKind::kDopri5, IntegratorKind::kRk4}) {
    LagModel m;
    m.record = true;
    const InputVectord u0 = trim_input();
    const InputSignals in = parse_input_specs({"stabilizer=pulses:2-5:+0.5,12-15:-0.5"}, ".");
    SimulationOptions o = tight(kind);
    o.duration_s = 20.0;
    const SimulationResult r = simulate(m, steady_state(m, u0), u0, in, o);
    ASSERT_EQ(r.summary.status, SimulationStatus::kCompleted);
    EXPECT_EQ(r.summary.segments, 5);
    EXPECT_EQ(r.summary.rhs_evaluations, m.calls);
    // Every model call sees the input of its own segment; at an edge time the
    // model is called with both the input before (end of the segment) and
    // after (start of the next one).
    const double w0 = LagModel::drive(u0);
    const double dw = 2.0 * 0.5 * units::kDegToRad;
    for (const double edge : {2.0, 5.0, 12.0, 15.0}) {
      bool before = false, after = false;
      for (const auto& [t, w] : m.seen) {
        if (t != edge) continue;
        const double w_before = LagModel::drive(u0 + in.increment_left_of(edge));
        const double w_after = LagModel::drive(u0 + in.increment_at(edge));
        before = before || w == w_before;
        after = after || w == w_after;
      }
      EXPECT_TRUE(before && after) << "edge " << edge;
    }
    for (const auto& [t, w] : m.seen) {
      const bool high = t > 2.0 && t < 5.0, low = t > 12.0 && t < 15.0;
      const bool edge = t == 2.0 || t == 5.0 || t == 12.0 || t == 15.0;
      if (edge) continue;
      EXPECT_NEAR(w, w0 + (high ? dw : 0.0) - (low ? dw : 0.0), 1e-14) << "t = " << t;
    }
  }
}

TEST(SimToyModel, GrammarSignalsMatchAnalyticForBothIntegrators) {
  const InputVectord u0 = trim_input();
  const InputSignals in = parse_input_specs(
      {"stabilizer=doublet:2:8:5", "elevator=step:1.05:-0.5", "thrust=step:20.5:40000"}, ".");
  const double d = units::kDegToRad;
  const std::vector<std::pair<double, double>> edges = {
      {1.05, -0.5 * d}, {2.0, 2.0 * 5.0 * d}, {10.0, -2.0 * 10.0 * d}, {18.0, 2.0 * 5.0 * d},
      {20.5, 1e-5 * 40000.0}};
  for (const auto& [kind, tol] : {std::pair{IntegratorKind::kDopri5, 1e-8},
                                  std::pair{IntegratorKind::kRk4, 1e-8}}) {
    const LagModel m;
    SimulationOptions o = tight(kind);
    o.duration_s = 30.0;
    const SimulationResult r = simulate(m, steady_state(m, u0), u0, in, o);
    ASSERT_EQ(r.summary.status, SimulationStatus::kCompleted);
    EXPECT_EQ(r.summary.segments, 6);
    EXPECT_LT(max_error_vs_exact(r, m, LagModel::drive(u0), edges), tol) << to_string(kind);
  }
}

TEST(SimToyModel, Rk4HitsStepsOffItsGrid) {
  const LagModel m;
  const InputVectord u0 = trim_input();
  InputSignals in;
  in.elevator.push_back(Signal::Step(2.0037, 0.05));
  SimulationOptions o = tight(IntegratorKind::kRk4);
  o.fixed_step_s = 0.01;
  o.duration_s = 5.0;
  const SimulationResult r = simulate(m, steady_state(m, u0), u0, in, o);
  ASSERT_EQ(r.summary.status, SimulationStatus::kCompleted);
  EXPECT_EQ(r.summary.rejected_steps, 0);
  EXPECT_LE(r.summary.max_step_s, 0.01 + 1e-15);
  EXPECT_LT(max_error_vs_exact(r, m, LagModel::drive(u0), {{2.0037, 0.05}}), 1e-8);
}

TEST(SimToyModel, SeriesInputMatchesRampSolution) {
  LagModel m;
  const InputVectord u0 = InputVectord::Zero();
  InputSignals in;
  in.elevator.push_back(Signal::Series({0.0, 10.0}, {0.0, 1.0}));  // rad: ramp then hold
  SimulationOptions o = tight();
  o.duration_s = 15.0;
  const SimulationResult r = simulate(m, StateVectord::Zero(), u0, in, o);
  ASSERT_EQ(r.summary.status, SimulationStatus::kCompleted);
  EXPECT_EQ(r.summary.segments, 2);
  double err = 0.0;
  for (std::size_t k = 0; k < r.time_s.size(); ++k) {
    const double t = r.time_s[k];
    for (int i = 0; i < kNumStates; ++i) {
      const double tau = m.tau(i), g = m.gain(i);
      const auto ramp = [&](double s) { return g * 0.1 * (s - tau * (1.0 - std::exp(-s / tau))); };
      const double exact =
          t <= 10.0 ? ramp(t) : g + (ramp(10.0) - g) * std::exp(-(t - 10.0) / tau);
      err = std::max(err, std::abs(r.states[k](i) - exact));
    }
    EXPECT_DOUBLE_EQ(r.inputs[k](InputIndex::kElevator), std::min(t, 10.0) / 10.0);
  }
  EXPECT_LT(err, 1e-8);
}

// A nonlinear five-state toy for the integrator comparison.
class PendulumModel : public DynamicModel {
 public:
  std::string name() const override { return "toy-pendulum"; }
  void derivatives(double, const StateVectord& x, const InputVectord& u, StateVectord& xdot,
                   EvalDiagnostics&) const override {
    xdot(0) = x(1);
    xdot(1) = -std::sin(x(0)) - 0.1 * x(1) + u(InputIndex::kElevator);
    xdot(2) = -0.5 * x(2) + x(0) * x(0);
    xdot(3) = 0.1 * x(1) * x(2);
    xdot(4) = std::cos(x(0)) + 1e-5 * u(InputIndex::kThrust);
  }
};

TEST(SimToyModel, AdaptiveAndRk4Agree) {
  const PendulumModel m;
  InputSignals in;
  in.elevator.push_back(Signal::Pulses({{1.0, 3.0, 0.5}, {6.0, 7.5, -0.8}}));
  in.thrust.push_back(Signal::Series({0.0, 5.0, 10.0}, {0.0, 1000.0, -500.0}));
  StateVectord x0;
  x0 << 0.3, 0.0, 0.1, 0.0, 100.0;
  SimulationOptions o = tight();
  o.duration_s = 12.0;
  o.output_rate_hz = 20.0;
  const SimulationResult a = simulate(m, x0, InputVectord::Zero(), in, o);
  o.integrator = IntegratorKind::kRk4;
  const SimulationResult b = simulate(m, x0, InputVectord::Zero(), in, o);
  ASSERT_EQ(a.summary.status, SimulationStatus::kCompleted);
  ASSERT_EQ(b.summary.status, SimulationStatus::kCompleted);
  ASSERT_EQ(a.time_s, b.time_s);
  double diff = 0.0;
  for (std::size_t k = 0; k < a.time_s.size(); ++k) {
    diff = std::max(diff, (a.states[k] - b.states[k]).cwiseAbs().maxCoeff());
    EXPECT_EQ(a.inputs[k], b.inputs[k]);
  }
  EXPECT_LT(diff, 1e-8);
  EXPECT_GT(a.summary.accepted_steps, 0);
  EXPECT_LT(a.summary.accepted_steps, b.summary.accepted_steps);
}

TEST(SimToyModel, StopRequestedByModelKeepsSamplesSoFar) {
  for (const IntegratorKind kind : {IntegratorKind::kDopri5, IntegratorKind::kRk4}) {
    LagModel m;
    m.stop_after_s = 3.0;
    const InputVectord u0 = trim_input();
    InputSignals in;
    in.elevator.push_back(Signal::Step(1.0, 0.05));
    SimulationOptions o;
    o.integrator = kind;
    const SimulationResult r = simulate(m, steady_state(m, u0), u0, in, o);
    EXPECT_EQ(r.summary.status, SimulationStatus::kStoppedByModel) << to_string(kind);
    EXPECT_THAT(r.summary.message, HasSubstr("toy stop at t = "));
    ASSERT_FALSE(r.time_s.empty());
    EXPECT_LE(r.time_s.back(), 3.0);
    EXPECT_GE(r.time_s.back(), 2.0);
    EXPECT_LE(r.summary.final_time_s, 3.0);
    EXPECT_EQ(r.summary.output_samples, static_cast<long>(r.time_s.size()));
    EXPECT_LT(max_error_vs_exact(r, m, LagModel::drive(u0), {{1.0, 0.05}}), 1e-6);
    EXPECT_THAT(r.summary.BriefReport(), HasSubstr("stopped_by_model"));
  }
}

TEST(SimToyModel, NonFiniteDerivativeEndsTheRun) {
  for (const IntegratorKind kind : {IntegratorKind::kDopri5, IntegratorKind::kRk4}) {
    LagModel m;
    m.nan_after_s = 4.003;
    const InputVectord u0 = trim_input();
    const SimulationResult r =
        simulate(m, steady_state(m, u0), u0, {}, SimulationOptions{.integrator = kind});
    EXPECT_EQ(r.summary.status, SimulationStatus::kNonFiniteState) << to_string(kind);
    EXPECT_THAT(r.summary.message, HasSubstr("non-finite"));
    EXPECT_LE(r.summary.final_time_s, 4.003);
    EXPECT_GT(r.summary.final_time_s, 3.9);
    for (const StateVectord& x : r.states) EXPECT_TRUE(x.allFinite());
    EXPECT_EQ(r.summary.to_json().dump().find("NaN"), std::string::npos);
    EXPECT_EQ(r.summary.FullReport().find("nan"), std::string::npos);
  }
}

TEST(SimToyModel, NonFiniteAtStartIsReported) {
  LagModel m;
  m.nan_after_s = -1.0;
  const SimulationResult r = simulate(m, StateVectord::Zero(), InputVectord::Zero(), {}, {});
  EXPECT_EQ(r.summary.status, SimulationStatus::kNonFiniteState);
  EXPECT_EQ(r.time_s.size(), 1u);
  EXPECT_EQ(r.summary.final_time_s, 0.0);
}

// x_alpha' = x_alpha^2 blows up at t = 1 / x_alpha(0).
class BlowUpModel : public DynamicModel {
 public:
  std::string name() const override { return "toy-blowup"; }
  void derivatives(double, const StateVectord& x, const InputVectord&, StateVectord& xdot,
                   EvalDiagnostics&) const override {
    xdot.setZero();
    xdot(StateIndex::kAlpha) = x(StateIndex::kAlpha) * x(StateIndex::kAlpha);
  }
};

TEST(SimToyModel, BlowUpEndsWithStepSizeCollapse) {
  const BlowUpModel m;
  StateVectord x0 = StateVectord::Zero();
  x0(StateIndex::kAlpha) = 0.5;  // blows up at t = 2 s
  SimulationOptions o;
  o.duration_s = 5.0;
  o.min_step_s = 1e-9;
  const SimulationResult r = simulate(m, x0, InputVectord::Zero(), {}, o);
  EXPECT_EQ(r.summary.status, SimulationStatus::kStepSizeCollapse);
  EXPECT_THAT(r.summary.message, HasSubstr("min_step_s"));
  EXPECT_LT(r.summary.final_time_s, 2.0);
  EXPECT_GT(r.summary.final_time_s, 1.99);
  EXPECT_EQ(r.time_s.back(), 1.9);
  EXPECT_NEAR(r.states.back()(StateIndex::kAlpha), 1.0 / (2.0 - 1.9), 1e-5);
}

TEST(SimToyModel, CancelFlagInterrupts) {
  LagModel m;
  const InputVectord u0 = trim_input();
  std::atomic<bool> cancel{true};
  const SimulationResult r0 = simulate(m, steady_state(m, u0), u0, {}, {}, &cancel);
  EXPECT_EQ(r0.summary.status, SimulationStatus::kInterrupted);
  EXPECT_EQ(r0.time_s.size(), 1u);

  for (const IntegratorKind kind : {IntegratorKind::kDopri5, IntegratorKind::kRk4}) {
    cancel = false;
    m.cancel = &cancel;
    m.cancel_after_s = 2.0;
    InputSignals in;
    in.elevator.push_back(Signal::Pulses({{1.0, 1.5, 0.1}}));
    SimulationOptions o;
    o.integrator = kind;
    o.max_step_s = 0.2;
    const SimulationResult r = simulate(m, steady_state(m, u0), u0, in, o, &cancel);
    EXPECT_EQ(r.summary.status, SimulationStatus::kInterrupted) << to_string(kind);
    EXPECT_THAT(r.summary.message, HasSubstr("interrupted"));
    EXPECT_GE(r.summary.final_time_s, 2.0);
    EXPECT_LT(r.summary.final_time_s, 2.5);
    EXPECT_LE(r.time_s.back(), r.summary.final_time_s);
  }
}

TEST(SimToyModel, RejectsNonFiniteInitialStateAndTrim) {
  const LagModel m;
  StateVectord x0 = StateVectord::Zero();
  x0(StateIndex::kSpeed) = std::nan("");
  try {
    simulate(m, x0, InputVectord::Zero(), {}, {});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("speed"));
  }
  InputVectord u = InputVectord::Zero();
  u(InputIndex::kThrust) = kInf;
  try {
    simulate(m, StateVectord::Zero(), u, {}, {});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("thrust"));
  }
}

TEST(SimSummary, DiagnosticsAreCopiedAndReportsNeverShowNaN) {
  LagModel m;
  const InputVectord u0 = trim_input();
  const SimulationResult clean = simulate(m, steady_state(m, u0), u0, {}, {});
  ASSERT_TRUE(clean.summary.completed());
  EXPECT_TRUE(std::isnan(clean.summary.first_trim_failure_time_s));
  const nlohmann::json j = clean.summary.to_json();
  EXPECT_TRUE(j.at("first_trim_failure_time_s").is_null());
  EXPECT_TRUE(j.at("first_clamped_table").is_null());
  EXPECT_EQ(j.at("status"), "completed");
  EXPECT_EQ(j.at("model"), "toy-lag");
  EXPECT_EQ(j.at("options").at("integrator"), "dopri5");
  EXPECT_EQ(j.at("rhs_evaluations"), clean.summary.rhs_evaluations);
  EXPECT_EQ(j.dump().find("NaN"), std::string::npos);
  for (const std::string& report : {clean.summary.BriefReport(), clean.summary.FullReport()}) {
    EXPECT_EQ(report.find("nan"), std::string::npos) << report;
    EXPECT_THAT(report, HasSubstr("completed"));
  }
  EXPECT_THAT(clean.summary.FullReport(), HasSubstr("Termination: completed"));

  m.clamp_after_s = 30.0;
  const SimulationResult r = simulate(m, steady_state(m, u0), u0, {}, {});
  ASSERT_TRUE(r.summary.completed());
  EXPECT_GT(r.summary.clamped_lookups, 0);
  EXPECT_EQ(r.summary.first_clamped_table, "CL_alpha");
  EXPECT_EQ(r.summary.trim_failures, r.summary.clamped_lookups);
  EXPECT_GT(r.summary.first_trim_failure_time_s, 30.0);
  EXPECT_LT(r.summary.first_trim_failure_time_s, 32.0);
  EXPECT_EQ(r.summary.to_json().at("first_clamped_table"), "CL_alpha");
  EXPECT_THAT(r.summary.FullReport(), HasSubstr("CL_alpha"));
  EXPECT_THAT(r.summary.BriefReport(), HasSubstr("trim failures"));
}

TEST(SimSummary, SummaryCountsMatchTheModelCalls) {
  LagModel m;
  const InputVectord u0 = trim_input();
  InputSignals in;
  in.elevator.push_back(Signal::Step(2.0, 0.01));
  const SimulationResult r = simulate(m, steady_state(m, u0), u0, in, {});
  EXPECT_EQ(r.summary.rhs_evaluations, m.calls);
  // Per segment: f(t0) + initial-step estimate; 6 per attempted step.
  EXPECT_EQ(m.calls, 2 * r.summary.segments +
                         6 * (r.summary.accepted_steps + r.summary.rejected_steps));
  EXPECT_GT(r.summary.min_step_s, 0.0);
  EXPECT_LE(r.summary.max_step_s, 1.0);
}

TEST(SimOptions, ValidateNamesTheField) {
  const auto message = [](auto mutate) {
    SimulationOptions o;
    mutate(o);
    try {
      o.Validate();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message([](SimulationOptions&) {}), "no error");
  EXPECT_THAT(message([](SimulationOptions& o) { o.duration_s = 0.0; }), HasSubstr("duration_s"));
  EXPECT_THAT(message([](SimulationOptions& o) { o.duration_s = kInf; }), HasSubstr("duration_s"));
  EXPECT_THAT(message([](SimulationOptions& o) { o.output_rate_hz = -1.0; }),
              HasSubstr("output_rate_hz"));
  EXPECT_THAT(message([](SimulationOptions& o) { o.output_rate_hz = 1e4, o.duration_s = 1e5; }),
              HasSubstr("output_rate_hz"));
  EXPECT_THAT(message([](SimulationOptions& o) { o.rtol = 0.0; }), HasSubstr("rtol"));
  EXPECT_THAT(message([](SimulationOptions& o) { o.atol = std::nan(""); }), HasSubstr("atol"));
  EXPECT_THAT(message([](SimulationOptions& o) { o.max_step_s = 0.0; }), HasSubstr("max_step_s"));
  EXPECT_THAT(message([](SimulationOptions& o) { o.min_step_s = 2.0; }), HasSubstr("min_step_s"));
  EXPECT_THAT(message([](SimulationOptions& o) { o.fixed_step_s = -0.01; }),
              HasSubstr("fixed_step_s"));
  EXPECT_THAT(message([](SimulationOptions& o) { o.integrator = static_cast<IntegratorKind>(7); }),
              HasSubstr("integrator"));
  const LagModel m;
  SimulationOptions bad;
  bad.duration_s = -1.0;
  EXPECT_THROW(simulate(m, StateVectord::Zero(), InputVectord::Zero(), {}, bad), InputError);
}

TEST(SimOptions, ParsesIntegratorKind) {
  EXPECT_EQ(parse_integrator_kind("dopri5"), IntegratorKind::kDopri5);
  EXPECT_EQ(parse_integrator_kind("rk4"), IntegratorKind::kRk4);
  EXPECT_EQ(to_string(IntegratorKind::kRk4), "rk4");
  try {
    parse_integrator_kind("euler");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("'euler'"));
  }
}

}  // namespace
}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/sim/simulator.h"

#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "aerolpv/core/error.h"
#include "aerolpv/core/validate.h"
#include "aerolpv/sim/dopri5.h"
#include "aerolpv/sim/rk4.h"
#include "aerolpv/core/json_number.h"

namespace aerolpv {

std::string_view to_string(IntegratorKind kind) { return enum_name(kind); }

IntegratorKind parse_integrator_kind(std::string_view name) { return parse_enum<IntegratorKind>(name); }

std::string_view to_string(SimulationStatus status) { return enum_name(status); }

void SimulationOptions::Validate() const {
  validate_options(*this, "SimulationOptions");
  if (duration_s * output_rate_hz > 1e7) {
    throw InputError(fmt::format(
        "SimulationOptions.output_rate_hz = {} Hz with duration_s = {} s gives {} samples, "
        "more than the allowed 1e7",
        output_rate_hz, duration_s, duration_s * output_rate_hz));
  }
  if (!(min_step_s < max_step_s)) {
    throw InputError(fmt::format(
        "SimulationOptions.min_step_s = {} s must be smaller than max_step_s = {} s", min_step_s,
        max_step_s));
  }
  if (duration_s / fixed_step_s > 1e9) {
    throw InputError(fmt::format(
        "SimulationOptions.fixed_step_s = {} s with duration_s = {} s gives more than the "
        "allowed 1e9 RK4 steps",
        fixed_step_s, duration_s));
  }
}

namespace {

std::string format_state(const StateVectord& x) {
  std::string out;
  for (int i = 0; i < kNumStates; ++i) {
    out += fmt::format("{}{} = {:.6g} {}", i == 0 ? "" : ", ", kStateNames[i], x(i),
                       kStateUnits[i]);
  }
  return out;
}

// Sample times k / rate for k = 0, 1, ... up to duration, ending exactly at
// the duration.
std::vector<double> sample_times(double duration_s, double rate_hz) {
  const auto n_grid = static_cast<long>(std::floor(duration_s * rate_hz + 1e-9));
  std::vector<double> t;
  t.reserve(static_cast<std::size_t>(n_grid) + 2);
  for (long k = 0; k <= n_grid; ++k) {
    t.push_back(std::min(static_cast<double>(k) / rate_hz, duration_s));
  }
  if (t.back() < duration_s) {
    if (duration_s - t.back() <= 1e-9 / rate_hz && t.size() > 1) {
      t.back() = duration_s;
    } else {
      t.push_back(duration_s);
    }
  }
  return t;
}

struct Outcome {
  SimulationStatus status = SimulationStatus::kCompleted;
  std::string message;
  double final_time_s = 0.0;
  long segments = 0;
};

// Where the state first left the data. Every accepted state is evaluated by
// the model: a step's last right-hand-side call is at the step's end (DOPRI5's
// FSAL stage, RK4's first stage of the next step), a segment's first at its
// start. So the state left the data at the first accepted state whose
// evaluation looked a table up outside its data, and was inside at the
// accepted state before it. Trial stages and rejected steps are not states
// of the solution; they are only counted. No extra evaluations are made (a
// re-trimming model's warm start would see them).
struct DataExitWatch {
  long before = 0;             // diag.clamped_lookups before the latest call
  bool last_call_left = false;  // the latest call looked a table up outside its data
  bool found = false;
  double time_s = 0.0;
  double inside_time_s = 0.0;
  OutsideLookup what;

  // Notes, at the accepted state at t (after `inside_s`), whether the latest call left the data.
  bool check(double t, double inside_s, const EvalDiagnostics& diag) {
    if (found || !last_call_left) return false;
    found = true;
    time_s = t;
    inside_time_s = inside_s;
    what = diag.latest_outside;
    // A model that counts without record_outside: the name it gave, if any.
    if (!what.found()) what.table = diag.first_clamped_table.empty() ? "(unnamed)" : diag.first_clamped_table;
    return true;
  }
};

std::string describe_exit(const OutsideLookup& what, double t, double inside_s) {
  std::string out = fmt::format("left the data of table {} at t = {:.6g} s", what.table, t);
  if (inside_s < t) out += fmt::format(" (inside at t = {:.6g} s)", inside_s);
  const std::string var = what.describe_variable();
  if (!var.empty()) out += ": " + var;
  return out;
}

// The segment loop, shared by both steppers (duck-typed: Initialize, Step,
// DenseOutput, t, y, dydt, counters).
template <class Stepper, class Classify>
Outcome run_segments(Stepper& stepper, Classify classify, const DynamicModel& model,
                     const StateVectord& x0, const InputVectord& u_trim,
                     const InputSignals& signals, const std::vector<double>& boundaries,
                     const std::vector<double>& samples, const std::atomic<bool>* cancel,
                     bool stop_on_leaving_data, EvalDiagnostics& diag, DataExitWatch& exit,
                     SimulationResult& result) {
  Outcome out;
  const bool piecewise_constant = signals.piecewise_constant();
  std::size_t k = 0;
  const auto record = [&](double t, const StateVectord& x, const InputVectord& u) {
    result.time_s.push_back(t);
    result.states.push_back(x);
    result.inputs.push_back(u);
  };
  const auto stop_message = [&](double t) {
    return diag.stop_message.empty()
               ? fmt::format("the model '{}' requested a stop at t = {:.6g} s", model.name(), t)
               : diag.stop_message;
  };
  const auto cancelled = [cancel]() {
    return cancel != nullptr && cancel->load(std::memory_order_relaxed);
  };
  const auto left_data = [&](double t) {
    out.status = SimulationStatus::kLeftData;
    out.message = describe_exit(exit.what, exit.time_s, exit.inside_time_s);
    out.final_time_s = t;
  };

  StateVectord x = x0;
  double t_good = boundaries.front();
  for (std::size_t seg = 0; seg + 1 < boundaries.size(); ++seg) {
    const double ta = boundaries[seg];
    const double tb = boundaries[seg + 1];
    const bool final_segment = seg + 2 == boundaries.size();
    const double t_mid = 0.5 * (ta + tb);
    const InputVectord u_seg = u_trim + signals.increment_at(ta);  // right side at ta
    for (; k < samples.size() && samples[k] <= ta; ++k) record(samples[k], x, u_seg);
    if (cancelled()) {
      out.status = SimulationStatus::kInterrupted;
      out.message = fmt::format("interrupted at t = {:.6g} s", ta);
      out.final_time_s = ta;
      return out;
    }

    // Within [ta, tb] the model sees this segment's input, also at tb.
    auto rhs = [&](double t, const StateVectord& xs, StateVectord& xdot) {
      exit.before = diag.clamped_lookups;
      if (piecewise_constant) {
        model.derivatives(t, xs, u_seg, xdot, diag);
      } else {
        const InputVectord u = u_trim + (t < t_mid ? signals.increment_at(t)
                                                   : signals.increment_left_of(t));
        model.derivatives(t, xs, u, xdot, diag);
      }
      exit.last_call_left = diag.clamped_lookups > exit.before;
    };
    // Initialize's first call is at the segment's start, (ta, x): capture it.
    bool first_call = true, start_left = false;
    auto rhs_start = [&](double t, const StateVectord& xs, StateVectord& xdot) {
      rhs(t, xs, xdot);
      if (first_call) start_left = exit.last_call_left;
      first_call = false;
    };
    ++out.segments;
    stepper.Initialize(rhs_start, ta, x, tb);
    exit.last_call_left = start_left;
    if (exit.check(ta, ta, diag) && stop_on_leaving_data) {
      left_data(ta);
      return out;
    }
    if (diag.stop_requested) {
      out.status = SimulationStatus::kStoppedByModel;
      out.message = stop_message(ta);
      out.final_time_s = ta;
      return out;
    }
    if (!stepper.dydt().allFinite()) {
      out.status = SimulationStatus::kNonFiniteState;
      out.message = fmt::format("the derivative is not finite at t = {:.6g} s ({})", ta,
                                format_state(x));
      out.final_time_s = ta;
      return out;
    }

    while (stepper.t() < tb) {
      const double t_before = stepper.t();
      const SimulationStatus status = classify(stepper.Step(rhs, tb));
      if (diag.stop_requested) {
        out.status = SimulationStatus::kStoppedByModel;
        out.message = stop_message(t_before);
        out.final_time_s = t_good;
        return out;
      }
      if (status != SimulationStatus::kCompleted) {
        out.final_time_s = t_good;
        out.status = status;
        if (status == SimulationStatus::kNonFiniteState) {
          out.message = fmt::format(
              "the state or its derivative became non-finite in the step after t = {:.6g} s ({})",
              t_good, format_state(stepper.y()));
        } else {
          out.message = fmt::format(
              "the step size fell below min_step_s = {:g} s at t = {:.6g} s ({})",
              result.summary.options.min_step_s, t_good, format_state(stepper.y()));
        }
        return out;
      }
      const bool stop_here = exit.check(stepper.t(), t_good, diag) && stop_on_leaving_data;
      t_good = stepper.t();
      // Samples inside this step; a sample at tb belongs to the next segment
      // (right-side input) unless this is the last one.
      for (; k < samples.size() && samples[k] <= stepper.t() && (samples[k] < tb || final_segment);
           ++k) {
        const double ts = samples[k];
        const InputVectord u =
            piecewise_constant ? u_seg
                               : InputVectord(u_trim + (ts < t_mid ? signals.increment_at(ts)
                                                                   : signals.increment_left_of(ts)));
        if (ts == stepper.t()) {
          record(ts, stepper.y(), u);
        } else {
          record(ts, stepper.DenseOutput(ts), u);
        }
      }
      if (stop_here) {
        left_data(t_good);
        return out;
      }
      if (cancelled()) {
        out.status = SimulationStatus::kInterrupted;
        out.message = fmt::format("interrupted at t = {:.6g} s", t_good);
        out.final_time_s = t_good;
        return out;
      }
    }
    x = stepper.y();
  }
  out.final_time_s = boundaries.back();
  out.message = fmt::format("simulated {:g} s", boundaries.back());
  return out;
}

void copy_counters(const IntegratorCounters& c, SimulationSummary& s) {
  s.accepted_steps = c.accepted_steps;
  s.rejected_steps = c.rejected_steps;
  s.rhs_evaluations = c.rhs_evaluations;
  if (c.accepted_steps > 0) {
    s.min_step_s = c.min_step_s;
    s.max_step_s = c.max_step_s;
  }
}


std::string format_or_none(double v, std::string_view unit) {
  return std::isfinite(v) ? fmt::format("{:.6g} {}", v, unit) : std::string("none");
}

}  // namespace

SimulationResult simulate(const DynamicModel& model, const StateVectord& x0,
                          const InputVectord& u_trim, const InputSignals& signals,
                          const SimulationOptions& options, const std::atomic<bool>* cancel) {
  options.Validate();
  for (int i = 0; i < kNumStates; ++i) {
    if (!std::isfinite(x0(i))) {
      throw InputError(fmt::format("initial state {} = {} {} is not a finite number",
                                   kStateNames[i], x0(i), kStateUnits[i]));
    }
  }
  for (int i = 0; i < kNumInputs; ++i) {
    if (!std::isfinite(u_trim(i))) {
      throw InputError(fmt::format("trim input {} = {} {} is not a finite number",
                                   kInputNames[i], u_trim(i), kInputUnits[i]));
    }
  }
  const auto wall_start = std::chrono::steady_clock::now();

  SimulationResult result;
  SimulationSummary& summary = result.summary;
  summary.model_name = model.name();
  summary.options = options;

  std::vector<double> boundaries{0.0};
  for (const double t : options.restart_at_slope_changes ? signals.discontinuities(0.0, options.duration_s)
                                                         : signals.jumps(0.0, options.duration_s)) {
    boundaries.push_back(t);
  }
  boundaries.push_back(options.duration_s);
  const std::vector<double> samples = sample_times(options.duration_s, options.output_rate_hz);
  result.time_s.reserve(samples.size());
  result.states.reserve(samples.size());
  result.inputs.reserve(samples.size());

  EvalDiagnostics diag;
  DataExitWatch exit;
  Outcome outcome;
  if (options.integrator == IntegratorKind::kDopri5) {
    Dopri5Options dopts;
    dopts.rtol = options.rtol;
    dopts.atol = options.atol;
    dopts.max_step_s = options.max_step_s;
    dopts.min_step_s = options.min_step_s;
    dopts.Validate();
    const StateVectord atol =
        (options.atol * x0.cwiseAbs().cwiseMax(StateVectord::Ones()).array()).matrix();
    Dopri5<kNumStates> stepper(dopts, atol);
    outcome = run_segments(
        stepper,
        [](Dopri5Status s) {
          switch (s) {
            case Dopri5Status::kOk:
              return SimulationStatus::kCompleted;
            case Dopri5Status::kNonFinite:
              return SimulationStatus::kNonFiniteState;
            case Dopri5Status::kStepSizeCollapse:
              break;
          }
          return SimulationStatus::kStepSizeCollapse;
        },
        model, x0, u_trim, signals, boundaries, samples, cancel, options.stop_on_leaving_data, diag, exit,
        result);
    copy_counters(stepper.counters(), summary);
  } else {
    Rk4Options ropts;
    ropts.step_s = options.fixed_step_s;
    Rk4<kNumStates> stepper(ropts);
    outcome = run_segments(
        stepper,
        [](Rk4Status s) {
          return s == Rk4Status::kOk ? SimulationStatus::kCompleted
                                     : SimulationStatus::kNonFiniteState;
        },
        model, x0, u_trim, signals, boundaries, samples, cancel, options.stop_on_leaving_data, diag, exit,
        result);
    copy_counters(stepper.counters(), summary);
  }

  if (exit.found) {
    summary.data_exit = exit.what;
    summary.data_exit_time_s = exit.time_s;
    summary.data_exit_inside_time_s = exit.inside_time_s;
    if (outcome.status == SimulationStatus::kCompleted) {
      // The message stays "simulated T s" (the exit is in DataExitReport).
      outcome.status = SimulationStatus::kCompletedOutsideData;
    }
  }
  summary.status = outcome.status;
  summary.message = outcome.message;
  summary.final_time_s = outcome.final_time_s;
  summary.segments = outcome.segments;
  summary.output_samples = static_cast<long>(result.time_s.size());
  summary.clamped_lookups = diag.clamped_lookups;
  summary.first_clamped_table = diag.first_clamped_table;
  summary.trim_failures = diag.trim_failures;
  summary.first_trim_failure_time_s = diag.first_trim_failure_time_s;
  summary.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

// ---------------------------------------------------------------- reports

std::string SimulationSummary::BriefReport() const {
  std::string out = fmt::format(
      "Simulation ({}, {}): {} at t = {:.6g} s of {:.6g} s, {} samples, {} steps ({} rejected), "
      "{} rhs evaluations",
      model_name.empty() ? "model" : model_name, to_string(options.integrator), to_string(status),
      final_time_s, options.duration_s, output_samples, accepted_steps, rejected_steps,
      rhs_evaluations);
  if (clamped_lookups > 0) out += fmt::format(", {} clamped lookups", clamped_lookups);
  if (trim_failures > 0) out += fmt::format(", {} trim failures", trim_failures);
  if (!completed()) {
    out += fmt::format(": {}", message);
    if (left_data() && status != SimulationStatus::kLeftData) out += "; " + DataExitReport();
  } else if (left_data()) {
    out += ": " + DataExitReport();
  }
  return out;
}

std::string SimulationSummary::DataExitReport() const {
  return left_data() ? describe_exit(data_exit, data_exit_time_s, data_exit_inside_time_s) : std::string();
}

std::string SimulationSummary::FullReport() const {
  std::string out = "Simulation report\n";
  const auto row = [&out](std::string_view name, const std::string& value) {
    out += fmt::format("  {:<28}{}\n", name, value);
  };
  row("model", model_name.empty() ? std::string("(unnamed)") : model_name);
  if (options.integrator == IntegratorKind::kDopri5) {
    row("integrator", fmt::format("dopri5 (rtol {:g}, atol {:g} state-scaled, step {:g} .. {:g} s)",
                                  options.rtol, options.atol, options.min_step_s,
                                  options.max_step_s));
  } else {
    row("integrator", fmt::format("rk4 (nominal step {:g} s)", options.fixed_step_s));
  }
  row("duration", fmt::format("{:.6g} s", options.duration_s));
  row("final time", fmt::format("{:.6g} s", final_time_s));
  row("output samples", fmt::format("{} at {:g} Hz", output_samples, options.output_rate_hz));
  row("segments (restarts)", fmt::format("{}", segments));
  row("accepted steps", fmt::format("{}", accepted_steps));
  row("rejected steps", fmt::format("{}", rejected_steps));
  row("rhs evaluations", fmt::format("{}", rhs_evaluations));
  row("step size min / max", accepted_steps > 0
                                 ? fmt::format("{:.4g} s / {:.4g} s", min_step_s, max_step_s)
                                 : std::string("n/a (no step)"));
  row("clamped table lookups",
      clamped_lookups > 0 ? fmt::format("{} (first: {})", clamped_lookups,
                                        first_clamped_table.empty() ? "?" : first_clamped_table)
                          : std::string("0"));
  row("left the data", left_data() ? DataExitReport().substr(std::string_view("left the data ").size())
                                   : std::string("no (every accepted state inside the data)"));
  row("trim failures",
      trim_failures > 0
          ? fmt::format("{} (first at {})", trim_failures, format_or_none(first_trim_failure_time_s, "s"))
          : std::string("0"));
  row("wall time", fmt::format("{:.3f} ms", wall_time_s * 1e3));
  out += fmt::format("Termination: {} ({})\n", to_string(status), message);
  return out;
}

nlohmann::json SimulationSummary::to_json() const {
  nlohmann::json j;
  j["status"] = std::string(to_string(status));
  j["message"] = message;
  j["model"] = model_name.empty() ? nlohmann::json(nullptr) : nlohmann::json(model_name);
  j["options"] = {{"integrator", std::string(to_string(options.integrator))},
                  {"duration_s", json_number(options.duration_s)},
                  {"output_rate_hz", json_number(options.output_rate_hz)},
                  {"rtol", json_number(options.rtol)},
                  {"atol", json_number(options.atol)},
                  {"max_step_s", json_number(options.max_step_s)},
                  {"min_step_s", json_number(options.min_step_s)},
                  {"fixed_step_s", json_number(options.fixed_step_s)},
                  {"stop_on_leaving_data", options.stop_on_leaving_data}};
  j["final_time_s"] = json_number(final_time_s);
  j["output_samples"] = output_samples;
  j["segments"] = segments;
  j["accepted_steps"] = accepted_steps;
  j["rejected_steps"] = rejected_steps;
  j["rhs_evaluations"] = rhs_evaluations;
  j["min_step_used_s"] = accepted_steps > 0 ? json_number(min_step_s) : nlohmann::json(nullptr);
  j["max_step_used_s"] = accepted_steps > 0 ? json_number(max_step_s) : nlohmann::json(nullptr);
  j["clamped_lookups"] = clamped_lookups;
  j["first_clamped_table"] =
      first_clamped_table.empty() ? nlohmann::json(nullptr) : nlohmann::json(first_clamped_table);
  if (left_data()) {
    nlohmann::json e = data_exit.to_json();
    e["time_s"] = json_number(data_exit_time_s);
    e["inside_time_s"] = json_number(data_exit_inside_time_s);
    j["left_data"] = e;
  } else {
    j["left_data"] = nullptr;
  }
  j["trim_failures"] = trim_failures;
  j["first_trim_failure_time_s"] = json_number(first_trim_failure_time_s);
  j["wall_time_s"] = json_number(wall_time_s);
  return j;
}

}  // namespace aerolpv

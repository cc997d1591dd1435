// SPDX-License-Identifier: Apache-2.0
/// @file
/// Several models on one time grid, compared by the error index
/// (analysis/model_comparison.h).

#include "aerolpv/core/stopwatch.h"
#include "aerolpv/core/json_number.h"
#include "aerolpv/analysis/model_comparison.h"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/model/display_units.h"

namespace aerolpv {

namespace {

ModelRun simulate_into(ModelRun run, const DynamicModel& model, const StateVectord& x0, const InputVectord& u0,
                       const InputSignals& signals, const SimulationOptions& sim,
                       const std::atomic<bool>* cancel) {
  const auto t0 = std::chrono::steady_clock::now();
  try {
    run.result = simulate(model, x0, u0, signals, sim, cancel);
    run.simulated = true;
    run.status = model_run_status(run.result.summary.status);
    run.message = run.result.summary.message;
  } catch (const std::exception& e) {
    run.simulated = false;
    run.result = SimulationResult{};
    run.status = ModelRunStatus::kFailed;
    run.message = fmt::format("simulating '{}' failed: {}", run.label, e.what());
  }
  run.simulate_time_s = seconds_since(t0);
  return run;
}

}  // namespace

ModelRunStatus model_run_status(SimulationStatus status) {
  switch (status) {
    case SimulationStatus::kCompleted: return ModelRunStatus::kCompleted;
    case SimulationStatus::kCompletedOutsideData: return ModelRunStatus::kCompleted;
    case SimulationStatus::kLeftData: return ModelRunStatus::kLeftData;
    case SimulationStatus::kStoppedByModel: return ModelRunStatus::kStoppedByModel;
    case SimulationStatus::kStepSizeCollapse: return ModelRunStatus::kStepSizeCollapse;
    case SimulationStatus::kNonFiniteState: return ModelRunStatus::kNonFiniteState;
    case SimulationStatus::kInterrupted: return ModelRunStatus::kInterrupted;
  }
  return ModelRunStatus::kFailed;
}

nlohmann::json json_number_or_null(double v) { return json_number(v); }

std::string format_or_na(double v, std::string_view spec) {
  return std::isfinite(v) ? fmt::format(fmt::runtime(spec), v) : std::string("n/a");
}

nlohmann::json ModelRun::to_json() const {
  nlohmann::json j;
  j["label"] = label;
  j["model"] = model;
  j["built"] = built;
  j["simulated"] = simulated;
  j["completed"] = completed();
  j["status"] = std::string(enum_name(status));
  j["message"] = message;
  if (simulated) {
    const SimulationSummary& s = result.summary;
    j["final_time_s"] = json_number_or_null(s.final_time_s);
    j["samples"] = s.output_samples;
    j["segments"] = s.segments;
    j["accepted_steps"] = s.accepted_steps;
    j["rejected_steps"] = s.rejected_steps;
    j["rhs_evaluations"] = s.rhs_evaluations;
    j["clamped_lookups"] = s.clamped_lookups;
    j["first_clamped_table"] = s.first_clamped_table.empty() ? nlohmann::json(nullptr)
                                                             : nlohmann::json(s.first_clamped_table);
    j["trim_failures"] = s.trim_failures;
    j["first_trim_failure_time_s"] = json_number_or_null(s.first_trim_failure_time_s);
    j["left_data"] = s.to_json()["left_data"];
    j["final_state"] = result.states.empty() ? nlohmann::json(nullptr) : state_display_json(result.states.back());
  } else {
    for (const char* k : {"final_time_s", "samples", "rhs_evaluations", "trim_failures",
                          "first_trim_failure_time_s", "left_data", "final_state"}) {
      j[k] = nullptr;
    }
  }
  return j;
}

nlohmann::json ModelRun::timing_json() const {
  return {{"label", label}, {"model", model}, {"build_time_s", build_time_s}, {"simulate_time_s", simulate_time_s}};
}

ModelRun run_built_model(std::string label, std::string_view model_name, const DynamicModel& model,
                         const StateVectord& x0, const InputVectord& u0, const InputSignals& signals,
                         const SimulationOptions& sim, const std::atomic<bool>* cancel) {
  ModelRun run;
  run.label = std::move(label);
  run.model = std::string(model_name);
  run.built = true;
  return simulate_into(std::move(run), model, x0, u0, signals, sim, cancel);
}

ModelRun run_model(std::string label, std::string_view model_name, std::shared_ptr<const Aircraft> aircraft,
                   const AeroOptions& aero, const ModelFactoryOptions& factory, const StateVectord& x0,
                   const InputVectord& u0, const InputSignals& signals, const SimulationOptions& sim,
                   const std::atomic<bool>* cancel) {
  sim.Validate();
  ModelRun run;
  run.label = std::move(label);
  run.model = std::string(model_name);
  const auto t0 = std::chrono::steady_clock::now();
  std::unique_ptr<DynamicModel> model;
  try {
    model = make_model(model_name, std::move(aircraft), aero, factory);
  } catch (const std::exception& e) {
    run.build_time_s = seconds_since(t0);
    run.status = ModelRunStatus::kBuildFailed;
    run.message = fmt::format("building model '{}' failed: {}", run.model, e.what());
    return run;
  }
  run.build_time_s = seconds_since(t0);
  run.built = true;
  return simulate_into(std::move(run), *model, x0, u0, signals, sim, cancel);
}

nlohmann::json RunComparison::to_json() const {
  nlohmann::json j;
  if (index) {
    j = index->to_json();
    for (size_t i = 0; i < 5; ++i) j[fmt::format("J{}", i + 1)] = json_number_or_null(index->j[i]);
    j["sum"] = json_number_or_null(index->sum);
    j["message"] = nullptr;
  } else {
    for (int i = 1; i <= 5; ++i) j[fmt::format("J{}", i)] = nullptr;
    for (const char* k : {"sum", "t_final_s", "t_common_s", "coverage", "samples", "floored_samples"}) j[k] = nullptr;
    j["message"] = message;
  }
  return j;
}

RunComparison compare_runs(const ModelRun& reference, const ModelRun& other, const ErrorIndexOptions& options) {
  RunComparison c;
  if (!reference.simulated) {
    c.message = fmt::format("no reference: {}", reference.message);
    return c;
  }
  if (!reference.completed()) {
    c.message = fmt::format("the reference run '{}' did not complete: {}", reference.label, reference.message);
    return c;
  }
  if (!other.simulated) {
    c.message = other.message;
    return c;
  }
  if (other.result.time_s.size() < 2) {
    c.message = fmt::format("'{}' ended after {} sample(s) ({}): nothing to compare", other.label,
                            other.result.time_s.size(), other.message);
    return c;
  }
  try {
    c.index = error_index(reference.result.time_s, reference.result.states, other.result.time_s,
                          other.result.states, options);
  } catch (const std::exception& e) {
    c.message = fmt::format("no error index for '{}': {}", other.label, e.what());
  }
  return c;
}

void ComparisonOptions::Validate() const {
  if (models.empty()) throw InputError("ComparisonOptions.models: give at least one model");
  for (const std::string& m : models) {
    bool known = false;
    for (std::string_view n : kModelNames) known = known || n == m;
    if (!known) {
      throw InputError(fmt::format("ComparisonOptions.models: unknown model '{}' (allowed: {})", m,
                                   fmt::join(kModelNames, ", ")));
    }
  }
  sim.Validate();
  factory.Validate();
  error_index.Validate();
  if (threads < 0 || threads > 1024) {
    throw InputError(fmt::format("ComparisonOptions.threads = {} is outside [0, 1024]", threads));
  }
}

bool ComparisonResult::all_completed() const {
  for (const ComparisonRow& r : rows) {
    if (!r.run.completed()) return false;
  }
  return true;
}

std::string ComparisonResult::Table() const {
  std::ostringstream os;
  using units::kRadToDeg;
  os << fmt::format("start trim: alpha {:.3f} deg, V {:.3f} m/s, h {:.1f} m ({}); elevator {:.4f} deg, "
                    "stabilizer {:.4f} deg, thrust {:.1f} N per engine\n",
                    trim.state.alpha_rad * kRadToDeg, trim.state.speed_m_s, trim.state.altitude_m,
                    trim.acceptable ? "acceptable" : "NOT acceptable: " + trim.message,
                    trim.controls.elevator_rad * kRadToDeg, trim.controls.stabilizer_rad * kRadToDeg,
                    trim.controls.thrust_n);
  os << fmt::format("inputs: {}; {} s at {} Hz, {}; error index vs '{}' (J1 alpha, J2 V, J3 h, J4 theta, J5 q)\n",
                    input_specs.empty() ? std::string("none") : fmt::format("{}", fmt::join(input_specs, " ")),
                    sim.duration_s, sim.output_rate_hz, to_string(sim.integrator),
                    rows.empty() ? std::string("-") : rows.front().run.label);
  os << fmt::format("{:<14} {:<17} {:>7} {:>8} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>9}\n", "model", "status",
                    "t_end_s", "coverage", "J1", "J2", "J3", "J4", "J5", "sum", "trim_fail");
  for (size_t k = 0; k < rows.size(); ++k) {
    const ComparisonRow& r = rows[k];
    const double t_end = r.run.simulated ? r.run.result.summary.final_time_s : std::nan("");
    std::string cov = k == 0 ? "ref" : "n/a";
    std::array<std::string, 6> js;
    js.fill(k == 0 ? "-" : "n/a");
    if (r.comparison.index) {
      const ErrorIndex& e = *r.comparison.index;
      cov = format_or_na(e.coverage, "{:.3f}");
      for (size_t i = 0; i < 5; ++i) js[i] = format_or_na(e.j[i]);
      js[5] = format_or_na(e.sum);
    }
    os << fmt::format("{:<14} {:<17} {:>7} {:>8} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>9}\n", r.run.label,
                      enum_name(r.run.status), format_or_na(t_end, "{:.2f}"), cov, js[0], js[1], js[2], js[3], js[4], js[5],
                      r.run.simulated ? std::to_string(r.run.result.summary.trim_failures) : std::string("n/a"));
  }
  for (const ComparisonRow& r : rows) {
    if (!r.run.completed()) os << fmt::format("  {}: {}\n", r.run.label, r.run.message);
    if (r.run.simulated && r.run.result.summary.left_data() && r.run.status != ModelRunStatus::kLeftData) {
      os << fmt::format("  {}: {}\n", r.run.label, r.run.result.summary.DataExitReport());
    }
    if (r.run.simulated && r.run.result.summary.trim_failures > 0) {
      os << fmt::format("  {}: {} failed trims (criterion: outside the acceptable trim map), the first at t = {} s\n",
                        r.run.label, r.run.result.summary.trim_failures,
                        format_or_na(r.run.result.summary.first_trim_failure_time_s, "{:.2f}"));
    }
    if (!r.comparison.message.empty() && r.run.simulated) {
      os << fmt::format("  {}: {}\n", r.run.label, r.comparison.message);
    }
  }
  return os.str();
}

nlohmann::json ComparisonResult::to_json(bool with_timing) const {
  nlohmann::json j;
  j["trim"] = trim.to_json();
  j["inputs"] = input_specs;
  j["duration_s"] = sim.duration_s;
  j["output_rate_hz"] = sim.output_rate_hz;
  j["integrator"] = std::string(to_string(sim.integrator));
  j["reference"] = rows.empty() ? nlohmann::json(nullptr) : nlohmann::json(rows.front().run.label);
  j["all_completed"] = all_completed();
  nlohmann::json arr = nlohmann::json::array();
  for (size_t k = 0; k < rows.size(); ++k) {
    nlohmann::json r = rows[k].run.to_json();
    r["error_index"] = k == 0 ? nlohmann::json(nullptr) : rows[k].comparison.to_json();
    if (with_timing) r["timing"] = rows[k].run.timing_json();
    arr.push_back(std::move(r));
  }
  j["runs"] = std::move(arr);
  if (with_timing) j["wall_time_s"] = wall_time_s;
  return j;
}

ComparisonResult compare_models(std::shared_ptr<const Aircraft> aircraft, const AeroOptions& aero,
                                const ComparisonOptions& options, const std::atomic<bool>* cancel) {
  if (!aircraft) throw InputError("compare_models: the aircraft is null");
  options.Validate();
  const auto t0 = std::chrono::steady_clock::now();
  ComparisonResult out;
  out.sim = options.sim;
  out.input_specs = options.input_specs;
  // A converged start outside the limits is used, and reported in the result.
  out.trim = trim_start(*aircraft, aero, options.start, UnacceptableStart::kAccept);
  const StateVectord x0 = out.trim.state.to_vector();
  const InputVectord u0 = out.trim.controls.to_vector();
  const int n = static_cast<int>(options.models.size());
  out.rows.resize(options.models.size());
  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (int k = 0; k < n; ++k) {
    const std::string& name = options.models[static_cast<size_t>(k)];
    out.rows[static_cast<size_t>(k)].run =
        run_model(name, name, aircraft, aero, options.factory, x0, u0, options.signals, options.sim, cancel);
  }
  for (size_t k = 1; k < out.rows.size(); ++k) {
    out.rows[k].comparison = compare_runs(out.rows[0].run, out.rows[k].run, options.error_index);
  }
  out.wall_time_s = seconds_since(t0);
  return out;
}

}  // namespace aerolpv

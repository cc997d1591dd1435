// SPDX-License-Identifier: Apache-2.0
/// @file
/// trim -> model -> simulate -> summary (pipeline/trimmed_simulation.h).

#include "aerolpv/pipeline/trimmed_simulation.h"

#include <chrono>

#include <fmt/format.h>

#include "aerolpv/core/error.h"
#include "aerolpv/core/json_number.h"
#include "aerolpv/core/stopwatch.h"
#include "aerolpv/core/units.h"
#include "aerolpv/model/display_units.h"

namespace aerolpv {

std::string trim_problems(const TrimResult& trim) {
  std::string why = trim.message;
  for (const auto& v : trim.violations) why += "; " + v.describe();
  return why;
}

TrimResult trim_start(const Aircraft& aircraft, const AeroOptions& aero, const FlightPoint& start,
                      UnacceptableStart policy) {
  // Without a stabilizer the start's alpha is the level trim's (trim_level_start).
  TrimResult trim = trim_level_start(aircraft, aero, start.alpha_rad, start.speed_m_s, start.altitude_m);
  const bool reject = !trim.converged || (!trim.acceptable && policy == UnacceptableStart::kReject);
  if (reject) {
    throw InputError(fmt::format("cannot start: the trim at alpha {:.6g} deg, {:.6g} m/s, {:.6g} m is not {}: {}",
                                 start.alpha_rad * units::kRadToDeg, start.speed_m_s, start.altitude_m,
                                 trim.converged ? "acceptable" : "converged", trim_problems(trim)));
  }
  return trim;
}

ModelFactoryOptions factory_options_at(ModelFactoryOptions options, const FlightPoint& start) {
  options.trim_alpha_rad = start.alpha_rad;
  options.trim_speed_m_s = start.speed_m_s;
  options.trim_altitude_m = start.altitude_m;
  return options;
}

void TrimmedSimulationOptions::Validate() const {
  bool known = false;
  for (std::string_view n : kModelNames) known = known || n == model;
  if (!known) {
    throw InputError(fmt::format("unknown model '{}': allowed models are {}", model, fmt::join(kModelNames, ", ")));
  }
  factory.Validate();
  sim.Validate();
}

nlohmann::json TrimmedSimulation::summary_json() const {
  const SimulationSummary& s = result.summary;
  nlohmann::json j;
  j["model"] = model_name;
  j["status"] = std::string(to_string(s.status));
  j["message"] = s.message;
  j["completed"] = s.completed();
  j["final_time_s"] = s.final_time_s;
  j["final_state"] = result.states.empty() ? nlohmann::json(nullptr) : state_display_json(result.states.back());
  j["steps"] = s.accepted_steps;
  j["rejected_steps"] = s.rejected_steps;
  j["rhs_evaluations"] = s.rhs_evaluations;
  j["clamped_lookups"] = s.clamped_lookups;
  j["first_clamped_table"] =
      s.first_clamped_table.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.first_clamped_table);
  j["left_data"] = s.to_json()["left_data"];
  j["trim_failures"] = s.trim_failures;
  j["first_trim_failure_time_s"] = json_number(s.first_trim_failure_time_s);
  j["trim"] = trim.to_json();
  j["samples"] = s.output_samples;
  j["wall_time_s"] = s.wall_time_s;
  return j;
}

TrimmedSimulation run_trimmed_simulation(std::shared_ptr<const Aircraft> aircraft, const AeroOptions& aero,
                                         const TrimmedSimulationOptions& options, const InputSignals& signals,
                                         const std::atomic<bool>* cancel) {
  if (!aircraft) throw InputError("run_trimmed_simulation: the aircraft is null");
  options.Validate();
  TrimmedSimulation run;
  run.trim = trim_start(*aircraft, aero, options.start, options.unacceptable_start);
  // The models' trim point defaults to the start (factory_options_at); an
  // aircraft without a stabilizer starts from the level trim at (V, h), so
  // the default trim point is that trim's alpha.
  ModelFactoryOptions factory = options.factory;
  if (!aircraft->effectors.stabilizer && factory.trim_alpha_rad == options.start.alpha_rad &&
      factory.trim_speed_m_s == options.start.speed_m_s && factory.trim_altitude_m == options.start.altitude_m) {
    factory.trim_alpha_rad = run.trim.state.alpha_rad;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const std::unique_ptr<DynamicModel> model = make_model(options.model, aircraft, aero, factory);
  run.build_time_s = seconds_since(t0);
  run.model_name = model->name();
  run.result = simulate(*model, run.trim.state.to_vector(), run.trim.controls.to_vector(), signals, options.sim,
                        cancel);
  return run;
}

}  // namespace aerolpv

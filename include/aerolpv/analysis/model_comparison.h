// SPDX-License-Identifier: Apache-2.0
/// @file
/// Running several models on the same time grid and comparing each with a
/// reference run by the paper's error index (analysis/error_index.h): the
/// engine of `aerolpv compare` and of the reproduction (analysis/reproduction.h).
///
/// A model that cannot be built (an unknown name, a Function Substitution trim
/// point that does not trim) or whose simulation throws is a *result*: its
/// ModelRun has status `build_failed` / `failed` and the message, and the other
/// models still run. A simulation that ends early (a re-trimming model with
/// `--on-trim-failure stop` leaving the trim map) keeps its samples; its error
/// index is computed over the common span and reports `coverage` < 1.
#pragma once

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "aerolpv/trim/paper_point.h"
#include "aerolpv/aero/aero_options.h"
#include "aerolpv/model/aircraft.h"
#include "aerolpv/analysis/error_index.h"
#include "aerolpv/core/enum_names.h"
#include "aerolpv/core/units.h"
#include "aerolpv/model/dynamic_model.h"
#include "aerolpv/pipeline/trimmed_simulation.h"
#include "aerolpv/qlpv/model_factory.h"
#include "aerolpv/sim/signals.h"
#include "aerolpv/sim/simulator.h"
#include "aerolpv/trim/trim.h"

namespace aerolpv {

/// How one model run ended: its simulation's status, or why there is none.
enum class ModelRunStatus {
  /// SimulationStatus::kCompleted or kCompletedOutsideData: the run reached
  /// its end (whether the state left the data is in the run's "left_data").
  /// One value for both, so that the paper reproduction's records keep their
  /// status; the simulation summary itself tells them apart.
  kCompleted,
  kStoppedByModel,    ///< SimulationStatus::kStoppedByModel
  kStepSizeCollapse,  ///< SimulationStatus::kStepSizeCollapse
  kNonFiniteState,    ///< SimulationStatus::kNonFiniteState
  kInterrupted,       ///< SimulationStatus::kInterrupted
  kBuildFailed,       ///< the model could not be built
  kFailed,            ///< the simulation threw (or could not start)
  kLeftData,          ///< SimulationStatus::kLeftData (stopped where the state left the data)
};

template <>
struct EnumNames<ModelRunStatus> {
  static constexpr std::string_view kWhat = "run status";
  static constexpr std::array<std::pair<ModelRunStatus, std::string_view>, 8> kNames{{
      {ModelRunStatus::kCompleted, "completed"}, {ModelRunStatus::kStoppedByModel, "stopped_by_model"},
      {ModelRunStatus::kStepSizeCollapse, "step_size_collapse"}, {ModelRunStatus::kNonFiniteState, "non_finite_state"},
      {ModelRunStatus::kInterrupted, "interrupted"}, {ModelRunStatus::kBuildFailed, "build_failed"},
      {ModelRunStatus::kFailed, "failed"}, {ModelRunStatus::kLeftData, "left_data"}}};
};

/// The run status of a simulation that returned (same names as SimulationStatus).
ModelRunStatus model_run_status(SimulationStatus status);

/// One model simulated (or not) from a start state.
struct ModelRun {
  std::string label;  ///< name shown in tables (e.g. `function2`)
  std::string model;  ///< make_model() name (e.g. `function`)
  bool built = false;      ///< the model was built
  bool simulated = false;  ///< simulate() returned (completed or ended early)
  /// model_run_status(summary.status) when simulated; kBuildFailed or kFailed otherwise.
  ModelRunStatus status = ModelRunStatus::kBuildFailed;
  std::string message;      ///< why it ended (simulator message or the exception text)
  SimulationResult result;  ///< samples (empty when not simulated)
  double build_time_s = 0.0;     ///< building the model (e.g. the LP decomposition), s
  double simulate_time_s = 0.0;  ///< simulate(), s

  /// True when simulated to the end.
  bool completed() const { return simulated && result.summary.completed(); }
  /// The deterministic part as JSON (status, message, summary counters, final
  /// state in user units, "left_data" as in SimulationSummary::to_json); no
  /// wall times (see timing_json()).
  nlohmann::json to_json() const;
  /// Build and simulation wall times.
  nlohmann::json timing_json() const;
};

/// Builds `model_name` with make_model() and simulates it (see the file
/// comment); never throws for a model that fails, only for invalid `sim`.
ModelRun run_model(std::string label, std::string_view model_name, std::shared_ptr<const Aircraft> aircraft,
                   const AeroOptions& aero, const ModelFactoryOptions& factory, const StateVectord& x0,
                   const InputVectord& u0, const InputSignals& signals, const SimulationOptions& sim,
                   const std::atomic<bool>* cancel = nullptr);

/// Simulates an already built `model` (shared, e.g. one Function Substitution
/// model for several inputs: its derivatives must be thread-safe); never
/// throws for a run that fails.
ModelRun run_built_model(std::string label, std::string_view model_name, const DynamicModel& model,
                         const StateVectord& x0, const InputVectord& u0, const InputSignals& signals,
                         const SimulationOptions& sim, const std::atomic<bool>* cancel = nullptr);

/// The error index of `other` against `reference`, or why there is none
/// (a run without samples, a reference that did not complete, mismatched
/// grids, non-finite states).
struct RunComparison {
  std::optional<ErrorIndex> index;
  std::string message;  ///< empty when `index` is set
  nlohmann::json to_json() const;  ///< J1..J5, sum, coverage, ... or nulls and the message
};

/// Compares two runs (see RunComparison); never throws.
RunComparison compare_runs(const ModelRun& reference, const ModelRun& other, const ErrorIndexOptions& options = {});

/// What `aerolpv compare` runs.
struct ComparisonOptions {
  /// Models in make_model() names; the first is the reference (normally `nonlinear`).
  std::vector<std::string> models = {"nonlinear", "jacobian", "state", "function"};
  FlightPoint start;                    ///< start trim (paper mode), the same for every model
  InputSignals signals;                 ///< input increments on the trim controls
  std::vector<std::string> input_specs; ///< their specs, for the report
  SimulationOptions sim;                ///< the same grid for every model
  ModelFactoryOptions factory;          ///< trim point of `function`/`qlpv-form`, Gamma, policy, ...
  ErrorIndexOptions error_index;
  int threads = 0;  ///< models simulated in parallel; 0 = all cores, in [0, 1024]

  /// @throws InputError naming the field (no models, an unknown model name, ...).
  void Validate() const;
};

/// One row of the comparison.
struct ComparisonRow {
  ModelRun run;
  RunComparison comparison;  ///< against rows[0] (empty message and no index for the reference itself)
};

/// The comparison: the start trim and one row per model.
struct ComparisonResult {
  TrimResult trim;
  std::vector<ComparisonRow> rows;
  SimulationOptions sim;
  std::vector<std::string> input_specs;
  double wall_time_s = 0.0;

  /// True when every run completed.
  bool all_completed() const;
  /// A text table: model, status, t_end, coverage, J1..J5, sum, trim failures,
  /// then one line per run that did not complete with its message.
  std::string Table() const;
  /// Deterministic JSON (no wall times unless `with_timing`).
  nlohmann::json to_json(bool with_timing = false) const;
};

/// Trims at the start point in paper mode (pipeline/trimmed_simulation.h,
/// trim_start), simulates every model from that trim on the same grid (in
/// parallel; each run_model: make_model then simulate) and compares each
/// with the first.
/// @throws InputError for invalid options or a start trim that does not
///   converge (an unacceptable but converged trim is used, and reported).
ComparisonResult compare_models(std::shared_ptr<const Aircraft> aircraft, const AeroOptions& aero,
                                const ComparisonOptions& options, const std::atomic<bool>* cancel = nullptr);

/// A finite number as JSON, a non-finite one as null.
nlohmann::json json_number_or_null(double v);
/// `fmt::format(spec, v)` for a finite v, `n/a` otherwise (spec e.g. "{:.4e}").
std::string format_or_na(double v, std::string_view spec = "{:.4e}");

}  // namespace aerolpv

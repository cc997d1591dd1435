// SPDX-License-Identifier: Apache-2.0
/// @file
/// What run_reproduction() (marcos_balas_2001/reproduction.h) produces: the
/// status of each experiment, each run and each model build, the figures'
/// contents, Tables 3 and 4 beside the paper's, the nonlinear responses and a
/// verdict per claim. Statuses and verdicts are enums with name tables
/// (core/enum_names.h); their names are the text written to results.json and
/// the report.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "aerolpv/aero/aero_options.h"
#include "aerolpv/analysis/model_comparison.h"
#include "aerolpv/core/enum_names.h"
#include "aerolpv/qlpv/function_decomposition.h"
#include "aerolpv/sim/simulator.h"
#include "aerolpv/trim/trim.h"
#include "aerolpv/trim/trim_map.h"
#include "marcos_balas_2001/options.h"
#include "marcos_balas_2001/paper_data.h"

namespace aerolpv {

/// How an experiment went.
enum class ExperimentStatus {
  kOk,       ///< everything ran to the end
  kPartial,  ///< it ran, but some run failed, stopped early or has no paper value
  kFailed,   ///< nothing usable (e.g. the model could not be built)
  kSkipped,  ///< not selected
};

template <>
struct EnumNames<ExperimentStatus> {
  static constexpr std::string_view kWhat = "experiment status";
  static constexpr std::array<std::pair<ExperimentStatus, std::string_view>, 4> kNames{{
      {ExperimentStatus::kOk, "ok"}, {ExperimentStatus::kPartial, "partial"}, {ExperimentStatus::kFailed, "failed"},
      {ExperimentStatus::kSkipped, "skipped"}}};
};
/// `ok`, `partial`, `failed`, `skipped`.
std::string_view to_string(ExperimentStatus status);

/// How a run of the reproduction went: how its simulation ended
/// (ModelRun's ModelRunStatus, with the same names), or that it was not planned
/// (`skipped`, `not run`).
enum class RunOutcome {
  kCompleted,
  kStoppedByModel,
  kStepSizeCollapse,
  kNonFiniteState,
  kInterrupted,
  kNotBuilt,     ///< the model could not be built
  kFailed,       ///< the simulation threw, or could not start
  kSkipped,      ///< a table row whose run was not selected
  kNotRun,       ///< a figure series without a run
  kLeftData,     ///< stopped where the state left the data (never in the reproduction: no stop option)
};

template <>
struct EnumNames<RunOutcome> {
  static constexpr std::string_view kWhat = "run outcome";
  static constexpr std::array<std::pair<RunOutcome, std::string_view>, 10> kNames{{
      {RunOutcome::kCompleted, "completed"}, {RunOutcome::kStoppedByModel, "stopped_by_model"},
      {RunOutcome::kStepSizeCollapse, "step_size_collapse"}, {RunOutcome::kNonFiniteState, "non_finite_state"},
      {RunOutcome::kInterrupted, "interrupted"}, {RunOutcome::kNotBuilt, "build_failed"},
      {RunOutcome::kFailed, "failed"}, {RunOutcome::kSkipped, "skipped"}, {RunOutcome::kNotRun, "not run"},
      {RunOutcome::kLeftData, "left_data"}}};
};
std::string_view to_string(RunOutcome outcome);
/// The outcome of `run` (its ModelRun::status, by name).
RunOutcome run_outcome(const ModelRun& run);

/// The verdict on a claim of the paper.
enum class ClaimOutcome { kHolds, kPartlyHolds, kDoesNotHold, kNotEvaluated };

template <>
struct EnumNames<ClaimOutcome> {
  static constexpr std::string_view kWhat = "claim verdict";
  static constexpr std::array<std::pair<ClaimOutcome, std::string_view>, 4> kNames{{
      {ClaimOutcome::kHolds, "holds"}, {ClaimOutcome::kPartlyHolds, "partly holds"},
      {ClaimOutcome::kDoesNotHold, "does not hold"}, {ClaimOutcome::kNotEvaluated, "not evaluated"}}};
};
/// `holds`, `partly holds`, `does not hold`, `not evaluated`.
std::string_view to_string(ClaimOutcome outcome);

/// What a time marked on a figure is.
enum class FigureEventKind {
  kInput,        ///< an input edge
  kTrimFailure,  ///< the first failed trim of a re-trimming model
  kStopped,      ///< the end of a run that stopped early
};

template <>
struct EnumNames<FigureEventKind> {
  static constexpr std::string_view kWhat = "figure event";
  static constexpr std::array<std::pair<FigureEventKind, std::string_view>, 3> kNames{{
      {FigureEventKind::kInput, "input"}, {FigureEventKind::kTrimFailure, "trim_failure"},
      {FigureEventKind::kStopped, "stopped"}}};
};
std::string_view to_string(FigureEventKind kind);

/// One experiment's outcome.
struct ExperimentRecord {
  std::string id;
  std::string title;
  ExperimentStatus status = ExperimentStatus::kSkipped;
  std::string message;       ///< what happened, one or more sentences
  double wall_time_s = 0.0;  ///< its jobs' summed wall time (timing only)
};

/// One run of the reproduction, by key (e.g. `state/strong`, `function2/1`).
struct ReproductionRun {
  std::string key;       ///< `<label>/<deflection>`
  std::string file_tag;  ///< CSV name without extension (e.g. `state_strong`)
  std::string deflection;
  AeroOptions aero;  ///< the aerodynamic model it ran with
  ModelRun run;
};

/// One Function Substitution model (Tables 3-4, Figs. 7-8).
struct FunctionModelRecord {
  std::string label;      ///< `function1` ... or the Table 3 label
  PaperTrimPoint point;   ///< where it is built
  bool built = false;
  std::string message;    ///< build error, or the decomposition's brief report
  TrimResult trim;        ///< the model's own trim (when built)
  FunctionDecompositionSummary summary;  ///< the LP decomposition (when built)
  double build_time_s = 0.0;
};

/// A row of Table 3 or 4.
struct ErrorTableRow {
  std::string model_label;  ///< ours: `state`, `jacobian`, `function`, `function1..3`
  std::string paper_model;  ///< the paper's row: `state`, `jacobian`, `function1..3`
  std::string deflection;   ///< `1`, `2`, `3`
  std::string run_key;      ///< ReproductionResult::runs key ("" when not run)
  RunOutcome status = RunOutcome::kSkipped;  ///< the run's outcome, or `skipped`
  std::string message;
  RunComparison comparison; ///< ours vs the nonlinear run of the same deflection
  std::optional<PaperTable3Row> paper;
};

/// A time marked on a figure.
struct FigureEvent {
  double time_s = 0.0;
  FigureEventKind kind = FigureEventKind::kInput;
  std::string text;
};

/// A figure: which runs it overlays (plotted by python3 -m aerolpv.plot report).
struct FigureRecord {
  std::string id;      ///< `fig1` ... `fig8`
  std::string title;
  std::string file;    ///< relative to the output dir, e.g. `figures/fig3_state_defl1.png`
  std::string model_label;  ///< the quasi-LPV (or aero) model shown
  std::string deflection;   ///< `1`, `strong`, `figure1`, or empty for fig2
  std::vector<std::pair<std::string, std::string>> series;  ///< (legend label, run key)
  RunComparison comparison;  ///< second series vs first
  std::vector<FigureEvent> events;  ///< marked on the plot
};

/// Fig. 1: the two aero models, each from its own conventional trim.
struct Figure1Record {
  TrimResult reduced_trim, complete_trim;
  std::string reduced_key, complete_key;
  /// The complete model's response shifted to start from the reduced
  /// model's trim (x + x0_reduced - x0_complete), against the reduced run:
  /// compares the responses, not the two trims.
  RunComparison shifted;
  /// max_t |x(t) - x(0)| per state in user units (deg, deg/s, m/s, deg, m), reduced then complete.
  std::array<double, 5> reduced_peak{}, complete_peak{};
};

/// Fig. 2: the trim map.
struct Figure2Record {
  bool computed = false;
  TrimMapResult map;
  std::string paper_point_reason;  ///< to_string(primary_reason) of the grid point nearest the trim point
  /// Acceptable alpha band at the grid speed nearest the paper's (deg; NaN if none).
  double band_speed_m_s = 0.0, band_alpha_min_deg = 0.0, band_alpha_max_deg = 0.0;
  /// Extent of the acceptable region (NaN if none).
  double alpha_min_deg = 0.0, alpha_max_deg = 0.0, speed_min_m_s = 0.0, speed_max_m_s = 0.0;
};

/// The nonlinear response to one deflection, as a yardstick for the errors.
struct ResponseRecord {
  std::string deflection;
  std::string run_key;  ///< the nonlinear run
  /// The error index of "no response" (the trim state held for the whole
  /// run) against the nonlinear run: the size of the response in the units of
  /// J. A model "tracks" when its J is at most a tenth of this.
  RunComparison still;
  /// Ranges of the nonlinear run in user units (deg, m/s, m); NaN if not run.
  double alpha_min_deg = 0.0, alpha_max_deg = 0.0, theta_min_deg = 0.0, theta_max_deg = 0.0;
  double speed_min_m_s = 0.0, speed_max_m_s = 0.0, altitude_min_m = 0.0, altitude_max_m = 0.0;
};

/// The verdict on one claim.
struct ClaimVerdict {
  std::string id;
  std::string text;     ///< the claim as in the paper data
  ClaimOutcome verdict = ClaimOutcome::kNotEvaluated;
  std::string reason;   ///< why, with the numbers
  nlohmann::json evidence = nlohmann::json::object();  ///< the numbers behind it
};

/// Everything run_reproduction() produced.
struct ReproductionResult {
  PaperData paper;
  ReproductionOptions options;   ///< as used (cancel cleared)
  SimulationOptions sim;         ///< the grid every run used
  std::string aircraft_name;
  double mass_kg = 0.0, iyy_kg_m2 = 0.0, xcg_mac = 0.0;
  AeroOptions aero;
  TrimResult trim;               ///< paper-mode trim at the paper's trim point
  std::string trim_error;        ///< non-empty if it could not be computed
  std::map<std::string, ReproductionRun> runs;
  std::vector<FunctionModelRecord> function_models;
  std::vector<TrimResult> table2_trims;  ///< paper-mode trims at the Table 2 points
  Figure1Record fig1;
  Figure2Record fig2;
  std::vector<FigureRecord> figures;     ///< fig1..fig8, the selected ones
  std::vector<ErrorTableRow> table3, table4;
  std::map<std::string, ResponseRecord> responses;  ///< per deflection with a nonlinear run
  std::vector<ClaimVerdict> claims;
  std::vector<ExperimentRecord> experiments;  ///< kExperimentIds order
  bool cancelled = false;

  // Timing (never in results_json()).
  double wall_time_s = 0.0;
  double trim_map_time_s = 0.0;
  double builds_time_s = 0.0;       ///< phase of model builds and independent runs
  double shared_runs_time_s = 0.0;  ///< phase of the runs of the shared (Function Substitution) models
  double analysis_time_s = 0.0;     ///< error indices, tables, claims
  int threads = 1;

  /// The run with `key`, or nullptr.
  const ReproductionRun* run(const std::string& key) const;
  /// Deterministic JSON: configuration, trims, run summaries, figures,
  /// tables (ours beside the paper's), claims, experiment statuses. Non-finite
  /// numbers are null (marcos_balas_2001/results_json.cc).
  nlohmann::json results_json() const;
  /// Wall times: total, phases, per experiment, per model build, per run.
  nlohmann::json timing_json() const;
  /// The timing breakdown as text.
  std::string TimingReport() const;
  /// One line per experiment and claim.
  std::string BriefReport() const;
};

}  // namespace aerolpv

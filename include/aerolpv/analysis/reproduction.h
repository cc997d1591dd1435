/// @file
/// The whole of Marcos & Balas (2001), Section 6, run end to end: every
/// figure's simulations, the trim map, Tables 3 and 4 and a verdict on each
/// of the paper's claims, compared with the published numbers read from
/// `<data_dir>/paper/` (analysis/paper_data.h). `aerolpv reproduce` calls
/// run_reproduction() and writes the files (analysis/reproduction_report.h).
///
/// ## Experiments (ids)
///
/// | id       | what                                                                                        |
/// |----------|---------------------------------------------------------------------------------------------|
/// | `fig1`   | complete vs reduced aerodynamic model, Fig. 1's step (1.2 deg elevator at 15 s)              |
/// | `fig2`   | the paper-mode trim map at 7000 m (alpha -2:12:0.1 deg x V 120:300:1 m/s)                    |
/// | `fig3-8` | nonlinear vs State Transformation (3, 4), Jacobian (5, 6), Function Substitution (7, 8) for deflection 1 (odd) and the strong doublet (even) |
/// | `table3` | J_1..J_5 and sum of the three quasi-LPV models for deflections 1-3                          |
/// | `table4` | Function Substitution models built at the three Table 2 trim points, deflections 1-3        |
///
/// Every simulation starts from the paper-mode trim at the paper's trim point
/// (2.29 deg, 203 m/s, 7000 m) with the inputs added to the trim controls,
/// except Fig. 1: the complete aerodynamic model has no acceptable trim at
/// alpha = 2.29 deg (the paper's mode fixes alpha), so, like the paper's
/// "the difference in AoA is due to software constraints", each aero model is
/// trimmed in the conventional mode at 203 m/s, 7000 m with the elevator
/// fixed at 0 (alpha free) and the step is applied from its own trim.
/// Table 4's models are built at their Table 2 points and simulated from the
/// paper's trim point, as the paper did.
///
/// ## Failures are results
///
/// Each experiment, model build and simulation is caught on its own: a model
/// that cannot be built, throws, or stops early (leaving the trim map with
/// TrimFailurePolicy::kStop) is recorded with its status and message, its
/// error index is computed over the span it covered (coverage < 1), and the
/// rest still runs.
///
/// ## Determinism
///
/// Jobs run in parallel (OpenMP) but each writes only its own slot, every
/// re-trimming model is built fresh for its run (no shared warm start), and
/// the trim map is thread-count independent; so results_json() is
/// byte-identical between runs. Wall times live only in timing_json().
#pragma once

#include <array>
#include <atomic>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "aerolpv/core/enum_names.h"
#include "aerolpv/aero/aero_options.h"
#include "aerolpv/aircraft/aircraft.h"
#include "aerolpv/analysis/error_index.h"
#include "aerolpv/analysis/model_comparison.h"
#include "aerolpv/analysis/paper_data.h"
#include "aerolpv/qlpv/function_decomposition.h"
#include "aerolpv/qlpv/model_factory.h"
#include "aerolpv/qlpv/trim_failure_policy.h"
#include "aerolpv/sim/simulator.h"
#include "aerolpv/trim/trim.h"
#include "aerolpv/trim/trim_map.h"

namespace aerolpv {

/// The experiment ids in report order.
inline constexpr std::array<std::string_view, 10> kExperimentIds = {
    "fig1", "fig2", "fig3", "fig4", "fig5", "fig6", "fig7", "fig8", "table3", "table4"};

/// Settings of run_reproduction(). The defaults are the paper's.
struct ReproductionOptions {
  /// Simulated time, s; 0 = the paper's (`duration_s` of the experiments file, 60 s).
  double duration_s = 0.0;
  /// Output samples per second: the time grid of every run and of the error
  /// index quadrature (trapezoidal rule on the samples).
  double output_rate_hz = 10.0;
  /// Integrator and tolerances (duration_s and output_rate_hz are overridden by the fields above).
  SimulationOptions sim;
  /// What the re-trimming models (State Transformation, Jacobian) do where the
  /// trim fails: continue with the unacceptable trim (default; the paper's
  /// State Transformation runs) or stop (the paper's Jacobian run).
  TrimFailurePolicy trim_failure_policy = TrimFailurePolicy::kContinue;
  /// The three quasi-LPV models of Figs. 3-8 and Table 3, in that order
  /// (State Transformation, Jacobian, Function Substitution). Any make_model()
  /// name; a name that cannot be built makes its rows fail (used in tests).
  std::array<std::string, 3> models = {"state", "jacobian", "function"};
  /// Function Substitution settings (Gamma, LP method, lambda, grid); its trim
  /// point and the trim failure policy are set per experiment.
  ModelFactoryOptions factory;
  ErrorIndexOptions error_index;
  /// The trim map of Fig. 2 (rad, m/s, m): alpha -2:12:0.1 deg, V 120:300:1 m/s, 7000 m.
  std::vector<double> map_alpha_rad = default_map_alpha_rad();
  std::vector<double> map_speed_m_s = default_map_speed_m_s();
  double map_altitude_m = 7000.0;
  /// Experiments to run (ids of kExperimentIds); empty = all. The others are `skipped`.
  std::vector<std::string> experiments;
  /// Threads for the jobs and the trim map; 0 = all cores, in [0, 1024].
  int threads = 0;
  /// When set and it becomes true, the run stops early and the result is `cancelled`.
  const std::atomic<bool>* cancel = nullptr;

  /// @throws InputError naming the field (bad rate, unknown experiment id, ...).
  void Validate() const;
  /// True when experiment `id` is selected.
  bool selected(std::string_view id) const;

  static std::vector<double> default_map_alpha_rad();
  static std::vector<double> default_map_speed_m_s();
};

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
  std::string status;       ///< the run's status, or `skipped`
  std::string message;
  RunComparison comparison; ///< ours vs the nonlinear run of the same deflection
  std::optional<PaperTable3Row> paper;
};

/// A time marked on a figure: an input edge (`input`), the first failed trim
/// of a re-trimming model (`trim_failure`) or the end of a run that stopped
/// early (`stopped`).
struct FigureEvent {
  double time_s = 0.0;
  std::string kind;
  std::string text;
};

/// A figure: which runs it overlays (plotted by scripts/make_report.py).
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
  std::string verdict;  ///< `holds`, `partly holds`, `does not hold`, `not evaluated`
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
  /// numbers are null.
  nlohmann::json results_json() const;
  /// Wall times: total, phases, per experiment, per model build, per run.
  nlohmann::json timing_json() const;
  /// The timing breakdown as text.
  std::string TimingReport() const;
  /// One line per experiment and claim.
  std::string BriefReport() const;
};

/// Runs the reproduction (see the file comment) with `aircraft` (the paper's
/// reduced aerodynamic model via `aero`; Fig. 1 also uses the complete one).
/// @throws InputError for invalid options or a null aircraft. Everything
///   else is recorded in the result.
ReproductionResult run_reproduction(std::shared_ptr<const Aircraft> aircraft, const AeroOptions& aero,
                                    const PaperData& paper, const ReproductionOptions& options = {});

}  // namespace aerolpv

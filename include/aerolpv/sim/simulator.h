// SPDX-License-Identifier: Apache-2.0
/// @file
/// Time simulation of a DynamicModel from a trim point under input signals:
/// options, result, summary and the `simulate` entry point.
///
/// The run is split into segments between the input discontinuities (every
/// breakpoint of the signals); the integrator is restarted at each, so steps
/// and pulses are applied exactly. Output samples are taken at k / rate
/// (t = 0 and the end included) from the integrator's dense output. A run
/// that cannot finish (the model asks to stop, the step collapses, the state
/// becomes non-finite, the caller cancels) is reported in the summary status
/// with the samples up to that point; it never throws.
#pragma once

#include <array>
#include <atomic>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "aerolpv/core/enum_names.h"
#include "aerolpv/core/options_schema.h"
#include "aerolpv/model/dynamic_model.h"
#include "aerolpv/model/state.h"
#include "aerolpv/sim/signals.h"

namespace aerolpv {

/// Which integrator `simulate` uses.
enum class IntegratorKind {
  kDopri5,  ///< adaptive Dormand-Prince 5(4) with dense output (default)
  kRk4,     ///< classic RK4 with a fixed step fitted to each segment
};

template <>
struct EnumNames<IntegratorKind> {
  static constexpr std::string_view kWhat = "integrator";
  static constexpr std::array<std::pair<IntegratorKind, std::string_view>, 2> kNames{{
      {IntegratorKind::kDopri5, "dopri5"}, {IntegratorKind::kRk4, "rk4"}}};
};

/// `dopri5` or `rk4`.
std::string_view to_string(IntegratorKind kind);
/// Parses `dopri5` or `rk4`; throws InputError quoting `name` otherwise.
IntegratorKind parse_integrator_kind(std::string_view name);

/// Settings of `simulate`. The fields, their units and ranges are described
/// once, in Serialize (core/options_schema.h): the CLI flags (`--duration`,
/// `--rate`, `--integrator`, `--rtol`, `--atol`, `--max-step`, `--min-step`,
/// `--step`, `--stop-on-leaving-data`), the Python class `aerolpv.SimulationOptions` and JSON come from it.
struct SimulationOptions {
  IntegratorKind integrator = IntegratorKind::kDopri5;
  /// Simulated time, s.
  double duration_s = 60.0;
  /// Output sample rate, Hz; samples at k / rate and at the end (at most 1e7
  /// samples).
  double output_rate_hz = 10.0;
  /// DOPRI5 relative tolerance.
  double rtol = 1e-8;
  /// DOPRI5 absolute tolerance, state-scaled: state i uses
  /// atol * max(1, |x0_i|) in its own SI unit, where x0 is the initial state.
  /// So it is absolute for the angles and rates (rad, rad/s) and relative to
  /// the trim value for speed (m/s) and altitude (m).
  double atol = 1e-10;
  /// Largest DOPRI5 step, s.
  double max_step_s = 1.0;
  /// Smallest DOPRI5 step, s (< max_step_s); below it the run ends with
  /// SimulationStatus::kStepSizeCollapse.
  double min_step_s = 1e-10;
  /// Nominal RK4 step, s (at most 1e9 steps per run).
  double fixed_step_s = 0.01;
  /// End the run (SimulationStatus::kLeftData) at the first accepted state
  /// at which a table is looked up outside its data. Off: the run goes on
  /// with the tables held at their ends (kCompletedOutsideData at the end).
  bool stop_on_leaving_data = false;
  /// Restart the integrator also where a piecewise-linear input series
  /// changes slope (every sample of a `csv:` or Series signal), as well as
  /// at its jumps. Off: only at jumps; DOPRI5's step control takes the
  /// kinks of the (continuous) input, at a cost in accuracy there that the
  /// tolerances bound. A long recorded input (e.g. JSBSim's thrust history)
  /// runs several times faster off.
  bool restart_at_slope_changes = true;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit(field("integrator", &integrator).described("dopri5 (adaptive, default) or rk4 (fixed step)"));
    a->Visit(field("duration_s", &duration_s).above(0).at_most(1e6).in_unit("s").on_command_line("duration")
                 .described("simulated time"));
    a->Visit(field("output_rate_hz", &output_rate_hz).above(0).at_most(1e4).in_unit("Hz").on_command_line("rate")
                 .described("output samples per second"));
    a->Visit(field("rtol", &rtol).at_least(1e-14).at_most(1).described("DOPRI5 relative tolerance"));
    a->Visit(field("atol", &atol).above(0).at_most(1)
                 .described("DOPRI5 absolute tolerance (state-scaled: times max(1, |x0_i|))"));
    a->Visit(field("max_step_s", &max_step_s).above(0).at_most(1e6).in_unit("s").on_command_line("max-step")
                 .described("largest DOPRI5 step"));
    a->Visit(field("min_step_s", &min_step_s).above(0).at_most(1e6).in_unit("s").on_command_line("min-step")
                 .described("smallest DOPRI5 step (below it the run ends: step_size_collapse)"));
    a->Visit(field("fixed_step_s", &fixed_step_s).above(0).at_most(1e6).in_unit("s").on_command_line("step")
                 .described("RK4 step"));
    a->Visit(field("restart_at_slope_changes", &restart_at_slope_changes)
                 .described("restart the integrator where an input series changes slope, not only at jumps"));
    a->Visit(field("stop_on_leaving_data", &stop_on_leaving_data)
                 .described("end the run where the state first leaves the data of a table (status left_data)"));
  }

  /// Checks each field's range (naming it: `SimulationOptions.rtol = 0 is
  /// outside [1e-14, 1]`) and the limits between fields (min_step_s <
  /// max_step_s, at most 1e7 samples and 1e9 RK4 steps).
  /// @throws InputError
  void Validate() const;
};

/// How a simulation ended.
enum class SimulationStatus {
  kCompleted,         ///< reached duration_s, every accepted state inside the data
  kStoppedByModel,    ///< the model set EvalDiagnostics::stop_requested
  kStepSizeCollapse,  ///< DOPRI5 needed a step below min_step_s
  kNonFiniteState,    ///< the state or its derivative became NaN/inf
  kInterrupted,       ///< the cancel flag was set
  /// Reached duration_s, but the state left the data of a table on the way
  /// (SimulationSummary::data_exit): the values after it are extrapolated.
  kCompletedOutsideData,
  /// Ended where the state left the data (SimulationOptions::stop_on_leaving_data).
  kLeftData,
};

template <>
struct EnumNames<SimulationStatus> {
  static constexpr std::string_view kWhat = "simulation status";
  static constexpr std::array<std::pair<SimulationStatus, std::string_view>, 7> kNames{{
      {SimulationStatus::kCompleted, "completed"}, {SimulationStatus::kStoppedByModel, "stopped_by_model"},
      {SimulationStatus::kStepSizeCollapse, "step_size_collapse"},
      {SimulationStatus::kNonFiniteState, "non_finite_state"}, {SimulationStatus::kInterrupted, "interrupted"},
      {SimulationStatus::kCompletedOutsideData, "completed_outside_data"},
      {SimulationStatus::kLeftData, "left_data"}}};
};

/// `completed`, `stopped_by_model`, `step_size_collapse`, `non_finite_state`,
/// `interrupted`, `completed_outside_data`, `left_data`.
std::string_view to_string(SimulationStatus status);

/// What happened in a simulation (Ceres-style summary).
struct SimulationSummary {
  SimulationStatus status = SimulationStatus::kCompleted;
  std::string message;     ///< one line: why the run ended
  std::string model_name;  ///< DynamicModel::name()
  SimulationOptions options;  ///< the options used

  double final_time_s = 0.0;  ///< last time with a valid state, s
  long output_samples = 0;    ///< samples in the result
  long segments = 0;          ///< integrator (re)starts: input discontinuities + 1

  long accepted_steps = 0;
  long rejected_steps = 0;     ///< always 0 for RK4
  long rhs_evaluations = 0;    ///< calls of DynamicModel::derivatives by the integrator
  double min_step_s = 0.0;     ///< smallest accepted step, s (0 when no step was made)
  double max_step_s = 0.0;     ///< largest accepted step, s (0 when no step was made)

  long clamped_lookups = 0;         ///< from EvalDiagnostics (trial stages included)
  std::string first_clamped_table;  ///< from EvalDiagnostics (empty: none)
  /// Where the state first left the data: the first lookup outside the data
  /// in the model evaluation at the first accepted state (a step's end, or
  /// a segment's start) that has one. Found() false when every accepted
  /// state is inside (lookups of rejected steps or of a step's trial stages
  /// alone are only counted in clamped_lookups).
  OutsideLookup data_exit;
  /// The time of that accepted state, s; NaN when the state never left.
  double data_exit_time_s = std::numeric_limits<double>::quiet_NaN();
  /// The accepted state before it, which was inside the data, s (the state
  /// left the data in (data_exit_inside_time_s, data_exit_time_s]; equal to
  /// data_exit_time_s when it left at a segment's start, i.e. by an input
  /// step, or at t = 0); NaN when the state never left.
  double data_exit_inside_time_s = std::numeric_limits<double>::quiet_NaN();
  long trim_failures = 0;           ///< from EvalDiagnostics
  /// Time of the first trim failure, s; NaN when there was none (reported as
  /// "none" / JSON null, never as NaN).
  double first_trim_failure_time_s = std::numeric_limits<double>::quiet_NaN();

  double wall_time_s = 0.0;  ///< elapsed real time of simulate(), s

  /// True when the run reached duration_s: kCompleted, or
  /// kCompletedOutsideData (see left_data()).
  bool completed() const {
    return status == SimulationStatus::kCompleted || status == SimulationStatus::kCompletedOutsideData;
  }
  /// True when the state left the data of a table (data_exit is set),
  /// whatever the status.
  bool left_data() const { return data_exit.found(); }
  /// `left the data of table cm_basic at t = 12.3 s (inside at t = 12.2 s):
  /// alpha_w_deg = 24.1 outside [-4, 24]`; "" when the state never left.
  std::string DataExitReport() const;
  /// One line: status, time reached, samples, steps, rhs evaluations.
  std::string BriefReport() const;
  /// Multi-line table of every field.
  std::string FullReport() const;
  /// Every field as JSON: the options under "options", the step sizes used
  /// as "min_step_used_s" / "max_step_used_s", the exit from the data as
  /// "left_data" ({"table", "variable", "value", "lo", "hi", "time_s",
  /// "inside_time_s"}, null when the state never left); non-finite numbers,
  /// empty names and step sizes of a run without steps are null (never NaN).
  nlohmann::json to_json() const;
};

/// Samples of a simulation: time_s[k], states[k] and the absolute inputs
/// inputs[k] (trim + increment; at a discontinuity the value after it).
struct SimulationResult {
  std::vector<double> time_s;
  std::vector<StateVectord> states;
  std::vector<InputVectord> inputs;
  SimulationSummary summary;
};

/// Simulates `model` from state `x0` for options.duration_s seconds with the
/// inputs `u_trim + signals.increment_at(t)`.
///
/// The integrator is restarted at every discontinuity of `signals` in
/// (0, duration_s); within a segment the model sees the segment's own input
/// (also at its end point). Output is sampled at k / output_rate_hz and at the
/// end; a sample at a discontinuity shows the input after it (the sample at
/// duration_s shows the input of the last segment). The run stops early, with
/// the samples so far, when the model sets `diag.stop_requested`, the step
/// size collapses, the state becomes non-finite, or `*cancel` becomes true
/// (checked after every step). Throws InputError for invalid options or a
/// non-finite x0 or u_trim.
SimulationResult simulate(const DynamicModel& model, const StateVectord& x0,
                          const InputVectord& u_trim, const InputSignals& signals,
                          const SimulationOptions& options,
                          const std::atomic<bool>* cancel = nullptr);

}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
/// @file
/// Input signals for a simulation: increments added to the trim controls, one
/// list of signals per control channel (elevator, stabilizer, thrust), and
/// the parser of the command-line grammar that builds them.
///
/// Grammar (one spec per string; several specs for one channel add up):
///
///     elevator=step:TIME_S:AMPLITUDE            step of AMPLITUDE from TIME_S on
///     stabilizer=pulses:T0-T1:A,T0-T1:A,...     A on [T0, T1) for each pulse
///     stabilizer=doublet:T0:HALF_WIDTH_S:A      +A on [T0, T0+W), -A on [T0+W, T0+2W)
///     elevator=csv:FILE                         piecewise-linear series from a CSV file
///
/// Amplitudes of elevator and stabilizer are in DEGREES in the grammar and in
/// CSV files; thrust is in N per engine. Parsed signals store SI units
/// (radians, N). Examples: `elevator=step:2:-0.5`,
/// `stabilizer=pulses:2-5:+0.5,12-15:-0.5`, `stabilizer=doublet:2:8:5`
/// (+5 deg on 2-10 s, -5 deg on 10-18 s), the strong doublet of Marcos & Balas
/// `stabilizer=pulses:2-10:+5,20-28:-5`, `thrust=step:2:40000`.
///
/// Signals are right-continuous: at an edge time the value is the one after
/// the edge (value()), the one before is left_value(). Every edge (and every
/// kink of a series) is a breakpoint where the simulator restarts its
/// integrator, so steps and pulses are applied exactly.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "aerolpv/model/state.h"

namespace aerolpv {

/// One scalar input increment as a function of time, in SI units.
class Signal {
 public:
  enum class Kind {
    kStep,     ///< amplitude from a time on
    kPulses,   ///< list of rectangular pulses
    kDoublet,  ///< +A then -A, each for a half-width
    kSeries,   ///< piecewise-linear time series, held at its end values
  };

  /// One rectangular pulse: `amplitude` on [start_s, end_s).
  struct Pulse {
    double start_s = 0.0;
    double end_s = 0.0;
    double amplitude = 0.0;
  };

  /// `amplitude` (SI) for t >= `time_s`. Throws InputError for non-finite values.
  static Signal Step(double time_s, double amplitude);
  /// Sum of `pulses`; overlapping pulses add. Throws InputError when the list
  /// is empty, a value is not finite or end_s <= start_s.
  static Signal Pulses(std::vector<Pulse> pulses);
  /// +`amplitude` on [start_s, start_s + half_width_s), -`amplitude` on
  /// [start_s + half_width_s, start_s + 2 half_width_s). Throws InputError for
  /// non-finite values or half_width_s <= 0.
  static Signal Doublet(double start_s, double half_width_s, double amplitude);
  /// Linear interpolation in (`time_s`, `values`) (SI), held at the first and
  /// last value outside. Throws InputError unless the sizes match, there is at
  /// least one point, every number is finite and the times strictly increase.
  static Signal Series(std::vector<double> time_s, std::vector<double> values);

  Kind kind() const { return kind_; }
  /// Value at `t_s` (right-continuous: at an edge, the value after it).
  double value(double t_s) const;
  /// Limit of the value from the left at `t_s` (at an edge, the value before it).
  double left_value(double t_s) const;
  /// Times (s, ascending, unique) where the signal jumps, or for a series
  /// changes slope (every sample time).
  std::vector<double> breakpoints() const;
  /// True for step, pulses and doublet (constant between breakpoints).
  bool piecewise_constant() const { return kind_ != Kind::kSeries; }
  /// Human-readable description (the spec it was parsed from, if any).
  const std::string& description() const { return description_; }
  /// Sets the description shown in reports.
  void set_description(std::string text) { description_ = std::move(text); }

  /// The pulses of a step (one pulse ending at +inf), pulses or doublet signal.
  const std::vector<Pulse>& pulses() const { return pulses_; }
  /// The samples of a series (empty otherwise).
  const std::vector<double>& series_time_s() const { return time_s_; }
  const std::vector<double>& series_values() const { return values_; }

 private:
  Signal() = default;

  Kind kind_ = Kind::kStep;
  std::vector<Pulse> pulses_;  // step and doublet are stored as pulses too
  std::vector<double> time_s_, values_;
  std::string description_;
};

/// Reads a piecewise-linear series from a CSV file with header `time_s,value`,
/// `#` comment lines and blank lines allowed, strictly increasing finite times
/// and finite values. Values are multiplied by `value_scale` (e.g. degrees to
/// radians). Throws DataError naming the file and the line.
Signal read_signal_csv(const std::filesystem::path& file, double value_scale = 1.0);

/// The input increments of a simulation, per channel; signals of one channel add.
struct InputSignals {
  std::vector<Signal> elevator;    ///< rad
  std::vector<Signal> stabilizer;  ///< rad
  std::vector<Signal> thrust;      ///< N per engine

  /// Increment of the inputs at `t_s` (right-continuous), in InputIndex order.
  InputVectord increment_at(double t_s) const;
  /// Increment of the inputs just before `t_s` (left limit).
  InputVectord increment_left_of(double t_s) const;
  /// Breakpoints of all signals strictly inside (`t0_s`, `t1_s`), ascending, unique.
  std::vector<double> discontinuities(double t0_s, double t1_s) const;
  /// Only the jumps (the breakpoints of the piecewise-constant signals; a
  /// series is continuous) strictly inside (`t0_s`, `t1_s`), ascending, unique.
  std::vector<double> jumps(double t0_s, double t1_s) const;
  /// True when every signal is constant between breakpoints.
  bool piecewise_constant() const;
  /// True when no channel has a signal.
  bool empty() const { return elevator.empty() && stabilizer.empty() && thrust.empty(); }
};

/// Parses specs of the grammar above (see the file comment). Relative CSV
/// paths are relative to `base_dir`. Throws InputError for a malformed spec
/// (unknown channel or kind, malformed or non-finite number, T1 <= T0, ...)
/// and DataError for a missing or malformed CSV file; the one-line message
/// quotes the spec and the offending token.
InputSignals parse_input_specs(const std::vector<std::string>& specs,
                               const std::filesystem::path& base_dir);

}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
/// @file
/// The interface every simulated model implements: the nonlinear aircraft, the
/// eq. (31) quasi-LPV form, and the Jacobian, State Transformation and Function
/// Substitution quasi-LPV models. The simulator only sees this interface, so
/// every model is simulated, compared and exported the same way.
#pragma once

#include <limits>
#include <string>

#include "aerolpv/model/state.h"
#include "aerolpv/tables/outside_lookup.h"

namespace aerolpv {

/// Per-run counters a model fills while it is evaluated. One per simulation
/// (never shared between threads); the simulator copies it into its summary.
struct EvalDiagnostics {
  long rhs_evaluations = 0;   ///< calls of DynamicModel::derivatives
  long clamped_lookups = 0;   ///< table lookups outside the data range (value held at the end)
  std::string first_clamped_table;  ///< name of the first table looked up outside its range
  /// The first lookup outside the data in any evaluation (trial stages of
  /// the integrator included), in detail.
  OutsideLookup first_outside;
  /// The first lookup outside the data of the latest evaluation that left
  /// the data (the simulator reads it after each evaluation whose count grew).
  OutsideLookup latest_outside;
  long trim_failures = 0;     ///< re-trims that did not give an acceptable trim
  double first_trim_failure_time_s = std::numeric_limits<double>::quiet_NaN();
  bool stop_requested = false;  ///< the model cannot go on (e.g. trim failed, policy = stop)
  std::string stop_message;     ///< why, with the time and the state

  /// Adds `count` lookups outside the data of one evaluation: `table_name`
  /// is what first_clamped_table shows, `first` the evaluation's first such
  /// lookup in detail (LookupCounter::first). Nothing when count <= 0.
  void record_outside(long count, const std::string& table_name, const OutsideLookup& first) {
    if (count <= 0) return;
    if (clamped_lookups == 0) {
      first_clamped_table = table_name;
      first_outside = first;
    }
    clamped_lookups += count;
    latest_outside = first;
  }
};

/// A continuous-time model `xdot = f(t, x, u)` on the aircraft's five states and
/// three inputs (see state.h for order and units).
class DynamicModel {
 public:
  virtual ~DynamicModel() = default;

  /// Short machine name (`nonlinear`, `qlpv-form`, `jacobian`, ...).
  virtual std::string name() const = 0;

  /// Evaluates the state derivative at time `t_s`, state `x` and absolute
  /// input `u` (not an increment). Must not throw for finite arguments: a model
  /// that cannot go on sets `diag.stop_requested` with a message and returns a
  /// finite `xdot`.
  virtual void derivatives(double t_s, const StateVectord& x, const InputVectord& u,
                           StateVectord& xdot, EvalDiagnostics& diag) const = 0;
};

}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
// Internal to src/qlpv: small helpers shared by the quasi-LPV models
// (scheduling/non-scheduling splits, diagnostics, JSON numbers).
#pragma once

#include <cmath>
#include <string>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "aerolpv/core/json_number.h"
#include "aerolpv/model/dynamic_model.h"
#include "aerolpv/model/state.h"
#include "aerolpv/tables/table.h"
#include "aerolpv/trim/trim.h"

namespace aerolpv::qlpv_internal {

/// z = [alpha, V, h] of a state.
inline Eigen::Vector3d scheduling_of(const StateVectord& x) {
  return {x(StateIndex::kAlpha), x(StateIndex::kSpeed), x(StateIndex::kAltitude)};
}

/// w = [q, theta] of a state.
inline Eigen::Vector2d non_scheduling_of(const StateVectord& x) {
  return {x(StateIndex::kPitchRate), x(StateIndex::kPitch)};
}

/// The state with scheduling part z and non-scheduling part w.
inline StateVectord state_of(const Eigen::Vector3d& z, const Eigen::Vector2d& w) {
  StateVectord x;
  x(StateIndex::kAlpha) = z(SchedulingIndex::kAlpha);
  x(StateIndex::kSpeed) = z(SchedulingIndex::kSpeed);
  x(StateIndex::kAltitude) = z(SchedulingIndex::kAltitude);
  x(StateIndex::kPitchRate) = w(0);
  x(StateIndex::kPitch) = w(1);
  return x;
}

/// Adds the clamped lookups of `counter` to `diag`.
inline void record_clamps(const LookupCounter& counter, EvalDiagnostics& diag) {
  diag.record_outside(counter.clamped, counter.first_table, counter.first);
}

/// Adds the clamped lookups of a trim (the model's own re-trim at its
/// scheduling point) to `diag`, shown as "trim (extrapolated tables)" with
/// the trim's first lookup outside the data in detail.
inline void record_trim_clamps(const TrimResult& trim, EvalDiagnostics& diag) {
  diag.record_outside(trim.clamped_lookups, "trim (extrapolated tables)", trim.first_outside);
}

/// Records one clamped lookup named `table` in `diag`.
inline void record_clamp(const std::string& table, EvalDiagnostics& diag) {
  OutsideLookup o;
  o.table = table;
  diag.record_outside(1, table, o);
}

using aerolpv::json_matrix;
using aerolpv::json_number;
using aerolpv::json_vector;

/// Replaces non-finite entries by zero (a model must return a finite xdot).
inline void make_finite(StateVectord& xdot) {
  for (int i = 0; i < kNumStates; ++i) {
    if (!std::isfinite(xdot(i))) xdot(i) = 0.0;
  }
}

}  // namespace aerolpv::qlpv_internal

// SPDX-License-Identifier: Apache-2.0
/// @file
/// The integration loop shared by the steppers (sim/dopri5.h, sim/rk4.h):
/// step from t0 to t1 and report the state at requested output times, exact
/// at the step ends and from the stepper's dense output in between.
///
/// A stepper provides `Initialize(f, t0, y0, t1)`, `Step(f, t1)` returning a
/// status enum whose success value is `kOk`, `t()`, `y()`, `DenseOutput(t)`
/// and `counters()` (IntegratorCounters); the result is
/// `IntegrationResult<Status>`. The work counters and the result are the same
/// types for every stepper, so that a caller (sim/simulator.h) reports them
/// once.
#pragma once

#include <algorithm>
#include <cstddef>
#include <limits>
#include <span>

#include <Eigen/Core>

namespace aerolpv {

/// Work counters of a stepper (a fixed-step one never rejects a step).
struct IntegratorCounters {
  long accepted_steps = 0;
  long rejected_steps = 0;
  long rhs_evaluations = 0;
  /// Smallest / largest accepted step, s (+inf / 0 before the first step).
  double min_step_s = std::numeric_limits<double>::infinity();
  double max_step_s = 0.0;

  /// Adds another run's counters (min/max combine).
  void Add(const IntegratorCounters& other) {
    accepted_steps += other.accepted_steps;
    rejected_steps += other.rejected_steps;
    rhs_evaluations += other.rhs_evaluations;
    min_step_s = std::min(min_step_s, other.min_step_s);
    max_step_s = std::max(max_step_s, other.max_step_s);
  }
};

/// Outcome of an integration with a stepper whose step status is `Status`.
template <class Status>
struct IntegrationResult {
  Status status = Status::kOk;
  double t_final = 0.0;  ///< time reached, s (t1 on success)
  IntegratorCounters counters;
};

/// Integrates with `stepper` from (`t0`, `y`) to `t1` and calls
/// `observer(t, y_at_t)` for each of `output_times` (ascending, in [t0, t1];
/// those at or before t0 get the initial state). Stops at the first step
/// whose status is not kOk and returns it. On return `y` holds the state at
/// the returned t_final.
template <class Result, class Stepper, class F, class Vec, class Observer>
Result integrate_with_output(Stepper& stepper, F&& f, double t0, Vec& y, double t1,
                             std::span<const double> output_times, Observer&& observer) {
  Result result;
  result.t_final = t0;
  std::size_t k = 0;
  for (; k < output_times.size() && output_times[k] <= t0; ++k) observer(t0, y);
  if (!(t1 > t0)) return result;
  stepper.Initialize(f, t0, y, t1);
  while (stepper.t() < t1) {
    const auto status = stepper.Step(f, t1);
    if (status != decltype(status)::kOk) {
      result.status = status;
      break;
    }
    for (; k < output_times.size() && output_times[k] <= stepper.t(); ++k) {
      if (output_times[k] == stepper.t()) {
        observer(stepper.t(), stepper.y());
      } else {
        observer(output_times[k], stepper.DenseOutput(output_times[k]));
      }
    }
  }
  y = stepper.y();
  result.t_final = stepper.t();
  result.counters = stepper.counters();
  return result;
}

/// Validates `options`, builds `Stepper<N>` from them and integrates with
/// output (integrate_with_output); the no-output form passes no times.
template <template <int> class Stepper, int N, class Options, class F, class Observer>
auto integrate_with_stepper(F&& f, double t0, Eigen::Matrix<double, N, 1>& y, double t1, const Options& options,
                            std::span<const double> output_times, Observer&& observer) {
  options.Validate();
  Stepper<N> stepper(options);
  using Status = decltype(stepper.Step(f, t1));
  return integrate_with_output<IntegrationResult<Status>>(stepper, f, t0, y, t1, output_times, observer);
}

}  // namespace aerolpv

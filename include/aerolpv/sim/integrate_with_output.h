/// @file
/// The integration loop shared by the steppers (sim/dopri5.h, sim/rk4.h):
/// step from t0 to t1 and report the state at requested output times, exact
/// at the step ends and from the stepper's dense output in between.
///
/// A stepper provides `Initialize(f, t0, y0, t1)`, `Step(f, t1)` returning a
/// status enum whose success value is `kOk`, `t()`, `y()`, `DenseOutput(t)`
/// and `counters()`; a result type provides `status`, `t_final` and
/// `counters`.
#pragma once

#include <cstddef>
#include <span>

namespace aerolpv {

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

}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
/// @file
/// Fixed-step classic 4th-order Runge-Kutta integrator (RK4) on fixed-size
/// Eigen vectors, with the same interface style as Dopri5.
///
/// The step is fitted to each interval: an interval of length L is covered by
/// n = ceil(L / step_s) equal steps of L / n, so the interval end (an input
/// discontinuity, the end of the run) is hit exactly. f at the end of each
/// step is kept (it is the next step's first stage), so each step costs four
/// rhs calls and a cubic Hermite dense output (error O(h^4)) is free.
#pragma once

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <span>
#include <string_view>
#include <utility>

#include <Eigen/Core>

#include "aerolpv/core/enum_names.h"
#include "aerolpv/sim/integrate_with_output.h"

namespace aerolpv {

/// Settings of Rk4.
struct Rk4Options {
  /// Nominal step, s (> 0); the step used is the largest <= step_s that
  /// divides the interval into equal steps.
  double step_s = 0.01;

  /// Throws InputError naming the field when it is out of range.
  void Validate() const;
};

/// Outcome of Rk4::Step and of integrate_rk4.
enum class Rk4Status {
  kOk,         ///< step taken
  kNonFinite,  ///< the step produced a non-finite state or derivative (state kept)
};

template <>
struct EnumNames<Rk4Status> {
  static constexpr std::string_view kWhat = "RK4 status";
  static constexpr std::array<std::pair<Rk4Status, std::string_view>, 2> kNames{{
      {Rk4Status::kOk, "ok"}, {Rk4Status::kNonFinite, "non_finite"}}};
};

/// Machine-readable name of an Rk4Status (`ok`, `non_finite`).
std::string_view to_string(Rk4Status status);

/// Work counters of an Rk4 stepper (the steppers share the type; never a rejected step).
using Rk4Counters = IntegratorCounters;

/// Fixed-step RK4 stepper on `Eigen::Matrix<double, N, 1>`.
template <int N>
class Rk4 {
 public:
  static_assert(N > 0, "Rk4 needs a fixed, positive state dimension");
  using Vec = Eigen::Matrix<double, N, 1>;

  /// `options` must be valid.
  explicit Rk4(const Rk4Options& options) : options_(options) {}

  /// Starts an interval at (`t0`, `y0`) ending at `t_end` (> t0): evaluates
  /// f(t0, y0) and fits the step to the interval.
  template <class F>
  void Initialize(F& f, double t0, const Vec& y0, double t_end) {
    t_ = t0;
    t_old_ = t0;
    y_ = y0;
    y_old_ = y0;
    f(t_, y_, f_);
    f_old_ = f_;
    ++counters_.rhs_evaluations;
    has_step_ = false;
    Fit(t_end);
  }

  /// Makes one step towards `t_end` (> t(); normally the end given to
  /// Initialize, a different one refits the step from t()). The last step
  /// lands on `t_end` exactly.
  template <class F>
  Rk4Status Step(F& f, double t_end) {
    assert(t_end > t_);
    if (t_end != t_end_) Fit(t_end);
    const double t_new =
        (step_index_ + 1 >= num_steps_) ? t_end_ : t_start_ + static_cast<double>(step_index_ + 1) * h_;
    const double h = t_new - t_;
    const double half = 0.5 * h;
    ytmp_ = y_ + half * f_;
    f(t_ + half, ytmp_, k2_);
    ytmp_ = y_ + half * k2_;
    f(t_ + half, ytmp_, k3_);
    ytmp_ = y_ + h * k3_;
    f(t_new, ytmp_, k4_);
    ytmp_ = y_ + (h / 6.0) * (f_ + 2.0 * (k2_ + k3_) + k4_);
    f(t_new, ytmp_, k2_);  // f at the new point: next first stage and dense output
    counters_.rhs_evaluations += 4;
    if (!ytmp_.allFinite() || !k2_.allFinite()) return Rk4Status::kNonFinite;

    ++counters_.accepted_steps;
    counters_.min_step_s = std::min(counters_.min_step_s, h);
    counters_.max_step_s = std::max(counters_.max_step_s, h);
    t_old_ = t_;
    y_old_ = y_;
    f_old_ = f_;
    t_ = t_new;
    y_ = ytmp_;
    f_ = k2_;
    ++step_index_;
    has_step_ = true;
    return Rk4Status::kOk;
  }

  /// Cubic Hermite interpolant at `t` in [t_old(), t()] (before the first step: y()).
  Vec DenseOutput(double t) const {
    if (!has_step_) return y_;
    const double h = t_ - t_old_;
    const double s = (t - t_old_) / h;
    const double s2 = s * s, s3 = s2 * s;
    return (2.0 * s3 - 3.0 * s2 + 1.0) * y_old_ + ((s3 - 2.0 * s2 + s) * h) * f_old_ +
           (3.0 * s2 - 2.0 * s3) * y_ + ((s3 - s2) * h) * f_;
  }

  double t() const { return t_; }              ///< current time, s
  const Vec& y() const { return y_; }           ///< state at t()
  const Vec& dydt() const { return f_; }        ///< f(t(), y())
  double t_old() const { return t_old_; }      ///< start of the last step, s
  const Vec& y_old() const { return y_old_; }   ///< state at t_old()
  double fitted_step() const { return h_; }    ///< step used on this interval, s
  const Rk4Counters& counters() const { return counters_; }
  const Rk4Options& options() const { return options_; }

 private:
  void Fit(double t_end) {
    t_start_ = t_;
    t_end_ = t_end;
    const double span = t_end - t_;
    // 1e-9 relative slack: an interval of exactly k nominal steps gets k steps.
    const double n = std::max(1.0, std::ceil(span / options_.step_s * (1.0 - 1e-9)));
    num_steps_ = static_cast<long>(n);
    h_ = span / n;
    step_index_ = 0;
  }

  Rk4Options options_;
  double t_ = 0.0, t_old_ = 0.0, t_start_ = 0.0, t_end_ = 0.0, h_ = 0.0;
  long num_steps_ = 0, step_index_ = 0;
  bool has_step_ = false;
  Vec y_ = Vec::Zero(), y_old_ = Vec::Zero(), ytmp_ = Vec::Zero();
  Vec f_ = Vec::Zero(), f_old_ = Vec::Zero(), k2_ = Vec::Zero(), k3_ = Vec::Zero(),
      k4_ = Vec::Zero();
  Rk4Counters counters_;
};

/// Result of integrate_rk4.
using Rk4Result = IntegrationResult<Rk4Status>;

/// Integrates y' = f(t, y) from (`t0`, `y`) to `t1` (> t0) with fitted fixed
/// steps, calling `observer(t, y_at_t)` for each of `output_times` (ascending,
/// in [t0, t1]; Hermite dense output between steps). On return `y` holds the
/// state at t_final. `options` are validated.
template <int N, class F, class Observer>
Rk4Result integrate_rk4(F&& f, double t0, Eigen::Matrix<double, N, 1>& y, double t1,
                        const Rk4Options& options, std::span<const double> output_times,
                        Observer&& observer) {
  return integrate_with_stepper<Rk4, N>(std::forward<F>(f), t0, y, t1, options, output_times,
                                       std::forward<Observer>(observer));
}

/// Integrates y' = f(t, y) from (`t0`, `y`) to `t1` without output.
template <int N, class F>
Rk4Result integrate_rk4(F&& f, double t0, Eigen::Matrix<double, N, 1>& y, double t1,
                        const Rk4Options& options) {
  return integrate_rk4<N>(std::forward<F>(f), t0, y, t1, options, std::span<const double>{},
                          [](double, const Eigen::Matrix<double, N, 1>&) {});
}

}  // namespace aerolpv

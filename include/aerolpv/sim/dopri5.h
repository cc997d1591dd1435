// SPDX-License-Identifier: Apache-2.0
/// @file
/// Adaptive Dormand-Prince 5(4) integrator (DOPRI5) with error control, PI or
/// standard step-size controller, Hairer's initial step selection, FSAL and
/// the free 4th-order dense output, on fixed-size Eigen vectors.
///
/// The stepper is a class template on the state dimension `N`; the right-hand
/// side is a template callable `void(double t, const Vec& y, Vec& ydot)`, so the
/// hot loop is inlined and allocation free. The formulas follow Hairer,
/// Norsett & Wanner, "Solving Ordinary Differential Equations I", 2nd ed.,
/// Sec. II.4-II.6, and their Fortran code DOPRI5 (version of 2004).
///
/// Typical use (one segment, output at chosen times):
/// @code
///   aerolpv::Dopri5<2> stepper(options);
///   stepper.Initialize(rhs, t0, y0, t1);
///   while (stepper.t() < t1) {
///     if (stepper.Step(rhs, t1) != aerolpv::Dopri5Status::kOk) break;
///     // stepper.DenseOutput(t) is valid for t in [stepper.t_old(), stepper.t()]
///   }
/// @endcode
/// A step-size collapse or a non-finite state is returned as a status, never
/// thrown.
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

/// Step-size controller of Dopri5.
enum class Dopri5Controller {
  kPI,        ///< Gustafsson/Hairer PI controller (beta = 0.04): smoother step sequence
  kStandard,  ///< classical controller h_new = h * safety * err^(-1/5)
};

/// Outcome of Dopri5::Step and of integrate_dopri5.
enum class Dopri5Status {
  kOk,                ///< step accepted (or integration reached its end)
  kStepSizeCollapse,  ///< the step needed for the tolerance fell below min_step_s
  kNonFinite,         ///< the step kept producing non-finite values until it collapsed
};

template <>
struct EnumNames<Dopri5Status> {
  static constexpr std::string_view kWhat = "DOPRI5 status";
  static constexpr std::array<std::pair<Dopri5Status, std::string_view>, 3> kNames{{
      {Dopri5Status::kOk, "ok"}, {Dopri5Status::kStepSizeCollapse, "step_size_collapse"},
      {Dopri5Status::kNonFinite, "non_finite"}}};
};

/// Machine-readable name of a Dopri5Status (`ok`, `step_size_collapse`, `non_finite`).
std::string_view to_string(Dopri5Status status);

/// Settings of Dopri5. Defaults are Hairer's, with tight tolerances.
struct Dopri5Options {
  /// Relative tolerance (dimensionless), in [1e-14, 1].
  double rtol = 1e-8;
  /// Absolute tolerance in the units of each state component, > 0. Component
  /// i is accepted when |error_i| <= atol_i + rtol * max(|y_i(t)|, |y_i(t+h)|)
  /// in the RMS sense. A per-component vector can be passed to the Dopri5
  /// constructor instead.
  double atol = 1e-10;
  /// Largest step, s (> 0; infinity allowed).
  double max_step_s = std::numeric_limits<double>::infinity();
  /// Smallest step, s (> 0). A step that must be smaller than this (other than
  /// the short last step that lands on the end of the interval) ends the
  /// integration with Dopri5Status::kStepSizeCollapse.
  double min_step_s = 1e-10;
  /// First step, s; 0 = Hairer's automatic selection (costs one extra rhs call).
  double initial_step_s = 0.0;
  /// Step-size controller.
  Dopri5Controller controller = Dopri5Controller::kPI;
  /// Safety factor of the controller, in (0, 1).
  double safety = 0.9;
  /// Smallest allowed ratio new step / old step, in (0, 1).
  double min_factor = 0.2;
  /// Largest allowed ratio new step / old step, > 1.
  double max_factor = 10.0;

  /// Throws InputError naming the first field that is out of range.
  void Validate() const;
};

/// Work counters of a Dopri5 stepper (the steppers share the type).
using Dopri5Counters = IntegratorCounters;

namespace dopri5_detail {
// Butcher tableau of Dormand & Prince (1980), Hairer's dopri5.f.
inline constexpr double c2 = 1.0 / 5.0, c3 = 3.0 / 10.0, c4 = 4.0 / 5.0, c5 = 8.0 / 9.0;
inline constexpr double a21 = 1.0 / 5.0;
inline constexpr double a31 = 3.0 / 40.0, a32 = 9.0 / 40.0;
inline constexpr double a41 = 44.0 / 45.0, a42 = -56.0 / 15.0, a43 = 32.0 / 9.0;
inline constexpr double a51 = 19372.0 / 6561.0, a52 = -25360.0 / 2187.0,
                        a53 = 64448.0 / 6561.0, a54 = -212.0 / 729.0;
inline constexpr double a61 = 9017.0 / 3168.0, a62 = -355.0 / 33.0, a63 = 46732.0 / 5247.0,
                        a64 = 49.0 / 176.0, a65 = -5103.0 / 18656.0;
inline constexpr double a71 = 35.0 / 384.0, a73 = 500.0 / 1113.0, a74 = 125.0 / 192.0,
                        a75 = -2187.0 / 6784.0, a76 = 11.0 / 84.0;
// Error coefficients (5th minus embedded 4th order weights).
inline constexpr double e1 = 71.0 / 57600.0, e3 = -71.0 / 16695.0, e4 = 71.0 / 1920.0,
                        e5 = -17253.0 / 339200.0, e6 = 22.0 / 525.0, e7 = -1.0 / 40.0;
// Dense output (Shampine's 4th-order continuous extension, Hairer's contd5).
inline constexpr double d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0,
                        d4 = -10690763975.0 / 1880347072.0, d5 = 701980252875.0 / 199316789632.0,
                        d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;
inline constexpr double kPiBeta = 0.04;  // Hairer's recommended beta for DOPRI5
}  // namespace dopri5_detail

/// Adaptive Dormand-Prince 5(4) stepper on `Eigen::Matrix<double, N, 1>`.
///
/// Call Initialize once per interval (it evaluates f at the start, FSAL keeps
/// it afterwards), then Step until t() reaches the end. After an accepted step,
/// DenseOutput(t) gives the 4th-order continuous solution on [t_old(), t()].
template <int N>
class Dopri5 {
 public:
  static_assert(N > 0 || N == Eigen::Dynamic,
                "Dopri5 needs a positive state dimension or Eigen::Dynamic");
  using Vec = Eigen::Matrix<double, N, 1>;

  /// Uses `options.atol` for every component. `options` must be valid.
  explicit Dopri5(const Dopri5Options& options)
      : Dopri5(options, Vec::Constant(N == Eigen::Dynamic ? 0 : N, options.atol)) {}

  /// Uses the per-component absolute tolerance `atol` (> 0, state units).
  /// With N = Eigen::Dynamic an empty `atol` means `options.atol` for every
  /// component, sized at Initialize.
  Dopri5(const Dopri5Options& options, const Vec& atol) : options_(options), atol_(atol) {
    expo1_ = 0.2 - beta() * 0.75;
    if constexpr (N != Eigen::Dynamic) Resize(N);
  }

  /// Starts an interval at (`t0`, `y0`). `t_end` (> t0) only bounds the
  /// automatic initial step. Evaluates f(t0, y0) and, unless an initial step
  /// is given in the options, once more for Hairer's step estimate.
  template <class F>
  void Initialize(F& f, double t0, const Vec& y0, double t_end) {
    if constexpr (N == Eigen::Dynamic) {
      if (y_.size() != y0.size()) Resize(y0.size());
      if (atol_.size() != y0.size()) atol_ = Vec::Constant(y0.size(), options_.atol);
    }
    t_ = t0;
    t_old_ = t0;
    y_ = y0;
    y_old_ = y0;
    f(t_, y_, k1_);
    ++counters_.rhs_evaluations;
    facold_ = 1e-4;
    reject_ = false;
    has_step_ = false;
    const double span = t_end - t0;
    double h = options_.initial_step_s > 0.0 ? options_.initial_step_s : InitialStep(f, span);
    h = std::min({h, options_.max_step_s, span > 0.0 ? span : h});
    h_ = h;
  }

  /// Makes one accepted step towards `t_end` (> t(); the step never passes
  /// it and the last one lands on it exactly), retrying rejected steps with a
  /// smaller step. Returns kOk, or the reason the integration cannot go on
  /// (the state then stays at t()).
  template <class F>
  Dopri5Status Step(F& f, double t_end) {
    using namespace dopri5_detail;
    assert(t_end > t_);
    bool last_failure_non_finite = false;
    for (;;) {
      double h = std::min(h_, options_.max_step_s);
      bool last = false;
      if (t_ + 1.01 * h >= t_end) {
        h = t_end - t_;
        last = true;
      }
      const double h_floor =
          std::max(options_.min_step_s, 16.0 * std::numeric_limits<double>::epsilon() * std::abs(t_));
      if (!last && h < h_floor) {
        return last_failure_non_finite ? Dopri5Status::kNonFinite
                                       : Dopri5Status::kStepSizeCollapse;
      }

      // Stages 2..7; k1_ holds f(t, y) (FSAL).
      y1_ = y_ + h * (a21 * k1_);
      f(t_ + c2 * h, y1_, k2_);
      y1_ = y_ + h * (a31 * k1_ + a32 * k2_);
      f(t_ + c3 * h, y1_, k3_);
      y1_ = y_ + h * (a41 * k1_ + a42 * k2_ + a43 * k3_);
      f(t_ + c4 * h, y1_, k4_);
      y1_ = y_ + h * (a51 * k1_ + a52 * k2_ + a53 * k3_ + a54 * k4_);
      f(t_ + c5 * h, y1_, k5_);
      ysti_ = y_ + h * (a61 * k1_ + a62 * k2_ + a63 * k3_ + a64 * k4_ + a65 * k5_);
      const double t_new = last ? t_end : t_ + h;  // c6 = c7 = 1
      f(t_new, ysti_, k6_);
      y1_ = y_ + h * (a71 * k1_ + a73 * k3_ + a74 * k4_ + a75 * k5_ + a76 * k6_);
      f(t_new, y1_, k7_);
      counters_.rhs_evaluations += 6;

      // Error estimate, RMS norm scaled by atol + rtol * max(|y0|, |y1|).
      const Vec err_vec = h * (e1 * k1_ + e3 * k3_ + e4 * k4_ + e5 * k5_ + e6 * k6_ + e7 * k7_);
      const Vec scale = atol_.array() + options_.rtol * y_.cwiseAbs().cwiseMax(y1_.cwiseAbs()).array();
      const double err = std::sqrt((err_vec.array() / scale.array()).square().sum() / dim());
      const bool finite = std::isfinite(err) && y1_.allFinite() && k7_.allFinite();

      if (finite && err <= 1.0) {
        // Accepted: new step from the controller, FSAL, dense output.
        const double fac11 = std::pow(err, expo1_);
        double fac = fac11 / std::pow(facold_, beta());
        fac = std::clamp(fac / options_.safety, 1.0 / options_.max_factor, 1.0 / options_.min_factor);
        double h_new = h / fac;
        facold_ = std::max(err, 1e-4);
        if (reject_) h_new = std::min(h_new, h);
        reject_ = false;

        // Dense output coefficients (Hairer's rcont1..rcont5).
        const Vec ydiff = y1_ - y_;
        const Vec bspl = h * k1_ - ydiff;
        r1_ = y_;
        r2_ = ydiff;
        r3_ = bspl;
        r4_ = ydiff - h * k7_ - bspl;
        r5_ = h * (d1 * k1_ + d3 * k3_ + d4 * k4_ + d5 * k5_ + d6 * k6_ + d7 * k7_);

        ++counters_.accepted_steps;
        counters_.min_step_s = std::min(counters_.min_step_s, h);
        counters_.max_step_s = std::max(counters_.max_step_s, h);
        t_old_ = t_;
        y_old_ = y_;
        h_last_ = h;
        t_ = t_new;
        y_ = y1_;
        k1_ = k7_;
        // A short last step does not shrink the proposal for the next interval.
        h_ = last ? std::max(h_new, h_) : h_new;
        has_step_ = true;
        return Dopri5Status::kOk;
      }

      // Rejected: shrink (hard, when the step produced non-finite values).
      ++counters_.rejected_steps;
      reject_ = true;
      last_failure_non_finite = !finite;
      if (finite) {
        const double fac11 = std::pow(err, expo1_);
        h_ = h / std::min(1.0 / options_.min_factor, fac11 / options_.safety);
      } else {
        h_ = h * options_.min_factor;
      }
      if (h_ < h_floor) {
        return last_failure_non_finite ? Dopri5Status::kNonFinite
                                       : Dopri5Status::kStepSizeCollapse;
      }
    }
  }

  /// The 4th-order continuous solution at `t` in [t_old(), t()] after an
  /// accepted step (before the first step: y()).
  Vec DenseOutput(double t) const {
    if (!has_step_) return y_;
    const double theta = (t - t_old_) / h_last_;
    const double theta1 = 1.0 - theta;
    return r1_ + theta * (r2_ + theta1 * (r3_ + theta * (r4_ + theta1 * r5_)));
  }

  double t() const { return t_; }          ///< current time, s
  const Vec& y() const { return y_; }       ///< state at t()
  const Vec& dydt() const { return k1_; }   ///< f(t(), y()) (FSAL)
  double t_old() const { return t_old_; }  ///< start of the last accepted step, s
  const Vec& y_old() const { return y_old_; }  ///< state at t_old()
  double proposed_step() const { return h_; }  ///< next step the controller proposes, s
  const Dopri5Counters& counters() const { return counters_; }
  const Dopri5Options& options() const { return options_; }

 private:
  double beta() const {
    return options_.controller == Dopri5Controller::kPI ? dopri5_detail::kPiBeta : 0.0;
  }

  // Hairer's HINIT (order 5), in the RMS norm of the error test.
  template <class F>
  double InitialStep(F& f, double span) {
    const Vec sk = atol_.array() + options_.rtol * y_.cwiseAbs().array();
    const double dnf = std::sqrt((k1_.array() / sk.array()).square().sum() / dim());
    const double dny = std::sqrt((y_.array() / sk.array()).square().sum() / dim());
    double h = (dnf <= 1e-5 || dny <= 1e-5) ? 1e-6 : 0.01 * (dny / dnf);
    if (span > 0.0) h = std::min(h, span);
    h = std::min(h, options_.max_step_s);
    y1_ = y_ + h * k1_;
    f(t_ + h, y1_, k2_);
    ++counters_.rhs_evaluations;
    const double der2 = std::sqrt(((k2_ - k1_).array() / sk.array()).square().sum() / dim()) / h;
    const double der12 = std::max(std::abs(der2), dnf);
    const double h1 = (der12 <= 1e-15 || !std::isfinite(der12))
                          ? std::max(1e-6, h * 1e-3)
                          : std::pow(0.01 / der12, 1.0 / 5.0);
    return std::min(100.0 * h, h1);
  }

  Dopri5Options options_;
  Vec atol_;
  double expo1_ = 0.2;
  double t_ = 0.0, t_old_ = 0.0, h_ = 0.0, h_last_ = 1.0;
  double facold_ = 1e-4;
  bool reject_ = false;
  bool has_step_ = false;
  // The state dimension as a double (N, or the size of a dynamic state).
  double dim() const {
    if constexpr (N == Eigen::Dynamic) {
      return static_cast<double>(y_.size());
    } else {
      return static_cast<double>(N);
    }
  }
  void Resize(Eigen::Index n) {
    for (Vec* v : {&y_, &y_old_, &y1_, &ysti_, &k1_, &k2_, &k3_, &k4_, &k5_, &k6_, &k7_, &r1_,
                   &r2_, &r3_, &r4_, &r5_}) {
      v->setZero(n);
    }
  }
  Vec y_, y_old_, y1_, ysti_;
  Vec k1_, k2_, k3_, k4_, k5_, k6_, k7_;
  Vec r1_, r2_, r3_, r4_, r5_;
  Dopri5Counters counters_;
};

/// Result of integrate_dopri5.
using Dopri5Result = IntegrationResult<Dopri5Status>;

/// Integrates y' = f(t, y) from (`t0`, `y`) to `t1` (> t0) and calls
/// `observer(t, y_at_t)` for each of `output_times` (ascending, in [t0, t1];
/// dense output between steps, exact values at t0 and t1). On return `y`
/// holds the state at the returned t_final. `options` are validated.
template <int N, class F, class Observer>
Dopri5Result integrate_dopri5(F&& f, double t0, Eigen::Matrix<double, N, 1>& y, double t1,
                              const Dopri5Options& options, std::span<const double> output_times,
                              Observer&& observer) {
  return integrate_with_stepper<Dopri5, N>(std::forward<F>(f), t0, y, t1, options, output_times,
                                          std::forward<Observer>(observer));
}

/// Integrates y' = f(t, y) from (`t0`, `y`) to `t1` without output.
template <int N, class F>
Dopri5Result integrate_dopri5(F&& f, double t0, Eigen::Matrix<double, N, 1>& y, double t1,
                              const Dopri5Options& options) {
  return integrate_dopri5<N>(std::forward<F>(f), t0, y, t1, options, std::span<const double>{},
                             [](double, const Eigen::Matrix<double, N, 1>&) {});
}

}  // namespace aerolpv

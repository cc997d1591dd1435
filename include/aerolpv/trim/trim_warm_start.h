// SPDX-License-Identifier: Apache-2.0
/// @file
/// The warm start of a model that re-trims along a run (the Jacobian and
/// State Transformation quasi-LPV models): the controls of the last
/// converged trim, offered as the next trim's initial guess. Neighbouring
/// right-hand-side calls trim at nearby points, so the Newton solve then
/// takes one or two iterations instead of a cold start.
///
/// Thread-safe (a model may be evaluated from parallel loops). A run is
/// bit-reproducible only if the warm start is reset before it.
#pragma once

#include <mutex>
#include <optional>

#include "aerolpv/model/state.h"
#include "aerolpv/trim/trim.h"

namespace aerolpv {

class TrimWarmStart {
 public:
  /// `options` with the last converged controls as `initial_guess` (if any).
  TrimOptions apply(TrimOptions options) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (last_controls_) options.initial_guess = last_controls_;
    return options;
  }

  /// Keeps `controls` as the next guess if `converged`.
  void remember(bool converged, const Input& controls) const {
    if (!converged) return;
    const std::lock_guard<std::mutex> lock(mutex_);
    last_controls_ = controls;
  }

  /// Forgets the last controls (the next trim starts from the solver's guesses).
  void reset() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    last_controls_.reset();
  }

 private:
  mutable std::mutex mutex_;
  mutable std::optional<Input> last_controls_;
};

}  // namespace aerolpv

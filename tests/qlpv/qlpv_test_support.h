// SPDX-License-Identifier: Apache-2.0
/// @file
/// Shared helpers of the quasi-LPV tests: the paper's trim point, scaled
/// right-hand-side comparisons, random points near the trim map.
#pragma once

#include <cmath>
#include <random>

#include "aerolpv/model/aircraft.h"
#include "aerolpv/core/units.h"
#include "aerolpv/model/dynamic_model.h"
#include "aerolpv/model/state.h"
#include "aerolpv/trim/trim.h"
#include "test_utilities/b747.h"

namespace aerolpv::test {

/// The paper's trim point (alpha 2.29 deg, V 203 m/s, h 7000 m).
inline const TrimResult& paper_trim() {
  static const TrimResult trim =
      trim_level_flight(*b747(), AeroOptions{}, 2.29 * units::kDegToRad, 203.0, 7000.0);
  return trim;
}

/// Accelerations in comparable units: alpha' V / g, q' Iyy / (m g cbar),
/// V' / g (all in g, as the trim residual), theta' (rad/s), h' / V (rad).
inline StateVectord scaled_rates(const Aircraft& ac, const StateVectord& xdot, double speed) {
  const double g = units::kStandardGravity;
  StateVectord s;
  s(StateIndex::kAlpha) = xdot(StateIndex::kAlpha) * speed / g;
  s(StateIndex::kPitchRate) =
      xdot(StateIndex::kPitchRate) * ac.params.iyy_kg_m2 / (ac.params.mass_kg * g * ac.params.mean_chord_m);
  s(StateIndex::kSpeed) = xdot(StateIndex::kSpeed) / g;
  s(StateIndex::kPitch) = xdot(StateIndex::kPitch);
  s(StateIndex::kAltitude) = xdot(StateIndex::kAltitude) / speed;
  return s;
}

/// xdot of `model` at (x, u), with fresh diagnostics.
inline StateVectord rhs(const DynamicModel& model, const StateVectord& x, const InputVectord& u,
                        EvalDiagnostics* diag_out = nullptr) {
  EvalDiagnostics diag;
  StateVectord xdot;
  model.derivatives(0.0, x, u, xdot, diag);
  if (diag_out) *diag_out = diag;
  return xdot;
}

/// A random acceptable paper-mode trim near the 1-g line: alpha, V, h drawn,
/// redrawn until the trim is acceptable.
inline TrimResult random_acceptable_trim(std::mt19937& rng) {
  auto uni = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  for (;;) {
    const double h = uni(5500.0, 10000.0);
    const double v = uni(180.0, 240.0);
    // Lift ~ weight picks alpha roughly; the acceptable band is narrow.
    const double a = uni(0.0, 6.0) * units::kDegToRad;
    const TrimResult t = trim_level_flight(*b747(), AeroOptions{}, a, v, h);
    if (t.acceptable) return t;
  }
}

}  // namespace aerolpv::test

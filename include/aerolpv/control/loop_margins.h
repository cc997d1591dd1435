// SPDX-License-Identifier: Apache-2.0
/// @file
/// Classical stability margins of a feedback loop, one loop at a time, at the
/// plant inputs: the loop is broken at input `i` with every other loop
/// closed, and the gain and phase margins of the broken loop's
/// negative-feedback return ratio `L_i(j w)` are found on a frequency sweep
/// refined by bisection.
///
/// With the controller `u = K y` (positive-feedback sign, as synthesis
/// returns it) and `M = K P`, the signal returning to input `i` is
/// `r_i = M_ii + M_io (I - M_oo)^{-1} M_oi` and `L_i = -r_i`.
///
/// * gain margins: at every phase crossover (`angle L_i = -180 deg`),
///   `-20 log10 |L_i|` dB. The upward margin is the smallest positive one
///   (how much the loop gain may grow), the downward margin the negative one
///   closest to zero (how much it may shrink, for a conditionally stable
///   loop, e.g. one with integral action on an unstable or lightly damped
///   mode); +/-infinity when there is none;
/// * phase margin: at every gain crossover (`|L_i| = 1`),
///   `180 deg + angle L_i` wrapped to (-180, 180]; reported: the smallest.
///
/// A loop with no crossover of a kind reports +infinity for that margin.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "aerolpv/lti/state_space.h"

namespace aerolpv::control {

struct LoopMargin {
  std::string input;  ///< the plant input where the loop is broken
  double gain_margin_db = std::numeric_limits<double>::infinity();  ///< upward, > 0
  double phase_crossover_rad_s = std::numeric_limits<double>::quiet_NaN();
  double lower_gain_margin_db = -std::numeric_limits<double>::infinity();  ///< downward, < 0
  double lower_phase_crossover_rad_s = std::numeric_limits<double>::quiet_NaN();
  double phase_margin_deg = std::numeric_limits<double>::infinity();
  double gain_crossover_rad_s = std::numeric_limits<double>::quiet_NaN();
  nlohmann::json to_json() const;
};

struct MarginOptions {
  double omega_min_rad_s = 1e-4;
  double omega_max_rad_s = 1e3;
  int points = 1500;  ///< logarithmically spaced
};

/// `plant` maps the controls to the measurements, `controller` the
/// measurements to the controls (names matched: the controller's inputs are
/// plant outputs, its outputs plant inputs). One margin per controller
/// output, in the controller's output order.
std::vector<LoopMargin> input_loop_margins(const lti::StateSpace& plant, const lti::StateSpace& controller,
                                           const MarginOptions& options = {});

}  // namespace aerolpv::control

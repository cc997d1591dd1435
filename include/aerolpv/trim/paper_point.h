// SPDX-License-Identifier: Apache-2.0
/// @file
/// The trim point of Marcos & Balas (2001), written once: level flight at
/// alpha 2.29 deg, V 203 m/s, h 7000 m (the paper's Table 2, first row; the
/// reproduction's data/paper/marcos_balas_2001_experiments.json states the
/// same point for the experiments). Every default that means "the paper's
/// point" (CLI flags, Options structs, Python keywords) refers to this.
#pragma once

#include "aerolpv/core/units.h"

namespace aerolpv {

/// The paper's trim point, SI plus the degree form of the user boundary.
struct PaperPoint {
  static constexpr double kAlphaDeg = 2.29;
  static constexpr double kAlphaRad = kAlphaDeg * units::kDegToRad;
  static constexpr double kSpeed_m_s = 203.0;
  static constexpr double kAltitude_m = 7000.0;
};

}  // namespace aerolpv

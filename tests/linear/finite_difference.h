// SPDX-License-Identifier: Apache-2.0
/// @file
/// Central finite differences of a right-hand side `f(x, u)`, for checking the
/// AD Jacobians of the linear and quasi-LPV models (tests only: the library
/// never differentiates numerically). Entries whose one-sided differences
/// disagree (a table breakpoint inside the stencil) are reported as kinks so
/// that a test can skip them instead of comparing against a wrong reference.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include <Eigen/Core>
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "aerolpv/linear/jacobian.h"
#include "aerolpv/model/state.h"

namespace aerolpv::test {

/// Typical magnitudes of the states and inputs: the finite-difference step is
/// 1e-5 of these, and they set the size floor of the comparison.
inline StateVectord state_scales() { return (StateVectord() << 0.1, 0.1, 100.0, 0.1, 1000.0).finished(); }
inline InputVectord input_scales() { return (InputVectord() << 0.1, 0.1, 1e4).finished(); }

/// [A B] by central differences, with a kink mask.
struct FiniteDifferenceJacobian {
  Eigen::Matrix<double, kNumStates, kNumStates + kNumInputs> j;
  Eigen::Matrix<bool, kNumStates, kNumStates + kNumInputs> kink;
};

inline FiniteDifferenceJacobian central_differences(
    const std::function<StateVectord(const StateVectord&, const InputVectord&)>& f, const StateVectord& x,
    const InputVectord& u, double rel_step = 1e-5) {
  FiniteDifferenceJacobian out;
  out.kink.setConstant(false);
  const StateVectord f0 = f(x, u);
  for (int c = 0; c < kNumStates + kNumInputs; ++c) {
    const bool is_state = c < kNumStates;
    const double h = rel_step * (is_state ? state_scales()(c) : input_scales()(c - kNumStates));
    auto at = [&](double step) {
      StateVectord xs = x;
      InputVectord us = u;
      if (is_state) {
        xs(c) += step;
      } else {
        us(c - kNumStates) += step;
      }
      return f(xs, us);
    };
    const StateVectord fp = at(h), fm = at(-h), fp2 = at(2 * h), fm2 = at(-2 * h);
    // Fourth-order central difference.
    out.j.col(c) = (8.0 * (fp - fm) - (fp2 - fm2)) / (12.0 * h);
    for (int r = 0; r < kNumStates; ++r) {
      const double right = (fp2(r) - f0(r)) / (2 * h), left = (f0(r) - fm2(r)) / (2 * h);
      const double scale = std::max({std::abs(right), std::abs(left), 1e-300});
      out.kink(r, c) = std::abs(right - left) > 1e-3 * scale && std::abs(right - left) > 1e-9;
    }
  }
  return out;
}

/// Compares AD [A B] with central differences, entry by entry, to `rel_tol`
/// relative plus an absolute floor `1e-9 R_i / s_j` for entries near zero
/// (R_i the row's largest |J_ik| s_k, s_j the column's scale: 1e-9 of the
/// row's typical contribution, the rounding level of the stencil). Returns
/// the number of kink entries skipped; adds a failure for each mismatch.
/// [[nodiscard]]: every caller bounds the skipped share (kink_share below),
/// so that a test cannot pass having skipped everything (issue 28).
[[nodiscard]] inline int expect_jacobians_match(const StateMatrix& a, const InputMatrix& b, const FiniteDifferenceJacobian& fd,
                                  double rel_tol, const std::string& where) {
  Eigen::Matrix<double, kNumStates, kNumStates + kNumInputs> ad;
  ad << a, b;
  Eigen::Matrix<double, 1, kNumStates + kNumInputs> s;
  s << state_scales().transpose(), input_scales().transpose();
  int kinks = 0;
  for (int r = 0; r < kNumStates; ++r) {
    const double row = (ad.row(r).cwiseAbs().cwiseProduct(s)).maxCoeff();
    for (int c = 0; c < kNumStates + kNumInputs; ++c) {
      if (fd.kink(r, c)) {
        ++kinks;
        continue;
      }
      const double tol = rel_tol * std::abs(ad(r, c)) + 1e-9 * row / s(c);
      EXPECT_NEAR(ad(r, c), fd.j(r, c), tol) << where << fmt::format(" entry ({}, {})", r, c);
    }
  }
  return kinks;
}

/// The share of the [A B] entries (40 per point) skipped as kinks over
/// `points` comparisons. The bounds the callers assert: at random points,
/// where a table breakpoint falls inside a +-2e-5-of-scale stencil with a
/// probability of order 1e-4 per axis, at most one entry per point on
/// average (1/40); at level-flight trims, where the stencil's kink test also
/// flags the theta column (cos(theta - alpha) has a smooth maximum at theta =
/// alpha: one-sided slopes of opposite sign about zero), at most that column
/// plus one entry per point (6/40).
inline double kink_share(int kinks, int points) { return kinks / (40.0 * points); }
inline constexpr double kMaxKinkShareRandomPoints = 1.0 / 40.0;
inline constexpr double kMaxKinkShareLevelTrims = 6.0 / 40.0;

}  // namespace aerolpv::test

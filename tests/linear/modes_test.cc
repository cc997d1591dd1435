// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/linear/modes.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/linear/linearize.h"
#include "test_utilities/b747.h"

namespace aerolpv {
namespace {

using Complex = std::complex<double>;
using units::kDegToRad;

/// Characteristic polynomial det(sI - A) = sum_k c_k s^k (c_5 = 1) by the
/// Faddeev-LeVerrier recursion: M_0 = 0, M_k = A M_{k-1} + c_{n-k+1} I,
/// c_{n-k} = -tr(A M_k) / k. Independent of any eigen-solver.
std::vector<double> characteristic_polynomial(const StateMatrix& a) {
  const int n = kNumStates;
  std::vector<double> c(static_cast<size_t>(n) + 1, 0.0);
  c[static_cast<size_t>(n)] = 1.0;
  StateMatrix m = StateMatrix::Zero();
  for (int k = 1; k <= n; ++k) {
    m = a * m + c[static_cast<size_t>(n - k + 1)] * StateMatrix::Identity();
    c[static_cast<size_t>(n - k)] = -(a * m).trace() / k;
  }
  return c;
}

Complex evaluate(const std::vector<double>& c, Complex s) {
  Complex p = 0.0;
  for (size_t k = c.size(); k-- > 0;) p = p * s + c[k];
  return p;
}

Complex derivative(const std::vector<double>& c, Complex s) {
  Complex p = 0.0;
  for (size_t k = c.size(); k-- > 1;) p = p * s + static_cast<double>(k) * c[k];
  return p;
}

/// Roots of a monic polynomial by Durand-Kerner, polished by Newton.
std::vector<Complex> polynomial_roots(const std::vector<double>& c) {
  const size_t n = c.size() - 1;
  std::vector<Complex> z(n);
  for (size_t i = 0; i < n; ++i) z[i] = std::pow(Complex(0.4, 0.9), static_cast<double>(i));
  for (int it = 0; it < 2000; ++it) {
    double change = 0.0;
    for (size_t i = 0; i < n; ++i) {
      Complex den = 1.0;
      for (size_t j = 0; j < n; ++j) {
        if (j != i) den *= z[i] - z[j];
      }
      const Complex step = evaluate(c, z[i]) / den;
      z[i] -= step;
      change = std::max(change, std::abs(step));
    }
    if (change < 1e-15) break;
  }
  for (Complex& r : z) {
    for (int it = 0; it < 5; ++it) {
      const Complex d = derivative(c, r);
      if (std::abs(d) > 0.0) r -= evaluate(c, r) / d;
    }
  }
  return z;
}

StateMatrix paper_point_a() {
  return linearize_at_trim(*test::b747(), {}, 2.29 * kDegToRad, 203.0, 7000.0).a;
}

TEST(ModalAnalysis, EigenvaluesMatchTheCharacteristicPolynomialRoots) {
  const double points[][3] = {{2.29, 203.0, 7000.0}, {4.5, 185.0, 9000.0}, {5.5, 195.0, 10000.0}};
  for (const auto& p : points) {
    const StateMatrix a = linearize_at_trim(*test::b747(), {}, p[0] * kDegToRad, p[1], p[2]).a;
    const ModalAnalysis m = analyze_modes(a);
    const std::vector<double> c = characteristic_polynomial(a);
    const std::vector<Complex> roots = polynomial_roots(c);
    const double big = m.eigenvalues.cwiseAbs().maxCoeff();
    std::vector<bool> used(roots.size(), false);
    for (int k = 0; k < kNumStates; ++k) {
      const Complex l = m.eigenvalues(k);
      size_t best = 0;
      double dist = 1e300;
      for (size_t r = 0; r < roots.size(); ++r) {
        if (!used[r] && std::abs(roots[r] - l) < dist) {
          dist = std::abs(roots[r] - l);
          best = r;
        }
      }
      used[best] = true;
      EXPECT_LT(dist, 1e-9 * big + 1e-6 * std::abs(l)) << "eigenvalue " << l << " vs root " << roots[best];
    }
    // Invariants: trace = sum, det = product, and the eigenpairs.
    Complex sum = 0.0, prod = 1.0;
    for (int k = 0; k < kNumStates; ++k) {
      sum += m.eigenvalues(k);
      prod *= m.eigenvalues(k);
    }
    EXPECT_NEAR(sum.real(), a.trace(), 1e-12 * big);
    EXPECT_NEAR(sum.imag(), 0.0, 1e-12 * big);
    EXPECT_NEAR(prod.real(), a.determinant(), 1e-7 * std::abs(a.determinant()) + 1e-18);
    for (int k = 0; k < kNumStates; ++k) {
      const auto v = m.eigenvectors.col(k);
      EXPECT_LT((a.cast<Complex>() * v - m.eigenvalues(k) * v).norm(), 1e-10 * big);
    }
  }
}

TEST(ModalAnalysis, PaperPointModesArePlausible) {
  const ModalAnalysis m = analyze_modes(paper_point_a());
  SCOPED_TRACE(m.FullReport());
  // Short period: a fast, well-damped pair. (Omega_n of 1-2 rad/s; the B747's
  // short-period *period* is 2 pi / omega_d, about 5 s here.)
  ASSERT_TRUE(m.short_period.found);
  EXPECT_TRUE(m.short_period.oscillatory);
  EXPECT_GT(m.short_period.natural_frequency_rad_s, 1.0);
  EXPECT_LT(m.short_period.natural_frequency_rad_s, 2.0);
  EXPECT_GT(m.short_period.period_s, 3.0);
  EXPECT_LT(m.short_period.period_s, 8.0);
  EXPECT_GT(m.short_period.damping_ratio, 0.3);
  EXPECT_LT(m.short_period.damping_ratio, 0.8);
  EXPECT_GT(m.short_period.participation(StateIndex::kAlpha) + m.short_period.participation(StateIndex::kPitchRate), 0.9);
  // Phugoid: slow, lightly damped, V and theta.
  ASSERT_TRUE(m.phugoid.oscillatory);
  EXPECT_GT(m.phugoid.period_s, 60.0);
  EXPECT_LT(m.phugoid.period_s, 120.0);
  EXPECT_GT(m.phugoid.damping_ratio, 0.0);
  EXPECT_LT(m.phugoid.damping_ratio, 0.1);
  EXPECT_GT(m.phugoid.participation(StateIndex::kSpeed) + m.phugoid.participation(StateIndex::kPitch), 0.8);
  EXPECT_TRUE(std::isfinite(m.phugoid.time_to_half_s));
  // Against the classical approximations (issue 28):
  // * short period: the (alpha, q) block of A (Z_alpha, M_alpha, M_q with the
  //   speed and attitude frozen) gives omega_n and zeta within 5 %;
  // * phugoid: Lanchester's omega_n = sqrt(2) g / V (constant alpha, no drag,
  //   thrust or compressibility effects, no density gradient) within 15 %,
  //   the accuracy usually quoted for jet transports (here +9 %: the density
  //   gradient of the altitude state stiffens it, docs/validation.md).
  {
    const StateMatrix a = paper_point_a();
    const Eigen::EigenSolver<Eigen::Matrix2d> es(Eigen::Matrix2d(a.block<2, 2>(StateIndex::kAlpha, StateIndex::kAlpha)));
    const Complex l = es.eigenvalues()(0);
    EXPECT_NEAR(m.short_period.natural_frequency_rad_s, std::abs(l), 0.05 * std::abs(l));
    EXPECT_NEAR(m.short_period.damping_ratio, -l.real() / std::abs(l), 0.05 * -l.real() / std::abs(l));
    const double lanchester = std::sqrt(2.0) * units::kStandardGravity / 203.0;
    EXPECT_NEAR(m.phugoid.natural_frequency_rad_s, lanchester, 0.15 * lanchester);
    EXPECT_NEAR(m.phugoid.period_s, 2.0 * 3.14159265358979323846 / lanchester,
                0.15 * 2.0 * 3.14159265358979323846 / lanchester);
  }
  // Height mode: real, near zero, dominated by h; stable or unstable.
  ASSERT_EQ(m.height.eigenvalues.size(), 1u);
  EXPECT_EQ(m.height.eigenvalues[0].imag(), 0.0);
  EXPECT_LT(std::abs(m.height.eigenvalues[0].real()), 1e-3);
  EXPECT_GT(m.height.participation(StateIndex::kAltitude), 0.5);
  EXPECT_TRUE(std::isfinite(m.height.time_to_half_s) != std::isfinite(m.height.time_to_double_s));
  EXPECT_TRUE(std::isnan(m.height.period_s));
}

TEST(ModalAnalysis, ShortPeriodMatchesTheTwoByTwoApproximation) {
  // Classic short-period approximation: the (alpha, q) block of A.
  const StateMatrix a = paper_point_a();
  const Eigen::Matrix2d sp = a.block<2, 2>(StateIndex::kAlpha, StateIndex::kAlpha);
  const Eigen::EigenSolver<Eigen::Matrix2d> es(sp);
  const Complex l = es.eigenvalues()(0);
  const double wn = std::abs(l), zeta = -l.real() / wn;
  const ModalAnalysis m = analyze_modes(a);
  EXPECT_NEAR(m.short_period.natural_frequency_rad_s, wn, 0.05 * wn);
  EXPECT_NEAR(m.short_period.damping_ratio, zeta, 0.05 * zeta);
}

TEST(ModalAnalysis, IdentificationIsInvariantUnderStateScaling) {
  const StateMatrix a = paper_point_a();
  StateVectord d;
  d << 57.3, 57.3, 0.01, 57.3, 0.001;  // e.g. deg, deg/s, hm/s, deg, km
  const StateMatrix scaled = d.asDiagonal() * a * d.cwiseInverse().asDiagonal();
  const ModalAnalysis m0 = analyze_modes(a), m1 = analyze_modes(scaled);
  EXPECT_NEAR(m0.short_period.natural_frequency_rad_s, m1.short_period.natural_frequency_rad_s, 1e-9);
  EXPECT_NEAR(m0.phugoid.period_s, m1.phugoid.period_s, 1e-6);
  EXPECT_NEAR(m0.height.eigenvalues[0].real(), m1.height.eigenvalues[0].real(), 1e-12);
  EXPECT_LT((m0.participation - m1.participation).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(ModalAnalysis, SplitPhugoidIsReportedAsTwoRealRoots) {
  // Block-diagonal toy: a short-period pair in (alpha, q), two real roots in
  // (V, theta), and a slightly stable altitude root. Reordered eigenvalues
  // must not matter: the identification uses participation.
  StateMatrix a = StateMatrix::Zero();
  a.block<2, 2>(StateIndex::kAlpha, StateIndex::kAlpha) << -0.6, 1.0, -1.5, -0.6;
  a.block<2, 2>(StateIndex::kSpeed, StateIndex::kSpeed) << -0.05, -0.001, 0.01, -0.02;  // real roots
  a(StateIndex::kAltitude, StateIndex::kAltitude) = -2e-5;
  const ModalAnalysis m = analyze_modes(a);
  EXPECT_TRUE(m.short_period.oscillatory);
  EXPECT_FALSE(m.phugoid.oscillatory);
  ASSERT_EQ(m.phugoid.eigenvalues.size(), 2u);
  EXPECT_THAT(m.phugoid.note, ::testing::HasSubstr("split into two real roots"));
  EXPECT_TRUE(std::isnan(m.phugoid.period_s));
  // Both real roots stable: omega_n = sqrt(l1 l2) and zeta >= 1.
  EXPECT_GE(m.phugoid.damping_ratio, 1.0);
  EXPECT_TRUE(std::isfinite(m.phugoid.time_to_half_s));
  EXPECT_NEAR(m.height.eigenvalues[0].real(), -2e-5, 1e-15);
  EXPECT_THAT(m.height.note, ::testing::HasSubstr("stable"));
  const nlohmann::json j = m.to_json();
  EXPECT_TRUE(j["phugoid"]["period_s"].is_null());
  EXPECT_FALSE(j["phugoid"]["oscillatory"].get<bool>());
}

TEST(ModalAnalysis, PhugoidSplitIntoRootsOfOppositeSignIsReportedNotNull) {
  // speed/theta block [[-0.01, 0.02], [0.01, 0]]: roots l = (-0.01 +- sqrt(1e-4 + 8e-4)) / 2 =
  // 0.01, -0.02, so omega_n = sqrt(-l1 l2) = sqrt(2e-4), zeta = -(l1 + l2)/(2 omega_n)
  StateMatrix a = StateMatrix::Zero();
  a.block<2, 2>(StateIndex::kAlpha, StateIndex::kAlpha) << -0.6, 1.0, -1.5, -0.6;
  a.block<2, 2>(StateIndex::kSpeed, StateIndex::kSpeed) << -0.01, 0.02, 0.01, 0.0;
  a(StateIndex::kAltitude, StateIndex::kAltitude) = -2e-5;
  const ModalAnalysis m = analyze_modes(a);
  ASSERT_FALSE(m.phugoid.oscillatory);
  const double wn = std::sqrt(2e-4);
  EXPECT_NEAR(m.phugoid.natural_frequency_rad_s, wn, 1e-12);
  EXPECT_NEAR(m.phugoid.damping_ratio, 0.01 / (2.0 * wn), 1e-10);
  EXPECT_NEAR(m.phugoid.time_to_double_s, std::log(2.0) / 0.01, 1e-8);
  EXPECT_THAT(m.phugoid.note, ::testing::HasSubstr("opposite sign"));
  const nlohmann::json j = m.to_json();
  EXPECT_FALSE(j["phugoid"]["natural_frequency_rad_s"].is_null());
}

TEST(ModalAnalysis, OverdampedShortPeriodIsReportedHonestly) {
  StateMatrix a = StateMatrix::Zero();
  a.block<2, 2>(StateIndex::kAlpha, StateIndex::kAlpha) << -2.0, 1.0, 0.5, -3.0;  // real roots
  a.block<2, 2>(StateIndex::kSpeed, StateIndex::kSpeed) << -0.01, -9.8, 0.0006, 0.0;  // oscillatory
  a(StateIndex::kAltitude, StateIndex::kAltitude) = 3e-5;
  const ModalAnalysis m = analyze_modes(a);
  EXPECT_FALSE(m.short_period.oscillatory);
  EXPECT_TRUE(m.phugoid.oscillatory);
  EXPECT_THAT(m.short_period.note, ::testing::HasSubstr("overdamped"));
  EXPECT_TRUE(std::isfinite(m.height.time_to_double_s));
}

TEST(ModalAnalysis, RejectsNonFiniteMatrix) {
  StateMatrix a = StateMatrix::Identity();
  a(2, 3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(analyze_modes(a), InputError);
}

}  // namespace
}  // namespace aerolpv

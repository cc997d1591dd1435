// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/lti/hinf_norm.h"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "aerolpv/core/error.h"

namespace aerolpv::lti {
namespace {

using Complex = std::complex<double>;
using Eigen::MatrixXcd;
using Eigen::MatrixXd;

/// A random system with every pole's real part at most -margin.
StateSpace random_stable(int n, int m, int p, unsigned seed, bool with_d) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(0.05, 1.0);
  auto fill = [&](MatrixXd& x) {
    for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = normal(rng);
  };
  MatrixXd A(n, n), B(n, m), C(p, n), D = MatrixXd::Zero(p, m);
  fill(A);
  fill(B);
  fill(C);
  if (with_d) fill(D);
  const double max_re = Eigen::EigenSolver<MatrixXd>(A, false).eigenvalues().real().maxCoeff();
  A -= (max_re + uniform(rng)) * MatrixXd::Identity(n, n);
  return make_state_space(A, B, C, D);
}

/// sigma_max of G(j w) by an explicit inverse and sqrt(lambda_max(G^H G)):
/// a reference independent of the library's LU / SVD path.
double reference_sigma(const StateSpace& sys, double w) {
  const Eigen::Index n = sys.A.rows();
  const MatrixXcd resolvent =
      (Complex(0.0, w) * MatrixXcd::Identity(n, n) - sys.A.cast<Complex>()).inverse();
  const MatrixXcd G = sys.C.cast<Complex>() * resolvent * sys.B.cast<Complex>() +
                      sys.D.cast<Complex>();
  const Eigen::SelfAdjointEigenSolver<MatrixXcd> eig(G.adjoint() * G);
  return std::sqrt(std::max(0.0, eig.eigenvalues().maxCoeff()));
}

/// Dense log-spaced sweep, then golden-section refinement around the best sample.
double sweep_norm(const StateSpace& sys) {
  const std::vector<Pole> ps = poles(sys);
  const double lo = 1e-3 * std::max(ps.front().natural_frequency_rad_s, 1e-3);
  const double hi = 1e3 * std::max(ps.back().natural_frequency_rad_s, 1.0);
  const int count = 4000;
  std::vector<double> w(count);
  for (int i = 0; i < count; ++i) w[i] = lo * std::pow(hi / lo, double(i) / (count - 1));
  double best = std::max(reference_sigma(sys, 0.0), reference_sigma(sys, 1e12 * hi));
  int best_i = -1;
  for (int i = 0; i < count; ++i) {
    const double s = reference_sigma(sys, w[i]);
    if (s > best) best = s, best_i = i;
  }
  if (best_i <= 0 || best_i >= count - 1) return best;
  double a = w[best_i - 1], b = w[best_i + 1];
  const double r = (std::sqrt(5.0) - 1.0) / 2.0;
  double x1 = b - r * (b - a), x2 = a + r * (b - a);
  double f1 = reference_sigma(sys, x1), f2 = reference_sigma(sys, x2);
  for (int k = 0; k < 200 && b - a > 1e-15 * b; ++k) {
    if (f1 > f2) {
      b = x2, x2 = x1, f2 = f1, x1 = b - r * (b - a), f1 = reference_sigma(sys, x1);
    } else {
      a = x1, x1 = x2, f1 = f2, x2 = a + r * (b - a), f2 = reference_sigma(sys, x2);
    }
  }
  return std::max({best, f1, f2});
}

TEST(LtiHinfNorm, FirstOrderLagPeaksAtZeroFrequency) {
  for (const double a : {0.2, 1.0, 7.5}) {
    const HinfNormResult r = hinf_norm(transfer_function({1.0}, {1.0, a}, "u", "y"));
    EXPECT_TRUE(r.stable);
    EXPECT_TRUE(r.converged) << r.message;
    EXPECT_NEAR(r.norm, 1.0 / a, 2e-9 / a);
    EXPECT_EQ(r.peak_frequency_rad_s, 0.0);
  }
}

TEST(LtiHinfNorm, LightlyDampedSecondOrderResonancePeak) {
  const double wn = 3.0;
  for (const double zeta : {0.01, 0.1, 0.3, 0.6}) {
    const StateSpace sys =
        transfer_function({wn * wn}, {1.0, 2.0 * zeta * wn, wn * wn}, "u", "y");
    const HinfNormResult r = hinf_norm(sys);
    const double peak = 1.0 / (2.0 * zeta * std::sqrt(1.0 - zeta * zeta));
    const double peak_w = wn * std::sqrt(1.0 - 2.0 * zeta * zeta);
    EXPECT_TRUE(r.converged) << r.message;
    EXPECT_NEAR(r.norm, peak, 2e-9 * peak) << "zeta " << zeta;
    EXPECT_NEAR(r.peak_frequency_rad_s, peak_w, 1e-3 * peak_w) << "zeta " << zeta;
  }
}

TEST(LtiHinfNorm, FeedthroughPeakAtInfinity) {
  // (s + 1)/(s + 2): |G| rises from 1/2 to 1 as omega -> infinity.
  const HinfNormResult r = hinf_norm(transfer_function({1.0, 1.0}, {1.0, 2.0}, "u", "y"));
  EXPECT_TRUE(r.converged) << r.message;
  EXPECT_NEAR(r.norm, 1.0, 2e-9);
  EXPECT_TRUE(std::isinf(r.peak_frequency_rad_s));
  EXPECT_NEAR(max_singular_value(transfer_function({1.0, 1.0}, {1.0, 2.0}, "u", "y"),
                                 r.peak_frequency_rad_s),
              1.0, 1e-15);
}

TEST(LtiHinfNorm, FeedthroughWithInteriorPeak) {
  // 0.5 + 4/(s^2 + 0.4 s + 4): D != 0 and a resonance above sigma(D).
  const StateSpace sys = transfer_function({0.5, 0.2, 6.0}, {1.0, 0.4, 4.0}, "u", "y");
  const HinfNormResult r = hinf_norm(sys);
  const double ref = sweep_norm(sys);
  EXPECT_LE(ref, r.norm * (1.0 + 1e-9));
  EXPECT_NEAR(r.norm, ref, 1e-6 * ref);
}

TEST(LtiHinfNorm, RandomMimoSystemsMatchFrequencySweep) {
  struct Case {
    int n, m, p;
    unsigned seed;
    bool with_d;
  };
  const Case cases[] = {{1, 1, 1, 1, false}, {2, 1, 2, 2, true},   {3, 2, 2, 3, false},
                        {4, 2, 3, 4, true},  {6, 3, 2, 5, false},  {8, 2, 2, 6, true},
                        {10, 2, 2, 7, false}, {10, 2, 2, 8, true}, {10, 3, 3, 9, true}};
  for (const Case& c : cases) {
    const StateSpace sys = random_stable(c.n, c.m, c.p, c.seed, c.with_d);
    const HinfNormResult r = hinf_norm(sys);
    ASSERT_TRUE(r.stable);
    EXPECT_TRUE(r.converged) << r.message;
    const double ref = sweep_norm(sys);
    EXPECT_LE(ref, r.norm * (1.0 + 1e-9)) << "n " << c.n << " seed " << c.seed;
    EXPECT_NEAR(r.norm, ref, 1e-6 * ref) << "n " << c.n << " seed " << c.seed;
    // The reported peak frequency attains the norm.
    EXPECT_NEAR(reference_sigma(sys, r.peak_frequency_rad_s), r.norm, 1e-8 * r.norm);
  }
}

TEST(LtiHinfNorm, UnstableAndMarginalSystemsHaveInfiniteNorm) {
  for (const double a : {-1.0, 0.0}) {  // 1/(s - 1) and the integrator 1/s
    const HinfNormResult r = hinf_norm(transfer_function({1.0}, {1.0, a}, "u", "y"));
    EXPECT_FALSE(r.stable);
    EXPECT_TRUE(std::isinf(r.norm) && r.norm > 0.0);
    EXPECT_NE(r.message.find("unstable"), std::string::npos) << r.message;
  }
  EXPECT_FALSE(is_stable(transfer_function({1.0}, {1.0, 0.0}, "u", "y")));
  EXPECT_TRUE(is_stable(transfer_function({1.0}, {1.0, 0.5}, "u", "y")));
  EXPECT_FALSE(is_stable(transfer_function({1.0}, {1.0, 0.5}, "u", "y"), 0.6));
}

TEST(LtiHinfNorm, StaticGainAndZeroSystem) {
  MatrixXd D(1, 2);
  D << 3.0, 4.0;
  const HinfNormResult r = hinf_norm(static_gain(D));
  EXPECT_DOUBLE_EQ(r.norm, 5.0);
  EXPECT_EQ(r.peak_frequency_rad_s, 0.0);
  const StateSpace zero =
      make_state_space(-MatrixXd::Identity(2, 2), MatrixXd::Zero(2, 1), MatrixXd::Ones(1, 2),
                       MatrixXd::Zero(1, 1));
  EXPECT_EQ(hinf_norm(zero).norm, 0.0);
}

TEST(LtiHinfNorm, PolesDampingAndNaturalFrequency) {
  const double wn = 2.0, zeta = 0.3;
  MatrixXd A = MatrixXd::Zero(3, 3);  // an exact pole at the origin and wn, zeta
  A(1, 2) = 1.0;
  A(2, 1) = -wn * wn;
  A(2, 2) = -2.0 * zeta * wn;
  const std::vector<Pole> ps =
      poles(make_state_space(A, MatrixXd::Ones(3, 1), MatrixXd::Ones(1, 3), MatrixXd::Zero(1, 1)));
  ASSERT_EQ(ps.size(), 3u);
  EXPECT_EQ(ps[0].natural_frequency_rad_s, 0.0);  // the pole at the origin
  EXPECT_EQ(ps[0].damping, 1.0);
  for (int i = 1; i < 3; ++i) {
    EXPECT_NEAR(ps[i].natural_frequency_rad_s, wn, 1e-12);
    EXPECT_NEAR(ps[i].damping, zeta, 1e-12);
  }
  EXPECT_LT(ps[1].value.imag(), ps[2].value.imag());
}

TEST(LtiHinfNorm, FrequencyResponseMatchesExplicitResolvent) {
  const StateSpace sys = random_stable(5, 2, 3, 11, true);
  for (const double w : {0.0, 0.3, 2.0, 40.0}) {
    const Eigen::Index n = sys.A.rows();
    const MatrixXcd ref =
        sys.C * (Complex(0.0, w) * MatrixXcd::Identity(n, n) - sys.A.cast<Complex>()).inverse() *
            sys.B +
        sys.D.cast<Complex>();
    EXPECT_LT((frequency_response(sys, w) - ref).norm(), 1e-12 * ref.norm());
    EXPECT_NEAR(max_singular_value(sys, w), reference_sigma(sys, w), 1e-12 * ref.norm());
  }
  EXPECT_THROW(frequency_response(sys, std::nan("")), InputError);
}

TEST(LtiHinfNorm, RejectsBadOptions) {
  const StateSpace sys = transfer_function({1.0}, {1.0, 1.0}, "u", "y");
  HinfNormOptions options;
  options.relative_tolerance = 0.0;
  EXPECT_THROW(hinf_norm(sys, options), InputError);
  options = {};
  options.max_iterations = 0;
  EXPECT_THROW(hinf_norm(sys, options), InputError);
}

}  // namespace
}  // namespace aerolpv::lti

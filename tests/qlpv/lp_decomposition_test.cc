// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/qlpv/lp_decomposition.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "aerolpv/core/error.h"

namespace aerolpv {

// Readable statuses in gtest messages (found by ADL).
void PrintTo(LpStatus status, std::ostream* os) { *os << to_string(status); }

namespace {

using ::testing::HasSubstr;

double eq_tol(double F) { return 1e-9 * (1.0 + std::abs(F)); }

/// |sum f_i eta_i - F| computed here, independently of the library.
double residual(const Eigen::VectorXd& f, const Eigen::VectorXd& eta, double F) {
  long double s = 0.0L;
  for (Eigen::Index i = 0; i < f.size(); ++i) s += static_cast<long double>(f[i]) * eta[i];
  return static_cast<double>(std::abs(s - static_cast<long double>(F)));
}

/// The band constraints |f_i - f_eq,i| <= gamma |f_eq,i| + eps, to rounding.
void expect_in_band(const Eigen::VectorXd& f, const Eigen::VectorXd& f_eq, double gamma,
                    double eps) {
  for (Eigen::Index i = 0; i < f.size(); ++i) {
    const double bound = gamma * std::abs(f_eq[i]) + eps;
    EXPECT_LE(std::abs(f[i] - f_eq[i]), bound + 1e-12 * (std::abs(f_eq[i]) + std::abs(f[i]) + eps))
        << "component " << i;
  }
}

/// eps agreement, 1e-9 relative to the problem's own eps scale |r| / E (the
/// optimum for Gamma = 0, r = F - f_eq . eta, E = sum |eta_i|), plus a rounding
/// floor of 1e-15 |f_eq|_inf (eps is recomputed from f, whose entries are ~ f_eq).
double eps_tol(double eps_ref, const Eigen::VectorXd& f_eq, const Eigen::VectorXd& eta, double F) {
  const double r = F - f_eq.dot(eta);
  const double E = eta.cwiseAbs().sum();
  const double natural = E > 0.0 ? std::abs(r) / E : 0.0;  // eta = 0: degenerate, eps = 0 exactly
  return 1e-9 * (std::abs(eps_ref) + natural) + 1e-15 * f_eq.cwiseAbs().maxCoeff();
}

struct RandomCase {
  Eigen::VectorXd eta;
  Eigen::VectorXd f_eq;
  double F = 0.0;
  DecompositionPointOptions options;
};

/// Random per-point problems covering: |r| <= W (eps = 0), |r| > W, zero
/// components, Gamma = 0, and widely different scales.
RandomCase make_case(std::mt19937& rng, int kind) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> pos(0.0, 1.0);
  RandomCase c;
  const int n = 3;
  c.eta.resize(n);
  c.f_eq.resize(n);
  // Physical-like magnitudes: alpha ~ 0.05 rad, V ~ 30 m/s, h ~ 2000 m.
  const Eigen::Vector3d typical = (kind % 2 == 0) ? Eigen::Vector3d(0.05, 30.0, 2000.0)
                                                  : Eigen::Vector3d(1.0, 1.0, 1.0);
  for (int i = 0; i < n; ++i) {
    c.eta[i] = typical[i] * u(rng);
    c.f_eq[i] = u(rng) * 5.0 / typical[i];  // so f_eq,i * eta_i ~ O(1) for every i
  }
  if (kind % 5 == 1) c.eta[static_cast<Eigen::Index>(rng() % n)] = 0.0;  // a zero component
  if (kind % 7 == 3 && kind % 5 != 1) {  // two zero components (never all three)
    const auto keep = static_cast<Eigen::Index>(rng() % n);
    for (Eigen::Index i = 0; i < n; ++i) {
      if (i != keep) c.eta[i] = 0.0;
    }
  }
  c.options.gamma = (kind % 3 == 0) ? 0.0 : 0.3 * pos(rng);
  if (kind % 4 == 0) c.options.scales = typical;
  double W = 0.0;
  for (int i = 0; i < n; ++i) W += c.options.gamma * std::abs(c.f_eq[i]) * std::abs(c.eta[i]);
  const double base = c.f_eq.dot(c.eta);
  // Half the cases inside the band (|r| <= W: eps = 0), half outside.
  const double r = (kind % 2 == 0) ? W * u(rng) : (W + 3.0 * pos(rng) + 1e-3) * (u(rng) < 0 ? -1 : 1);
  c.F = base + r;
  return c;
}

// ------------------------------------------------------------------ closed form vs LP

/// Calls check(case, CLP's result) for 2000 random cases (make_case), each in a
/// SCOPED_TRACE naming it; CLP is forced (closed_form_when_unique off).
template <class Check>
void for_random_cases(unsigned seed, Check check) {
  std::mt19937 rng(seed);
  for (int k = 0; k < 2000; ++k) {
    const RandomCase c = make_case(rng, k);
    SCOPED_TRACE(::testing::Message() << "case " << k << " eta = " << c.eta.transpose()
                                      << " f_eq = " << c.f_eq.transpose() << " F = " << c.F
                                      << " gamma = " << c.options.gamma);
    DecompositionPointOptions clp_only = c.options;
    clp_only.closed_form_when_unique = false;
    check(c, decompose_point(c.eta, c.F, c.f_eq, clp_only));
  }
}

TEST(DecompositionClosedForm, MatchesLpAtManyRandomPoints) {
  int compared_f = 0;
  int zero_eps = 0;
  for_random_cases(20240611, [&](const RandomCase& c, const DecompositionPointResult& lp) {
    const DecompositionPointResult cf = decompose_point_closed_form(c.eta, c.F, c.f_eq, c.options);
    ASSERT_EQ(lp.status, LpStatus::Optimal) << lp.message;
    ASSERT_GT(lp.iterations, 0) << "CLP was not called: " << lp.message;
    ASSERT_EQ(cf.status, LpStatus::Optimal) << cf.message;
    EXPECT_NEAR(lp.eps, cf.eps, eps_tol(cf.eps, c.f_eq, c.eta, c.F));
    EXPECT_GE(lp.eps, 0.0);
    EXPECT_LE(residual(lp.f, c.eta, c.F), eq_tol(c.F));
    EXPECT_LE(residual(cf.f, c.eta, c.F), eq_tol(c.F));
    EXPECT_LE(lp.equality_residual, eq_tol(c.F));
    expect_in_band(lp.f, c.f_eq, c.options.gamma, lp.eps);
    expect_in_band(cf.f, c.f_eq, c.options.gamma, cf.eps);
    // Components with eta_i = 0 are held at f_eq by both.
    for (Eigen::Index i = 0; i < c.eta.size(); ++i) {
      if (c.eta[i] == 0.0) {
        EXPECT_EQ(lp.f[i], c.f_eq[i]);
        EXPECT_EQ(cf.f[i], c.f_eq[i]);
      }
    }
    // When eps* > 0 the optimum is unique: compare f too.
    if (cf.eps > 1e-6) {
      ++compared_f;
      for (Eigen::Index i = 0; i < c.eta.size(); ++i) {
        EXPECT_NEAR(lp.f[i], cf.f[i], 1e-8 * (std::abs(cf.f[i]) + std::abs(c.f_eq[i]) + cf.eps));
      }
    }
    if (cf.eps == 0.0) ++zero_eps;
  });
  // The generator covers both regimes.
  EXPECT_GT(compared_f, 500);
  EXPECT_GT(zero_eps, 500);
}

// decompose_point() takes the closed form exactly where the optimum is unique
// and then returns what CLP returns, to the LP's tolerance.
TEST(DecompositionPoint, ClosedFormWhereUniqueEqualsClp) {
  int closed = 0;
  int clp = 0;
  for_random_cases(20261217, [&](const RandomCase& c, const DecompositionPointResult& lp) {
    const DecompositionPointResult fast = decompose_point(c.eta, c.F, c.f_eq, c.options);
    ASSERT_EQ(fast.status, lp.status) << fast.message;
    EXPECT_NEAR(fast.eps, lp.eps, eps_tol(lp.eps, c.f_eq, c.eta, c.F));
    EXPECT_LE(residual(fast.f, c.eta, c.F), eq_tol(c.F));
    expect_in_band(fast.f, c.f_eq, c.options.gamma, fast.eps);
    // The same test as the solver's, computed here: W = sum gamma |f_eq,i| |eta_i|.
    const double r = c.F - c.f_eq.dot(c.eta);
    double W = 0.0;
    for (Eigen::Index i = 0; i < c.eta.size(); ++i) W += c.options.gamma * std::abs(c.f_eq[i] * c.eta[i]);
    const bool unique = W == 0.0 || std::abs(r) - W > 1e-6 * (std::abs(r) + W);
    if (unique) {
      ++closed;
      EXPECT_EQ(fast.iterations, 0);
      EXPECT_THAT(fast.message, HasSubstr("closed form"));
      for (Eigen::Index i = 0; i < c.eta.size(); ++i) {
        EXPECT_NEAR(fast.f[i], lp.f[i], 1e-8 * (std::abs(lp.f[i]) + std::abs(c.f_eq[i]) + lp.eps));
      }
    } else {
      ++clp;
      EXPECT_EQ(fast.f, lp.f);  // the same CLP solve
      EXPECT_EQ(fast.iterations, lp.iterations);
    }
  });
  EXPECT_GT(closed, 500);
  EXPECT_GT(clp, 500);
}

TEST(DecompositionClosedForm, EpsIsZeroInsideTheBand) {
  const Eigen::Vector3d eta(0.1, -2.0, 0.5);
  const Eigen::Vector3d f_eq(3.0, 1.0, -4.0);
  DecompositionPointOptions options;
  options.gamma = 0.2;
  // W = 0.2 * (0.3 + 2.0 + 2.0) = 0.86; take r = 0.5 and r = -0.86 (the edge).
  for (double r : {0.5, -0.86, 0.0}) {
    const double F = f_eq.dot(eta) + r;
    const auto lp = decompose_point(eta, F, f_eq, options);
    const auto cf = decompose_point_closed_form(eta, F, f_eq, options);
    ASSERT_EQ(lp.status, LpStatus::Optimal);
    EXPECT_NEAR(cf.eps, 0.0, 1e-15);
    EXPECT_NEAR(lp.eps, 0.0, 1e-12);
    EXPECT_LE(residual(lp.f, eta, F), eq_tol(F));
    EXPECT_LE(residual(cf.f, eta, F), eq_tol(F));
    expect_in_band(lp.f, f_eq, options.gamma, 0.0);
  }
  // r = 0: the closed form returns f_eq itself.
  const auto cf0 = decompose_point_closed_form(eta, f_eq.dot(eta), f_eq, options);
  EXPECT_LT((cf0.f - f_eq).norm(), 1e-14);
}

TEST(DecompositionClosedForm, HandComputedOutsideTheBand) {
  // eta = (1, -1), f_eq = (1, 1), gamma = 0: r = F - 0 = 4, W = 0, E = 2 -> eps = 2,
  // f = (1 + 2, 1 - 2) = (3, -1): 3 * 1 + (-1) * (-1) = 4.
  const Eigen::Vector2d eta(1.0, -1.0);
  const Eigen::Vector2d f_eq(1.0, 1.0);
  DecompositionPointOptions options;
  options.gamma = 0.0;
  for (const auto& result :
       {decompose_point(eta, 4.0, f_eq, options), decompose_point_closed_form(eta, 4.0, f_eq, options)}) {
    ASSERT_EQ(result.status, LpStatus::Optimal) << result.message;
    EXPECT_NEAR(result.eps, 2.0, 1e-12);
    EXPECT_NEAR(result.f[0], 3.0, 1e-12);
    EXPECT_NEAR(result.f[1], -1.0, 1e-12);
  }
}

// ------------------------------------------------------------------ special points

TEST(DecompositionPoint, GammaZeroPutsAllTheSlackInEps) {
  const Eigen::Vector3d eta(0.02, 10.0, -300.0);
  const Eigen::Vector3d f_eq(2.0, 0.01, 1e-4);
  DecompositionPointOptions options;
  options.gamma = 0.0;
  const double F = f_eq.dot(eta) + 0.7;
  const auto lp = decompose_point(eta, F, f_eq, options);
  const auto cf = decompose_point_closed_form(eta, F, f_eq, options);
  ASSERT_EQ(lp.status, LpStatus::Optimal);
  EXPECT_NEAR(cf.eps, 0.7 / eta.cwiseAbs().sum(), 1e-15);
  EXPECT_NEAR(lp.eps, cf.eps, 1e-9 * cf.eps);
  // Every component moves by exactly eps (all at their bounds).
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(std::abs(lp.f[i] - f_eq[i]), lp.eps, 1e-9 * lp.eps);
  EXPECT_LE(residual(lp.f, eta, F), eq_tol(F));
}

TEST(DecompositionPoint, ZeroComponentsAreHeldAtReference) {
  const Eigen::Vector3d eta(0.0, 5.0, 0.0);
  const Eigen::Vector3d f_eq(1.0, 2.0, 3.0);
  DecompositionPointOptions options;
  options.gamma = 0.1;
  const double F = 13.0;  // r = 13 - 10 = 3, W = 1.0, E = 5 -> eps = 0.4
  const auto lp = decompose_point(eta, F, f_eq, options);
  ASSERT_EQ(lp.status, LpStatus::Optimal);
  EXPECT_EQ(lp.f[0], 1.0);
  EXPECT_EQ(lp.f[2], 3.0);
  EXPECT_NEAR(lp.f[1], 2.6, 1e-12);
  EXPECT_NEAR(lp.eps, 0.4, 1e-12);
  EXPECT_LE(lp.equality_residual, eq_tol(F));
}

TEST(DecompositionPoint, NearZeroComponentKeepsEqualityExact) {
  // eta_0 is below degenerate_tol (scaled): held at f_eq, its contribution moved to the rhs.
  const Eigen::Vector3d eta(1e-14, 2.0, -1.0);
  const Eigen::Vector3d f_eq(1e6, 1.0, 1.0);
  DecompositionPointOptions options;
  const double F = 3.0;
  const auto lp = decompose_point(eta, F, f_eq, options);
  const auto cf = decompose_point_closed_form(eta, F, f_eq, options);
  ASSERT_EQ(lp.status, LpStatus::Optimal);
  EXPECT_EQ(lp.f[0], 1e6);
  EXPECT_EQ(cf.f[0], 1e6);
  EXPECT_LE(residual(lp.f, eta, F), eq_tol(F));
  EXPECT_NEAR(lp.eps, cf.eps, 1e-12);
}

TEST(DecompositionPoint, TrimPointIsDegenerate) {
  const Eigen::Vector3d f_eq(-4.0, 0.02, 3e-5);
  DecompositionPointOptions options;
  options.scales = Eigen::Vector3d(0.05, 30.0, 2000.0);
  for (const auto& result : {decompose_point(Eigen::Vector3d::Zero(), 0.0, f_eq, options),
                             decompose_point_closed_form(Eigen::Vector3d::Zero(), 0.0, f_eq, options)}) {
    EXPECT_EQ(result.status, LpStatus::Degenerate);
    EXPECT_TRUE(is_solution(result.status));
    EXPECT_EQ(result.eps, 0.0);
    EXPECT_EQ(result.f, Eigen::VectorXd(f_eq));
    EXPECT_EQ(result.equality_residual, 0.0);
    EXPECT_EQ(result.iterations, 0);
    EXPECT_THAT(result.message, HasSubstr("degenerate_tol"));
  }
  // Numerically zero (scaled) with a consistent F: still degenerate.
  const Eigen::Vector3d tiny(1e-15, 1e-12, 1e-10);
  const auto result = decompose_point(tiny, f_eq.dot(tiny), f_eq, options);
  EXPECT_EQ(result.status, LpStatus::Degenerate);
  EXPECT_EQ(result.f, Eigen::VectorXd(f_eq));
  EXPECT_LE(result.equality_residual, eq_tol(0.0));
}

TEST(DecompositionPoint, ZeroEtaWithNonzeroFIsInfeasible) {
  const Eigen::Vector3d f_eq(1.0, 2.0, 3.0);
  const auto result = decompose_point(Eigen::Vector3d::Zero(), 0.5, f_eq);
  EXPECT_EQ(result.status, LpStatus::Infeasible);
  EXPECT_FALSE(is_solution(result.status));
  EXPECT_TRUE(std::isinf(result.eps));
  EXPECT_THAT(result.message, HasSubstr("F(0) = 0"));
  EXPECT_EQ(result.f, Eigen::VectorXd(f_eq));
}

TEST(DecompositionPoint, WidelyDifferentScales) {
  // eta ~ [0.05 rad, 30 m/s, 2000 m], f_eq ~ partial derivatives of a lift-like F.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Vector3d typical(0.05, 30.0, 2000.0);
  const Eigen::Vector3d f_eq(5.3e4, 1.1e2, -0.37);
  for (int k = 0; k < 600; ++k) {
    const Eigen::Vector3d eta = typical.cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
    // F = linear part + a curvature term (as for a smooth F with F(0) = 0).
    const double F = f_eq.dot(eta) + 2e4 * eta[0] * eta[0] + 40.0 * eta[0] * eta[1] +
                     1e-5 * eta[2] * eta[2] * (k % 3 == 0 ? 10.0 : 1.0);
    DecompositionPointOptions scaled;
    scaled.gamma = 0.05;
    scaled.scales = typical;
    DecompositionPointOptions unscaled = scaled;
    unscaled.scales.resize(0);
    const auto cf = decompose_point_closed_form(eta, F, f_eq, scaled);
    const auto lp_s = decompose_point(eta, F, f_eq, scaled);
    const auto lp_u = decompose_point(eta, F, f_eq, unscaled);
    ASSERT_EQ(lp_s.status, LpStatus::Optimal) << lp_s.message;
    ASSERT_EQ(lp_u.status, LpStatus::Optimal) << lp_u.message;
    const double tol = eps_tol(cf.eps, f_eq, eta, F);
    EXPECT_NEAR(lp_s.eps, cf.eps, tol) << "k = " << k;
    EXPECT_NEAR(lp_u.eps, cf.eps, tol) << "k = " << k;  // scaling changes numerics, not the problem
    EXPECT_LE(residual(lp_s.f, eta, F), eq_tol(F));
    EXPECT_LE(residual(lp_u.f, eta, F), eq_tol(F));
    expect_in_band(lp_s.f, f_eq, scaled.gamma, lp_s.eps);
  }
}

// ------------------------------------------------------------------ options and reports

TEST(DecompositionOptions, NegativeGammaThrowsNamingGamma) {
  DecompositionPointOptions options;
  options.gamma = -0.1;
  try {
    options.Validate();
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("gamma"));
    EXPECT_THAT(e.what(), HasSubstr("-0.1"));
  }
  EXPECT_THROW(decompose_point(Eigen::Vector2d(1, 1), 1.0, Eigen::Vector2d(1, 1), options),
               InputError);
  EXPECT_THROW(decompose_point_closed_form(Eigen::Vector2d(1, 1), 1.0, Eigen::Vector2d(1, 1), options),
               InputError);
  GridDecompositionOptions grid;
  grid.gamma = -1.0;
  EXPECT_THROW(grid.Validate(), InputError);
}

TEST(DecompositionOptions, OtherInvalidInputThrows) {
  const Eigen::Vector2d v(1.0, 2.0);
  DecompositionPointOptions options;
  options.degenerate_tol = -1.0;
  EXPECT_THROW(options.Validate(), InputError);
  options = {};
  options.scales = Eigen::Vector2d(1.0, 0.0);
  try {
    options.Validate();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("scales[1]"));
  }
  options.scales = Eigen::Vector3d(1.0, 1.0, 1.0);  // wrong size
  EXPECT_THROW(decompose_point(v, 1.0, v, options), InputError);
  EXPECT_THROW(decompose_point(v, 1.0, Eigen::Vector3d(1, 1, 1)), InputError);
  EXPECT_THROW(decompose_point(v, std::nan(""), v), InputError);
  EXPECT_THROW(decompose_point(Eigen::VectorXd(), 1.0, Eigen::VectorXd()), InputError);
  GridDecompositionOptions grid;
  grid.lambda = -1e-3;
  try {
    grid.Validate();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("lambda"));
  }
}

TEST(DecompositionPoint, ReportsAndJson) {
  const auto result = decompose_point(Eigen::Vector2d(1.0, 2.0), 10.0, Eigen::Vector2d(1.0, 1.0));
  ASSERT_EQ(result.status, LpStatus::Optimal);
  EXPECT_THAT(result.BriefReport(), HasSubstr("Optimal"));
  EXPECT_THAT(result.FullReport(), HasSubstr("eps"));
  const nlohmann::json j = result.to_json();
  EXPECT_EQ(j.at("status"), "Optimal");
  EXPECT_EQ(j.at("f").size(), 2U);
  EXPECT_NEAR(j.at("eps").get<double>(), result.eps, 0.0);
  const auto infeasible = decompose_point(Eigen::Vector2d::Zero(), 1.0, Eigen::Vector2d(1.0, 1.0));
  EXPECT_TRUE(infeasible.to_json().at("eps").is_null());
  EXPECT_EQ(to_string(LpStatus::IterationLimit), "IterationLimit");
}

// ------------------------------------------------------------------ global grid LP

/// A lift-like row g(alpha, V, h) = 0.5 rho(h) V^2 (0.2 + 5.5 alpha + 2 alpha^2), with
/// F(eta) = g(z_eq + eta) - g(z_eq) and f_eq = grad g(z_eq).
struct LiftRow {
  Eigen::Vector3d z_eq{0.05, 200.0, 6000.0};
  static double g(const Eigen::Vector3d& z) {
    const double rho = 1.225 * std::exp(-z[2] / 9000.0);
    return 0.5 * rho * z[1] * z[1] * (0.2 + 5.5 * z[0] + 2.0 * z[0] * z[0]);
  }
  Eigen::Vector3d gradient() const {
    const double rho = 1.225 * std::exp(-z_eq[2] / 9000.0);
    const double cl = 0.2 + 5.5 * z_eq[0] + 2.0 * z_eq[0] * z_eq[0];
    const double q = 0.5 * rho * z_eq[1] * z_eq[1];
    return {q * (5.5 + 4.0 * z_eq[0]), rho * z_eq[1] * cl, -q * cl / 9000.0};
  }
};

/// A tensor grid around z_eq (through z_eq, so it has a degenerate point and
/// planes of zero components).
GridDecompositionProblem make_grid(int na, int nv, int nh) {
  const LiftRow row;
  GridDecompositionProblem problem;
  const int P = na * nv * nh;
  problem.eta.resize(P, 3);
  problem.F.resize(P);
  problem.f_eq = row.gradient().transpose();
  auto axis = [](double lo, double hi, int m, int k) {
    return m == 1 ? 0.5 * (lo + hi) : lo + (hi - lo) * k / (m - 1);
  };
  int p = 0;
  for (int kh = 0; kh < nh; ++kh) {
    for (int kv = 0; kv < nv; ++kv) {
      for (int ka = 0; ka < na; ++ka, ++p) {
        const Eigen::Vector3d z(axis(-0.05, 0.15, na, ka), axis(150.0, 250.0, nv, kv),
                                axis(3000.0, 9000.0, nh, kh));
        problem.eta.row(p) = (z - row.z_eq).transpose();
        problem.F[p] = LiftRow::g(z) - LiftRow::g(row.z_eq);
      }
    }
  }
  problem.neighbours = grid_neighbours({na, nv, nh});
  return problem;
}

const Eigen::Vector3d kScales(0.05, 30.0, 2000.0);

TEST(DecompositionGrid, NeighboursOfTensorGrid) {
  const auto pairs = grid_neighbours({3, 4, 2});
  EXPECT_EQ(pairs.size(), static_cast<std::size_t>(2 * 4 * 2 + 3 * 3 * 2 + 3 * 4 * 1));
  for (const auto& [p, q] : pairs) {
    EXPECT_LT(p, q);
    EXPECT_TRUE(q - p == 1 || q - p == 3 || q - p == 12);
  }
  EXPECT_TRUE(grid_neighbours({1}).empty());
  EXPECT_THROW(grid_neighbours({3, 0}), InputError);
}

TEST(DecompositionGlobal, LambdaZeroEqualsPerPointOptima) {
  const GridDecompositionProblem problem = make_grid(5, 5, 5);  // through z_eq
  GridDecompositionOptions options;
  options.lambda = 0.0;
  options.gamma = 0.1;
  options.scales = kScales;
  const GridDecompositionSummary global = decompose_grid_global(problem, options);
  ASSERT_EQ(global.status, LpStatus::Optimal) << global.FullReport();
  EXPECT_EQ(global.num_degenerate_points, 1);

  DecompositionPointOptions point;
  point.gamma = options.gamma;
  point.scales = kScales;
  double sum_eps = 0.0;
  double per_point_tv_f_rows = 0.0;
  Eigen::MatrixXd f_per_point(problem.eta.rows(), 3);
  for (Eigen::Index p = 0; p < problem.eta.rows(); ++p) {
    const Eigen::VectorXd eta = problem.eta.row(p).transpose();
    const Eigen::VectorXd f_eq = problem.f_eq.row(0).transpose();
    const auto r = decompose_point(eta, problem.F[p], f_eq, point);
    ASSERT_TRUE(is_solution(r.status)) << r.message;
    EXPECT_EQ(r.status == LpStatus::Degenerate, global.degenerate[static_cast<std::size_t>(p)]);
    const double tol = eps_tol(r.eps, f_eq, eta, problem.F[p]);
    EXPECT_NEAR(global.eps[p], r.eps, tol) << "point " << p;
    EXPECT_LE(global.equality_residual[p], eq_tol(problem.F[p]));
    EXPECT_LE(residual(global.f.row(p).transpose(), eta, problem.F[p]), eq_tol(problem.F[p]));
    sum_eps += r.eps;
    f_per_point.row(p) = r.f.transpose();
  }
  per_point_tv_f_rows = total_variation(f_per_point, problem.neighbours);
  EXPECT_NEAR(global.sum_eps, sum_eps, 1e-9 * sum_eps);
  EXPECT_NEAR(global.objective, global.sum_eps, 0.0);
  EXPECT_GT(sum_eps, 0.0);  // the row is nonlinear: some slack is needed
  EXPECT_GT(per_point_tv_f_rows, 0.0);
}

TEST(DecompositionGlobal, SmoothingDoesNotIncreaseTotalVariation) {
  const GridDecompositionProblem problem = make_grid(6, 5, 5);
  GridDecompositionOptions options;
  options.gamma = 0.1;
  options.scales = kScales;
  options.lambda = 0.0;
  const auto base = decompose_grid_global(problem, options);
  ASSERT_EQ(base.status, LpStatus::Optimal) << base.message;
  double previous_tv = base.total_variation;
  double previous_sum_eps = base.sum_eps;
  for (double lambda : {1e-4, 1e-2, 1.0, 100.0}) {
    options.lambda = lambda;
    const auto smooth = decompose_grid_global(problem, options);
    SCOPED_TRACE(smooth.FullReport());
    ASSERT_EQ(smooth.status, LpStatus::Optimal) << smooth.message;
    EXPECT_LE(smooth.total_variation, base.total_variation * (1.0 + 1e-9));
    // Parametric LP: TV is non-increasing and sum eps non-decreasing in lambda.
    // (to 1e-7: between two lambda > 0 runs both sides carry CLP's tolerances)
    EXPECT_LE(smooth.total_variation, previous_tv * (1.0 + 1e-7));
    EXPECT_GE(smooth.sum_eps, previous_sum_eps * (1.0 - 1e-7));
    EXPECT_GE(smooth.sum_eps, base.sum_eps * (1.0 - 1e-9));
    EXPECT_LE(smooth.max_equality_residual, 1e-9);
    for (Eigen::Index p = 0; p < problem.eta.rows(); ++p) {
      EXPECT_LE(smooth.equality_residual[p], eq_tol(problem.F[p]));
      expect_in_band(smooth.f.row(p).transpose(), problem.f_eq.row(0).transpose(), options.gamma,
                     smooth.eps[p]);
    }
    EXPECT_NEAR(smooth.objective, smooth.sum_eps + lambda * smooth.total_variation,
                1e-12 * smooth.objective);
    previous_tv = smooth.total_variation;
    previous_sum_eps = smooth.sum_eps;
  }
  // A tiny lambda keeps the per-point optimum of sum eps (exact penalty) and is
  // strictly smoother than an arbitrary per-point vertex.
  options.lambda = 1e-8;
  const auto tiny = decompose_grid_global(problem, options);
  ASSERT_EQ(tiny.status, LpStatus::Optimal) << tiny.message;
  EXPECT_NEAR(tiny.sum_eps, base.sum_eps, 1e-7 * base.sum_eps);
  EXPECT_LT(tiny.total_variation, base.total_variation);
}

TEST(DecompositionGlobal, PerPointReferenceValuesAndReports) {
  GridDecompositionProblem problem = make_grid(4, 3, 3);
  // Per-point f_eq (P x n): each point's own gradient-like reference.
  const Eigen::MatrixXd common = problem.f_eq;  // (replicate into itself would alias)
  problem.f_eq = common.replicate(problem.eta.rows(), 1);
  for (Eigen::Index p = 0; p < problem.f_eq.rows(); ++p) {
    problem.f_eq(p, 0) *= 1.0 + 0.01 * static_cast<double>(p);
  }
  GridDecompositionOptions options;
  options.scales = kScales;
  const auto summary = decompose_grid_global(problem, options);
  ASSERT_EQ(summary.status, LpStatus::Optimal) << summary.message;
  EXPECT_EQ(summary.num_points, 36);
  EXPECT_GT(summary.iterations, 0);
  EXPECT_THAT(summary.BriefReport(), HasSubstr("Optimal"));
  EXPECT_THAT(summary.FullReport(), HasSubstr("total variation"));
  const nlohmann::json j = summary.to_json();
  EXPECT_EQ(j.at("eps").size(), 36U);
  EXPECT_EQ(j.at("f").size(), 36U);
  EXPECT_EQ(j.at("f").at(0).size(), 3U);
  EXPECT_EQ(j.at("status"), "Optimal");
  for (Eigen::Index p = 0; p < problem.eta.rows(); ++p) {
    EXPECT_LE(summary.equality_residual[p], eq_tol(problem.F[p]));
  }
}

TEST(DecompositionGlobal, InconsistentDegeneratePointIsInfeasible) {
  GridDecompositionProblem problem = make_grid(3, 3, 3);  // the centre point is z_eq
  problem.F[13] = 1.0;
  const auto summary = decompose_grid_global(problem);
  EXPECT_EQ(summary.status, LpStatus::Infeasible);
  EXPECT_THAT(summary.message, HasSubstr("13"));
}

TEST(DecompositionGlobal, InvalidInputThrows) {
  GridDecompositionProblem problem = make_grid(3, 2, 2);
  GridDecompositionProblem bad = problem;
  bad.neighbours.emplace_back(0, 99);
  try {
    decompose_grid_global(bad);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("neighbours"));
  }
  bad = problem;
  bad.F.resize(3);
  EXPECT_THROW(decompose_grid_global(bad), InputError);
  bad = problem;
  bad.f_eq.resize(2, 3);
  EXPECT_THROW(decompose_grid_global(bad), InputError);
  bad = problem;
  bad.eta(1, 1) = std::nan("");
  EXPECT_THROW(decompose_grid_global(bad), InputError);
}

TEST(DecompositionGlobal, ThousandsOfPoints) {
  const GridDecompositionProblem problem = make_grid(15, 12, 12);  // 2160 points
  GridDecompositionOptions options;
  options.scales = kScales;
  options.lambda = 1e-3;
  const auto summary = decompose_grid_global(problem, options);
  SCOPED_TRACE(summary.FullReport());
  ASSERT_EQ(summary.status, LpStatus::Optimal) << summary.message;
  EXPECT_EQ(summary.num_points, 2160);
  EXPECT_EQ(summary.num_rows, 2160 * 7 + static_cast<int>(problem.neighbours.size()) * 3);
  for (Eigen::Index p = 0; p < problem.eta.rows(); ++p) {
    EXPECT_LE(summary.equality_residual[p], eq_tol(problem.F[p]));
  }
  // Smoothing pays: far smoother than the decoupled optimum.
  options.lambda = 0.0;
  const auto decoupled = decompose_grid_global(problem, options);
  ASSERT_EQ(decoupled.status, LpStatus::Optimal) << decoupled.message;
  EXPECT_LT(summary.total_variation, 0.1 * decoupled.total_variation);
  EXPECT_GE(summary.sum_eps, decoupled.sum_eps * (1.0 - 1e-9));
}

// ------------------------------------------------------------------ property

RC_GTEST_PROP(LpDecompositionProperty, EqualityAlwaysHolds, ()) {
  const int n = *rc::gen::inRange(1, 6);
  const bool use_scales = *rc::gen::arbitrary<bool>();
  Eigen::VectorXd eta(n);
  Eigen::VectorXd f_eq(n);
  Eigen::VectorXd scales(n);
  for (int i = 0; i < n; ++i) {
    const double s = std::pow(10.0, *rc::gen::inRange(-3, 4));
    scales[i] = s;
    const bool zero = *rc::gen::inRange(0, 4) == 0;
    eta[i] = zero ? 0.0 : s * *rc::gen::inRange(-1000000, 1000001) / 1e6;
    f_eq[i] = *rc::gen::inRange(-1000000, 1000001) / 1e5 / s;
  }
  const double F = *rc::gen::inRange(-1000000, 1000001) / 1e3;
  DecompositionPointOptions options;
  options.gamma = *rc::gen::inRange(0, 101) / 100.0;
  if (use_scales) options.scales = scales;
  const auto result = decompose_point(eta, F, f_eq, options);
  if (eta.isZero(0.0)) {
    RC_ASSERT(result.status == (F == 0.0 ? LpStatus::Degenerate : LpStatus::Infeasible));
    return;
  }
  RC_ASSERT(result.status == LpStatus::Optimal);
  RC_ASSERT(residual(result.f, eta, F) <= eq_tol(F));
  RC_ASSERT(result.equality_residual <= eq_tol(F));
  RC_ASSERT(result.eps >= 0.0);
  const auto cf = decompose_point_closed_form(eta, F, f_eq, options);
  RC_ASSERT(residual(cf.f, eta, F) <= eq_tol(F));
  RC_ASSERT(std::abs(result.eps - cf.eps) <= eps_tol(cf.eps, f_eq, eta, F) + 1e-300);
}

}  // namespace
}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
// Benchmarks of the Function Substitution decomposition LPs
// (aerolpv/qlpv/lp_decomposition.h): one per-point LP (decompose_point: the
// closed form where the optimum is unique, else CLP; and CLP at every point)
// against the closed form, and the global grid LP on a 10 x 10 x 10 grid
// (1000 points).

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "aerolpv/qlpv/lp_decomposition.h"

namespace {

using aerolpv::DecompositionPointOptions;
using aerolpv::GridDecompositionOptions;
using aerolpv::GridDecompositionProblem;

const Eigen::Vector3d kZeq(0.05, 200.0, 6000.0);  // alpha [rad], V [m/s], h [m]
const Eigen::Vector3d kScales(0.05, 30.0, 2000.0);

/// A lift-like row g(alpha, V, h) = 0.5 rho(h) V^2 (0.2 + 5.5 alpha + 2 alpha^2).
double lift(const Eigen::Vector3d& z) {
  const double rho = 1.225 * std::exp(-z[2] / 9000.0);
  return 0.5 * rho * z[1] * z[1] * (0.2 + 5.5 * z[0] + 2.0 * z[0] * z[0]);
}

Eigen::Vector3d lift_gradient(const Eigen::Vector3d& z) {
  const double rho = 1.225 * std::exp(-z[2] / 9000.0);
  const double cl = 0.2 + 5.5 * z[0] + 2.0 * z[0] * z[0];
  const double q = 0.5 * rho * z[1] * z[1];
  return {q * (5.5 + 4.0 * z[0]), rho * z[1] * cl, -q * cl / 9000.0};
}

struct PointCase {
  Eigen::VectorXd eta;
  double F;
};

std::vector<PointCase> make_points(int count) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<PointCase> cases;
  for (int k = 0; k < count; ++k) {
    const Eigen::Vector3d eta = kScales.cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
    cases.push_back({eta, lift(kZeq + eta) - lift(kZeq)});
  }
  return cases;
}

GridDecompositionProblem make_grid(int m) {
  GridDecompositionProblem problem;
  const int P = m * m * m;
  problem.eta.resize(P, 3);
  problem.F.resize(P);
  problem.f_eq = lift_gradient(kZeq).transpose();
  auto axis = [m](double lo, double hi, int k) { return lo + (hi - lo) * k / (m - 1); };
  int p = 0;
  for (int kh = 0; kh < m; ++kh) {
    for (int kv = 0; kv < m; ++kv) {
      for (int ka = 0; ka < m; ++ka, ++p) {
        const Eigen::Vector3d z(axis(-0.05, 0.15, ka), axis(150.0, 250.0, kv),
                                axis(3000.0, 9000.0, kh));
        problem.eta.row(p) = (z - kZeq).transpose();
        problem.F[p] = lift(z) - lift(kZeq);
      }
    }
  }
  problem.neighbours = aerolpv::grid_neighbours({m, m, m});
  return problem;
}

/// Solves the 256 points in turn with `solve(eta, F, f_eq, options)`.
template <class Solve>
void solve_points(benchmark::State& state, bool closed_form_when_unique, Solve solve) {
  const auto cases = make_points(256);
  const Eigen::VectorXd f_eq = lift_gradient(kZeq);
  DecompositionPointOptions options;
  options.scales = kScales;
  options.closed_form_when_unique = closed_form_when_unique;
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& c = cases[k++ % cases.size()];
    auto result = solve(c.eta, c.F, f_eq, options);
    benchmark::DoNotOptimize(result.eps);
  }
}

void BM_DecomposePointLp(benchmark::State& state) { solve_points(state, true, aerolpv::decompose_point); }
BENCHMARK(BM_DecomposePointLp);

/// The same points with CLP at every one (closed_form_when_unique off).
void BM_DecomposePointClp(benchmark::State& state) { solve_points(state, false, aerolpv::decompose_point); }
BENCHMARK(BM_DecomposePointClp);

void BM_DecomposePointClosedForm(benchmark::State& state) {
  solve_points(state, true, aerolpv::decompose_point_closed_form);
}
BENCHMARK(BM_DecomposePointClosedForm);

/// Global LP on 1000 points; the argument is lambda * 1e6 (0 = decoupled).
void BM_DecomposeGridGlobal1000(benchmark::State& state) {
  const GridDecompositionProblem problem = make_grid(10);
  GridDecompositionOptions options;
  options.scales = kScales;
  options.lambda = static_cast<double>(state.range(0)) * 1e-6;
  int iterations = 0;
  for (auto _ : state) {
    auto summary = aerolpv::decompose_grid_global(problem, options);
    iterations = summary.iterations;
    benchmark::DoNotOptimize(summary.objective);
  }
  state.counters["simplex_iterations"] = iterations;
}
BENCHMARK(BM_DecomposeGridGlobal1000)
    ->Arg(0)
    ->Arg(1)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace

// SPDX-License-Identifier: Apache-2.0
// LPV analysis and synthesis: the issue-12 reference cases and the nodal
// H-infinity norm. Results in docs/performance.md ("LPV analysis and synthesis").
#include <random>

#include <benchmark/benchmark.h>

#include "../tests/lpv/lpv_reference_systems.h"
#include "aerolpv/lpv/lpv_norm.h"
#include "aerolpv/lpv/lpv_synthesis.h"
#include "aerolpv/lti/hinf_norm.h"

namespace {

using namespace aerolpv;

lti::StateSpace random_stable(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  Eigen::MatrixXd A(n, n), B(n, 2), C(2, n), D = Eigen::MatrixXd::Zero(2, 2);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) A(i, j) = g(rng);
    B(i, 0) = g(rng);
    B(i, 1) = g(rng);
    C(0, i) = g(rng);
    C(1, i) = g(rng);
  }
  A.diagonal().array() -= 1.0 + A.cwiseAbs().rowwise().sum().maxCoeff() * 0.5;
  return lti::make_state_space(A, B, C, D);
}

void BM_HinfNorm10States(benchmark::State& state) {
  const lti::StateSpace s = random_stable(10, 3);
  for (auto _ : state) benchmark::DoNotOptimize(lti::hinf_norm(s).norm);
}
BENCHMARK(BM_HinfNorm10States)->Unit(benchmark::kMicrosecond);

void BM_LpvNormGridAnalysisRateUnbounded(benchmark::State& state) {
  const auto H = lpv::testing::delta_commutator();
  for (auto _ : state) benchmark::DoNotOptimize(lpv::lpv_norm(H).upper_bound);
}
BENCHMARK(BM_LpvNormGridAnalysisRateUnbounded)->Unit(benchmark::kMillisecond);

void BM_LpvNormGridAnalysisRateBounded(benchmark::State& state) {
  const auto H = lpv::testing::delta_commutator(1.0);
  lpv::LpvNormOptions opt;
  opt.basis = lpv::polynomial_basis(H, "delta", 3);
  for (auto _ : state) benchmark::DoNotOptimize(lpv::lpv_norm(H, opt).upper_bound);
}
BENCHMARK(BM_LpvNormGridAnalysisRateBounded)->Unit(benchmark::kMillisecond);

void BM_RotationRateBoundedOutputFeedback(benchmark::State& state) {
  const auto H = lpv::testing::rotation_interconnection(lpv::testing::rotation_plant(5.0));
  const lpv::SynthesisChannels ch{{"df", "dr1", "dr2", "dn1", "dn2"}, {"u1", "u2"}, {"eu1", "eu2", "ep1", "ep2"},
                                  {"y1", "y2"}};
  lpv::SynthesisOptions opt;
  opt.x_basis = {lpv::constant_basis(1),
                 lpv::custom_basis("cos", [](const Eigen::VectorXd& r) { return std::cos(r(0)); },
                                   [](const Eigen::VectorXd& r) { return Eigen::VectorXd::Constant(1, -std::sin(r(0))); }),
                 lpv::custom_basis("sin", [](const Eigen::VectorXd& r) { return std::sin(r(0)); },
                                   [](const Eigen::VectorXd& r) { return Eigen::VectorXd::Constant(1, std::cos(r(0))); })};
  opt.backoff = 0.02;
  lpv::SynthesisResult r;
  for (auto _ : state) {
    r = lpv::synthesize_output_feedback(H, ch, opt);
    benchmark::DoNotOptimize(r.gamma);
  }
  state.counters["assembly_ms"] = 1e3 * r.assembly_time_s;
  state.counters["sdp_ms"] = 1e3 * r.solve_time_s;
  state.counters["reconstruction_ms"] = 1e3 * r.reconstruction_time_s;
  state.counters["verification_ms"] = 1e3 * r.verification_time_s;
}
BENCHMARK(BM_RotationRateBoundedOutputFeedback)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

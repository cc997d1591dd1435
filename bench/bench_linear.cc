// SPDX-License-Identifier: Apache-2.0
// Benchmarks of the linearisation (AD Jacobians A, B at a point) and of the
// modal analysis of A. Run: build/bench/aerolpv_bench --benchmark_filter=Linear
#include <filesystem>
#include <memory>

#include <benchmark/benchmark.h>

#include "aerolpv/aircraft/aircraft_loader.h"
#include "aerolpv/core/units.h"
#include "aerolpv/linear/linearize.h"
#include "aerolpv/linear/modes.h"

namespace aerolpv {
namespace {

const Aircraft& linear_bench_aircraft() {
  static const Aircraft ac = load_aircraft(std::filesystem::path(AEROLPV_BENCH_DATA_DIR) / "b747");
  return ac;
}

void BM_LinearizeAtPoint(benchmark::State& state) {
  const Aircraft& ac = linear_bench_aircraft();
  const LinearModel at_trim = linearize_at_trim(ac, {}, 2.29 * units::kDegToRad, 203.0, 7000.0);
  for (auto _ : state) {
    LinearModel lin = linearize(ac, {}, at_trim.x0, at_trim.u0);
    benchmark::DoNotOptimize(lin);
  }
}
BENCHMARK(BM_LinearizeAtPoint);

void BM_LinearizeAtTrimCold(benchmark::State& state) {
  const Aircraft& ac = linear_bench_aircraft();
  for (auto _ : state) {
    LinearModel lin = linearize_at_trim(ac, {}, 2.29 * units::kDegToRad, 203.0, 7000.0);
    benchmark::DoNotOptimize(lin);
  }
}
BENCHMARK(BM_LinearizeAtTrimCold);

void BM_LinearModalAnalysis(benchmark::State& state) {
  const Aircraft& ac = linear_bench_aircraft();
  const LinearModel lin = linearize_at_trim(ac, {}, 2.29 * units::kDegToRad, 203.0, 7000.0);
  for (auto _ : state) {
    ModalAnalysis m = analyze_modes(lin.a);
    benchmark::DoNotOptimize(m);
  }
}
BENCHMARK(BM_LinearModalAnalysis);

}  // namespace
}  // namespace aerolpv

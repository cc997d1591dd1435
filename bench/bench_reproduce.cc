// SPDX-License-Identifier: Apache-2.0
/// @file
/// Benchmarks of the paper's reproduction (studies/marcos_balas_2001/reproduction.h): the whole
/// of Section 6 (every simulation, the trim map and the three Function
/// Substitution decompositions; no files, no plotting) on 1 and 2 threads, and
/// its parts: the experiments without the Function Substitution models, one
/// `compare` of the four models on deflection 1.
/// Run: build/bench/aerolpv_bench --benchmark_filter=Reproduce
#include <filesystem>
#include <memory>

#include <benchmark/benchmark.h>

#include "aerolpv/aircraft/aircraft_loader.h"
#include "aerolpv/analysis/model_comparison.h"
#include "marcos_balas_2001/paper_data.h"
#include "marcos_balas_2001/reproduction.h"
#include "aerolpv/sim/signals.h"

namespace aerolpv {
namespace {

const std::shared_ptr<const Aircraft>& aircraft() {
  static const auto ac =
      std::make_shared<const Aircraft>(load_aircraft(std::filesystem::path(AEROLPV_BENCH_DATA_DIR) / "b747"));
  return ac;
}

const PaperData& paper() {
  static const PaperData p = load_paper_data(std::filesystem::path(AEROLPV_BENCH_DATA_DIR) / "paper");
  return p;
}

void BM_ReproduceAll(benchmark::State& state) {
  ReproductionOptions o;
  o.threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    ReproductionResult r = run_reproduction(aircraft(), AeroOptions{}, paper(), o);
    benchmark::DoNotOptimize(r);
    state.counters["runs"] = static_cast<double>(r.runs.size());
    state.counters["trim_map_s"] = r.trim_map_time_s;
  }
}
BENCHMARK(BM_ReproduceAll)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

void BM_ReproduceWithoutFunctionSubstitution(benchmark::State& state) {
  // Figs. 1-6: trim map, the aero-model comparison and the re-trimming models.
  ReproductionOptions o;
  o.experiments = {"fig1", "fig2", "fig3", "fig4", "fig5", "fig6"};
  o.threads = 2;
  for (auto _ : state) {
    ReproductionResult r = run_reproduction(aircraft(), AeroOptions{}, paper(), o);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_ReproduceWithoutFunctionSubstitution)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ReproduceCompareDeflection1(benchmark::State& state) {
  // `aerolpv compare --models nonlinear,jacobian,state,function --input elevator=step:2:-0.5`
  ComparisonOptions o;
  o.input_specs = paper().deflection("1").inputs;
  o.signals = parse_input_specs(o.input_specs, ".");
  o.threads = 2;
  for (auto _ : state) {
    ComparisonResult r = compare_models(aircraft(), AeroOptions{}, o);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_ReproduceCompareDeflection1)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

}  // namespace
}  // namespace aerolpv

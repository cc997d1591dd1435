// SPDX-License-Identifier: Apache-2.0
// Benchmarks of the quasi-LPV models: one right-hand side of each, a 60 s
// simulation of each at the paper's trim point under deflection 1 (elevator
// -0.5 deg from t = 2 s; DOPRI5, rtol 1e-8), the gridded Jacobian build and the
// Function Substitution decomposition over the default grid.
// Run: build/bench/aerolpv_bench --benchmark_filter=Qlpv
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include <benchmark/benchmark.h>

#include "aerolpv/aircraft/aircraft_loader.h"
#include "aerolpv/core/units.h"
#include "aerolpv/qlpv/function_substitution_model.h"
#include "aerolpv/qlpv/gridded_lpv_model.h"
#include "aerolpv/qlpv/model_factory.h"
#include "aerolpv/sim/simulator.h"
#include "aerolpv/trim/trim.h"

namespace aerolpv {
namespace {

const std::shared_ptr<const Aircraft>& qlpv_bench_aircraft() {
  static const auto ac =
      std::make_shared<const Aircraft>(load_aircraft(std::filesystem::path(AEROLPV_BENCH_DATA_DIR) / "b747"));
  return ac;
}

const TrimResult& qlpv_bench_trim() {
  static const TrimResult t = trim_level_flight(*qlpv_bench_aircraft(), {}, 2.29 * units::kDegToRad, 203.0, 7000.0);
  return t;
}

/// One model per name, built once (the builds are benchmarked separately).
const DynamicModel& qlpv_bench_model(const std::string& name) {
  static std::map<std::string, std::unique_ptr<DynamicModel>> cache;
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, make_model(name, qlpv_bench_aircraft(), {}, {})).first;
  return *it->second;
}

void BM_QlpvRhs(benchmark::State& state, const std::string& name) {
  const DynamicModel& m = qlpv_bench_model(name);
  StateVectord x = qlpv_bench_trim().state.to_vector();
  x(StateIndex::kPitchRate) = 0.005;
  x(StateIndex::kAlpha) += 0.001;
  const InputVectord u = qlpv_bench_trim().controls.to_vector();
  StateVectord xdot;
  EvalDiagnostics diag;
  for (auto _ : state) {
    m.derivatives(0.0, x, u, xdot, diag);
    benchmark::DoNotOptimize(xdot);
  }
}

void BM_QlpvSimulate60s(benchmark::State& state, const std::string& name) {
  const DynamicModel& m = qlpv_bench_model(name);
  const InputSignals signals = parse_input_specs({"elevator=step:2:-0.5"}, ".");
  SimulationOptions so;
  so.duration_s = 60.0;
  long rhs = 0;
  for (auto _ : state) {
    SimulationResult r =
        simulate(m, qlpv_bench_trim().state.to_vector(), qlpv_bench_trim().controls.to_vector(), signals, so);
    rhs = r.summary.rhs_evaluations;
    benchmark::DoNotOptimize(r);
  }
  state.counters["rhs_evaluations"] = static_cast<double>(rhs);
}

void BM_QlpvBuildJacobianGrid(benchmark::State& state) {
  for (auto _ : state) {
    GriddedLpvModel g = build_gridded_lpv_model(*qlpv_bench_aircraft(), {}, LpvGridOptions{});
    benchmark::DoNotOptimize(g);
  }
  state.counters["points"] = static_cast<double>(LpvGridOptions{}.alpha_rad.size() *
                                                 LpvGridOptions{}.speed_m_s.size() *
                                                 LpvGridOptions{}.altitude_m.size());
}
BENCHMARK(BM_QlpvBuildJacobianGrid)->Unit(benchmark::kMillisecond);

void BM_QlpvFunctionSubstitutionDecomposition(benchmark::State& state) {
  FunctionSubstitutionOptions o;
  o.decomposition.method = state.range(0) == 0 ? DecompositionMethod::kPerPoint : DecompositionMethod::kGlobal;
  double lp_time = 0.0;
  int points = 0;
  for (auto _ : state) {
    FunctionSubstitutionModel m(qlpv_bench_aircraft(), {}, o);
    lp_time = m.summary().solve_time_s;
    points = m.summary().points;
    benchmark::DoNotOptimize(m);
  }
  state.counters["points"] = points;
  state.counters["lp_time_s"] = lp_time;
}
// Arg 0: per-point LPs; 1: the global LP (--decomposition global).
BENCHMARK(BM_QlpvFunctionSubstitutionDecomposition)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->MeasureProcessCPUTime();

int register_qlpv_benchmarks() {
  for (std::string_view name : kModelNames) {
    const std::string n(name);
    benchmark::RegisterBenchmark(("BM_QlpvRhs/" + n).c_str(), BM_QlpvRhs, n);
    benchmark::RegisterBenchmark(("BM_QlpvSimulate60s/" + n).c_str(), BM_QlpvSimulate60s, n)
        ->Unit(benchmark::kMillisecond);
  }
  return 0;
}
const int kQlpvBenchmarksRegistered = register_qlpv_benchmarks();

}  // namespace
}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
// Benchmarks of the trim: one trim cold and warm-started, the trim function
// with its IFT derivatives (called at every right-hand side of the State
// Transformation and Jacobian models), and a 100 x 100 trim map on 1 and 2
// threads. Run: build/bench/aerolpv_bench --benchmark_filter=Trim
#include <filesystem>
#include <memory>

#include <benchmark/benchmark.h>

#include "aerolpv/aircraft/aircraft_loader.h"
#include "aerolpv/core/units.h"
#include "aerolpv/trim/trim.h"
#include "aerolpv/trim/trim_functions.h"
#include "aerolpv/trim/trim_map.h"

namespace aerolpv {
namespace {

using units::kDegToRad;

const Aircraft& trim_bench_aircraft() {
  static const Aircraft ac = load_aircraft(std::filesystem::path(AEROLPV_BENCH_DATA_DIR) / "b747");
  return ac;
}

constexpr double kAlpha = 2.29 * kDegToRad;
constexpr double kSpeed = 203.0;
constexpr double kAltitude = 7000.0;

void BM_TrimPaperCold(benchmark::State& state) {
  const Aircraft& ac = trim_bench_aircraft();
  for (auto _ : state) {
    TrimResult r = trim_level_flight(ac, AeroOptions{}, kAlpha, kSpeed, kAltitude);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_TrimPaperCold);

void BM_TrimPaperWarm(benchmark::State& state) {
  // Warm start from the trim at a neighbouring grid point (0.1 deg, 1 m/s away).
  const Aircraft& ac = trim_bench_aircraft();
  TrimOptions opt;
  opt.initial_guess = trim_level_flight(ac, AeroOptions{}, kAlpha - 0.1 * kDegToRad, kSpeed - 1.0, kAltitude).controls;
  for (auto _ : state) {
    TrimResult r = trim_level_flight(ac, AeroOptions{}, kAlpha, kSpeed, kAltitude, opt);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_TrimPaperWarm);

void BM_TrimConventionalCold(benchmark::State& state) {
  const Aircraft& ac = trim_bench_aircraft();
  for (auto _ : state) {
    TrimResult r = trim_conventional(ac, AeroOptions{}, kSpeed, kAltitude, 0.0, FixedEffector::kElevator, 0.0);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_TrimConventionalCold);

void BM_TrimConventionalWarm(benchmark::State& state) {
  const Aircraft& ac = trim_bench_aircraft();
  const TrimResult prev = trim_conventional(ac, AeroOptions{}, kSpeed - 1.0, kAltitude, 0.0, FixedEffector::kElevator, 0.0);
  TrimOptions opt;
  opt.initial_alpha_rad = prev.state.alpha_rad;
  opt.initial_guess = prev.controls;
  for (auto _ : state) {
    TrimResult r = trim_conventional(ac, AeroOptions{}, kSpeed, kAltitude, 0.0, FixedEffector::kElevator, 0.0, opt);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_TrimConventionalWarm);

void BM_TrimFunctionCold(benchmark::State& state) {
  const Aircraft& ac = trim_bench_aircraft();
  const Eigen::Vector3d z(kAlpha, kSpeed, kAltitude);
  TrimFunctionValue v;
  for (auto _ : state) {
    trim_function(ac, AeroOptions{}, z, TrimOptions{}, v);
    benchmark::DoNotOptimize(v);
  }
}
BENCHMARK(BM_TrimFunctionCold);

void BM_TrimFunctionWarm(benchmark::State& state) {
  // As in a simulation step: z moved slightly, warm start from the last u_eq.
  const Aircraft& ac = trim_bench_aircraft();
  const Eigen::Vector3d z0(kAlpha, kSpeed, kAltitude);
  const Eigen::Vector3d z(kAlpha + 0.001 * kDegToRad, kSpeed + 0.01, kAltitude + 0.1);
  TrimOptions opt;
  opt.initial_guess = Input::from_vector(trim_function(ac, AeroOptions{}, z0).u_eq);
  TrimFunctionValue v;
  for (auto _ : state) {
    trim_function(ac, AeroOptions{}, z, opt, v);
    benchmark::DoNotOptimize(v);
  }
}
BENCHMARK(BM_TrimFunctionWarm);

void BM_TrimMap100x100(benchmark::State& state) {
  const Aircraft& ac = trim_bench_aircraft();
  TrimMapOptions mo;
  for (int i = 0; i < 100; ++i) {
    mo.alpha_rad.push_back((-2.0 + 14.0 * i / 99.0) * kDegToRad);
    mo.speed_m_s.push_back(120.0 + 180.0 * i / 99.0);
  }
  mo.altitude_m = {kAltitude};
  mo.threads = static_cast<int>(state.range(0));
  size_t acceptable = 0;
  for (auto _ : state) {
    const TrimMapResult map = compute_trim_map(ac, AeroOptions{}, mo);
    acceptable = map.acceptable;
    benchmark::DoNotOptimize(acceptable);
  }
  state.counters["points"] = 10000;
  state.counters["acceptable"] = static_cast<double>(acceptable);
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * 10000);
}
BENCHMARK(BM_TrimMap100x100)->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_TrimMapDefaultGrid(benchmark::State& state) {
  // The CLI default: alpha -2:12:0.1 deg x speed 120:300:1 m/s (141 x 181) at 7000 m.
  const Aircraft& ac = trim_bench_aircraft();
  TrimMapOptions mo;
  for (int i = 0; i <= 140; ++i) mo.alpha_rad.push_back((-2.0 + 0.1 * i) * kDegToRad);
  for (int i = 0; i <= 180; ++i) mo.speed_m_s.push_back(120.0 + i);
  mo.altitude_m = {kAltitude};
  mo.threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const TrimMapResult map = compute_trim_map(ac, AeroOptions{}, mo);
    benchmark::DoNotOptimize(map.acceptable);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * 141 * 181);
}
BENCHMARK(BM_TrimMapDefaultGrid)->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace aerolpv

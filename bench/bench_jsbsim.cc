// SPDX-License-Identifier: Apache-2.0
// Benchmarks of an imported JSBSim aircraft (data/jsbsim/737, B747): loading
// the file, the right-hand side and its AD Jacobian, and a cold level trim.
// JSBSim's own times on the same files: tools/jsbsim_reference/timings.md.
// Run: build/bench/aerolpv_bench --benchmark_filter=Jsbsim
#include <filesystem>
#include <string>

#include <benchmark/benchmark.h>

#include "aerolpv/aircraft/jsbsim_loader.h"
#include "aerolpv/linear/jacobian.h"
#include "aerolpv/model/longitudinal_dynamics.h"
#include "aerolpv/trim/trim.h"

namespace aerolpv {
namespace {

std::filesystem::path jsbsim_file(const std::string& name) {
  return std::filesystem::path(AEROLPV_BENCH_DATA_DIR) / "jsbsim" / name / (name + ".xml");
}

const Aircraft& bench_jet(int which) {
  static const Aircraft b737 = load_jsbsim_aircraft(jsbsim_file("737"));
  static const Aircraft b747 = load_jsbsim_aircraft(jsbsim_file("B747"));
  return which == 0 ? b737 : b747;
}

const char* jet_name(int which) { return which == 0 ? "737" : "B747"; }

void BM_JsbsimLoad(benchmark::State& state) {
  const auto file = jsbsim_file(jet_name(static_cast<int>(state.range(0))));
  for (auto _ : state) {
    Aircraft ac = load_jsbsim_aircraft(file);
    benchmark::DoNotOptimize(ac);
  }
  state.SetLabel(jet_name(static_cast<int>(state.range(0))));
}
BENCHMARK(BM_JsbsimLoad)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

/// The state and controls of JSBSim's cruise trim (tests/fixtures/jsbsim_reference/NAME/trim.csv).
void cruise_point(int which, StateVectord& x, InputVectord& u) {
  if (which == 0) {
    x << 0.0650603824446, 0.0, 231.5, 0.0650603824446, 10668.0;
    u << -0.124935367796, 0.0, 23694.7849819;
  } else {
    x << 0.0505164, 0.0, 252.077, 0.0505164, 10668.0;
    u << -0.098510, 0.0, 58551.05;
  }
}

void BM_JsbsimRhs(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  const Aircraft& ac = bench_jet(which);
  StateVectord x;
  InputVectord u;
  cruise_point(which, x, u);
  for (auto _ : state) {
    StateVectord f = longitudinal_derivatives<double>(ac, AeroOptions{}, x, u);
    benchmark::DoNotOptimize(f);
  }
  state.SetLabel(jet_name(which));
}
BENCHMARK(BM_JsbsimRhs)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_JsbsimJacobian(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  const Aircraft& ac = bench_jet(which);
  StateVectord x;
  InputVectord u;
  cruise_point(which, x, u);
  for (auto _ : state) {
    ModelJacobians j = model_jacobians(ac, AeroOptions{}, x, u);
    benchmark::DoNotOptimize(j);
  }
  state.SetLabel(jet_name(which));
}
BENCHMARK(BM_JsbsimJacobian)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_JsbsimTrimCold(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0));
  const Aircraft& ac = bench_jet(which);
  StateVectord x;
  InputVectord u;
  cruise_point(which, x, u);
  for (auto _ : state) {
    TrimResult r = trim_conventional(ac, AeroOptions{}, x(StateIndex::kSpeed), x(StateIndex::kAltitude), 0.0,
                                     FixedEffector::kStabilizer, 0.0);
    benchmark::DoNotOptimize(r);
  }
  state.SetLabel(jet_name(which));
}
BENCHMARK(BM_JsbsimTrimCold)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace aerolpv

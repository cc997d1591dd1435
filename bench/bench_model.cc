// SPDX-License-Identifier: Apache-2.0
// Benchmarks of the nonlinear model: one right-hand side (value; value and
// full 5x8 Jacobian by AD) and a 60 s simulation of the paper's deflection 1.
// Run: build/bench/aerolpv_bench --benchmark_filter=Model

#include <benchmark/benchmark.h>

#include <memory>

#include "aerolpv/aircraft/aircraft_loader.h"
#include "aerolpv/core/units.h"
#include "aerolpv/linear/jacobian.h"
#include "aerolpv/model/nonlinear_model.h"
#include "aerolpv/sim/signals.h"
#include "aerolpv/sim/simulator.h"
#include "aerolpv/trim/trim.h"

namespace {

using namespace aerolpv;

const std::shared_ptr<const Aircraft>& aircraft() {
  static const auto ac =
      std::make_shared<const Aircraft>(load_aircraft(std::string(AEROLPV_BENCH_DATA_DIR) + "/b747"));
  return ac;
}

const TrimResult& paper_trim() {
  static const TrimResult r =
      trim_level_flight(*aircraft(), AeroOptions{}, 2.29 * units::kDegToRad, 203.0, 7000.0);
  return r;
}

void BM_ModelRhsValue(benchmark::State& state) {
  const Aircraft& ac = *aircraft();
  StateVectord x = paper_trim().state.to_vector();
  const InputVectord u = paper_trim().controls.to_vector();
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    StateVectord f = longitudinal_derivatives<double>(ac, AeroOptions{}, x, u);
    benchmark::DoNotOptimize(f);
  }
}
BENCHMARK(BM_ModelRhsValue);

void BM_ModelRhsValueAndJacobian(benchmark::State& state) {
  const Aircraft& ac = *aircraft();
  StateVectord x = paper_trim().state.to_vector();
  const InputVectord u = paper_trim().controls.to_vector();
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    ModelJacobians j = model_jacobians(ac, AeroOptions{}, x, u);
    benchmark::DoNotOptimize(j);
  }
}
BENCHMARK(BM_ModelRhsValueAndJacobian);

// The complete model at 40,000 ft, Mach 0.80, with linear (arg 0) or
// monotone-cubic (arg 1) table interpolation: the cost of the smooth option.
struct CompleteAtMach08 {
  AeroOptions aero;
  StateVectord x;
  InputVectord u{0.0, 0.01, 50000.0};
  explicit CompleteAtMach08(const benchmark::State& state) {
    aero.model = AeroModelKind::kComplete;
    aero.interpolation = state.range(0) == 0 ? Interpolation::kLinear : Interpolation::kMonotoneCubic;
    x << 0.07, 0.0, 236.0, 0.07, 12192.0;
  }
};

void BM_ModelRhsCompleteInterpolation(benchmark::State& state) {
  CompleteAtMach08 p(state);
  for (auto _ : state) {
    benchmark::DoNotOptimize(p.x);
    StateVectord f = longitudinal_derivatives<double>(*aircraft(), p.aero, p.x, p.u);
    benchmark::DoNotOptimize(f);
  }
}
BENCHMARK(BM_ModelRhsCompleteInterpolation)->Arg(0)->Arg(1)->ArgName("cubic");

void BM_ModelJacobianCompleteInterpolation(benchmark::State& state) {
  CompleteAtMach08 p(state);
  for (auto _ : state) {
    benchmark::DoNotOptimize(p.x);
    ModelJacobians j = model_jacobians(*aircraft(), p.aero, p.x, p.u);
    benchmark::DoNotOptimize(j);
  }
}
BENCHMARK(BM_ModelJacobianCompleteInterpolation)->Arg(0)->Arg(1)->ArgName("cubic");

void BM_ModelSimulate60s(benchmark::State& state) {
  const NonlinearModel model(aircraft(), AeroOptions{});
  const InputSignals sig = parse_input_specs({"elevator=step:2:-0.5"}, ".");
  SimulationOptions o;
  o.rtol = std::pow(10.0, -static_cast<double>(state.range(0)));
  o.atol = o.rtol * 1e-2;
  long rhs = 0;
  for (auto _ : state) {
    SimulationResult r = simulate(model, paper_trim().state.to_vector(),
                                  paper_trim().controls.to_vector(), sig, o);
    rhs = r.summary.rhs_evaluations;
    benchmark::DoNotOptimize(r);
  }
  state.counters["rhs_evals"] = static_cast<double>(rhs);
}
BENCHMARK(BM_ModelSimulate60s)->Arg(6)->Arg(8)->ArgName("rtol_exp")->Unit(benchmark::kMillisecond);

void BM_ModelSimulate60sRk4(benchmark::State& state) {
  const NonlinearModel model(aircraft(), AeroOptions{});
  const InputSignals sig = parse_input_specs({"elevator=step:2:-0.5"}, ".");
  SimulationOptions o;
  o.integrator = IntegratorKind::kRk4;
  o.fixed_step_s = 0.02;
  for (auto _ : state) {
    SimulationResult r = simulate(model, paper_trim().state.to_vector(),
                                  paper_trim().controls.to_vector(), sig, o);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_ModelSimulate60sRk4)->Unit(benchmark::kMillisecond);

}  // namespace

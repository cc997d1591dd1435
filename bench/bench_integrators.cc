// SPDX-License-Identifier: Apache-2.0
// Timing of the integrators on a 5-state toy ODE over 60 s (the size of a
// B747 longitudinal run), and of simulate() with its segment and output
// bookkeeping. The rhs is deliberately cheap, so the time shown is mostly
// integrator overhead.

#include <cmath>
#include <string>

#include <benchmark/benchmark.h>

#include "aerolpv/sim/dopri5.h"
#include "aerolpv/sim/rk4.h"
#include "aerolpv/sim/simulator.h"

namespace {

using Vec5 = Eigen::Matrix<double, 5, 1>;

// Lightly damped short-period/phugoid-like linear modes plus a mild
// nonlinearity, driven by a pitch input.
struct ToyAircraft {
  double elevator = -0.01;
  void operator()(double /*t*/, const Vec5& x, Vec5& dx) const {
    dx(0) = x(1) - 0.8 * x(0) + 0.05 * std::sin(x(3));
    dx(1) = -2.0 * x(0) - 0.9 * x(1) + 1.5 * elevator;
    dx(2) = -0.01 * x(2) - 9.81 * std::sin(x(3) - x(0));
    dx(3) = x(1);
    dx(4) = x(2) * std::sin(x(3) - x(0));
  }
};

Vec5 initial_state() {
  Vec5 x;
  x << 0.05, 0.0, 250.0, 0.05, 10000.0;
  return x;
}

void BM_Dopri5_Toy5State_60s(benchmark::State& state) {
  aerolpv::Dopri5Options options;
  options.rtol = 1e-8;
  options.atol = 1e-10;
  options.max_step_s = 1.0;
  long rhs = 0, steps = 0;
  for (auto _ : state) {
    Vec5 x = initial_state();
    const auto result = aerolpv::integrate_dopri5<5>(ToyAircraft{}, 0.0, x, 60.0, options);
    benchmark::DoNotOptimize(x);
    rhs = result.counters.rhs_evaluations;
    steps = result.counters.accepted_steps;
  }
  state.counters["rhs_evaluations"] = static_cast<double>(rhs);
  state.counters["accepted_steps"] = static_cast<double>(steps);
  state.counters["ns_per_rhs"] = benchmark::Counter(
      static_cast<double>(rhs), benchmark::Counter::kIsIterationInvariantRate |
                                    benchmark::Counter::kInvert);
}
BENCHMARK(BM_Dopri5_Toy5State_60s)->Unit(benchmark::kMicrosecond);

void BM_Rk4_Toy5State_60s(benchmark::State& state) {
  aerolpv::Rk4Options options;
  options.step_s = 0.01;
  for (auto _ : state) {
    Vec5 x = initial_state();
    const auto result = aerolpv::integrate_rk4<5>(ToyAircraft{}, 0.0, x, 60.0, options);
    benchmark::DoNotOptimize(x);
    benchmark::DoNotOptimize(result.counters.rhs_evaluations);
  }
}
BENCHMARK(BM_Rk4_Toy5State_60s)->Unit(benchmark::kMicrosecond);

// The same ODE behind the DynamicModel interface, through simulate() with a
// stabilizer doublet (4 segments) and 10 Hz output.
class ToyModel : public aerolpv::DynamicModel {
 public:
  std::string name() const override { return "toy-aircraft"; }
  void derivatives(double t, const aerolpv::StateVectord& x, const aerolpv::InputVectord& u,
                   aerolpv::StateVectord& xdot, aerolpv::EvalDiagnostics& /*diag*/) const override {
    ToyAircraft f;
    f.elevator = u(aerolpv::InputIndex::kElevator) + u(aerolpv::InputIndex::kStabilizer);
    f(t, x, xdot);
  }
};

void BM_Simulate_Toy5State_60s(benchmark::State& state) {
  const ToyModel model;
  const aerolpv::InputSignals signals =
      aerolpv::parse_input_specs({"stabilizer=doublet:2:8:0.5"}, ".");
  aerolpv::InputVectord u_trim = aerolpv::InputVectord::Zero();
  u_trim(aerolpv::InputIndex::kElevator) = -0.01;
  aerolpv::SimulationOptions options;
  long rhs = 0;
  for (auto _ : state) {
    const aerolpv::SimulationResult r =
        aerolpv::simulate(model, initial_state(), u_trim, signals, options);
    benchmark::DoNotOptimize(r.states.data());
    rhs = r.summary.rhs_evaluations;
  }
  state.counters["rhs_evaluations"] = static_cast<double>(rhs);
}
BENCHMARK(BM_Simulate_Toy5State_60s)->Unit(benchmark::kMicrosecond);

}  // namespace

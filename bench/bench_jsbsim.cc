// SPDX-License-Identifier: Apache-2.0
// Benchmarks of an imported JSBSim aircraft (data/jsbsim/737, B747): loading
// the file, the right-hand side and its AD Jacobian, a cold level trim, and
// (all five jets) the 60-s elevator-step run of the JSBSim reference
// comparison (tests/aircraft/jsbsim_response_test.cc) at the loosest DOPRI5
// tolerance as accurate against JSBSim at 12 kHz as JSBSim at 120 Hz.
// JSBSim's own times on the same files: tools/jsbsim_reference/timings.md.
// Run: build/bench/aerolpv_bench --benchmark_filter=Jsbsim
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "aerolpv/aircraft/jsbsim_loader.h"
#include "aerolpv/core/units.h"
#include "aerolpv/linear/jacobian.h"
#include "aerolpv/model/longitudinal_dynamics.h"
#include "aerolpv/model/nonlinear_model.h"
#include "aerolpv/sim/simulator.h"
#include "aerolpv/trim/trim.h"
#include "aerolpv/trim/trim_request.h"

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

/// The five validation jets of tools/jsbsim_reference, in its order.
const char* const kJets[] = {"737", "B747", "A320", "MD11", "f16"};

std::filesystem::path reference_dir(const std::string& jet) {
  return std::filesystem::path(AEROLPV_BENCH_FIXTURE_DIR) / "jsbsim_reference" / jet;
}

/// The configuration of JSBSim's reference runs: the fuel, and for the F-16
/// the flight-control properties its runs fixed (as in
/// tests/aircraft/jsbsim_reference_jets.h).
JsbsimConfiguration reference_configuration(const std::string& jet, double fuel_fraction) {
  JsbsimConfiguration c;
  c.fuel_fraction = fuel_fraction;
  if (jet == "f16") c.properties = {{"fcs/lef-pos-rad", 0.0}, {"fcs/flaperon-mix-rad", 0.0}};
  return c;
}

std::vector<std::vector<std::string>> read_bench_csv(const std::filesystem::path& p, std::vector<std::string>& header) {
  std::ifstream in(p);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  std::string line;
  std::getline(in, line);
  auto split = [](const std::string& l) {
    std::vector<std::string> cells;
    std::stringstream ss(l);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
    return cells;
  };
  header = split(line);
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line))
    if (!line.empty()) rows.push_back(split(line));
  return rows;
}

size_t column_of(const std::vector<std::string>& header, const std::string& name) {
  for (size_t k = 0; k < header.size(); ++k)
    if (header[k] == name) return k;
  throw std::runtime_error("no column " + name);
}

// The cold level trim of every validation jet at each of JSBSim's four
// reference points (tools/jsbsim_reference/points.csv: speed, altitude and
// fuel as in tests/fixtures/jsbsim_reference/NAME/trim.csv), the request of
// the FGTrim comparison test (jsbsim_reference_test.cc): the problem FGTrim
// solves in tools/jsbsim_reference's timings, point for point. Args: jet
// (737, B747, A320, MD11, f16), point (row of trim.csv).
struct TrimPoint {
  std::string label;
  Aircraft aircraft;
  TrimRequest request;
};

/// Row `row` of the jet's trim.csv: its point name, fuel fraction, speed and
/// altitude.
TrimPoint trim_point(int jet, int row) {
  const std::string name = kJets[jet];
  std::vector<std::string> header;
  const auto rows = read_bench_csv(reference_dir(name) / "trim.csv", header);
  const std::vector<std::string>& cells = rows.at(static_cast<size_t>(row));
  auto num = [&](const std::string& column) { return std::stod(cells.at(column_of(header, column))); };
  TrimPoint p{name + " " + cells.at(column_of(header, "point")),
              load_jsbsim_aircraft(jsbsim_file(name), reference_configuration(name, num("set_fuel_fraction"))),
              TrimRequest{}};
  p.request.mode = TrimMode::kConventional;
  p.request.fixed = FixedEffector::kStabilizer;
  p.request.speed_m_s = num("vt_mps");
  p.request.altitude_m = num("h_sl_ft") * units::kFtToM;
  return p;
}

void BM_JsbsimTrimColdAtPoint(benchmark::State& state) {
  const TrimPoint p = trim_point(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  bool converged = true;
  for (auto _ : state) {
    TrimResult r = trim(p.aircraft, AeroOptions{}, p.request);
    converged = converged && r.converged;
    benchmark::DoNotOptimize(r);
  }
  if (!converged) state.SkipWithError("the trim did not converge");
  state.SetLabel(p.label);
}
BENCHMARK(BM_JsbsimTrimColdAtPoint)
    ->ArgsProduct({{0, 1, 2, 3, 4}, {0, 1, 2, 3}})
    ->Unit(benchmark::kMicrosecond);

// The 60-s (F-16: 3-s) elevator step from JSBSim's cruise_heavy trim, fed
// JSBSim's 12 kHz thrust history (linear between its 10 Hz / 1 Hz samples:
// 150 breakpoints, each an integrator restart), as in
// jsbsim_response_test.cc. DOPRI5 at rtol 1e-3 (atol 1e-5): at this and every
// tighter tolerance aerolpv's largest error against JSBSim at 12 kHz is the
// same (docs/performance.md) and, except the A320's h (a model difference,
// not integration), below JSBSim-at-120-Hz's. Arg 1 = 0: the thrust history;
// 1: the trim thrust held (JSBSim's timed 60-s run holds its controls).
struct StepCase {
  std::shared_ptr<const Aircraft> aircraft;
  StateVectord x0;
  InputVectord u0;
  InputSignals with_thrust, held_thrust;
  double window_s = 0.0;
};

const StepCase& step_case(int which) {
  static std::vector<std::unique_ptr<StepCase>> cases(5);
  auto& c = cases.at(static_cast<size_t>(which));
  if (c) return *c;
  const std::string jet = kJets[which];
  const auto dir = reference_dir(jet);
  std::vector<std::string> th, sh;
  const auto trim = read_bench_csv(dir / "trim.csv", th);
  const auto step = read_bench_csv(dir / "step_cruise_heavy_dt12000.csv", sh);
  size_t r = 0;
  while (trim.at(r).at(column_of(th, "point")) != "cruise_heavy") ++r;
  auto tv = [&](const std::string& name) { return std::stod(trim[r].at(column_of(th, name))); };
  c = std::make_unique<StepCase>();
  c->aircraft = std::make_shared<const Aircraft>(
      load_jsbsim_aircraft(jsbsim_file(jet), reference_configuration(jet, tv("set_fuel_fraction"))));
  c->x0 << tv("alpha_rad"), tv("q_rad_s"), tv("vt_fps") * units::kFtToM, tv("theta_rad"), tv("h_sl_ft") * units::kFtToM;
  c->u0 << tv("elevator_pos_rad"), 0.0, tv("thrust_N_0");
  std::vector<double> t, inc;
  for (const auto& row : step) {
    t.push_back(std::stod(row.at(column_of(sh, "t_s"))));
    inc.push_back(std::stod(row.at(column_of(sh, "thrust_lbf_0"))) * units::kLbfToN - c->u0(InputIndex::kThrust));
  }
  c->window_s = t.back();
  const double step_rad = (jet == "f16" ? -0.05 : -1.0) * units::kDegToRad;
  c->with_thrust.elevator.push_back(Signal::Step(1.0, step_rad));
  c->with_thrust.thrust.push_back(Signal::Series(t, inc));
  c->held_thrust.elevator.push_back(Signal::Step(1.0, step_rad));
  return *c;
}

void BM_JsbsimStepRun(benchmark::State& state) {
  const StepCase& c = step_case(static_cast<int>(state.range(0)));
  const NonlinearModel model(c.aircraft, AeroOptions{});
  SimulationOptions o;
  o.duration_s = c.window_s;
  o.output_rate_hz = 10.0;
  o.rtol = 1e-3;
  o.atol = 1e-5;
  // 2: the thrust history without a restart at each of its samples.
  o.restart_at_slope_changes = state.range(1) != 2;
  const InputSignals& in = state.range(1) == 1 ? c.held_thrust : c.with_thrust;
  long rhs = 0;
  for (auto _ : state) {
    SimulationResult res = simulate(model, c.x0, c.u0, in, o);
    if (!res.summary.completed()) state.SkipWithError("run did not complete");
    rhs = res.summary.rhs_evaluations;
    benchmark::DoNotOptimize(res);
  }
  static const char* const kFeeds[] = {" thrust history", " thrust held", " thrust history, no restarts"};
  state.SetLabel(std::string(kJets[state.range(0)]) + kFeeds[state.range(1)] +
                 " " + std::to_string(c.window_s).substr(0, 4) + " s");
  state.counters["rhs"] = static_cast<double>(rhs);
}
BENCHMARK(BM_JsbsimStepRun)
    ->ArgsProduct({{0, 1, 2, 3, 4}, {0, 1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();

}  // namespace
}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
// Benchmarks of the 747 control study (issue 13): one 60 s nonlinear
// closed-loop run with an LPV controller (target < 5 ms), and the whole study
// without figures (target < 30 s; BM_ControlStudyWhole, one iteration).

#include <benchmark/benchmark.h>

#include "aerolpv/aircraft/aircraft_loader.h"
#include "b747_lpv_control/study.h"
#include "marcos_balas_2001/paper_data.h"

namespace {

using namespace aerolpv;
using namespace aerolpv::studies::b747_control;

struct Setup {
  Aircraft ac = load_b747(AEROLPV_BENCH_DATA_DIR);
  PaperData paper = load_paper_data(std::filesystem::path(AEROLPV_BENCH_DATA_DIR) / "paper");
  AeroOptions aero = study_aero_options();
  Actuators act = study_actuators(ac);
  DesignModel dm = build_design_model(ac, aero, EnvelopeOptions{});
  DesignSet designs = [this] {
    DesignOptions o;
    o.synthesis.sdp.gap_tolerance = 1e-6;
    return design_controllers(ac, aero, dm, act, o);
  }();
};
const Setup& setup() {
  static const Setup s;
  return s;
}

void BM_ClosedLoop60sLpv(benchmark::State& state) {
  const Setup& s = setup();
  const DesignKind kind = state.range(0) == 0 ? DesignKind::kLpvUnbounded : DesignKind::kLpvBounded;
  Scenario sc = study_scenarios(s.paper).front();  // regulation_1, 60 s
  ClosedLoopOptions o;
  o.record_every = 0;
  for (auto _ : state) {
    ClosedLoopRun r = fly(s.ac, s.aero, s.act, s.dm, s.designs.get(kind), sc, o);
    benchmark::DoNotOptimize(r.metrics.ise_gamma_deg2_s);
  }
  state.SetLabel(std::string(to_string(kind)));
}
BENCHMARK(BM_ClosedLoop60sLpv)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_ControlStudyWhole(benchmark::State& state) {
  const Setup& s = setup();
  for (auto _ : state) {
    ControlStudyResult r = run_control_study(s.ac, s.paper);
    benchmark::DoNotOptimize(r.runs.size());
  }
}
BENCHMARK(BM_ControlStudyWhole)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

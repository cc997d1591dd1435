// SPDX-License-Identifier: Apache-2.0
// Simulations of the nonlinear B747 through the simulator: equilibrium at
// trim, adaptive vs fixed-step agreement, clamped lookups reported.

#include <gtest/gtest.h>

#include "aerolpv/core/units.h"
#include "aerolpv/model/nonlinear_model.h"
#include "aerolpv/sim/signals.h"
#include "aerolpv/sim/simulator.h"
#include "aerolpv/trim/trim.h"
#include "test_utilities/b747.h"

namespace aerolpv {
namespace {

using units::kDegToRad;

struct Start {
  StateVectord x0;
  InputVectord u0;
};

Start paper_trim(AeroModelKind kind = AeroModelKind::kReduced) {
  AeroOptions o;
  o.model = kind;
  const TrimResult r = trim_level_flight(*test::b747(), o, 2.29 * kDegToRad, 203.0, 7000.0);
  EXPECT_TRUE(r.converged);
  return {r.state.to_vector(), r.controls.to_vector()};
}

TEST(B747Simulation, TrimIsAnEquilibriumFor60Seconds) {
  // Tolerance: the trim residual is ~1e-17 g; the linear growth of that error
  // through the unstable height/phugoid dynamics over 60 s stays far below
  // 1e-6 in every state (rad, rad/s, m/s, rad, m).
  const Start s = paper_trim();
  const NonlinearModel model(test::b747(), AeroOptions{});
  const SimulationResult r = simulate(model, s.x0, s.u0, InputSignals{}, SimulationOptions{});
  ASSERT_TRUE(r.summary.completed()) << r.summary.message;
  for (const StateVectord& x : r.states) {
    EXPECT_LT((x - s.x0).cwiseAbs().maxCoeff(), 1e-6);
  }
  EXPECT_EQ(r.summary.clamped_lookups, 0);
}

TEST(B747Simulation, AdaptiveAndFixedStepAgree) {
  // Paper deflection 1. Stated tolerance (docs/validation.md): DOPRI5 at
  // rtol 1e-8 and RK4 at 0.01 s agree within 1e-6 deg in alpha, 1e-5 m/s in V,
  // 1e-4 m in h over 60 s.
  const Start s = paper_trim();
  const NonlinearModel model(test::b747(), AeroOptions{});
  const InputSignals sig = parse_input_specs({"elevator=step:2:-0.5"}, ".");
  SimulationOptions a;
  SimulationOptions b;
  b.integrator = IntegratorKind::kRk4;
  b.fixed_step_s = 0.01;
  const SimulationResult ra = simulate(model, s.x0, s.u0, sig, a);
  const SimulationResult rb = simulate(model, s.x0, s.u0, sig, b);
  ASSERT_EQ(ra.time_s.size(), rb.time_s.size());
  double max_alpha = 0, max_v = 0, max_h = 0;
  for (size_t k = 0; k < ra.time_s.size(); ++k) {
    EXPECT_DOUBLE_EQ(ra.time_s[k], rb.time_s[k]);
    const StateVectord d = (ra.states[k] - rb.states[k]).cwiseAbs();
    max_alpha = std::max(max_alpha, d(StateIndex::kAlpha) * units::kRadToDeg);
    max_v = std::max(max_v, d(StateIndex::kSpeed));
    max_h = std::max(max_h, d(StateIndex::kAltitude));
  }
  EXPECT_LT(max_alpha, 1e-6);
  EXPECT_LT(max_v, 1e-5);
  EXPECT_LT(max_h, 1e-4);
  // The response is not trivial: the step moves alpha by tenths of a degree.
  EXPECT_GT(std::abs(ra.states.back()(StateIndex::kAlpha) - s.x0(StateIndex::kAlpha)) * units::kRadToDeg, 0.1);
}

TEST(B747Simulation, CompleteModelTrimsAndHolds) {
  const TrimResult r = trim_level_flight(*test::b747(), AeroOptions{AeroModelKind::kComplete},
                                         2.29 * kDegToRad, 203.0, 7000.0);
  ASSERT_TRUE(r.converged);
  const NonlinearModel model(test::b747(), AeroOptions{AeroModelKind::kComplete});
  SimulationOptions o;
  o.duration_s = 20;
  const SimulationResult sim =
      simulate(model, r.state.to_vector(), r.controls.to_vector(), InputSignals{}, o);
  EXPECT_LT((sim.states.back() - r.state.to_vector()).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(B747Simulation, OutOfTableLookupsAreCounted) {
  // Start below the CL_basic Mach range (M < 0.3): every rhs clamps.
  const NonlinearModel model(test::b747(), AeroOptions{});
  StateVectord x0;
  x0 << 8 * kDegToRad, 0.0, 95.0, 8 * kDegToRad, 500.0;
  SimulationOptions o;
  o.duration_s = 1;
  const SimulationResult r = simulate(model, x0, InputVectord(0, 0, 60000), InputSignals{}, o);
  EXPECT_GT(r.summary.clamped_lookups, 0);
  EXPECT_FALSE(r.summary.first_clamped_table.empty());
}

}  // namespace
}  // namespace aerolpv

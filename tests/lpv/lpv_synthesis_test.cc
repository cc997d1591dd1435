// SPDX-License-Identifier: Apache-2.0
// LPV synthesis against Wu, Yang, Packard & Becker (1996) as in LPVTools'
// grid-synthesis tutorial, plus state feedback, an infeasible plant and the
// regularity checks.
#include "aerolpv/lpv/lpv_synthesis.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "aerolpv/core/error.h"
#include "aerolpv/lpv/lpv_norm.h"
#include "aerolpv/lpv/lpv_simulation.h"
#include "lpv/lpv_reference_systems.h"

namespace aerolpv::lpv {
namespace {

SynthesisChannels rotation_channels() {
  return {{"df", "dr1", "dr2", "dn1", "dn2"}, {"u1", "u2"}, {"eu1", "eu2", "ep1", "ep2"}, {"y1", "y2"}};
}

std::vector<BasisFunction> trig_basis(const GriddedLpvSystem& sys) {
  const int np = sys.num_parameters();
  return {constant_basis(np),
          custom_basis("cos(rho)", [](const Eigen::VectorXd& r) { return std::cos(r(0)); },
                       [](const Eigen::VectorXd& r) { return Eigen::VectorXd::Constant(1, -std::sin(r(0))); }),
          custom_basis("sin(rho)", [](const Eigen::VectorXd& r) { return std::sin(r(0)); },
                       [](const Eigen::VectorXd& r) { return Eigen::VectorXd::Constant(1, std::cos(r(0))); })};
}

void expect_verified(const SynthesisResult& r) {
  ASSERT_TRUE(r.ok()) << r.FullReport();
  for (const auto& v : r.verification) {
    EXPECT_TRUE(v.stable) << v.point;
    EXPECT_TRUE(v.lmi_holds) << v.point;
    EXPECT_LE(v.hinf_norm, r.gamma * (1 + 1e-9)) << v.point;
  }
}

TEST(LpvSynthesis, RotationExampleRateBoundedMatchesLpvTools) {
  const GriddedLpvSystem H = testing::rotation_interconnection(testing::rotation_plant(5.0));
  ASSERT_EQ(H.num_states(), 8);
  SynthesisOptions opt;
  opt.x_basis = trig_basis(H);
  opt.backoff = 0.02;  // the tutorial's BackOffFactor 1.02
  const SynthesisResult r = synthesize_output_feedback(H, rotation_channels(), opt);
  expect_verified(r);
  EXPECT_TRUE(r.controller_depends_on_rate);
  EXPECT_EQ(r.controller.num_states(), 8);
  // LPVTools reports normlpv = 0.9250 (= 1.02 x its optimum, LMI Lab).
  EXPECT_NEAR(r.gamma, 0.9250, 0.02) << r.FullReport();
  // The LPV bound of the closed loop, re-analysed independently at rate 0
  // (frozen), is at most gamma.
  EXPECT_LE(r.worst_nodal_norm, r.gamma);
}

TEST(LpvSynthesis, RotationExampleRateUnboundedIsNoBetterThanRateBounded) {
  // Over the full circle a constant X, Y must cope with an input direction
  // that turns around arbitrarily fast: gamma is orders of magnitude above
  // the rate-bounded one (docs/lpv.md). The ordering must hold.
  const GriddedLpvSystem H = testing::rotation_interconnection(testing::rotation_plant(5.0));
  SynthesisOptions rb;
  rb.x_basis = trig_basis(H);
  rb.backoff = 0.0;
  const SynthesisResult bounded = synthesize_output_feedback(H, rotation_channels(), rb);
  SynthesisOptions ru;
  ru.backoff = 0.0;
  const SynthesisResult unbounded = synthesize_output_feedback(H, rotation_channels(), ru);
  ASSERT_GT(bounded.gamma_optimal, 0.0) << bounded.FullReport();
  EXPECT_FALSE(unbounded.rate_bounded);
  // Either no constant X, Y exists within the solver's variable bounds
  // (reported infeasible by the phase-1 check) or its gamma is far larger.
  if (unbounded.status == SynthesisStatus::kInfeasible) {
    EXPECT_NE(unbounded.message.find("infeasible"), std::string::npos) << unbounded.message;
  } else {
    EXPECT_GT(unbounded.gamma_optimal, 10.0 * bounded.gamma_optimal) << unbounded.FullReport();
  }
}

TEST(LpvSynthesis, RotationExampleStateFeedback) {
  // State feedback on the same weighted plant (all states measured): gamma
  // is at most the output-feedback one.
  const GriddedLpvSystem H = testing::rotation_interconnection(testing::rotation_plant(5.0));
  SynthesisChannels ch = rotation_channels();
  ch.measurements.clear();
  SynthesisOptions opt;
  opt.x_basis = trig_basis(H);
  opt.backoff = 0.0;
  const SynthesisResult sf = synthesize_state_feedback(H, ch, opt);
  expect_verified(sf);
  SynthesisOptions of = opt;
  of.backoff = 0.02;
  const SynthesisResult out = synthesize_output_feedback(H, rotation_channels(), of);
  ASSERT_TRUE(out.ok());
  EXPECT_LE(sf.gamma_optimal, out.gamma_optimal * (1 + 1e-6));
  EXPECT_EQ(sf.controller.num_states(), 0);
  EXPECT_EQ(sf.controller.num_inputs(), H.num_states());
}

TEST(LpvSynthesis, ClosedLoopAlongRhoEqualsSinT) {
  const GriddedLpvSystem H = testing::rotation_interconnection(testing::rotation_plant(5.0));
  SynthesisOptions opt;
  opt.x_basis = trig_basis(H);
  opt.backoff = 0.02;
  const SynthesisResult r = synthesize_output_feedback(H, rotation_channels(), opt);
  ASSERT_TRUE(r.ok()) << r.FullReport();
  // Closed loop gridded over (rho, rho_rate): affine in the rate, so the
  // simulator interpolates it exactly.
  std::vector<lti::StateSpace> nodes;
  for (double rate : {-5.0, 5.0}) {
    Eigen::VectorXd v = Eigen::VectorXd::Constant(1, rate);
    const auto cl = close_loop(H, r.controller, rotation_channels(), v);
    nodes.insert(nodes.end(), cl.nodes().begin(), cl.nodes().end());
  }
  auto params = H.parameters();
  params.push_back({"rho_rate", "rad/s", {-5.0, 5.0}});
  const GriddedLpvSystem CL(params, nodes);
  ParameterTrajectory traj{[](double t) { return Eigen::VectorXd::Constant(1, std::sin(t)); },
                           [](double t) { return Eigen::VectorXd::Constant(1, std::cos(t)); }};
  auto input = [](double t) {  // a unit step in df
    Eigen::VectorXd u = Eigen::VectorXd::Zero(5);
    u(0) = t >= 1.0 ? 1.0 : 0.0;
    return u;
  };
  LpvSimulationOptions so;
  so.duration_s = 10.0;
  so.integrator.max_step_s = 0.05;
  const auto sim = simulate_lpv(CL, traj, input, Eigen::VectorXd::Zero(CL.num_states()), so);
  ASSERT_EQ(sim.status, LpvSimulationStatus::kCompleted) << sim.message;
  EXPECT_EQ(sim.samples_outside_grid, 0);
  EXPECT_EQ(sim.samples_rate_violation, 0);
  EXPECT_TRUE(sim.states.allFinite());
  // Bounded response: the L2 gain bound caps the energy of the errors.
  double e2 = 0.0, d2 = 0.0;
  for (int k = 0; k < static_cast<int>(sim.time_s.size()); ++k) {
    e2 += sim.outputs.col(k).squaredNorm();
    d2 += input(sim.time_s[k]).squaredNorm();
  }
  EXPECT_LE(std::sqrt(e2 / d2), r.gamma);
}

TEST(LpvSynthesis, UncontrollableUnstablePlantIsInfeasibleNotACrash) {
  SchedulingParameter p{"p", "", {0.0, 1.0}};
  const auto plant = GriddedLpvSystem::from_function({p}, [](const Eigen::VectorXd&) {
    // x' = x + d (u has no effect), e = [x; u], y = x + d.
    Eigen::MatrixXd A = Eigen::MatrixXd::Ones(1, 1), B(1, 2), C(3, 1), D(3, 2);
    B << 1, 0;
    C << 1, 0, 1;
    D << 0, 0, 0, 1, 1, 0;
    return lti::make_state_space(A, B, C, D, {"x"}, {"d", "u"}, {"e1", "e2", "y"});
  });
  const SynthesisChannels ch{{"d"}, {"u"}, {"e1", "e2"}, {"y"}};
  const SynthesisResult r = synthesize_output_feedback(plant, ch);
  EXPECT_EQ(r.status, SynthesisStatus::kInfeasible) << r.FullReport();
  EXPECT_FALSE(r.ok());
  SynthesisChannels sf = ch;
  sf.measurements.clear();
  const SynthesisResult s = synthesize_state_feedback(plant, sf);
  EXPECT_EQ(s.status, SynthesisStatus::kInfeasible) << s.FullReport();
}

TEST(LpvSynthesis, RegularityAssumptionsAreCheckedPerNode) {
  const GriddedLpvSystem H = testing::rotation_interconnection(testing::rotation_plant(5.0));
  // Without the control weights in the errors, D12 loses column rank.
  SynthesisChannels ch = rotation_channels();
  ch.errors = {"ep1", "ep2"};
  try {
    (void)synthesize_output_feedback(H, ch);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("D12"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("node 0"), std::string::npos) << e.what();
  }
  // Without the sensor noise, D21 loses row rank.
  ch = rotation_channels();
  ch.disturbances = {"df", "dr1", "dr2"};
  try {
    (void)synthesize_output_feedback(H, ch);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("D21"), std::string::npos) << e.what();
  }
  ch = rotation_channels();
  ch.controls = {"u1", "u3"};
  try {
    (void)synthesize_output_feedback(H, ch);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("u3"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace aerolpv::lpv

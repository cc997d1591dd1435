// SPDX-License-Identifier: Apache-2.0
// LPV induced-L2 analysis against LPVTools' grid-analysis tutorial
// (Peni & Seiler, ACC 2015) and the orderings every bound must respect.
#include "aerolpv/lpv/lpv_norm.h"

#include <cmath>

#include <gtest/gtest.h>

#include "aerolpv/core/error.h"
#include "aerolpv/lpv/lpv_simulation.h"
#include "lpv/lpv_reference_systems.h"

namespace aerolpv::lpv {
namespace {

TEST(LpvNorm, DeltaCommutatorHasZeroNodalNormsAndTheTutorialsRateUnboundedBound) {
  const GriddedLpvSystem H = testing::delta_commutator();
  const LpvNormResult r = lpv_norm(H);
  ASSERT_TRUE(r.ok()) << r.FullReport();
  for (const auto& node : r.nodes) EXPECT_LT(node.hinf.norm, 1e-9) << node.point;
  EXPECT_LT(r.lower_bound, 1e-9);
  // LPVTools (LMI Lab) prints 1.0024 for lpvnorm(H) on this grid. LMI Lab
  // stops at a relative accuracy of about 1e-2..1e-3 on such problems, so
  // agreement to 0.5 % is what the definition allows.
  EXPECT_NEAR(r.upper_bound, 1.0024, 0.005) << r.FullReport();
  EXPECT_LT(r.worst_lmi_eigenvalue, 0.0);
}

TEST(LpvNorm, RateBoundedBoundsRiseWithTheRateAndStayBelowTheRateUnboundedOne) {
  const GriddedLpvSystem H0 = testing::delta_commutator();
  const double unbounded = lpv_norm(H0).upper_bound;
  double previous = 0.0;
  for (double rate : {0.01, 0.05, 0.2, 1.0, 4.0}) {
    const GriddedLpvSystem H = H0.with_rate_bounds("delta", -rate, rate);
    LpvNormOptions opt;
    opt.basis = polynomial_basis(H, "delta", 3);  // [1, delta, delta^2, delta^3]
    const LpvNormResult r = lpv_norm(H, opt);
    ASSERT_TRUE(r.ok()) << "rate " << rate << "\n" << r.FullReport();
    EXPECT_GE(r.upper_bound, r.lower_bound);
    EXPECT_LE(r.upper_bound, unbounded * (1.0 + 1e-6)) << "rate " << rate;
    EXPECT_GE(r.upper_bound, previous * (1.0 - 1e-6)) << "rate " << rate;
    previous = r.upper_bound;
  }
  EXPECT_GT(previous, 0.0);
}

TEST(LpvNorm, EmpiricalGainOnRandomTrajectoriesNeverExceedsTheBound) {
  const GriddedLpvSystem H = testing::delta_commutator(1.0);
  LpvNormOptions opt;
  opt.basis = polynomial_basis(H, "delta", 3);
  const LpvNormResult r = lpv_norm(H, opt);
  ASSERT_TRUE(r.ok()) << r.FullReport();
  const EmpiricalGain g = estimate_l2_gain(H, 12, 20.0, 3);
  EXPECT_EQ(g.violations, 0);
  EXPECT_GT(g.gain, 0.0);
  EXPECT_LE(g.gain, r.upper_bound);
}

TEST(LpvNorm, UnstableNodeMeansAnInfiniteNorm) {
  SchedulingParameter p{"p", "", {0.0, 1.0}};
  const auto sys = GriddedLpvSystem::from_function({p}, [](const Eigen::VectorXd& r) {
    return lti::make_state_space(Eigen::MatrixXd::Constant(1, 1, r(0) - 0.5), Eigen::MatrixXd::Ones(1, 1),
                                 Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Zero(1, 1));
  });
  const LpvNormResult r = lpv_norm(sys);
  EXPECT_EQ(r.status, LpvNormStatus::kUnstableNode);
  EXPECT_TRUE(std::isinf(r.upper_bound));
  EXPECT_NE(r.message.find("p = 1"), std::string::npos) << r.message;
}

TEST(LpvNorm, MaskedNodesAreLeftOut) {
  SchedulingParameter p{"p", "", {0.0, 1.0, 2.0}};
  // The node at p = 2 is unstable but masked out.
  const auto sys = GriddedLpvSystem::from_function({p}, [](const Eigen::VectorXd& r) {
    return lti::make_state_space(Eigen::MatrixXd::Constant(1, 1, r(0) - 1.5), Eigen::MatrixXd::Ones(1, 1),
                                 Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Zero(1, 1));
  }, {true, true, false});
  const LpvNormResult r = lpv_norm(sys);
  ASSERT_TRUE(r.ok()) << r.FullReport();
  EXPECT_EQ(r.nodes.size(), 2u);
  // Pointwise norms are 1/1.5 and 1/0.5: a common P for a(p) in {-1.5,-0.5}
  // gives exactly the worst nodal norm 2 for this scalar system.
  EXPECT_NEAR(r.lower_bound, 2.0, 1e-8);
  EXPECT_NEAR(r.upper_bound, 2.0, 1e-4);
}

TEST(LpvNorm, BasisOnARateUnboundedParameterIsAnErrorNamingIt) {
  const GriddedLpvSystem H = testing::delta_commutator();
  LpvNormOptions opt;
  opt.basis = polynomial_basis(H, "delta", 1);
  try {
    (void)lpv_norm(H, opt);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("delta"), std::string::npos) << e.what();
  }
}

TEST(LpvSystem, InvalidInputNamesTheNodeAndField) {
  SchedulingParameter p{"p", "", {0.0, 1.0}};
  std::vector<lti::StateSpace> nodes = {
      lti::make_state_space(Eigen::MatrixXd::Zero(1, 1), Eigen::MatrixXd::Ones(1, 1), Eigen::MatrixXd::Ones(1, 1),
                            Eigen::MatrixXd::Zero(1, 1)),
      lti::make_state_space(Eigen::MatrixXd::Zero(2, 2), Eigen::MatrixXd::Ones(2, 1), Eigen::MatrixXd::Ones(1, 2),
                            Eigen::MatrixXd::Zero(1, 1))};
  try {
    GriddedLpvSystem sys({p}, nodes);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("node 1"), std::string::npos) << e.what();
  }
  SchedulingParameter bad{"q", "", {0.0, 1.0}, 2.0, 1.0};
  try {
    GriddedLpvSystem sys({bad}, {nodes[0], nodes[0]});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rate_min <= rate_max"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace aerolpv::lpv

// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/qlpv/jacobian_grid_model.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "aerolpv/core/error.h"
#include "aerolpv/qlpv/jacobian_model.h"
#include "qlpv/qlpv_test_support.h"

namespace aerolpv {
namespace {

using ::testing::HasSubstr;
using units::kDegToRad;

/// A 3 x 3 x 3 grid with the paper's trim point as its centre node.
JacobianGridModelOptions small_grid() {
  JacobianGridModelOptions o;
  o.grid.alpha_rad = {1.29 * kDegToRad, 2.29 * kDegToRad, 3.29 * kDegToRad};
  o.grid.speed_m_s = {193.0, 203.0, 213.0};
  o.grid.altitude_m = {6000.0, 7000.0, 8000.0};
  return o;
}

TEST(QlpvJacobianGrid, GridDataAndExportStruct) {
  LpvGridSummary summary;
  const GriddedLpvModel g = build_gridded_lpv_model(*test::b747(), {}, small_grid().grid, &summary);
  EXPECT_EQ(g.size(), 27u);
  EXPECT_EQ(summary.points, 27);
  EXPECT_EQ(g.a.size(), 27u);
  EXPECT_EQ(g.acceptable.size(), 27u);
  EXPECT_EQ(g.index(1, 1, 1), 13u);
  EXPECT_EQ(g.index(2, 0, 0), 2u);
  EXPECT_EQ(g.index(0, 1, 0), 3u);
  EXPECT_EQ(g.index(0, 0, 1), 9u);
  const size_t c = g.index(1, 1, 1);
  EXPECT_EQ(g.acceptable[c], 1);
  EXPECT_NEAR(g.x_eq[c](StateIndex::kAlpha), 2.29 * kDegToRad, 1e-15);
  EXPECT_TRUE(g.u_eq[c].isApprox(test::paper_trim().controls.to_vector(), 1e-9));
  EXPECT_LT(g.xdot_eq[c].cwiseAbs().maxCoeff(), 1e-9);
  // At (3.29 deg, 203 m/s) the stabilizer is beyond +3 deg: marked, not replaced.
  const size_t bad = g.index(2, 1, 1);
  EXPECT_EQ(g.acceptable[bad], 0);
  EXPECT_EQ(g.converged[bad], 1);
  EXPECT_THAT(g.trim_message[bad], HasSubstr("stabilizer"));
  EXPECT_GT(g.u_eq[bad](InputIndex::kStabilizer), test::b747()->limits.stabilizer_max_rad);
  const nlohmann::json j = g.to_json();
  EXPECT_EQ(j["A"].size(), 27u);
  EXPECT_EQ(j["acceptable"].size(), 27u);
  EXPECT_EQ(summary.acceptable, g.num_acceptable());
}

TEST(QlpvJacobianGrid, EqualsTheRetrimmingJacobianModelAtNodes) {
  const auto ac = test::b747();
  const JacobianGridModel grid(ac, {}, small_grid());
  EXPECT_EQ(grid.name(), "jacobian-grid");
  const JacobianModel jac(ac, {});
  const GriddedLpvModel& g = grid.grid();
  for (size_t p = 0; p < g.size(); ++p) {
    if (!g.converged[p]) continue;
    StateVectord x = g.x_eq[p];
    x(StateIndex::kPitchRate) = 0.01;
    x(StateIndex::kPitch) += 0.02;
    const InputVectord u = g.u_eq[p] + InputVectord(0.01, 0.0, 1000.0);
    const StateVectord a = test::rhs(grid, x, u), b = test::rhs(jac, x, u);
    EXPECT_LT(test::scaled_rates(*ac, a - b, x(StateIndex::kSpeed)).cwiseAbs().maxCoeff(), 1e-9) << "node " << p;
  }
}

TEST(QlpvJacobianGrid, InterpolationReproducesTheTrimStateAndIsZeroAtTheTrim) {
  const JacobianGridModel grid(test::b747(), {}, small_grid());
  const Eigen::Vector3d z(2.0 * kDegToRad, 199.0, 7400.0);
  const JacobianGridModel::Interpolated m = grid.interpolate(z);
  EXPECT_NEAR(m.x_eq(StateIndex::kAlpha), z(0), 1e-15);
  EXPECT_NEAR(m.x_eq(StateIndex::kPitch), z(0), 1e-15);
  EXPECT_NEAR(m.x_eq(StateIndex::kSpeed), z(1), 1e-12);
  EXPECT_NEAR(m.x_eq(StateIndex::kAltitude), z(2), 1e-10);
  EXPECT_EQ(m.x_eq(StateIndex::kPitchRate), 0.0);
  EXPECT_FALSE(m.clamped);
  const TrimResult& t = test::paper_trim();
  const StateVectord f = test::rhs(grid, t.state.to_vector(), t.controls.to_vector());
  EXPECT_LT(test::scaled_rates(*test::b747(), f, 203.0).cwiseAbs().maxCoeff(), 1e-10);
  // Outside the grid: held, counted as a clamped lookup.
  EvalDiagnostics diag;
  StateVectord x = t.state.to_vector();
  x(StateIndex::kAltitude) = 9000.0;
  StateVectord xdot;
  grid.derivatives(0.0, x, t.controls.to_vector(), xdot, diag);
  EXPECT_EQ(diag.clamped_lookups, 1);
  EXPECT_THAT(diag.first_clamped_table, HasSubstr("altitude above the grid"));
}

TEST(QlpvJacobianGrid, OffNodeTrimIsNotAnEquilibriumUnlessInserted) {
  // Default grid: the paper point (2.29 deg, 203 m/s) is not a node; the
  // interpolated u_eq there is not its trim, so the model is not at rest.
  const TrimResult& t = test::paper_trim();
  const JacobianGridModel plain(test::b747(), {}, JacobianGridModelOptions{});
  const StateVectord f = test::rhs(plain, t.state.to_vector(), t.controls.to_vector());
  EXPECT_GT(test::scaled_rates(*test::b747(), f, 203.0).cwiseAbs().maxCoeff(), 1e-5);
  JacobianGridModelOptions o;
  o.grid.insert_point = Eigen::Vector3d(t.state.alpha_rad, t.state.speed_m_s, t.state.altitude_m);
  const JacobianGridModel inserted(test::b747(), {}, o);
  EXPECT_EQ(inserted.grid().alpha_rad.size(), plain.grid().alpha_rad.size() + 1);
  EXPECT_EQ(inserted.grid().speed_m_s.size(), plain.grid().speed_m_s.size() + 1);
  EXPECT_EQ(inserted.grid().altitude_m.size(), plain.grid().altitude_m.size());  // 7000 m is a node
  const StateVectord g = test::rhs(inserted, t.state.to_vector(), t.controls.to_vector());
  EXPECT_LT(test::scaled_rates(*test::b747(), g, 203.0).cwiseAbs().maxCoeff(), 1e-10);
  o.grid.insert_point = Eigen::Vector3d(std::nan(""), 0.0, 0.0);
  EXPECT_THROW(JacobianGridModel(test::b747(), {}, o), InputError);
}

TEST(QlpvJacobianGrid, FailedGridPointsFollowThePolicy) {
  JacobianGridModelOptions o = small_grid();
  o.policy = TrimFailurePolicy::kStop;
  o.criterion = TrimFailureCriterion::kNotAcceptable;
  const JacobianGridModel stop(test::b747(), {}, o);
  const TrimResult& t = test::paper_trim();
  StateVectord x = t.state.to_vector();
  x(StateIndex::kAlpha) += 0.5 * kDegToRad;  // the cell towards 3.29 deg touches unacceptable nodes
  EvalDiagnostics diag;
  StateVectord xdot;
  stop.derivatives(3.25, x, t.controls.to_vector(), xdot, diag);
  EXPECT_TRUE(diag.stop_requested);
  EXPECT_THAT(diag.stop_message, HasSubstr("trim failed at t = 3.25 s"));
  EXPECT_THAT(diag.stop_message, HasSubstr("grid point (alpha 3.29 deg"));
  EXPECT_TRUE(xdot.allFinite());

  o.policy = TrimFailurePolicy::kContinue;
  const JacobianGridModel go(test::b747(), {}, o);
  EvalDiagnostics d2;
  go.derivatives(3.25, x, t.controls.to_vector(), xdot, d2);
  go.derivatives(3.5, x, t.controls.to_vector(), xdot, d2);
  EXPECT_FALSE(d2.stop_requested);
  EXPECT_EQ(d2.trim_failures, 2);
  EXPECT_DOUBLE_EQ(d2.first_trim_failure_time_s, 3.25);

  // The default criterion: only unconverged grid points fail.
  JacobianGridModelOptions lenient = small_grid();
  lenient.policy = TrimFailurePolicy::kStop;
  const JacobianGridModel converged_only(test::b747(), {}, lenient);
  EvalDiagnostics d3;
  converged_only.derivatives(3.25, x, t.controls.to_vector(), xdot, d3);
  EXPECT_FALSE(d3.stop_requested);
  EXPECT_EQ(d3.trim_failures, 0);
}

TEST(QlpvJacobianGrid, BadInput) {
  JacobianGridModelOptions o = small_grid();
  o.grid.speed_m_s = {203.0, 193.0};
  try {
    JacobianGridModel m(test::b747(), {}, o);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("LpvGridOptions.speed_m_s must be strictly increasing"));
  }
  o = small_grid();
  o.grid.alpha_rad = {30.0 * kDegToRad};
  try {
    JacobianGridModel m(test::b747(), {}, o);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("outside the model's range"));
  }
  GriddedLpvModel g = build_gridded_lpv_model(*test::b747(), {}, small_grid().grid);
  g.b.pop_back();
  EXPECT_THROW(JacobianGridModel(g, TrimFailurePolicy::kStop), InputError);
}

}  // namespace
}  // namespace aerolpv

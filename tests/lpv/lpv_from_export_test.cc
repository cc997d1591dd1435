// SPDX-License-Identifier: Apache-2.0
// aerolpv's exports as gridded LPV systems: matrices, names, grid and mask
// carried over, including through a JSON file.
#include "aerolpv/lpv/lpv_from_export.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>

#include "aerolpv/lpv/lpv_norm.h"
#include "test_utilities/temp_dir.h"

namespace aerolpv::lpv {
namespace {

LpvExport two_point_export() {
  LpvExport e;
  e.model = "jacobian-grid";
  e.description = "test";
  e.aircraft = "test";
  e.aero = "reduced";
  e.alpha_rad = {0.01, 0.05};
  e.speed_m_s = {200.0};
  e.altitude_m = {7000.0};
  for (int p = 0; p < 2; ++p) {
    StateMatrix A = StateMatrix::Zero();
    A.diagonal() << -1.0 - p, -2.0, -0.1, -0.3, -0.05;
    A(0, 1) = 0.5;
    InputMatrix B = InputMatrix::Zero();
    B(0, 0) = 1.0;
    B(2, 2) = 1e-4;
    if (p == 1) A(3, 3) = std::numeric_limits<double>::quiet_NaN();  // a failed point
    e.a.push_back(A);
    e.b.push_back(B);
    e.x_eq.push_back(StateVectord::Zero());
    e.u_eq.push_back(InputVectord::Zero());
  }
  e.mask = {1, 0};
  return e;
}

TEST(LpvFromExport, MatricesNamesGridAndMaskCarryOver) {
  const LpvExport e = two_point_export();
  const GriddedLpvSystem s = lpv_system_from_export(e, {{{-0.1, 0.1}, {-2.0, 2.0}, {-20.0, 20.0}}});
  ASSERT_EQ(s.num_nodes(), 2);
  EXPECT_TRUE(s.active(0));
  EXPECT_FALSE(s.active(1));
  EXPECT_EQ(s.parameters()[0].name, "alpha");
  EXPECT_EQ(s.parameters()[2].unit, "m");
  EXPECT_DOUBLE_EQ(s.parameters()[1].rate_max, 2.0);
  EXPECT_EQ(s.state_names()[2], "speed");
  EXPECT_EQ(s.input_names()[2], "thrust");
  EXPECT_TRUE(s.node(0).A.isApprox(Eigen::MatrixXd(e.a[0])));
  EXPECT_TRUE(s.node(0).B.isApprox(Eigen::MatrixXd(e.b[0])));
  EXPECT_TRUE(s.node(1).A.allFinite());
  // The analysis sees only the usable node: node 0's H-infinity norm is the
  // lower bound, and the NaN point never enters an LMI.
  const LpvNormResult r = lpv_norm(s);
  ASSERT_TRUE(r.ok()) << r.FullReport();
  EXPECT_EQ(r.nodes.size(), 1u);
  EXPECT_GE(r.upper_bound, r.lower_bound);
}

TEST(LpvFromExport, ReadsTheJsonExport) {
  const LpvExport e = two_point_export();
  const aerolpv::testing::TempDir tmp("lpv_from_export");
  const auto path = tmp / "export.json";
  {
    std::ofstream out(path);
    out << e.to_json().dump();
  }
  const GriddedLpvSystem s = read_lpv_system(path);
  ASSERT_EQ(s.num_nodes(), 2);
  EXPECT_FALSE(s.active(1));
  EXPECT_TRUE(s.node(0).A.isApprox(Eigen::MatrixXd(e.a[0])));
  EXPECT_FALSE(s.parameters()[0].rate_bounded());
}

}  // namespace
}  // namespace aerolpv::lpv

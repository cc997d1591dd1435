#include <gtest/gtest.h>

#include "aerolpv/core/units.h"
#include "aerolpv/model/longitudinal_dynamics.h"
#include "aerolpv/trim/trim.h"
#include "test_utilities/b747.h"

namespace aerolpv {
namespace {

using units::kDegToRad;
using units::kRadToDeg;

TEST(TrimLevelFlight, PaperPointTrimsInsideLimits) {
  const Aircraft& ac = *test::b747();
  const TrimResult r = trim_level_flight(ac, AeroOptions{}, 2.29 * kDegToRad, 203.0, 7000.0);
  std::cout << r.FullReport();
  EXPECT_TRUE(r.converged);
  EXPECT_TRUE(r.acceptable) << r.message;
  EXPECT_LT(r.residual_norm, 1e-9);
  // The residual is re-evaluated independently of the solver.
  const Eigen::Vector3d res =
      scaled_trim_residual(ac, AeroOptions{}, r.state.to_vector(), r.controls.to_vector());
  EXPECT_LT(res.norm(), 1e-9);
}

}  // namespace
}  // namespace aerolpv

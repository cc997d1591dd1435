// SPDX-License-Identifier: Apache-2.0
// Cross-check of aerolpv::Dopri5 against Boost.Odeint's runge_kutta_dopri5.

#include <array>
#include <cmath>
#include <vector>

#include <boost/numeric/odeint.hpp>
#include <gtest/gtest.h>

#include "aerolpv/sim/dopri5.h"

namespace aerolpv {
namespace {

namespace odeint = boost::numeric::odeint;
using Vec2 = Eigen::Matrix<double, 2, 1>;
using Array2 = std::array<double, 2>;

constexpr double kMu = 2.0;  // Van der Pol stiffness parameter (non-stiff regime)

void van_der_pol(double /*t*/, const Vec2& y, Vec2& dy) {
  dy(0) = y(1);
  dy(1) = kMu * (1.0 - y(0) * y(0)) * y(1) - y(0);
}

struct VanDerPolArray {
  void operator()(const Array2& y, Array2& dy, double /*t*/) const {
    dy[0] = y[1];
    dy[1] = kMu * (1.0 - y[0] * y[0]) * y[1] - y[0];
  }
};

TEST(IntegratorDopri5CrossCheck, MatchesOdeintAdaptiveOnVanDerPol) {
  // Both at tight tolerances; each is accurate to ~1e-10, so they agree to 1e-8.
  std::vector<double> times;
  for (int k = 0; k <= 200; ++k) times.push_back(0.1 * k);

  std::vector<Array2> reference;
  Array2 ya{2.0, 0.0};
  odeint::integrate_times(
      odeint::make_dense_output(1e-12, 1e-12, odeint::runge_kutta_dopri5<Array2>()),
      VanDerPolArray{}, ya, times.begin(), times.end(), 0.01,
      [&reference](const Array2& y, double) { reference.push_back(y); });
  ASSERT_EQ(reference.size(), times.size());

  Dopri5Options o;
  o.rtol = 1e-12;
  o.atol = 1e-12;
  std::vector<Vec2> ours;
  Vec2 y(2.0, 0.0);
  const Dopri5Result r = integrate_dopri5<2>(van_der_pol, 0.0, y, 20.0, o, times,
                                             [&ours](double, const Vec2& yt) { ours.push_back(yt); });
  ASSERT_EQ(r.status, Dopri5Status::kOk);
  ASSERT_EQ(ours.size(), times.size());
  double max_diff = 0.0;
  for (std::size_t k = 0; k < times.size(); ++k) {
    max_diff = std::max(max_diff, std::abs(ours[k](0) - reference[k][0]));
    max_diff = std::max(max_diff, std::abs(ours[k](1) - reference[k][1]));
  }
  EXPECT_LT(max_diff, 1e-8);
}

TEST(IntegratorDopri5CrossCheck, SameTableauAsOdeintAtFixedStep) {
  // With every step accepted at h = 0.01, both apply the identical tableau:
  // agreement to rounding.
  const double h = 0.01;
  Array2 ya{2.0, 0.0};
  odeint::integrate_n_steps(odeint::runge_kutta_dopri5<Array2>(), VanDerPolArray{}, ya, 0.0, h,
                            1000);

  Dopri5Options o;
  o.rtol = 1.0;
  o.atol = 1e6;
  o.initial_step_s = h;
  o.max_step_s = h;
  Vec2 y(2.0, 0.0);
  const Dopri5Result r = integrate_dopri5<2>(van_der_pol, 0.0, y, 10.0, o);
  ASSERT_EQ(r.status, Dopri5Status::kOk);
  EXPECT_EQ(r.counters.accepted_steps, 1000);
  EXPECT_NEAR(y(0), ya[0], 1e-11);
  EXPECT_NEAR(y(1), ya[1], 1e-11);
}

}  // namespace
}  // namespace aerolpv

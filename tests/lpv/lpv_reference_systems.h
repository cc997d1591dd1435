// SPDX-License-Identifier: Apache-2.0
// The LPV systems of the published reference cases, built through the
// library's own interconnection functions.
#pragma once

#include <cmath>
#include <numbers>
#include <vector>

#include <Eigen/Core>

#include "aerolpv/lpv/gridded_lpv_system.h"
#include "aerolpv/lti/state_space.h"

namespace aerolpv::lpv::testing {

inline std::vector<double> linspace(double a, double b, int n) {
  std::vector<double> v(n);
  for (int i = 0; i < n; ++i) v[i] = n == 1 ? a : a + (b - a) * i / (n - 1);
  return v;
}

/// LPVTools' grid-analysis tutorial: H = delta G - G delta, G = 1/(s+1),
/// delta in [-1, 1] on 10 points. x1 = G d, x2 = G (delta d), e = delta x1 - x2.
inline GriddedLpvSystem delta_commutator(double rate_bound = INFINITY) {
  SchedulingParameter delta{"delta", "", linspace(-1.0, 1.0, 10), -rate_bound, rate_bound};
  return GriddedLpvSystem::from_function({delta}, [](const Eigen::VectorXd& r) {
    const double d = r(0);
    Eigen::MatrixXd A = -Eigen::MatrixXd::Identity(2, 2), B(2, 1), C(1, 2), D = Eigen::MatrixXd::Zero(1, 1);
    B << 1.0, d;
    C << d, -1.0;
    return lti::make_state_space(A, B, C, D, {"x_Gd", "x_Gdeltad"}, {"d"}, {"e"});
  });
}

/// Wu, Yang, Packard & Becker (1996) as in LPVTools' grid-synthesis
/// tutorial: the plant G(rho) on 7 points of [-pi, pi] with rate bound 5.
inline GriddedLpvSystem rotation_plant(double rate_bound = 5.0) {
  SchedulingParameter rho{"rho", "rad", linspace(-std::numbers::pi, std::numbers::pi, 7), -rate_bound,
                          rate_bound};
  return GriddedLpvSystem::from_function({rho}, [](const Eigen::VectorXd& r) {
    const double c = std::cos(r(0)), s = std::sin(r(0));
    Eigen::MatrixXd A(4, 4), B(4, 3), C = Eigen::MatrixXd::Zero(2, 4), D = Eigen::MatrixXd::Zero(2, 3);
    A << 0.75, 2, c, s, 0, 0.5, -s, c, 0, 0, -10, 0, 0, 0, 0, -10;
    B << 0, 0, 0, 3, 0, 0, 0, 10, 0, 0, 0, 10;
    C(0, 0) = C(1, 1) = 1.0;
    return lti::make_state_space(A, B, C, D, {"x1", "x2", "x3", "x4"}, {"f", "u1", "u2"}, {"v1", "v2"});
  });
}

/// The tutorial's weighted interconnection (sysic): inputs [df; dr1 dr2;
/// dn1 dn2; u1 u2], outputs [eu1 eu2 (Wu u); ep1 ep2 (Wp (v - Wr dr));
/// y1 y2 (v - Wr dr + Wn dn)], with W_p = I, W_n = 10 (s+10)/(s+1000) I,
/// W_f = 1, W_u = I/280, W_r = 20/(s+0.2) I.
inline GriddedLpvSystem rotation_interconnection(const GriddedLpvSystem& G) {
  using lti::Summation;
  const lti::StateSpace Wf = lti::static_gain(Eigen::MatrixXd::Identity(1, 1), {"df"}, {"f"});
  const lti::StateSpace Wu = lti::static_gain(Eigen::MatrixXd::Identity(2, 2) / 280.0, {"u1", "u2"}, {"eu1", "eu2"});
  const lti::StateSpace Wn1 = lti::first_order(10.0, 100.0, 1000.0, "dn1", "n1");
  const lti::StateSpace Wn2 = lti::first_order(10.0, 100.0, 1000.0, "dn2", "n2");
  const lti::StateSpace Wr1 = lti::first_order(0.0, 20.0, 0.2, "dr1", "r1");
  const lti::StateSpace Wr2 = lti::first_order(0.0, 20.0, 0.2, "dr2", "r2");
  const std::vector<Summation> sums = {
      {"ep1", {{"v1", 1.0}, {"r1", -1.0}}},
      {"ep2", {{"v2", 1.0}, {"r2", -1.0}}},
      {"y1", {{"v1", 1.0}, {"r1", -1.0}, {"n1", 1.0}}},
      {"y2", {{"v2", 1.0}, {"r2", -1.0}, {"n2", 1.0}}},
  };
  return connect({G, Wf, Wu, Wn1, Wn2, Wr1, Wr2}, sums,
                 {"df", "dr1", "dr2", "dn1", "dn2", "u1", "u2"},
                 {"eu1", "eu2", "ep1", "ep2", "y1", "y2"});
}

}  // namespace aerolpv::lpv::testing

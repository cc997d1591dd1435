// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/qlpv/qlpv_form_model.h"

#include <cstdio>
#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/model/longitudinal_dynamics.h"
#include "aerolpv/trim/trim.h"
#include "linear/finite_difference.h"
#include "test_utilities/b747.h"

namespace aerolpv {
namespace {

using units::kDegToRad;

double uni(std::mt19937& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

/// Accelerations scaled to comparable sizes (g units as in the trim residual;
/// theta' and h' as they are).
StateVectord scaled(const Aircraft& ac, const StateVectord& xdot, double speed) {
  const double g = units::kStandardGravity;
  StateVectord s;
  s(StateIndex::kAlpha) = xdot(StateIndex::kAlpha) * speed / g;
  s(StateIndex::kPitchRate) = xdot(StateIndex::kPitchRate) * ac.params.iyy_kg_m2 /
                              (ac.params.mass_kg * g * ac.params.mean_chord_m);
  s(StateIndex::kSpeed) = xdot(StateIndex::kSpeed) / g;
  s(StateIndex::kPitch) = xdot(StateIndex::kPitch);
  s(StateIndex::kAltitude) = xdot(StateIndex::kAltitude);
  return s;
}

void random_point(std::mt19937& rng, StateVectord& x, InputVectord& u) {
  x << uni(rng, -2.0, 10.0) * kDegToRad, uni(rng, -3.0, 3.0) * kDegToRad, uni(rng, 150.0, 260.0),
      uni(rng, -10.0, 15.0) * kDegToRad, uni(rng, 4000.0, 11000.0);
  u << uni(rng, -10.0, 10.0) * kDegToRad, uni(rng, -5.0, 3.0) * kDegToRad, uni(rng, 1e4, 8e4);
}

TEST(QlpvForm, ExactAtTheExpansionPoint) {
  const Aircraft& ac = *test::b747();
  std::mt19937 rng(31);
  for (AeroModelKind kind : {AeroModelKind::kReduced, AeroModelKind::kComplete}) {
    AeroOptions aero;
    aero.model = kind;
    for (int k = 0; k < 50; ++k) {
      StateVectord x;
      InputVectord u;
      random_point(rng, x, u);
      const double theta_eq = x(StateIndex::kPitch), q_eq = x(StateIndex::kPitchRate);
      const StateVectord f_nl = longitudinal_derivatives<double>(ac, aero, x, u);
      const StateVectord f_form = qlpv_form_derivatives<double>(ac, aero, x, u, theta_eq, q_eq);
      const StateVectord d = scaled(ac, f_form - f_nl, x(StateIndex::kSpeed));
      EXPECT_LT(d.cwiseAbs().maxCoeff(), 1e-12) << "point " << k << " " << to_string(kind);
      const QlpvFormDrag cd = qlpv_form_drag(ac, aero, x, u, theta_eq, q_eq);
      FlightQuantities<double> fq;
      longitudinal_derivatives<double>(ac, aero, x, u, nullptr, &fq);
      EXPECT_NEAR(cd.cd, fq.cd, 1e-14);
    }
  }
}

TEST(QlpvForm, ErrorIsQuadraticInThetaDeviation) {
  // With theta_eq = alpha, gravity enters alpha' as g cos(theta - alpha) / V:
  // the expansion (27-28) misses -(g / V) dth^2 / 2 there (pure second order),
  // while V' and h' see sin(theta - alpha), whose expansion error is cubic.
  const Aircraft& ac = *test::b747();
  const AeroOptions aero;
  StateVectord x;
  x << 3.0 * kDegToRad, 0.0, 200.0, 3.0 * kDegToRad, 7000.0;
  const InputVectord u(-1.0 * kDegToRad, 0.5 * kDegToRad, 42000.0);
  const double theta_eq = x(StateIndex::kPitch);
  const double g = units::kStandardGravity, speed = x(StateIndex::kSpeed);
  double previous = 0.0, previous_v = 0.0;
  for (double dth : {0.08, 0.04, 0.02, 0.01}) {
    StateVectord xp = x;
    xp(StateIndex::kPitch) = theta_eq + dth;
    const StateVectord e = qlpv_form_derivatives<double>(ac, aero, xp, u, theta_eq, 0.0) -
                           longitudinal_derivatives<double>(ac, aero, xp, u);
    const double err = std::abs(e(StateIndex::kAlpha));
    EXPECT_NEAR(err, g / speed * (1.0 - std::cos(dth)), 1e-6 * err + 1e-15) << "dth " << dth;
    const double err_v = std::abs(e(StateIndex::kSpeed));
    EXPECT_LT(err_v, g * dth * dth * dth / 6.0 * 1.01);
    EXPECT_LT(std::abs(e(StateIndex::kAltitude)), speed * dth * dth * dth / 6.0 * 1.01);
    if (previous > 0.0) {
      EXPECT_NEAR(previous / err, 4.0, 0.1) << "dth " << dth;
      EXPECT_NEAR(previous_v / err_v, 8.0, 0.2) << "dth " << dth;
    }
    previous = err;
    previous_v = err_v;
  }
  // theta_eq != alpha: V' sees a second-order term too.
  StateVectord xo = x;
  xo(StateIndex::kPitch) = theta_eq + 0.02;
  const double e1 = std::abs((qlpv_form_derivatives<double>(ac, aero, xo, u, theta_eq + 0.1, 0.0) -
                              longitudinal_derivatives<double>(ac, aero, xo, u))(StateIndex::kSpeed));
  EXPECT_GT(e1, 0.0);
}

TEST(QlpvForm, ErrorIsAtMostQuadraticInPitchRateDeviation) {
  // Only the drag depends non-linearly on q (through CL* and the piecewise
  // linear CD(CL*) table): the error is zero while CL* stays in one table
  // segment and bounded by C (q - q_eq)^2 overall.
  const Aircraft& ac = *test::b747();
  const AeroOptions aero;
  StateVectord x;
  x << 3.0 * kDegToRad, 0.0, 200.0, 3.0 * kDegToRad, 7000.0;
  const InputVectord u(-1.0 * kDegToRad, 0.5 * kDegToRad, 42000.0);
  double worst_ratio = 0.0;
  for (double dq : {0.2, 0.1, 0.05, 0.02, 0.01, 0.001}) {
    StateVectord xp = x;
    xp(StateIndex::kPitchRate) = dq;
    const StateVectord e = qlpv_form_derivatives<double>(ac, aero, xp, u, x(StateIndex::kPitch), 0.0) -
                           longitudinal_derivatives<double>(ac, aero, xp, u);
    // Only V' and the moment's CN transfer see the drag.
    EXPECT_LT(std::abs(e(StateIndex::kAlpha)), 1e-12);
    EXPECT_EQ(e(StateIndex::kPitch), 0.0);
    EXPECT_EQ(e(StateIndex::kAltitude), 0.0);
    worst_ratio = std::max(worst_ratio, std::abs(e(StateIndex::kSpeed)) / (dq * dq));
  }
  EXPECT_LT(worst_ratio, 1.0);  // m/s^2 per (rad/s)^2
}

TEST(QlpvForm, DragDerivativeMatchesFiniteDifferences) {
  const Aircraft& ac = *test::b747();
  std::mt19937 rng(5);
  for (AeroModelKind kind : {AeroModelKind::kReduced, AeroModelKind::kComplete}) {
    AeroOptions aero;
    aero.model = kind;
    int compared = 0;
    for (int k = 0; k < 30; ++k) {
      StateVectord x;
      InputVectord u;
      random_point(rng, x, u);
      const double q_eq = x(StateIndex::kPitchRate);
      const QlpvFormDrag d = qlpv_form_drag(ac, aero, x, u, x(StateIndex::kPitch), q_eq);
      auto cd_at = [&](double q) {
        StateVectord xq = x;
        xq(StateIndex::kPitchRate) = q;
        FlightQuantities<double> fq;
        longitudinal_derivatives<double>(ac, aero, xq, u, nullptr, &fq);
        return fq.cd;
      };
      const double h = 1e-7;
      const double right = (cd_at(q_eq + h) - cd_at(q_eq)) / h, left = (cd_at(q_eq) - cd_at(q_eq - h)) / h;
      if (std::abs(right - left) > 1e-4 * std::abs(right)) continue;  // table breakpoint
      ++compared;
      EXPECT_NEAR(d.dcd_dq, (cd_at(q_eq + h) - cd_at(q_eq - h)) / (2 * h), 1e-6 * std::abs(d.dcd_dq) + 1e-12);
      EXPECT_NEAR(d.cd_at_q_eq, cd_at(q_eq), 1e-15);
    }
    EXPECT_GT(compared, 20);
  }
}

TEST(QlpvForm, MatrixFormEqualsTheRightHandSide) {
  const Aircraft& ac = *test::b747();
  const AeroOptions aero;
  std::mt19937 rng(11);
  for (int k = 0; k < 40; ++k) {
    StateVectord x;
    InputVectord u;
    random_point(rng, x, u);
    const Eigen::Vector3d z(x(StateIndex::kAlpha), x(StateIndex::kSpeed), x(StateIndex::kAltitude));
    const double theta_eq = uni(rng, -5.0, 10.0) * kDegToRad, q_eq = uni(rng, -0.02, 0.02);
    const QlpvFormMatrices m = qlpv_form_matrices(ac, aero, z, theta_eq, q_eq);
    StateVectord v = x;
    v(StateIndex::kPitch) -= theta_eq;
    const StateVectord xdot = m.a * v + m.b * u + m.f;
    const StateVectord rhs = qlpv_form_derivatives<double>(ac, aero, x, u, theta_eq, q_eq);
    const StateVectord d = scaled(ac, xdot - rhs, x(StateIndex::kSpeed));
    EXPECT_LT(d.cwiseAbs().maxCoeff(), 1e-10) << "point " << k;
    // z-columns are zero by construction (all pure-z terms in f).
    for (int c : {StateIndex::kAlpha, StateIndex::kSpeed, StateIndex::kAltitude}) EXPECT_EQ(m.a.col(c).norm(), 0.0);
    // The same from the model object.
    QlpvFormModel model(test::b747(), aero, theta_eq, q_eq);
    EvalDiagnostics diag;
    StateVectord f_model;
    model.derivatives(0.0, x, u, f_model, diag);
    EXPECT_EQ(f_model, rhs);
    EXPECT_EQ(diag.rhs_evaluations, 1);
  }
}

TEST(QlpvForm, MatricesAndJacobiansMatchCentralDifferences) {
  const Aircraft& ac = *test::b747();
  const AeroOptions aero;
  std::mt19937 rng(13);
  int kinks_j = 0, kinks_m = 0;
  for (int k = 0; k < 30; ++k) {
    StateVectord x;
    InputVectord u;
    random_point(rng, x, u);
    const double theta_eq = uni(rng, -5.0, 10.0) * kDegToRad, q_eq = uni(rng, -0.02, 0.02);
    const auto f = [&](const StateVectord& xx, const InputVectord& uu) {
      return qlpv_form_derivatives<double>(ac, aero, xx, uu, theta_eq, q_eq);
    };
    const test::FiniteDifferenceJacobian fd = test::central_differences(f, x, u);
    const ModelJacobians j = qlpv_form_jacobians(ac, aero, x, u, theta_eq, q_eq);
    kinks_j += test::expect_jacobians_match(j.a, j.b, fd, 1e-6, "qlpv-form jacobian " + std::to_string(k));
    // The eq. (31) matrices are the (q, theta, u) columns.
    const Eigen::Vector3d z(x(StateIndex::kAlpha), x(StateIndex::kSpeed), x(StateIndex::kAltitude));
    const QlpvFormMatrices m = qlpv_form_matrices(ac, aero, z, theta_eq, q_eq, u);
    test::FiniteDifferenceJacobian g = fd;
    for (int c : {StateIndex::kAlpha, StateIndex::kSpeed, StateIndex::kAltitude}) g.j.col(c).setZero();
    kinks_m += test::expect_jacobians_match(m.a, m.b, g, 1e-6, "qlpv-form matrices " + std::to_string(k));
  }
  std::printf("[kinks] %d of %d entries skipped (share %.4f, bound %.4f)\n", kinks_j, 40 * 30,
              test::kink_share(kinks_j, 30), test::kMaxKinkShareRandomPoints);
  EXPECT_LE(test::kink_share(kinks_j, 30), test::kMaxKinkShareRandomPoints) << kinks_j << " skipped as kinks";
  std::printf("[kinks] %d of %d entries skipped (share %.4f, bound %.4f)\n", kinks_m, 40 * 30,
              test::kink_share(kinks_m, 30), test::kMaxKinkShareRandomPoints);
  EXPECT_LE(test::kink_share(kinks_m, 30), test::kMaxKinkShareRandomPoints) << kinks_m << " skipped as kinks";
}

TEST(QlpvForm, ModelNameAndBadInput) {
  QlpvFormModel m(test::b747(), {}, 0.04, 0.0);
  EXPECT_EQ(m.name(), "qlpv-form");
  EXPECT_THROW(QlpvFormModel(nullptr, {}, 0.04, 0.0), InputError);
  EXPECT_THROW(QlpvFormModel(test::b747(), {}, std::nan(""), 0.0), InputError);
}

}  // namespace
}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
// Trim functions of the State Transformation model: w_eq(z), u_eq(z) and
// their derivatives by the implicit-function theorem.
#include <cmath>
#include <iostream>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/linear/jacobian.h"
#include "aerolpv/trim/trim_functions.h"
#include "test_utilities/b747.h"

namespace aerolpv {
namespace {

using units::kDegToRad;

/// Points away from the table breakpoints (alpha_w every 1 deg in Cm_basic;
/// Mach 0.3/0.4/0.5/0.6/0.65/0.7/0.8; altitude every 10,000 ft; CL* every
/// 0.2). The paper's point (2.29 deg, 203 m/s, 7000 m) is at Mach 0.650, a
/// breakpoint of Cm_deltaEO and dCm_aeroelastic, so 200 m/s (Mach 0.640)
/// stands in for it: at a breakpoint AD gives the right-hand segment's
/// derivative and a central difference the mean of the two.
const Eigen::Vector3d kPoints[] = {
    {2.29 * kDegToRad, 200.0, 7000.0},
    {4.5 * kDegToRad, 185.0, 9000.0},   // Table 2, model 2
    {5.5 * kDegToRad, 195.0, 10000.0},  // Table 2, model 3
    {1.3 * kDegToRad, 230.0, 4500.0},
    {3.6 * kDegToRad, 170.0, 5500.0},
};

TEST(TrimFunctions, DwDzIsThePapersEquation32) {
  const Aircraft& ac = *test::b747();
  for (const Eigen::Vector3d& z : kPoints) {
    const TrimFunctionValue v = trim_function(ac, AeroOptions{}, z);
    Eigen::Matrix<double, 2, 3> eq32;
    eq32 << 0, 0, 0,  // dq_eq/dz
        1, 0, 0;      // dtheta_eq/dz
    EXPECT_EQ(v.dw_dz, eq32);
    EXPECT_EQ(v.w_eq(NonSchedulingIndex::kPitchRate), 0.0);
    EXPECT_EQ(v.w_eq(NonSchedulingIndex::kPitch), z(SchedulingIndex::kAlpha));
  }
}

TEST(TrimFunctions, UeqIsThePaperModeTrim) {
  const Aircraft& ac = *test::b747();
  const Eigen::Vector3d& z = kPoints[0];
  const TrimFunctionValue v = trim_function(ac, AeroOptions{}, z);
  const TrimResult r = trim_level_flight(ac, AeroOptions{}, z(0), z(1), z(2));
  ASSERT_TRUE(v.trim.acceptable);
  EXPECT_TRUE(v.derivatives_valid);
  EXPECT_EQ(v.u_eq, r.controls.to_vector());
}

TEST(TrimFunctions, DuDzMatchesCentralDifferencesOfRetrimmedPoints) {
  const Aircraft& ac = *test::b747();
  TrimOptions tight;
  tight.tolerance = 1e-14;
  // Steps small enough for the O(h^2) error (u_eq(alpha) is strongly curved:
  // d2T/dalpha2 ~ 3e8 N/rad^2) and large enough for the 1e-14 trim tolerance.
  const double steps[3] = {1e-5, 1e-3, 0.1};  // rad, m/s, m
  double worst = 0.0;
  for (const AeroModelKind kind : {AeroModelKind::kReduced, AeroModelKind::kComplete}) {
    AeroOptions aero;
    aero.model = kind;
    for (const Eigen::Vector3d& z : kPoints) {
      const TrimFunctionValue v = trim_function(ac, aero, z, tight);
      ASSERT_TRUE(v.derivatives_valid);
      Eigen::Matrix3d fd;
      for (int j = 0; j < 3; ++j) {
        Eigen::Vector3d zp = z, zm = z;
        zp(j) += steps[j];
        zm(j) -= steps[j];
        const TrimResult rp = trim_level_flight(ac, aero, zp(0), zp(1), zp(2), tight);
        const TrimResult rm = trim_level_flight(ac, aero, zm(0), zm(1), zm(2), tight);
        ASSERT_TRUE(rp.converged && rm.converged);
        fd.col(j) = (rp.controls.to_vector() - rm.controls.to_vector()) / (2.0 * steps[j]);
      }
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
          // Relative error, with a floor of 1e-6 of the row's largest entry
          // (in the row's scaled units) for entries that are nearly zero.
          const double scale = std::max(std::abs(v.du_dz(i, j)),
                                        1e-6 * (v.du_dz.row(i).cwiseAbs().cwiseProduct(Eigen::RowVector3d(steps[0], steps[1], steps[2]))).maxCoeff() / steps[j]);
          const double rel = std::abs(v.du_dz(i, j) - fd(i, j)) / scale;
          worst = std::max(worst, rel);
          EXPECT_LT(rel, 1e-5) << fmt::format("{} z = ({}, {}, {}), du[{}]/dz[{}]: IFT {} vs FD {}", to_string(kind),
                                              z(0), z(1), z(2), i, j, v.du_dz(i, j), fd(i, j));
        }
      }
    }
  }
  std::cout << fmt::format("worst relative difference IFT vs central FD: {:.2e}\n", worst);
}

TEST(TrimFunctions, DerivativesZeroTheLinearisedTrimEquations) {
  // d/dz f(x(z), u_eq(z)) = A dx/dz + B du_eq/dz = 0 in the rows V', alpha', q',
  // with A, B from the independent linearisation code path (model_jacobians).
  const Aircraft& ac = *test::b747();
  for (const Eigen::Vector3d& z : kPoints) {
    const TrimFunctionValue v = trim_function(ac, AeroOptions{}, z);
    const ModelJacobians jac = model_jacobians(ac, AeroOptions{}, v.trim.state.to_vector(), v.u_eq);
    Eigen::Matrix<double, kNumStates, 3> dx_dz = Eigen::Matrix<double, kNumStates, 3>::Zero();
    dx_dz(StateIndex::kAlpha, SchedulingIndex::kAlpha) = 1.0;
    dx_dz(StateIndex::kSpeed, SchedulingIndex::kSpeed) = 1.0;
    dx_dz(StateIndex::kAltitude, SchedulingIndex::kAltitude) = 1.0;
    dx_dz.row(StateIndex::kPitchRate) = v.dw_dz.row(NonSchedulingIndex::kPitchRate);
    dx_dz.row(StateIndex::kPitch) = v.dw_dz.row(NonSchedulingIndex::kPitch);
    const Eigen::Matrix<double, kNumStates, 3> total = jac.a * dx_dz + jac.b * v.du_dz;
    for (const int row : {StateIndex::kSpeed, StateIndex::kAlpha, StateIndex::kPitchRate}) {
      const double scale = (jac.a.row(row).cwiseAbs() * dx_dz.cwiseAbs()).maxCoeff() +
                           (jac.b.row(row).cwiseAbs() * v.du_dz.cwiseAbs()).maxCoeff();
      EXPECT_LT(total.row(row).cwiseAbs().maxCoeff(), 1e-12 * scale) << "row " << row;
    }
  }
}

TEST(TrimFunctions, WarmStartGivesTheSameValueInFewerIterations) {
  const Aircraft& ac = *test::b747();
  const Eigen::Vector3d z0 = kPoints[0];
  const TrimFunctionValue cold = trim_function(ac, AeroOptions{}, z0);
  Eigen::Vector3d z1 = z0;
  z1(SchedulingIndex::kSpeed) += 0.3;
  z1(SchedulingIndex::kAlpha) += 0.01 * kDegToRad;
  TrimOptions warm_opt;
  warm_opt.initial_guess = Input::from_vector(cold.u_eq);
  TrimFunctionValue warm;
  trim_function(ac, AeroOptions{}, z1, warm_opt, warm);
  const TrimFunctionValue cold1 = trim_function(ac, AeroOptions{}, z1);
  ASSERT_TRUE(warm.trim.converged);
  EXPECT_EQ(warm.trim.starts, 1);
  EXPECT_LE(warm.trim.iterations, 3);
  EXPECT_LT((warm.u_eq - cold1.u_eq).cwiseQuotient(Eigen::Vector3d(1.0, 1.0, 1e5)).norm(), 1e-12);
  EXPECT_LT((warm.du_dz - cold1.du_dz).norm(), 1e-9 * cold1.du_dz.norm());
}

TEST(TrimFunctions, OutOfRangeZThrowsAndUnacceptableTrimIsReported) {
  const Aircraft& ac = *test::b747();
  EXPECT_THROW(trim_function(ac, AeroOptions{}, Eigen::Vector3d(NAN, 200.0, 7000.0)), InputError);
  EXPECT_THROW(trim_function(ac, AeroOptions{}, Eigen::Vector3d(0.03, 200.0, 20000.0)), InputError);
  // Far outside the trim map: converged but unacceptable, derivatives still valid.
  const TrimFunctionValue v = trim_function(ac, AeroOptions{}, Eigen::Vector3d(10.0 * kDegToRad, 280.0, 7000.0));
  EXPECT_FALSE(v.trim.acceptable);
  EXPECT_FALSE(v.trim.violations.empty());
  EXPECT_EQ(v.derivatives_valid, v.trim.converged);
}

}  // namespace
}  // namespace aerolpv

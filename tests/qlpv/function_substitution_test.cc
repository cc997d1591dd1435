// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/qlpv/function_substitution_model.h"

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "aerolpv/core/error.h"
#include "aerolpv/qlpv/qlpv_form_model.h"
#include "qlpv/qlpv_test_support.h"
#include "test_utilities/temp_dir.h"

namespace aerolpv {
namespace {

using ::testing::HasSubstr;
using units::kDegToRad;

/// The default model (paper trim point, default grid), built once.
const FunctionSubstitutionModel& default_model() {
  static const FunctionSubstitutionModel model(test::b747(), {});
  return model;
}

/// A small grid around the paper's trim point, for the error cases.
FunctionSubstitutionOptions small_options() {
  FunctionSubstitutionOptions o;
  o.decomposition.alpha_rad = {0.0, 5.0 * kDegToRad};
  o.decomposition.speed_m_s = {180.0, 220.0};
  o.decomposition.altitude_m = {6000.0, 8000.0};
  return o;
}

TEST(QlpvFunction, DecompositionIsExactAtEveryGridPoint) {
  const FunctionSubstitutionModel& m = default_model();
  const FunctionDecomposition& d = m.decomposition();
  const FunctionDecompositionSummary& s = m.summary();
  SCOPED_TRACE(s.FullReport());
  ASSERT_TRUE(s.ok()) << s.message;
  ASSERT_EQ(d.f.size(), d.size());
  ASSERT_EQ(d.eps.size(), d.size());
  EXPECT_EQ(s.points, static_cast<int>(d.size()));
  EXPECT_EQ(s.degenerate_points, 1);  // the trim point is a node
  const SchedulingGrid grid = d.grid();
  for (size_t p = 0; p < d.size(); ++p) {
    const Eigen::Vector3d z = grid.point(p);
    const Eigen::Vector3d eta = z - m.z_eq();
    const StateVectord F = m.nonlinear_part(z);
    for (int r = 0; r < kNumStates; ++r) {
      ASSERT_TRUE(is_solution(d.status[p][static_cast<size_t>(r)]));
      EXPECT_LE(std::abs(d.f[p].row(r).dot(eta) - F(r)), 1e-9 * (1.0 + std::abs(F(r)))) << "point " << p << " row " << r;
      EXPECT_TRUE(std::isfinite(d.eps[p](r)));
      EXPECT_GE(d.eps[p](r), 0.0);
      EXPECT_EQ(d.value[p](r), F(r));
    }
  }
  EXPECT_LE(s.max_relative_equality_residual, 1e-9);
  // theta' = q: F_theta = q_eq = 0 everywhere.
  EXPECT_EQ(s.max_eps(StateIndex::kPitch), 0.0);
  EXPECT_EQ(s.status_counts[static_cast<size_t>(LpStatus::Infeasible)], 0);
}

TEST(QlpvFunction, ReferenceCoefficientsAreTheJacobianOfF) {
  const FunctionSubstitutionModel& m = default_model();
  const DecompositionCoefficients f_eq = m.decomposition().f_eq;
  const Eigen::Vector3d z = m.z_eq();
  const double steps[3] = {1e-6, 1e-3, 1e-1};
  for (int i = 0; i < 3; ++i) {
    Eigen::Vector3d zp = z, zm = z;
    zp(i) += steps[i];
    zm(i) -= steps[i];
    const StateVectord fd = (m.nonlinear_part(zp) - m.nonlinear_part(zm)) / (2.0 * steps[i]);
    for (int r = 0; r < kNumStates; ++r) {
      EXPECT_NEAR(f_eq(r, i), fd(r), 1e-6 * std::abs(f_eq(r, i)) + 1e-9 * f_eq.row(r).cwiseAbs().maxCoeff())
          << "row " << r << " col " << i;
    }
  }
  // The trim node carries f = f_eq; F(0) = 0.
  EXPECT_LT(m.nonlinear_part(z).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_EQ(m.decomposition().interpolate(z), f_eq);
}

TEST(QlpvFunction, ZeroAtTheTrimAndEqualToTheEq31FormAtGridNodes) {
  const auto ac = test::b747();
  const FunctionSubstitutionModel& m = default_model();
  EXPECT_EQ(m.name(), "function");
  const StateVectord f0 = test::rhs(m, m.x_eq(), m.u_eq());
  EXPECT_LT(test::scaled_rates(*ac, f0, 203.0).cwiseAbs().maxCoeff(), 1e-10);
  const QlpvFormModel form(ac, {}, m.x_eq()(StateIndex::kPitch), 0.0);
  const SchedulingGrid grid = m.decomposition().grid();
  std::mt19937 rng(8);
  std::uniform_int_distribution<size_t> pick(0, grid.size() - 1);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  for (int k = 0; k < 50; ++k) {
    const Eigen::Vector3d z = grid.point(pick(rng));
    StateVectord x;
    x << z(0), 0.02 * d(rng), z(1), m.x_eq()(StateIndex::kPitch) + 0.05 * d(rng), z(2);
    const InputVectord u = m.u_eq() + InputVectord(0.02 * d(rng), 0.01 * d(rng), 5000.0 * d(rng));
    const StateVectord e = test::scaled_rates(*ac, test::rhs(m, x, u) - test::rhs(form, x, u), z(1));
    EXPECT_LT(e.cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(QlpvFunction, QuasiLpvMatricesGiveTheRightHandSide) {
  const FunctionSubstitutionModel& m = default_model();
  const Eigen::Vector3d z(3.1 * kDegToRad, 190.0, 7300.0);
  const FunctionSubstitutionModel::Matrices mat = m.matrices(z);
  StateVectord x;
  x << z(0), 0.01, z(1), 0.06, z(2);
  const InputVectord u = m.u_eq() + InputVectord(0.01, 0.0, 0.0);
  EXPECT_LT((mat.a * (x - m.x_eq()) + mat.b * (u - m.u_eq()) - test::rhs(m, x, u)).norm(), 1e-13);
  // theta' = q exactly.
  EXPECT_EQ(mat.a(StateIndex::kPitch, StateIndex::kPitchRate), 1.0);
  EXPECT_FALSE(mat.clamped);
}

TEST(QlpvFunction, ExportWritesFAndEpsPerGridPoint) {
  const FunctionDecomposition& d = default_model().decomposition();
  const aerolpv::testing::TempDir tmp("qlpv_decomposition");
  const std::filesystem::path file = tmp / "decomposition.csv";
  write_decomposition_csv(d, file);
  std::ifstream in(file);
  std::string header;
  std::getline(in, header);
  EXPECT_THAT(header, HasSubstr("f_alpha,f_speed,f_altitude"));
  EXPECT_THAT(header, HasSubstr("eps"));
  size_t lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  EXPECT_EQ(lines, d.size() * kNumStates);
  const nlohmann::json j = d.to_json();
  EXPECT_EQ(j["f"].size(), d.size());
  EXPECT_EQ(j["eps"].size(), d.size());
  EXPECT_EQ(j["f"][0].size(), 5u);
  const nlohmann::json s = default_model().summary().to_json();
  EXPECT_EQ(s["status"], "success");
  EXPECT_TRUE(s.contains("max_eps"));
  EXPECT_TRUE(s.contains("status_counts"));
  EXPECT_TRUE(s.contains("solve_time_s"));
}

TEST(QlpvFunction, GlobalLpIsAlsoExact) {
  FunctionSubstitutionOptions o;
  o.decomposition.alpha_rad = {0.0, 2.5 * kDegToRad, 5.0 * kDegToRad};
  o.decomposition.speed_m_s = {180.0, 200.0, 220.0};
  o.decomposition.altitude_m = {6000.0, 7000.0, 8000.0};
  o.decomposition.method = DecompositionMethod::kGlobal;
  const FunctionSubstitutionModel m(test::b747(), {}, o);
  ASSERT_TRUE(m.summary().ok()) << m.summary().message;
  EXPECT_EQ(m.summary().lps, kNumStates);
  EXPECT_LE(m.summary().max_relative_equality_residual, 1e-9);
  const StateVectord f0 = test::rhs(m, m.x_eq(), m.u_eq());
  EXPECT_LT(f0.cwiseAbs().maxCoeff(), 1e-9);
}

TEST(QlpvFunction, RejectsATrimPointThatDoesNotTrimAcceptably) {
  FunctionSubstitutionOptions o = small_options();
  o.trim_speed_m_s = 215.0;  // alpha 2.29 deg at 215 m/s needs stabilizer > +3 deg
  try {
    FunctionSubstitutionModel m(test::b747(), {}, o);
    ADD_FAILURE() << "no throw";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("does not trim acceptably"));
    EXPECT_THAT(e.what(), HasSubstr("stabilizer"));
  }
  o = small_options();
  o.trim_alpha_rad = 40.0 * kDegToRad;  // outside the data
  EXPECT_THROW(FunctionSubstitutionModel(test::b747(), {}, o), InputError);
}

TEST(QlpvFunction, RejectsAGridThatDoesNotContainTheTrimPoint) {
  FunctionSubstitutionOptions o = small_options();
  o.decomposition.speed_m_s = {100.0, 150.0};
  try {
    FunctionSubstitutionModel m(test::b747(), {}, o);
    ADD_FAILURE() << "no throw";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("does not contain the trim point"));
  }
}

TEST(QlpvFunction, RejectsNegativeGammaAndBadGrids) {
  FunctionSubstitutionOptions o = small_options();
  o.decomposition.gamma = -0.1;
  try {
    FunctionSubstitutionModel m(test::b747(), {}, o);
    ADD_FAILURE() << "no throw";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("FunctionDecompositionOptions.gamma = -0.1"));
  }
  o = small_options();
  o.decomposition.altitude_m = {};
  EXPECT_THROW(FunctionSubstitutionModel(test::b747(), {}, o), InputError);
  o = small_options();
  o.decomposition.scales(1) = 0.0;
  EXPECT_THROW(FunctionSubstitutionModel(test::b747(), {}, o), InputError);
  o = small_options();
  o.trim_altitude_m = std::nan("");
  EXPECT_THROW(FunctionSubstitutionModel(test::b747(), {}, o), InputError);
}

TEST(QlpvFunction, InfeasibleLpIsAnErrorNamingPointAndRow) {
  // F(0) != 0: at the trim node (eta = 0) no bounded f exists.
  FunctionDecompositionOptions o;
  o.alpha_rad = {0.0, 0.1};
  o.speed_m_s = {190.0, 210.0};
  o.altitude_m = {6000.0, 8000.0};
  const Eigen::Vector3d z_eq(0.05, 200.0, 7000.0);
  const auto F = [&](const Eigen::Vector3d& z) {
    StateVectord v = StateVectord::Zero();
    v(StateIndex::kSpeed) = 1.0 + (z - z_eq).sum();
    return v;
  };
  FunctionDecompositionSummary s;
  const FunctionDecomposition d = decompose_function(F, z_eq, DecompositionCoefficients::Zero(), o, s);
  EXPECT_FALSE(s.ok());
  EXPECT_THAT(s.message, HasSubstr("row 'speed'"));
  EXPECT_THAT(s.message, HasSubstr("grid point"));
  EXPECT_THAT(s.message, HasSubstr("Infeasible"));
  EXPECT_GE(s.status_counts[static_cast<size_t>(LpStatus::Infeasible)], 1);
  EXPECT_EQ(d.degenerate[d.index(1, 1, 1)], 1);
}

TEST(QlpvFunction, ModelRefusesAFailedDecomposition) {
  // The same failure through the model: a degenerate tolerance so large that
  // every point counts as eta = 0 while F != 0 there.
  FunctionSubstitutionOptions o = small_options();
  o.decomposition.degenerate_tol = 1e9;
  try {
    FunctionSubstitutionModel m(test::b747(), {}, o);
    ADD_FAILURE() << "no throw";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("the decomposition failed, no model built"));
    EXPECT_THAT(e.what(), HasSubstr("grid point"));
    EXPECT_THAT(e.what(), HasSubstr("row '"));
  }
}

TEST(QlpvFunction, RawUnitsOptionStillExact) {
  FunctionSubstitutionOptions o = small_options();
  o.decomposition.normalize = false;
  const FunctionSubstitutionModel m(test::b747(), {}, o);
  ASSERT_TRUE(m.summary().ok());
  EXPECT_LE(m.summary().max_relative_equality_residual, 1e-9);
  EXPECT_FALSE(m.decomposition().normalized);
}

}  // namespace
}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
// Property tests of the quasi-LPV models (rapidcheck): at a random trim
// point, every model that make_model() builds has the nonlinear model's
// right-hand side: xdot ~ 0, the same as the nonlinear xdot.
// The gridded models get a 3 x 3 x 3 grid around the trim point (which is a
// grid node), so that a case costs 27 trims instead of the default ~1200.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/model/nonlinear_model.h"
#include "aerolpv/qlpv/model_factory.h"
#include "aerolpv/trim/trim.h"
#include "property/property_generators.h"
#include "test_utilities/b747.h"

namespace aerolpv {
namespace {

using property::uniform;
using units::kDegToRad;

void check_model_at_trim(std::string_view name) {
  const auto& ac = test::b747();
  const AeroOptions aero;
  ModelFactoryOptions opt;
  opt.trim_speed_m_s = *uniform(170.0, 250.0);
  opt.trim_altitude_m = *uniform(4000.0, 11000.0);
  // A level-flight alpha that trims: the conventional trim with the elevator
  // held at a random small deflection (the stabilizer trims).
  const TrimResult conventional =
      trim_conventional(*ac, aero, opt.trim_speed_m_s, opt.trim_altitude_m, 0.0, FixedEffector::kElevator,
                        *uniform(-2.0, 2.0) * kDegToRad);
  RC_PRE(conventional.acceptable);
  opt.trim_alpha_rad = conventional.state.alpha_rad;
  const TrimResult trim = trim_level_flight(*ac, aero, opt.trim_alpha_rad, opt.trim_speed_m_s, opt.trim_altitude_m);
  RC_PRE(trim.acceptable);
  const double da = 1.0 * kDegToRad, dv = 10.0, dh = 1000.0;
  opt.jacobian_grid.alpha_rad = {opt.trim_alpha_rad - da, opt.trim_alpha_rad, opt.trim_alpha_rad + da};
  opt.jacobian_grid.speed_m_s = {opt.trim_speed_m_s - dv, opt.trim_speed_m_s, opt.trim_speed_m_s + dv};
  opt.jacobian_grid.altitude_m = {opt.trim_altitude_m - dh, opt.trim_altitude_m, opt.trim_altitude_m + dh};
  opt.function_grid.alpha_rad = {opt.trim_alpha_rad - 2 * da, opt.trim_alpha_rad + 2 * da};
  opt.function_grid.speed_m_s = {opt.trim_speed_m_s - 2 * dv, opt.trim_speed_m_s + 2 * dv};
  opt.function_grid.altitude_m = {opt.trim_altitude_m - dh, opt.trim_altitude_m + dh};
  opt.function_grid.insert_trim_point = true;
  std::unique_ptr<DynamicModel> model;
  try {
    model = make_model(name, ac, aero, opt);
  } catch (const InputError& e) {
    RC_FAIL(std::string(name) + " could not be built at an acceptable trim point: " + e.what());
  }
  const StateVectord x = trim.state.to_vector();
  const InputVectord u = trim.controls.to_vector();
  StateVectord f_nl, f_model;
  EvalDiagnostics d_nl, d_model;
  NonlinearModel(ac, aero).derivatives(0.0, x, u, f_nl, d_nl);
  model->derivatives(0.0, x, u, f_model, d_model);
  RC_ASSERT(!d_model.stop_requested);
  // Scaled like the trim residual: V' / g, alpha' V / g, q' Iyy / (m g cbar), in g;
  // theta' and h' exactly.
  const double g = units::kStandardGravity;
  const double m = ac->params.mass_kg, cbar = ac->params.mean_chord_m, iyy = ac->params.iyy_kg_m2;
  const double v = x(StateIndex::kSpeed);
  auto scaled = [&](const StateVectord& f) {
    Eigen::Vector3d s;
    s << f(StateIndex::kSpeed) / g, f(StateIndex::kAlpha) * v / g, f(StateIndex::kPitchRate) * iyy / (m * g * cbar);
    return s;
  };
  RC_ASSERT(scaled(f_nl).norm() < 1e-9);
  RC_ASSERT(scaled(f_model).norm() < 1e-8);
  RC_ASSERT((scaled(f_model) - scaled(f_nl)).norm() < 1e-8);
  RC_ASSERT(std::abs(f_model(StateIndex::kPitch) - f_nl(StateIndex::kPitch)) <= 1e-12);
  RC_ASSERT(std::abs(f_model(StateIndex::kAltitude) - f_nl(StateIndex::kAltitude)) <= 1e-9);
}

AEROLPV_PROP(PropertyQlpv, QlpvFormEqualsNonlinearAtItsTrim, 500, ()) { check_model_at_trim("qlpv-form"); }
AEROLPV_PROP(PropertyQlpv, JacobianEqualsNonlinearAtItsTrim, 300, ()) { check_model_at_trim("jacobian"); }
AEROLPV_PROP(PropertyQlpv, JacobianGridEqualsNonlinearAtItsTrim, 200, ()) { check_model_at_trim("jacobian-grid"); }
AEROLPV_PROP(PropertyQlpv, StateTransformationEqualsNonlinearAtItsTrim, 300, ()) { check_model_at_trim("state"); }
AEROLPV_PROP(PropertyQlpv, FunctionSubstitutionEqualsNonlinearAtItsTrim, 100, ()) { check_model_at_trim("function"); }

TEST(PropertyQlpv, EveryFactoryNameIsCovered) {
  // The properties above cover every quasi-LPV name; a new name must get one.
  for (std::string_view n : kModelNames) {
    EXPECT_TRUE(n == "nonlinear" || n == "qlpv-form" || n == "jacobian" || n == "jacobian-grid" ||
                n == "state" || n == "function")
        << "no property test for model '" << n << "'";
  }
}

}  // namespace
}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
// The pipeline (pipeline/trimmed_simulation.h), the display table
// (model/display_units.h) and the option schemas of SimulationOptions,
// TrimOptions and ModelFactoryOptions (JSON, ranges, degrees, lists), and
// the CLI flags generated from them.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "aerolpv/core/error.h"
#include "aerolpv/core/options_json.h"
#include "aerolpv/model/display_units.h"
#include "aerolpv/model/nonlinear_model.h"
#include "aerolpv/pipeline/trimmed_simulation.h"
#include "aerolpv/sim/signals.h"
#include "test_utilities/b747.h"
#include "test_utilities/cli_runner.h"

namespace aerolpv {
namespace {

using ::testing::HasSubstr;
constexpr double kPi = 3.14159265358979323846;

TEST(DisplayUnits, StatesAndInputsInDegreesWithNullForNonFinite) {
  StateVectord x;
  x << 0.1, -0.02, 203.0, 0.3, 7000.0;
  const nlohmann::json j = state_display_json(x);
  EXPECT_NEAR(j.at("alpha_deg").get<double>(), 0.1 * 180.0 / kPi, 1e-13);
  EXPECT_NEAR(j.at("q_deg_s").get<double>(), -0.02 * 180.0 / kPi, 1e-13);
  EXPECT_EQ(j.at("speed_m_s").get<double>(), 203.0);
  EXPECT_NEAR(j.at("theta_deg").get<double>(), 17.188733853924696, 1e-12);
  EXPECT_EQ(j.at("altitude_m").get<double>(), 7000.0);
  EXPECT_EQ(j.size(), 5u);
  InputVectord u;
  u << -0.01, NAN, 40000.0;
  const nlohmann::json ju = input_display_json(u);
  EXPECT_NEAR(ju.at("elevator_deg").get<double>(), -0.5729577951308232, 1e-14);
  EXPECT_TRUE(ju.at("stabilizer_deg").is_null());  // never a NaN printed as a number
  EXPECT_EQ(ju.at("thrust_n").get<double>(), 40000.0);
}

TEST(TrimmedSimulation, AtRestWithoutInputsAndTheSameAsTheStepsByHand) {
  TrimmedSimulationOptions o;
  o.sim.duration_s = 10.0;
  const TrimmedSimulation rest = run_trimmed_simulation(test::b747(), AeroOptions{}, o, InputSignals{});
  ASSERT_TRUE(rest.result.summary.completed());
  EXPECT_EQ(rest.model_name, "nonlinear");
  EXPECT_EQ(rest.result.time_s.size(), 101u);
  // A trim is an equilibrium: without inputs the state stays there.
  const StateVectord drift = rest.result.states.back() - rest.trim.state.to_vector();
  EXPECT_LT(drift.cwiseAbs().maxCoeff(), 1e-6) << drift.transpose();
  EXPECT_NEAR(rest.trim.state.alpha_rad, 2.29 * kPi / 180.0, 1e-15);

  // With an input: the same run as trim + NonlinearModel + simulate by hand.
  const InputSignals step = parse_input_specs({"elevator=step:2:-0.5"}, ".");
  const TrimmedSimulation run = run_trimmed_simulation(test::b747(), AeroOptions{}, o, step);
  const TrimResult trim = trim_level_flight(*test::b747(), AeroOptions{}, o.start.alpha_rad, o.start.speed_m_s,
                                            o.start.altitude_m);
  const NonlinearModel model(test::b747(), AeroOptions{});
  const SimulationResult by_hand = simulate(model, trim.state.to_vector(), trim.controls.to_vector(), step, o.sim);
  ASSERT_EQ(run.result.states.size(), by_hand.states.size());
  EXPECT_EQ(run.result.states.back(), by_hand.states.back());
  const nlohmann::json j = run.summary_json();
  EXPECT_EQ(j.at("status"), "completed");
  EXPECT_NEAR(j.at("final_state").at("alpha_deg").get<double>(), by_hand.states.back()(0) * 180.0 / kPi, 1e-12);
  EXPECT_EQ(j.at("samples").get<long>(), 101);
}

TEST(TrimmedSimulation, UnacceptableStartIsRejectedOrAcceptedAsAsked) {
  // alpha 12 deg at 250 m/s: converges far outside the effector limits (docs/reliability.md).
  const FlightPoint bad{12.0 * kPi / 180.0, 250.0, 7000.0};
  try {
    trim_start(*test::b747(), AeroOptions{}, bad, UnacceptableStart::kReject);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot start: the trim at alpha 12 deg, 250 m/s, 7000 m is not acceptable"));
    EXPECT_THAT(e.what(), HasSubstr("elevator"));
  }
  const TrimResult accepted = trim_start(*test::b747(), AeroOptions{}, bad, UnacceptableStart::kAccept);
  EXPECT_TRUE(accepted.converged);
  EXPECT_FALSE(accepted.acceptable);
  EXPECT_THAT(trim_problems(accepted), HasSubstr("above its maximum"));
  TrimmedSimulationOptions o;
  o.model = "lpv";
  EXPECT_THROW(run_trimmed_simulation(test::b747(), AeroOptions{}, o, InputSignals{}), InputError);
}

TEST(TrimmedSimulation, FactoryTrimPointAtTheStart) {
  const FlightPoint p{0.05, 210.0, 8000.0};
  const ModelFactoryOptions f = factory_options_at({}, p);
  EXPECT_EQ(f.trim_alpha_rad, 0.05);
  EXPECT_EQ(f.trim_speed_m_s, 210.0);
  EXPECT_EQ(f.trim_altitude_m, 8000.0);
  EXPECT_EQ(f.gamma, ModelFactoryOptions{}.gamma);
}

TEST(OptionSchemas, SimulationOptionsJsonRangesAndCrossFieldLimits) {
  SimulationOptions o;
  nlohmann::json j = options_to_json(o);
  EXPECT_EQ(j.at("integrator"), "dopri5");
  EXPECT_EQ(j.at("duration_s"), 60.0);
  options_from_json(nlohmann::json::parse(R"({"integrator": "rk4", "fixed_step_s": 0.02})"), &o, "sim");
  EXPECT_EQ(o.integrator, IntegratorKind::kRk4);
  EXPECT_EQ(o.fixed_step_s, 0.02);
  try {
    options_from_json(nlohmann::json::parse(R"({"rtol": 0})"), &o, "sim");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("sim.rtol = 0 must be a number in [1e-14, 1]"));
  }
  EXPECT_THROW(options_from_json(nlohmann::json::parse(R"({"duration": 5})"), &o, "sim"), InputError);
  SimulationOptions inf;
  inf.max_step_s = INFINITY;  // values must be finite
  EXPECT_THROW(inf.Validate(), InputError);
  SimulationOptions many;
  many.duration_s = 1e6;
  many.output_rate_hz = 1e3;  // 1e9 samples
  try {
    many.Validate();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("more than the allowed 1e7"));
  }
  SimulationOptions steps;
  steps.min_step_s = 2.0;
  EXPECT_THROW(steps.Validate(), InputError);
}

TEST(OptionSchemas, ModelFactoryOptionsInDegreesWithGridListsAndNoSilentOverride) {
  ModelFactoryOptions o;
  const nlohmann::json j = options_to_json(o);
  EXPECT_NEAR(j.at("trim_alpha_deg").get<double>(), 2.29, 1e-13);  // shown in degrees
  EXPECT_EQ(j.at("decomposition_method"), "per-point");
  EXPECT_EQ(j.at("jacobian_grid").at("speed_m_s").size(), 12u);  // 150:10:260
  EXPECT_NEAR(j.at("jacobian_grid").at("alpha_deg").at(0).get<double>(), -2.0, 1e-13);
  EXPECT_EQ(j.at("function_grid").at("scales").size(), 3u);
  options_from_json(nlohmann::json::parse(R"({"trim_alpha_deg": 4.5, "jacobian_grid": {"alpha_deg": [0, 2, 4],
      "trim": {"max_iterations": 30}}, "function_grid": {"scales": [0.2, 40, 2000]}})"), &o, "model");
  EXPECT_EQ(o.trim_alpha_rad, 4.5 * units::kDegToRad);  // converted as deg * kDegToRad, exactly
  ASSERT_EQ(o.jacobian_grid.alpha_rad.size(), 3u);
  EXPECT_EQ(o.jacobian_grid.alpha_rad[2], 4.0 * units::kDegToRad);
  EXPECT_EQ(o.jacobian_grid.trim.max_iterations, 30);
  EXPECT_EQ(o.function_grid.scales(1), 40.0);
  EXPECT_NO_THROW(o.Validate());
  try {
    options_from_json(nlohmann::json::parse(R"({"function_grid": {"scales": [1, 2]}})"), &o, "model");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("model.function_grid.scales must have 3 elements"));
  }
  try {
    options_from_json(nlohmann::json::parse(R"({"jacobian_grid": {"speed_m_s": [150, "x"]}})"), &o, "model");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("model.jacobian_grid.speed_m_s"));
  }
  ModelFactoryOptions shadow;
  shadow.function_grid.gamma = 0.3;  // not used by make_model: an error, not a silent override
  try {
    shadow.Validate();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("function_grid.gamma = 0.3 is not used: set ModelFactoryOptions.gamma"));
  }
  ModelFactoryOptions negative;
  negative.gamma = -0.1;
  EXPECT_THROW(negative.Validate(), InputError);
  ModelFactoryOptions unsorted;
  unsorted.jacobian_grid.speed_m_s = {200.0, 150.0};
  EXPECT_THROW(unsorted.Validate(), InputError);
}

TEST(OptionSchemas, TrimOptionsNameTheField) {
  TrimOptions o;
  o.tolerance = 0.0;
  try {
    o.Validate();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("TrimOptions.tolerance = 0 is outside (0, 1]"));
  }
}

// The CLI flags generated from the schemas.
TEST(OptionSchemaFlags, SimulateTakesTheSchemaFlags) {
  using testing::run_cli;
  const auto dir = testing::cli_scratch_dir();
  const std::string csv = (dir / "schema_flags.csv").string();
  // --max-step bounds the DOPRI5 step: more steps than the default max 1 s.
  const auto base = run_cli("simulate --alpha 2.29 --speed 203 --altitude 7000 --duration 20 --json --out " + csv,
                            "schema_base");
  ASSERT_EQ(base.code, 0) << base.err;
  const auto small = run_cli("simulate --alpha 2.29 --speed 203 --altitude 7000 --duration 20 --max-step 0.05 "
                             "--json --out " + csv, "schema_small");
  ASSERT_EQ(small.code, 0) << small.err;
  const auto jb = nlohmann::json::parse(base.out), js = nlohmann::json::parse(small.out);
  EXPECT_GE(js.at("steps").get<long>(), 400);  // 20 s / 0.05 s
  EXPECT_LT(jb.at("steps").get<long>(), js.at("steps").get<long>());
  // An enum flag by name; a wrong name exits 2 with one line naming the choices.
  const auto rk4 = run_cli("simulate --alpha 2.29 --speed 203 --altitude 7000 --duration 2 --integrator rk4 "
                           "--step 0.01 --json --out " + csv, "schema_rk4");
  ASSERT_EQ(rk4.code, 0) << rk4.err;
  EXPECT_EQ(nlohmann::json::parse(rk4.out).at("steps").get<long>(), 200);
  const auto euler = run_cli("simulate --alpha 2.29 --speed 203 --altitude 7000 --integrator euler --out " + csv,
                             "schema_euler");
  EXPECT_EQ(euler.code, 2);
  EXPECT_THAT(euler.err, HasSubstr("dopri5"));
  // function_grid's gamma is the factory's --fs-gamma: no second flag.
  const auto fg = run_cli("simulate --alpha 2.29 --speed 203 --altitude 7000 --function-grid-gamma 0.2 --out " + csv,
                          "schema_fg");
  EXPECT_EQ(fg.code, 2);
  // A list flag: the jacobian-grid model on a coarse grid.
  const auto grid = run_cli("simulate --alpha 2.29 --speed 203 --altitude 7000 --duration 5 --model jacobian-grid "
                            "--jacobian-grid-alpha-deg 0,2,4,6 --jacobian-grid-speed-m-s 180,200,220 "
                            "--jacobian-grid-altitude-m 6000,8000 --input elevator=step:1:-0.5 --json --out " + csv,
                            "schema_grid");
  ASSERT_EQ(grid.code, 0) << grid.err;
  EXPECT_EQ(nlohmann::json::parse(grid.out).at("status"), "completed");
  const auto bad_grid = run_cli("simulate --alpha 2.29 --speed 203 --altitude 7000 --model jacobian-grid "
                                "--jacobian-grid-speed-m-s 220,180 --out " + csv, "schema_bad_grid");
  EXPECT_EQ(bad_grid.code, 2);
  EXPECT_THAT(bad_grid.err, HasSubstr("strictly increasing"));
}

}  // namespace
}  // namespace aerolpv

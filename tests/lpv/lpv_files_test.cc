// SPDX-License-Identifier: Apache-2.0
// LPV system files (lpv/lpv_system_file.h), basis texts (lpv/basis.h) and
// synthesis problem files (lpv/synthesis_problem.h).

#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "aerolpv/core/error.h"
#include "aerolpv/lpv/basis.h"
#include "aerolpv/lpv/lpv_system_file.h"
#include "aerolpv/lpv/synthesis_problem.h"
#include "lpv/lpv_reference_systems.h"
#include "test_utilities/cli_runner.h"

namespace aerolpv::lpv {
namespace {

namespace fs = std::filesystem;

void expect_same_system(const GriddedLpvSystem& a, const GriddedLpvSystem& b, double tol = 0.0) {
  ASSERT_EQ(a.num_nodes(), b.num_nodes());
  ASSERT_EQ(a.num_parameters(), b.num_parameters());
  for (int p = 0; p < a.num_parameters(); ++p) {
    EXPECT_EQ(a.parameters()[p].name, b.parameters()[p].name);
    EXPECT_EQ(a.parameters()[p].unit, b.parameters()[p].unit);
    EXPECT_EQ(a.parameters()[p].grid, b.parameters()[p].grid);
    EXPECT_EQ(a.parameters()[p].rate_min, b.parameters()[p].rate_min);
    EXPECT_EQ(a.parameters()[p].rate_max, b.parameters()[p].rate_max);
  }
  EXPECT_EQ(a.state_names(), b.state_names());
  EXPECT_EQ(a.input_names(), b.input_names());
  EXPECT_EQ(a.output_names(), b.output_names());
  for (int k = 0; k < a.num_nodes(); ++k) {
    EXPECT_EQ(a.active(k), b.active(k)) << k;
    EXPECT_LE((a.node(k).A - b.node(k).A).cwiseAbs().maxCoeff(), tol) << k;
    EXPECT_TRUE(a.node(k).B.isApprox(b.node(k).B, 0.0) || (a.node(k).B - b.node(k).B).cwiseAbs().maxCoeff() <= tol) << k;
    EXPECT_TRUE(a.node(k).D.isApprox(b.node(k).D, 0.0) || (a.node(k).D - b.node(k).D).cwiseAbs().maxCoeff() <= tol) << k;
    EXPECT_LE((a.node(k).C - b.node(k).C).cwiseAbs().maxCoeff(), tol) << k;
  }
}

TEST(LpvSystemFile, JsonAndMatRoundTripWithMaskAndUnboundedRates) {
  // Rate-unbounded parameter (null / Inf in the files) and a masked node.
  const GriddedLpvSystem base = testing::rotation_interconnection(testing::rotation_plant(5.0));
  std::vector<bool> mask(base.num_nodes(), true);
  mask[2] = false;
  const GriddedLpvSystem s(base.parameters(), base.nodes(), mask);
  const GriddedLpvSystem unbounded = testing::delta_commutator();
  for (const char* ext : {".json", ".mat"}) {
    const fs::path p = aerolpv::testing::cli_scratch_dir() / (std::string("rot") + ext);
    write_lpv_system(s, p);
    ASSERT_TRUE(is_lpv_system_file(p)) << ext;
    expect_same_system(s, read_lpv_system_file(p));
    const fs::path q = aerolpv::testing::cli_scratch_dir() / (std::string("delta") + ext);
    write_lpv_system(unbounded, q);
    const GriddedLpvSystem back = read_lpv_system_file(q);
    EXPECT_TRUE(std::isinf(back.parameters()[0].rate_max)) << ext;
    expect_same_system(unbounded, back);
  }
}

TEST(LpvSystemFile, BadFilesNameTheEntry) {
  nlohmann::json j = lpv_system_to_json(testing::delta_commutator());
  j["nodes"][3]["B"] = {{1.0}};
  try {
    lpv_system_from_json(j, "plant.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "plant.json: nodes[3].B must be an array of 2 rows");
  }
  j = lpv_system_to_json(testing::delta_commutator());
  j["parameters"][0]["rate_min"] = 2.0;
  j["parameters"][0]["rate_max"] = 1.0;
  EXPECT_THROW(lpv_system_from_json(j), InputError);
  const fs::path txt = aerolpv::testing::cli_scratch_dir() / "plant.txt";
  EXPECT_THROW(write_lpv_system(testing::delta_commutator(), txt), InputError);
  EXPECT_FALSE(fs::exists(txt));
}

// A static gain (no states: A, B and C have 0 elements, as in a
// state-feedback controller) through .mat and .json. The .mat reader once
// passed matio's null data pointer of an empty variable to memcpy (UBSan,
// src/io/mat_file.cc).
TEST(LpvSystemFile, StaticGainWithNoStatesRoundTrips) {
  SchedulingParameter rho{"rho", "rad", {-1.0, 0.0, 2.0}, -3.0, 3.0};
  const GriddedLpvSystem gain = GriddedLpvSystem::from_function({rho}, [](const Eigen::VectorXd& r) {
    Eigen::MatrixXd D(2, 1);
    D << 1.0 + r(0), -2.0 * r(0);
    return lti::make_state_space(Eigen::MatrixXd(0, 0), Eigen::MatrixXd(0, 1), Eigen::MatrixXd(2, 0), D, {},
                                 {"y"}, {"u1", "u2"});
  });
  for (const char* ext : {".json", ".mat"}) {
    const fs::path p = aerolpv::testing::cli_scratch_dir() / (std::string("static_gain") + ext);
    write_lpv_system(gain, p);
    const GriddedLpvSystem back = read_lpv_system_file(p);
    EXPECT_EQ(back.num_states(), 0) << ext;
    ASSERT_EQ(back.num_nodes(), 3) << ext;
    EXPECT_EQ(back.parameters()[0].grid, gain.parameters()[0].grid) << ext;
    EXPECT_EQ(back.parameters()[0].rate_max, 3.0) << ext;
    EXPECT_EQ(back.input_names(), gain.input_names()) << ext;
    EXPECT_EQ(back.output_names(), gain.output_names()) << ext;
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(back.node(k).A.size(), 0) << ext;
      EXPECT_EQ(back.node(k).B.rows(), 0) << ext;
      EXPECT_EQ(back.node(k).C.cols(), 0) << ext;
      EXPECT_TRUE(back.node(k).D == gain.node(k).D) << ext << " node " << k;
    }
    EXPECT_EQ(back.node(2).D(1, 0), -4.0) << ext;
  }
}

TEST(BasisText, ValuesAndGradientsMatchTheFormulas) {
  SchedulingParameter a{"alpha", "rad", {0.0, 0.1, 0.2}}, v{"speed", "m/s", {150.0, 200.0}};
  const GriddedLpvSystem s = GriddedLpvSystem::from_function({a, v}, [](const Eigen::VectorXd&) {
    return lti::static_gain(Eigen::MatrixXd::Identity(1, 1));
  });
  const auto basis = parse_basis({"1", "alpha", "speed^2", "cos(alpha)", "sin(alpha)^3", "alpha*speed", "exp(alpha)"}, s);
  ASSERT_EQ(basis.size(), 7u);
  const Eigen::Vector2d r(0.13, 181.0);
  const double x = r(0), y = r(1);
  const std::vector<double> f = {1, x, y * y, std::cos(x), std::pow(std::sin(x), 3), x * y, std::exp(x)};
  const std::vector<Eigen::Vector2d> g = {{0, 0}, {1, 0}, {0, 2 * y}, {-std::sin(x), 0},
                                          {3 * std::pow(std::sin(x), 2) * std::cos(x), 0}, {y, x}, {std::exp(x), 0}};
  for (size_t k = 0; k < basis.size(); ++k) {
    EXPECT_NEAR(basis[k].value(r), f[k], 1e-12 * std::max(1.0, std::abs(f[k]))) << basis[k].name;
    EXPECT_LE((basis[k].gradient(r) - g[k]).norm(), 1e-12 * std::max(1.0, g[k].norm())) << basis[k].name;
  }
  EXPECT_EQ(basis[4].name, "sin(alpha)^3");
  auto message = [&](const std::string& t) {
    try {
      parse_basis_function(t, s);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("beta"), "basis 'beta': 'beta' is not a scheduling parameter (known: alpha, speed)");
  EXPECT_EQ(message("tan(alpha)"), "basis 'tan(alpha)': unknown function 'tan' (allowed: cos, sin, exp)");
  EXPECT_EQ(message("alpha^0"), "basis 'alpha^0': exponent '0' must be an integer in [1, 20]");
  EXPECT_EQ(message("alpha**2"), "basis 'alpha**2': an empty factor around '*'");
  EXPECT_EQ(message(" "), "basis: an empty basis function; use '1' for the constant");
}

TEST(SynthesisProblemFile, RotationExampleBuildsTheTutorialInterconnection) {
  // The example problem file, interconnected by the JSON reader, against the
  // interconnection written directly against the C++ API.
  const fs::path file = fs::path(AEROLPV_TEST_SOURCE_DIR) / ".." / "examples" / "lpv" / "rotation_problem.json";
  const SynthesisProblem p = read_synthesis_problem(file);
  const GriddedLpvSystem expected = testing::rotation_interconnection(testing::rotation_plant(5.0));
  ASSERT_EQ(p.plant.num_states(), expected.num_states());
  EXPECT_EQ(p.plant.input_names(), expected.input_names());
  EXPECT_EQ(p.plant.output_names(), expected.output_names());
  // State names differ (the file names its weights); compare transfer
  // behaviour through the matrices, which connect orders identically.
  for (int k = 0; k < expected.num_nodes(); ++k) {
    EXPECT_LE((p.plant.node(k).A - expected.node(k).A).cwiseAbs().maxCoeff(), 1e-12) << k;
    EXPECT_LE((p.plant.node(k).B - expected.node(k).B).cwiseAbs().maxCoeff(), 1e-12) << k;
    EXPECT_LE((p.plant.node(k).C - expected.node(k).C).cwiseAbs().maxCoeff(), 1e-12) << k;
    EXPECT_LE((p.plant.node(k).D - expected.node(k).D).cwiseAbs().maxCoeff(), 1e-12) << k;
  }
  EXPECT_EQ(p.controller, ControllerKind::kOutputFeedback);
  EXPECT_EQ(p.options.backoff, 0.02);
  ASSERT_EQ(p.options.x_basis.size(), 3u);
  EXPECT_NEAR(p.options.x_basis[2].value(Eigen::VectorXd::Constant(1, 0.4)), std::sin(0.4), 1e-15);
  EXPECT_EQ(p.channels.measurements, (std::vector<std::string>{"y1", "y2"}));
}

TEST(SynthesisProblemFile, ErrorsNameTheFileAndTheEntry) {
  const fs::path dir = fs::path(AEROLPV_TEST_SOURCE_DIR) / ".." / "examples" / "lpv";
  nlohmann::json j = nlohmann::json::parse(aerolpv::testing::slurp(dir / "rotation_problem.json"));
  auto message = [&](const nlohmann::json& problem) {
    try {
      synthesis_problem_from_json(problem, dir, "p.json");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  nlohmann::json bad = j;
  bad["options"]["backoff"] = -0.5;
  EXPECT_EQ(message(bad), "options.backoff = -0.5 must be a number in [0, 10]");
  bad = j;
  bad["x_basis"] = {"1", "cos(theta)"};
  EXPECT_EQ(message(bad), "p.json: basis 'cos(theta)': 'theta' is not a scheduling parameter (known: rho)");
  bad = j;
  bad["channels"].erase("measurements");
  EXPECT_EQ(message(bad), "p.json: channels: 'measurements' is missing");
  bad = j;
  bad["controler"] = "state_feedback";
  EXPECT_EQ(message(bad), "p.json: unknown entry 'controler'");
  bad = j;
  bad["blocks"][2]["transfer_function"]["den"] = {0, 1};
  EXPECT_NE(message(bad), "no error");
  bad = j;
  bad["plant"]["rates"]["rho"] = {5, -5};
  EXPECT_NE(message(bad).find("rho"), std::string::npos) << message(bad);
}

}  // namespace
}  // namespace aerolpv::lpv

// SPDX-License-Identifier: Apache-2.0
// The 747 LPV flight-control study (studies/b747_lpv_control): every
// controller's closed loop checked at every node independently of the
// study's own checks (eigenvalues of the loop assembled here; the H-infinity
// norm on a frequency grid, not by the Hamiltonian bisection the synthesis
// uses), the rate-bounded bound against the rate-unbounded one, the LPV
// controllers flying the manoeuvres on the nonlinear model, the grid exits
// reported, and deterministic results. Left out under the sanitizers (the
// study's four syntheses take ~15 s in the release build).

#include <cmath>
#include <complex>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "aerolpv/aircraft/aircraft_loader.h"
#include "aerolpv/core/error.h"
#include "aerolpv/lpv/lpv_simulation.h"
#include "b747_lpv_control/study.h"
#include "marcos_balas_2001/paper_data.h"

namespace aerolpv {
namespace {
// Its own namespace: the using-directive must not reach the files after this
// one in a unity batch (tests/studies/reproduction_test.cc).
namespace control_study_test {

using namespace studies::b747_control;

const Aircraft& aircraft() {
  static const Aircraft ac = load_b747(AEROLPV_TEST_DATA_DIR);
  return ac;
}
const PaperData& paper() {
  static const PaperData p = load_paper_data(std::filesystem::path(AEROLPV_TEST_DATA_DIR) / "paper");
  return p;
}

// ctest runs every TEST in its own process, so the full study (~17 s) is
// run once, by one test, and its acceptance points are checked by the
// functions below.
// Closed loop of plant (d, u -> e, y) and controller (y -> u), assembled here.
Eigen::MatrixXcd loop_response(const lti::StateSpace& P, const lti::StateSpace& K, const lpv::SynthesisChannels& ch,
                               double w, Eigen::MatrixXd* Acl_out = nullptr) {
  std::vector<int> id, iu, ie, iy;
  for (const auto& n : ch.disturbances) id.push_back(P.input_index(n));
  for (const auto& n : ch.controls) iu.push_back(P.input_index(n));
  for (const auto& n : ch.errors) ie.push_back(P.output_index(n));
  for (const auto& n : ch.measurements) iy.push_back(P.output_index(n));
  const auto pick = [](const Eigen::MatrixXd& M, const std::vector<int>& r, const std::vector<int>& c) {
    Eigen::MatrixXd o(r.size(), c.size());
    for (std::size_t i = 0; i < r.size(); ++i)
      for (std::size_t j = 0; j < c.size(); ++j) o(i, j) = M(r[i], c[j]);
    return o;
  };
  std::vector<int> all_x(P.num_states());
  for (int i = 0; i < P.num_states(); ++i) all_x[i] = i;
  const Eigen::MatrixXd B1 = pick(P.B, all_x, id), B2 = pick(P.B, all_x, iu);
  const Eigen::MatrixXd C1 = pick(P.C, ie, all_x), C2 = pick(P.C, iy, all_x);
  const Eigen::MatrixXd D11 = pick(P.D, ie, id), D12 = pick(P.D, ie, iu), D21 = pick(P.D, iy, id);
  // D22 = 0 (checked by the synthesis); u = Ck xk + Dk y
  const int n = P.num_states(), nk = K.num_states();
  Eigen::MatrixXd A(n + nk, n + nk), B(n + nk, id.size()), C(ie.size(), n + nk), D(ie.size(), id.size());
  A << P.A + B2 * K.D * C2, B2 * K.C, K.B * C2, K.A;
  B << B1 + B2 * K.D * D21, K.B * D21;
  C << C1 + D12 * K.D * C2, D12 * K.C;
  D = D11 + D12 * K.D * D21;
  if (Acl_out) *Acl_out = A;
  const Eigen::MatrixXcd M = std::complex<double>(0, w) * Eigen::MatrixXcd::Identity(n + nk, n + nk) - A.cast<std::complex<double>>();
  return C.cast<std::complex<double>>() * M.partialPivLu().solve(B.cast<std::complex<double>>()) + D.cast<std::complex<double>>();
}

double swept_norm(const lti::StateSpace& P, const lti::StateSpace& K) {
  double best = 0.0;
  for (int i = 0; i <= 600; ++i) {
    const double w = std::pow(10.0, -4.0 + 7.0 * i / 600.0);
    const Eigen::MatrixXcd G = loop_response(P, K, study_channels(), w);
    best = std::max(best, Eigen::JacobiSVD<Eigen::MatrixXcd>(G).singularValues()(0));
  }
  return best;
}

lti::StateSpace frozen(const lpv::GriddedLpvSystem& k, double v, double h) {
  Eigen::VectorXd p(k.num_parameters());
  for (int i = 0; i < k.num_parameters(); ++i) {
    const auto& name = k.parameters()[i].name;
    p(i) = name == "speed" ? v : name == "altitude" ? h : 0.0;
  }
  return lpv::interpolate(k, p);
}

void every_controller_is_stable_at_every_node_within_its_bound(const ControlStudyResult& res) {
  const auto r = [&res]() -> const ControlStudyResult& { return res; };
  const auto& dm = r().model;
  for (const auto& d : r().designs.designs) {
    SCOPED_TRACE(std::string(to_string(d.kind)));
    ASSERT_TRUE(d.ok) << d.message;
    ASSERT_TRUE(std::isfinite(d.gamma_bound));
    int checked = 0;
    for (int k = 0; k < r().designs.plant.num_nodes(); ++k) {
      if (!r().designs.plant.active(k)) continue;
      const double v = dm.nodes[k].speed_m_s, h = dm.nodes[k].altitude_m;
      const lti::StateSpace K = frozen(d.controller, v, h);
      Eigen::MatrixXd A;
      loop_response(r().designs.plant.node(k), K, study_channels(), 1.0, &A);
      EXPECT_LT(A.eigenvalues().real().maxCoeff(), 0.0) << "node " << v << " m/s " << h << " m";
      ++checked;
      if (d.kind != DesignKind::kLti) {
        // the LPV bound holds for every frozen point; the pointwise bound is the largest nodal one
        EXPECT_LE(swept_norm(r().designs.plant.node(k), K), d.gamma_bound * (1 + 1e-6)) << "node " << v << ", " << h;
      }
    }
    EXPECT_EQ(checked, dm.num_active());
  }
  // the LTI design within its bound at its own design point
  const auto& lti = r().designs.get(DesignKind::kLti);
  EXPECT_LE(swept_norm(r().designs.paper_point_plant, lti.controller.node(0)), lti.gamma_bound * (1 + 1e-6));
}

void rate_bounded_bound_is_at_most_the_rate_unbounded_one(const ControlStudyResult& res) {
  const auto r = [&res]() -> const ControlStudyResult& { return res; };
  const auto& ru = r().designs.get(DesignKind::kLpvUnbounded);
  const auto& rb = r().designs.get(DesignKind::kLpvBounded);
  EXPECT_LE(rb.gamma_optimal, ru.gamma_optimal * (1 + 1e-6));
  EXPECT_TRUE(rb.controller.num_parameters() == 3) << "the rate-bounded controller depends on the speed rate";
}

void lpv_controllers_fly_the_manoeuvres(const ControlStudyResult& res) {
  const auto r = [&res]() -> const ControlStudyResult& { return res; };
  for (DesignKind d : {DesignKind::kLpvUnbounded, DesignKind::kLpvBounded}) {
    for (const char* sc : {"climb", "descent", "climb_light", "climb_heavy", "climb_cg_forward", "climb_cg_aft"}) {
      const ClosedLoopRun* run = r().run(sc, d);
      ASSERT_NE(run, nullptr);
      SCOPED_TRACE(std::string(sc) + " / " + std::string(to_string(d)));
      EXPECT_EQ(run->status, RunStatus::kCompleted) << run->message;
      EXPECT_TRUE(run->metrics.settled);
      ASSERT_FALSE(run->rows.empty());
      const auto& last = run->rows.back();
      const double h_target = std::string(sc) == "descent" ? 7000.0 : 10000.0;
      const double v_target = std::string(sc) == "descent" ? 185.0 : 240.0;
      EXPECT_NEAR(last[2], h_target, 20.0);  // altitude, m
      EXPECT_NEAR(last[1], v_target, 1.0);   // speed, m/s
      EXPECT_LT(run->metrics.peak_gamma_error_deg, 2.0);
      EXPECT_EQ(run->violations.outside_grid, 0);
    }
  }
}

void leaving_the_grid_is_reported(const ControlStudyResult& res) {
  const auto r = [&res]() -> const ControlStudyResult& { return res; };
  for (DesignKind d : {DesignKind::kLpvUnbounded, DesignKind::kLpvBounded}) {
    const ClosedLoopRun* run = r().run("leave_grid", d);
    ASSERT_NE(run, nullptr);
    EXPECT_GT(run->violations.outside_grid, 0);
    EXPECT_GT(run->violations.above[0], 0) << "above the speed grid";
    EXPECT_NE(run->violations.first_violation.find("speed"), std::string::npos) << run->violations.first_violation;
    EXPECT_GT(run->metrics.samples_outside_grid, 0);
    const auto j = run->to_json();
    EXPECT_EQ(j["controller_scheduling"]["outside_grid"].get<long>(), run->violations.outside_grid);
  }
}

void design_model_matches_the_nonlinear_model_at_a_node(const ControlStudyResult& res) {
  const auto r = [&res]() -> const ControlStudyResult& { return res; };
  int at_node = 0;
  for (const auto& m : r().open_loop) {
    ASSERT_EQ(m.status, "compared");
    if (m.point != "node") continue;
    ++at_node;
    EXPECT_LT(m.index.sum, 0.01) << "deflection " << m.deflection;
  }
  EXPECT_EQ(at_node, 3);
}

TEST(ControlStudy, AcceptancePointsOnTheFullStudy) {
#ifdef AEROLPV_SANITIZED
  GTEST_SKIP() << "the full study runs in the release build only";
#endif
  const ControlStudyResult res = run_control_study(aircraft(), paper());
  {
    SCOPED_TRACE("every controller stable at every node, within its bound");
    every_controller_is_stable_at_every_node_within_its_bound(res);
  }
  {
    SCOPED_TRACE("rate-bounded gamma <= rate-unbounded gamma");
    rate_bounded_bound_is_at_most_the_rate_unbounded_one(res);
  }
  {
    SCOPED_TRACE("the LPV closed loops fly the manoeuvres");
    lpv_controllers_fly_the_manoeuvres(res);
  }
  {
    SCOPED_TRACE("a run that leaves the grid is reported");
    leaving_the_grid_is_reported(res);
  }
  {
    SCOPED_TRACE("the design model at a node");
    design_model_matches_the_nonlinear_model_at_a_node(res);
  }
  for (const auto& c : res.claims) RecordProperty(c.id, std::string(to_string(c.verdict)));
}

TEST(ControlStudySmall, DeterministicBetweenRuns) {
#ifdef AEROLPV_SANITIZED
  GTEST_SKIP() << "release build only";
#endif
  ControlStudyOptions o;
  o.envelope.speed_m_s = {190.0, 230.0};
  o.envelope.altitude_m = {6000.0, 9000.0};
  o.scenarios = {"regulation_1"};
  const auto a = run_control_study(aircraft(), paper(), o).to_json().dump();
  const auto b = run_control_study(aircraft(), paper(), o).to_json().dump();
  EXPECT_EQ(a, b);
}

TEST(ControlStudySmall, BadInputsAreInputErrors) {
  ControlStudyOptions o;
  o.scenarios = {"barrel_roll"};
  EXPECT_THROW(run_control_study(aircraft(), paper(), o), InputError);
  EnvelopeOptions e;
  e.speed_m_s = {200.0, 190.0};
  EXPECT_THROW(e.validate(aircraft()), InputError);
  e.speed_m_s = {200.0, 400.0};  // Mach > 0.97 at 5000 m
  EXPECT_THROW(e.validate(aircraft()), InputError);
}

}  // namespace control_study_test
}  // namespace
}  // namespace aerolpv

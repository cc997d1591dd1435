// SPDX-License-Identifier: Apache-2.0
// Time responses of every quasi-LPV model against the nonlinear model at the
// paper's trim point (Marcos & Balas 2001, Table 1 inputs). The measured
// numbers are printed (and quoted in docs/qlpv.md). Two kinds of bound: the
// regression bounds, about 1.5x the measured values, so a regression in any
// model shows; and independent ones (issue 28): the paper's Table 3
// (data/paper/marcos_balas_2001_table3.csv) within a decade, the
// second-order error law of the first-order-exact models, and the
// reproduction's yardstick J_still for "follows" -- with the paper's claims
// that do not hold here asserted as KNOWN FAILUREs of their measured size.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "aerolpv/analysis/error_index.h"
#include "aerolpv/qlpv/model_factory.h"
#include "aerolpv/sim/simulator.h"
#include "marcos_balas_2001/paper_data.h"
#include "qlpv/qlpv_test_support.h"

namespace aerolpv {
namespace {

using ::testing::HasSubstr;
using units::kRadToDeg;

struct Errors {
  StateVectord max_abs = StateVectord::Zero();  ///< SI
  double final_time_s = 0.0;
  SimulationSummary summary;
};

SimulationResult run(const DynamicModel& m, const std::string& spec, double duration_s = 60.0) {
  const TrimResult& t = test::paper_trim();
  SimulationOptions so;
  so.duration_s = duration_s;
  so.output_rate_hz = 10.0;
  return simulate(m, t.state.to_vector(), t.controls.to_vector(), parse_input_specs({spec}, "."), so);
}

Errors compare(const SimulationResult& r, const SimulationResult& ref, double until_s = 1e9) {
  Errors e;
  for (size_t k = 0; k < std::min(r.states.size(), ref.states.size()); ++k) {
    if (r.time_s[k] > until_s) break;
    e.max_abs = e.max_abs.cwiseMax((r.states[k] - ref.states[k]).cwiseAbs());
  }
  e.final_time_s = r.summary.final_time_s;
  e.summary = r.summary;
  return e;
}

void print(const std::string& title, const std::string& name, const Errors& e) {
  std::printf("[tracking] %-34s %-14s t_end %5.1f s  max|err| alpha %.3e deg  q %.3e deg/s  V %.3e m/s  "
              "theta %.3e deg  h %.3e m  trim failures %ld  wall %.3f s\n",
              title.c_str(), name.c_str(), e.final_time_s, e.max_abs(0) * kRadToDeg, e.max_abs(1) * kRadToDeg,
              e.max_abs(2), e.max_abs(3) * kRadToDeg, e.max_abs(4), e.summary.trim_failures, e.summary.wall_time_s);
}

/// Sum J (eqs. 34-35) of `r` against the nonlinear run `ref`.
double error_sum(const SimulationResult& r, const SimulationResult& ref) {
  return error_index(ref.time_s, ref.states, r.time_s, r.states).sum;
}

/// J_still: the error index of holding the trim state for the whole run
/// (the size of the response in J's units; docs/reproduction.md).
double j_still(const SimulationResult& ref) {
  const std::vector<StateVectord> still(ref.states.size(), test::paper_trim().state.to_vector());
  return error_index(ref.time_s, ref.states, ref.time_s, still).sum;
}

/// The paper's sum J (Table 3) for `model` (state, jacobian, function1) and deflection.
double paper_sum(const std::string& model, const std::string& deflection) {
  static const PaperData p =
      load_paper_data(std::filesystem::path(AEROLPV_TEST_DATA_DIR) / "paper");
  const PaperTable3Row* row = p.table3_row(model, deflection);
  EXPECT_TRUE(row && row->sum) << model << " " << deflection;
  return row && row->sum ? *row->sum : std::nan("");
}

const std::map<std::string, std::unique_ptr<DynamicModel>>& models() {
  static const auto m = [] {
    std::map<std::string, std::unique_ptr<DynamicModel>> out;
    for (std::string_view name : kModelNames) out[std::string(name)] = make_model(name, test::b747(), {}, {});
    return out;
  }();
  return m;
}

TEST(QlpvTracking, EveryDefaultModelStaysAtTheTrimWithoutInput) {
  // The default-grid models (not only the small grids of model_factory_test).
  const TrimResult& t = test::paper_trim();
  for (const auto& [name, m] : models()) {
    const SimulationResult r = run(*m, "elevator=step:100:0");  // no input within 60 s
    ASSERT_TRUE(r.summary.completed()) << name;
    StateVectord dev = StateVectord::Zero();
    for (const StateVectord& x : r.states) dev = dev.cwiseMax((x - t.state.to_vector()).cwiseAbs());
    EXPECT_LT(dev(StateIndex::kAlpha), 1e-8) << name;
    EXPECT_LT(dev(StateIndex::kSpeed), 1e-6) << name;
    EXPECT_LT(dev(StateIndex::kAltitude), 1e-4) << name;
    EXPECT_EQ(r.summary.trim_failures, 0) << name;
  }
}

TEST(QlpvTracking, Deflection1EveryModelTracksTheNonlinearModel) {
  const std::string spec = "elevator=step:2:-0.5";
  const SimulationResult ref = run(*models().at("nonlinear"), spec);
  ASSERT_TRUE(ref.summary.completed());
  // Bounds on max |error| over 60 s: alpha deg, V m/s, theta deg, h m.
  struct Bound {
    double alpha_deg, speed_m_s, theta_deg, altitude_m;
  };
  const std::map<std::string, Bound> bounds = {
      {"qlpv-form", {0.005, 0.25, 0.08, 5.0}},   {"jacobian", {0.003, 0.15, 0.05, 3.5}},
      {"state", {0.003, 0.15, 0.05, 3.5}},        {"jacobian-grid", {0.25, 4.5, 1.1, 90.0}},
      {"function", {0.05, 0.4, 0.5, 40.0}},
  };
  // Independent of the code's errors: every model *tracks* by the
  // reproduction's yardstick (docs/reproduction.md, claim 1): J <= 0.1
  // J_still, J_still the error index of not moving at all (the size of the
  // response). The only bound of the jacobian-grid model that does not come
  // from its own errors (the paper has no such model).
  const double still = j_still(ref);
  for (const auto& [name, b] : bounds) {
    const SimulationResult r = run(*models().at(name), spec);
    ASSERT_TRUE(r.summary.completed()) << name << ": " << r.summary.message;
    const Errors e = compare(r, ref);
    print("deflection 1 (elevator -0.5 deg)", name, e);
    const double share = error_sum(r, ref) / still;
    std::printf("[tracking] deflection 1 %-14s J / J_still %.4f\n", name.c_str(), share);
    EXPECT_LE(share, 0.1) << name << " does not track (J_still " << still << ")";
    EXPECT_LT(e.max_abs(StateIndex::kAlpha) * kRadToDeg, b.alpha_deg) << name;
    EXPECT_LT(e.max_abs(StateIndex::kSpeed), b.speed_m_s) << name;
    EXPECT_LT(e.max_abs(StateIndex::kPitch) * kRadToDeg, b.theta_deg) << name;
    EXPECT_LT(e.max_abs(StateIndex::kAltitude), b.altitude_m) << name;
  }
  // Independent: the paper's Table 3 for deflection 1 -- each model's sum J
  // within one decade of the paper's (the reproduction's criterion; the
  // paper's data set and integration differ, docs/reproduction.md).
  for (const auto& [name, paper_name] : std::map<std::string, std::string>{
           {"state", "state"}, {"jacobian", "jacobian"}, {"function", "function1"}}) {
    const double j = error_sum(run(*models().at(name), spec), ref), jp = paper_sum(paper_name, "1");
    std::printf("[tracking] deflection 1 %-9s J %.3e, paper %.3e: %+.2f decades\n", name.c_str(), j, jp,
                std::log10(j / jp));
    EXPECT_LE(std::abs(std::log10(j / jp)), 1.0) << name << ": J " << j << ", paper " << jp;
  }
  // Independent: the models exact to first order (qlpv-form, state,
  // jacobian) have an error second order in the input, e = C a^2: from the
  // run at half the amplitude, e(-0.5 deg) = 4 e(-0.25 deg), to within the
  // third-order terms (a factor 3 to 5.5, as ErrorGrowsQuadratically... for V).
  const SimulationResult ref_half = run(*models().at("nonlinear"), "elevator=step:2:-0.25");
  for (const char* name : {"qlpv-form", "state", "jacobian"}) {
    const Errors full = compare(run(*models().at(name), spec), ref);
    const Errors half = compare(run(*models().at(name), "elevator=step:2:-0.25"), ref_half);
    for (const int k : {StateIndex::kAlpha, StateIndex::kSpeed, StateIndex::kPitch, StateIndex::kAltitude}) {
      EXPECT_LT(full.max_abs(k), 5.5 * half.max_abs(k)) << name << " state " << k;
      EXPECT_GT(full.max_abs(k), 3.0 * half.max_abs(k)) << name << " state " << k;
    }
  }
}

TEST(QlpvTracking, Deflections2And3AreTrackedToo) {
  for (const std::string spec : {"stabilizer=pulses:2-5:+0.5,12-15:-0.5", "thrust=step:2:40000"}) {
    const SimulationResult ref = run(*models().at("nonlinear"), spec);
    for (const char* name : {"qlpv-form", "jacobian", "state", "jacobian-grid", "function"}) {
      const SimulationResult r = run(*models().at(name), spec);
      ASSERT_TRUE(r.summary.completed()) << name;
      const Errors e = compare(r, ref);
      print(spec, name, e);
      EXPECT_LT(e.max_abs(StateIndex::kAlpha) * kRadToDeg, 0.5) << name << " " << spec;
      EXPECT_LT(e.max_abs(StateIndex::kSpeed), 5.0) << name << " " << spec;
    }
  }
}

TEST(QlpvTracking, ErrorGrowsQuadraticallyWithTheElevatorStep) {
  // State transformation and the eq. (31) form are exact to first order: their
  // error is second order in the excursion, so doubling the input roughly
  // quadruples it (the Jacobian model is the same as the state model).
  for (const char* name : {"state", "qlpv-form"}) {
    double previous = 0.0;
    for (double amplitude : {-0.25, -0.5, -1.0}) {
      const std::string spec = "elevator=step:2:" + std::to_string(amplitude);
      const SimulationResult ref = run(*models().at("nonlinear"), spec);
      const Errors e = compare(run(*models().at(name), spec), ref);
      print("elevator " + std::to_string(amplitude) + " deg", name, e);
      const double err = e.max_abs(StateIndex::kSpeed);
      if (previous > 0.0) {
        EXPECT_GT(err / previous, 3.0) << name;
        EXPECT_LT(err / previous, 5.5) << name;
      }
      previous = err;
    }
  }
}

TEST(QlpvTracking, StrongDoubletStopsTheRetrimmingModelsWithKStop) {
  const std::string spec = "stabilizer=pulses:2-10:+5,20-28:-5";
  ModelFactoryOptions o;
  o.trim_failure_policy = TrimFailurePolicy::kStop;
  for (const char* name : {"jacobian", "state"}) {
    const auto m = make_model(name, test::b747(), {}, o);
    const SimulationResult r = run(*m, spec);
    EXPECT_EQ(r.summary.status, SimulationStatus::kStoppedByModel) << name;
    EXPECT_THAT(r.summary.message, HasSubstr("trim failed at t = 2."));
    EXPECT_THAT(r.summary.message, HasSubstr("above its maximum"));
    EXPECT_LT(r.summary.final_time_s, 3.0);
    std::printf("[tracking] strong doublet, %s, stop: %s\n", name, r.summary.message.c_str());
  }
  // Criterion "unconverged": they run until the state leaves the data range.
  o.trim_failure_criterion = TrimFailureCriterion::kNotConverged;
  const auto m = make_model("jacobian", test::b747(), {}, o);
  const SimulationResult r = run(*m, spec);
  EXPECT_EQ(r.summary.status, SimulationStatus::kStoppedByModel);
  EXPECT_THAT(r.summary.message, HasSubstr("outside the model's data range"));
  std::printf("[tracking] strong doublet, jacobian, stop on unconverged: %s\n", r.summary.message.c_str());
}

TEST(QlpvTracking, StrongDoubletObservedBehaviourWithKContinue) {
  // Documented in docs/qlpv.md: with this data set the doublet drives theta
  // from -40 to +56 deg; no quasi-LPV model built on the eq. (31) cos/sin
  // expansion follows it closely, all stay finite and complete.
  const std::string spec = "stabilizer=pulses:2-10:+5,20-28:-5";
  const SimulationResult ref = run(*models().at("nonlinear"), spec);
  // The paper's claim 3 (Section 6, Fig. 8): only Function Substitution
  // follows the strong doublet; State and Jacobian do not. "Follows" with the
  // reproduction's yardstick (docs/reproduction.md): J <= 0.1 J_still, J_still
  // the error index of not moving at all. The second half holds; the first is
  // a KNOWN FAILURE with this data set (docs/qlpv.md section 6): Function
  // Substitution is no better than the others, at 0.14 J_still -- asserted as
  // a miss of that size (0.1-0.2 J_still), so that a fix shows.
  ASSERT_TRUE(ref.summary.completed());
  const double still = j_still(ref);
  EXPECT_GT(still, 10.0);  // a large response (75 in docs/reproduction.md)
  std::map<std::string, double> share;
  for (const char* name : {"qlpv-form", "jacobian", "state", "jacobian-grid", "function"}) {
    const SimulationResult r = run(*models().at(name), spec);
    EXPECT_TRUE(r.summary.completed()) << name << ": " << r.summary.message;
    print("strong doublet 0-10 s", name, compare(r, ref, 10.0));
    print("strong doublet 0-60 s", name, compare(r, ref));
    share[name] = error_sum(r, ref) / still;
    EXPECT_TRUE(std::isfinite(share[name])) << name;
    std::printf("[tracking] strong doublet %-14s J / J_still %.3f\n", name, share[name]);
  }
  EXPECT_GT(share["state"], 0.1) << "the paper: State Transformation does not follow";
  EXPECT_GT(share["jacobian"], 0.1) << "the paper: Jacobian does not follow";
  EXPECT_GT(share["function"], 0.1) << "KNOWN FAILURE fixed? Function Substitution now follows the strong doublet "
                                       "(the paper's claim 3): update docs/qlpv.md and docs/reproduction.md";
  EXPECT_LT(share["function"], 0.2) << "the known miss grew";
  EXPECT_GT(share["function"], 0.5 * share["state"]) << "KNOWN FAILURE: Function Substitution is not markedly "
                                                        "better than State Transformation here";
  std::printf("[KNOWN FAILURE] paper claim 3: Function Substitution J / J_still %.3f > 0.1 (does not follow)\n",
              share["function"]);
}

}  // namespace
}  // namespace aerolpv

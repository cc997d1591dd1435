// SPDX-License-Identifier: Apache-2.0
// The 747 LPV flight-control study end to end (study.h).

#include "b747_lpv_control/study.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "aerolpv/core/options_json.h"
#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/model/nonlinear_model.h"
#include "aerolpv/sim/simulator.h"

// OpenBLAS (Debian's default BLAS, used by DSDP) keeps a pthread pool whose
// idle threads spin. The study runs its nonlinear flights on both cores with
// OpenMP, and DSDP's BLAS calls for these problem sizes are small, so the
// pool only costs time here (17 s against 13 s for the whole study, docs/
// performance.md): the study sets it to one thread. The weak symbol is null
// with another BLAS, and then nothing happens. (The library itself leaves
// the BLAS alone: the rotation benchmark is faster with two threads.)
extern "C" void openblas_set_num_threads(int) __attribute__((weak));

namespace aerolpv::studies::b747_control {

std::string_view to_string(Verdict v) {
  switch (v) {
    case Verdict::kHolds: return "holds";
    case Verdict::kPartly: return "partly";
    case Verdict::kFails: return "fails";
  }
  return "unknown";
}

const ClosedLoopRun* ControlStudyResult::run(std::string_view scenario, DesignKind design) const {
  for (const auto& r : runs)
    if (r.scenario == scenario && r.design == design) return &r;
  return nullptr;
}

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::vector<double> range(double a, double b, double step) {
  std::vector<double> v;
  for (double x = a; x <= b + 1e-9; x += step) v.push_back(x);
  return v;
}

std::vector<OpenLoopMatch> open_loop_matches(const Aircraft& ac, const AeroOptions& aero, const DesignModel& dm,
                                             const PaperData& paper) {
  std::vector<OpenLoopMatch> out;
  auto shared = std::make_shared<const Aircraft>(ac);
  const NonlinearModel nonlinear(shared, aero);
  const DesignJacobianModel jacobian(dm);
  SimulationOptions so;
  so.duration_s = paper.duration_s > 0 ? paper.duration_s : 60.0;
  so.output_rate_hz = 10.0;
  struct P {
    const char* name;
    double v, h;
  };
  for (const P& p : {P{"paper", kPaperSpeed_m_s, kPaperAltitude_m}, P{"node", 215.0, 8000.0}}) {
    const TrimResult trim = trim_conventional(ac, aero, p.v, p.h, 0.0, FixedEffector::kElevator, 0.0);
    for (const char* id : {"1", "2", "3"}) {
      OpenLoopMatch m;
      m.point = p.name;
      m.speed_m_s = p.v;
      m.altitude_m = p.h;
      m.deflection = id;
      if (const PaperTable3Row* row = paper.table3_row("jacobian", id)) m.paper_jacobian_sum = row->sum;
      if (!trim.acceptable) {
        m.status = "no acceptable trim: " + trim.message;
        out.push_back(m);
        continue;
      }
      const InputSignals sig = parse_input_specs(paper.deflection(id).inputs, {});
      const SimulationResult a = simulate(nonlinear, trim.state.to_vector(), trim.controls.to_vector(), sig, so);
      const SimulationResult b = simulate(jacobian, trim.state.to_vector(), trim.controls.to_vector(), sig, so);
      if (a.time_s.empty() || b.time_s.empty()) {
        m.status = "a run produced no samples";
      } else {
        m.index = error_index(a.time_s, a.states, b.time_s, b.states);
        m.status = "compared";
      }
      out.push_back(m);
    }
  }
  return out;
}

double ise_total(const ClosedLoopRun* r) {
  return r == nullptr ? INFINITY : r->metrics.ise_gamma_deg2_s + r->metrics.ise_speed_m2_s;
}

std::vector<Claim> make_claims(const ControlStudyResult& r) {
  std::vector<Claim> c;
  // 1. nodal stability
  {
    Claim k{"nodal_stability", "Every controller is stable in closed loop at every active node of the design grid, "
                               "with its synthesis bound verified", Verdict::kHolds, ""};
    std::vector<std::string> parts;
    for (const auto& d : r.designs.designs) {
      parts.push_back(fmt::format("{}: {} unstable of {}, synthesis {}", to_string(d.kind), d.unstable_nodes,
                                  d.nodes.size(), d.ok ? "verified" : "not verified"));
      if (d.unstable_nodes > 0 || !d.ok) k.verdict = Verdict::kFails;
    }
    k.evidence = fmt::format("{}", fmt::join(parts, "; "));
    c.push_back(k);
  }
  // 2. rate-bounded <= rate-unbounded
  {
    const auto& ru = r.designs.get(DesignKind::kLpvUnbounded);
    const auto& rb = r.designs.get(DesignKind::kLpvBounded);
    Claim k{"rate_bounded_gamma", "The rate-bounded LPV bound is at most the rate-unbounded one",
            rb.gamma_optimal <= ru.gamma_optimal * (1 + 1e-6) ? Verdict::kHolds : Verdict::kFails,
            fmt::format("optimal gamma {:.4f} (rate-bounded) against {:.4f} (rate-unbounded), {:+.1f} %",
                        rb.gamma_optimal, ru.gamma_optimal, 100.0 * (rb.gamma_optimal / ru.gamma_optimal - 1.0))};
    c.push_back(k);
  }
  // 3. LPV closed loops fly the manoeuvres
  {
    Claim k{"lpv_flies_manoeuvres", "Both LPV controllers fly the climb and the descent, and their weight and cg "
                                    "variants, on the nonlinear model without loss of control", Verdict::kHolds, ""};
    std::vector<std::string> bad;
    int n = 0;
    for (const auto& run : r.runs) {
      if (run.design != DesignKind::kLpvUnbounded && run.design != DesignKind::kLpvBounded) continue;
      if (run.scenario.rfind("climb", 0) != 0 && run.scenario != "descent") continue;
      ++n;
      if (run.status != RunStatus::kCompleted) bad.push_back(run.scenario + "/" + std::string(to_string(run.design)));
    }
    if (!bad.empty()) k.verdict = Verdict::kFails;
    k.evidence = bad.empty() ? fmt::format("{} runs, all completed", n) : fmt::format("lost: {}", fmt::join(bad, ", "));
    c.push_back(k);
  }
  // 4. LPV beats LTI on the climb (a finding)
  {
    const double lti = ise_total(r.run("climb", DesignKind::kLti));
    const double ru = ise_total(r.run("climb", DesignKind::kLpvUnbounded));
    const double rb = ise_total(r.run("climb", DesignKind::kLpvBounded));
    Verdict v = (ru < lti && rb < lti) ? Verdict::kHolds : (ru < lti || rb < lti) ? Verdict::kPartly : Verdict::kFails;
    c.push_back({"lpv_beats_lti_climb", "The LPV controllers track better than the single LTI design on the climb "
                                        "(integral of squared gamma and speed errors)",
                 v, fmt::format("ISE gamma+speed: LTI {:.1f}, LPV unbounded {:.1f}, LPV bounded {:.1f}", lti, ru, rb)});
  }
  // 5. LTI across the grid
  {
    const auto& lti = r.designs.get(DesignKind::kLti);
    const auto& ru = r.designs.get(DesignKind::kLpvUnbounded);
    c.push_back({"lti_degrades_off_design", "The single LTI design degrades away from its design point: its worst nodal "
                                            "H-infinity norm exceeds the LPV design's bound",
                 lti.worst_nodal_norm > ru.gamma_bound ? Verdict::kHolds : Verdict::kFails,
                 fmt::format("LTI worst nodal norm {:.2f}, least damping {:.3f}, smallest phase margin {:.1f} deg; "
                             "LPV rate-unbounded bound {:.2f}",
                             lti.worst_nodal_norm, lti.worst_damping, lti.min_phase_margin_deg, ru.gamma_bound)});
  }
  // 6. pointwise interpolation between nodes
  {
    const auto& pw = r.designs.get(DesignKind::kPointwise);
    const auto& ru = r.designs.get(DesignKind::kLpvUnbounded);
    const auto& rb = r.designs.get(DesignKind::kLpvBounded);
    const int lpv_bad = ru.unstable_midpoints + rb.unstable_midpoints;
    Verdict v = pw.unstable_midpoints == 0 ? Verdict::kHolds : Verdict::kFails;
    c.push_back({"pointwise_between_nodes", "Interpolated pointwise designs stay stable between the nodes (frozen loops "
                                            "at every cell centre)",
                 v, fmt::format("pointwise: {} of {} cell centres unstable; LPV designs: {} unstable", pw.unstable_midpoints,
                                pw.midpoints.size(), lpv_bad)});
  }
  // 7. grid exits reported
  {
    Claim k{"grid_exits_reported", "A scheduled controller that is flown off its grid reports it", Verdict::kHolds, ""};
    std::vector<std::string> parts;
    for (DesignKind d : {DesignKind::kPointwise, DesignKind::kLpvUnbounded, DesignKind::kLpvBounded}) {
      const ClosedLoopRun* run = r.run("leave_grid", d);
      if (run == nullptr) {
        k.verdict = Verdict::kFails;
        parts.push_back(std::string(to_string(d)) + ": not run");
        continue;
      }
      const bool reported = run->violations.outside_grid > 0 || run->status != RunStatus::kCompleted;
      if (!reported) k.verdict = Verdict::kFails;
      parts.push_back(fmt::format("{}: {} samples outside the grid (first at t = {:.1f} s: {}){}", to_string(d),
                                  run->violations.outside_grid, run->violations.first_violation_time_s,
                                  run->violations.first_violation,
                                  run->status != RunStatus::kCompleted ? ", run " + std::string(to_string(run->status)) : ""));
    }
    k.evidence = fmt::format("{}", fmt::join(parts, "; "));
    c.push_back(k);
  }
  // 8. open-loop match at a node, and between nodes
  {
    Claim k{"design_model_open_loop", "At a design node the gridded design model follows the nonlinear model in open "
                                      "loop with J < 0.01 for each Table 1 deflection (the paper's re-trimmed Jacobian "
                                      "model has J ~ 1e-5 to 0.04, its rejected State Transformation runs J ~ 10); "
                                      "between nodes J is larger, because the interpolated trim is not an equilibrium",
            Verdict::kHolds, ""};
    std::vector<std::string> parts;
    int node_bad = 0;
    for (const auto& m : r.open_loop) {
      if (m.status != "compared") {
        parts.push_back(m.point + " " + m.deflection + ": " + m.status);
        k.verdict = Verdict::kFails;
        continue;
      }
      const double ref = m.paper_jacobian_sum.value_or(INFINITY);
      if (m.point == "node") node_bad += !(m.index.sum < 0.01);
      parts.push_back(fmt::format("{} ({:.0f} m/s, {:.0f} m) deflection {}: J {:.3g} (paper {:.3g})", m.point,
                                  m.speed_m_s, m.altitude_m, m.deflection, m.index.sum, ref));
    }
    if (node_bad > 0) k.verdict = Verdict::kFails;
    k.evidence = fmt::format("{}", fmt::join(parts, "; "));
    c.push_back(k);
  }
  return c;
}

}  // namespace

ControlStudyResult run_control_study(const Aircraft& ac, const PaperData& paper, const ControlStudyOptions& options) {
  check_scenario_names(paper, options.scenarios);
  if (openblas_set_num_threads != nullptr) openblas_set_num_threads(1);
  ControlStudyResult r;
  const AeroOptions aero = study_aero_options();
  const Actuators act = study_actuators(ac);
  auto t0 = Clock::now();
  r.model = build_design_model(ac, aero, options.envelope);
  r.timing["design_model_s"] = since(t0);
  t0 = Clock::now();
  r.region = level_trim_region(ac, aero, range(150.0, 285.0, 5.0), range(4000.0, 12000.0, 250.0));
  r.timing["trim_region_s"] = since(t0);
  t0 = Clock::now();
  r.open_loop = open_loop_matches(ac, aero, r.model, paper);
  r.timing["open_loop_s"] = since(t0);
  t0 = Clock::now();
  r.designs = design_controllers(ac, aero, r.model, act, options.design);
  r.timing["designs_s"] = since(t0);
  for (const auto& d : r.designs.designs) r.timing["synthesis_" + std::string(to_string(d.kind)) + "_s"] = d.synthesis_time_s;
  t0 = Clock::now();
  std::vector<Scenario> scenarios;
  for (Scenario& s : study_scenarios(paper)) {
    if (options.scenarios.empty() ||
        std::find(options.scenarios.begin(), options.scenarios.end(), s.name) != options.scenarios.end()) {
      scenarios.push_back(std::move(s));
    }
  }
  const int nd = static_cast<int>(r.designs.designs.size());
  const int total = static_cast<int>(scenarios.size()) * nd;
  r.runs.resize(total);
#pragma omp parallel for schedule(dynamic)
  for (int i = 0; i < total; ++i) {
    r.runs[i] = fly(ac, aero, act, r.model, r.designs.designs[i % nd], scenarios[i / nd], options.closed_loop);
  }
  r.timing["nonlinear_runs_s"] = since(t0);
  r.timing["nonlinear_runs"] = total;
  r.claims = make_claims(r);
  const ClosedLoopOptions& cl = options.closed_loop;
  r.configuration = {
      {"aero", options_to_json(aero)},
      {"weights", options.design.weights.to_json()},
      {"synthesis", {{"backoff", options.design.synthesis.backoff}, {"gap_tolerance", options.design.synthesis.sdp.gap_tolerance}}},
      {"actuators", {{"elevator_time_constant_s", act.elevator.time_constant_s},
                     {"elevator_min_deg", act.elevator.position_min * units::kRadToDeg},
                     {"elevator_max_deg", act.elevator.position_max * units::kRadToDeg},
                     {"elevator_rate_limit_deg_s", act.elevator.rate_limit * units::kRadToDeg},
                     {"engine_time_constant_s", act.engine.time_constant_s},
                     {"thrust_limits", "idle and maximum of the engine tables at the current Mach and altitude"}}},
      {"sensor_noise_1sigma", {{"q_deg_s", cl.noise.q_rad_s * units::kRadToDeg}, {"gamma_deg", cl.noise.gamma_rad * units::kRadToDeg},
                               {"speed_m_s", cl.noise.speed_m_s}, {"altitude_m", cl.noise.altitude_m}, {"on", cl.sensor_noise}}},
      {"flight_computer", {{"sample_time_s", cl.sample_time_s}, {"rk4_substeps", cl.substeps}}},
      {"altitude_loop", {{"bandwidth_rad_s", cl.altitude.bandwidth_rad_s},
                         {"gamma_limit_deg", cl.altitude.gamma_limit_rad * units::kRadToDeg},
                         {"gamma_rate_limit_deg_s", cl.altitude.gamma_rate_limit_rad_s * units::kRadToDeg},
                         {"speed_protection_start_m_s", cl.altitude.speed_protection_start_m_s}}}};
  return r;
}

nlohmann::json ControlStudyResult::to_json() const {
  nlohmann::json j;
  j["study"] = "747 LPV flight-path and airspeed control (aerolpv control-study)";
  j["configuration"] = configuration;
  j["design_model"] = model.to_json();
  nlohmann::json ol = nlohmann::json::array();
  for (const auto& m : open_loop) {
    ol.push_back({{"point", m.point},
                  {"speed_m_s", m.speed_m_s},
                  {"altitude_m", m.altitude_m},
                  {"deflection", m.deflection},
                  {"status", m.status},
                  {"error_index", m.status == "compared" ? m.index.to_json() : nlohmann::json(nullptr)},
                  {"paper_jacobian_sum", m.paper_jacobian_sum ? nlohmann::json(*m.paper_jacobian_sum) : nlohmann::json(nullptr)}});
  }
  j["open_loop_match"] = ol;
  nlohmann::json ds = nlohmann::json::array();
  for (const auto& d : designs.designs) ds.push_back(d.to_json());
  j["designs"] = ds;
  nlohmann::json rs = nlohmann::json::array();
  for (const auto& r : runs) rs.push_back(r.to_json());
  j["runs"] = rs;
  nlohmann::json cs = nlohmann::json::array();
  for (const auto& c : claims)
    cs.push_back({{"id", c.id}, {"text", c.text}, {"verdict", std::string(to_string(c.verdict))}, {"evidence", c.evidence}});
  j["claims"] = cs;
  return j;
}

}  // namespace aerolpv::studies::b747_control

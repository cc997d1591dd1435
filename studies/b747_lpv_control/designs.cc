// SPDX-License-Identifier: Apache-2.0
// The four controllers of the 747 study and their nodal checks (designs.h).

#include "b747_lpv_control/designs.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "aerolpv/control/pointwise_scheduling.h"
#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/lpv/lpv_simulation.h"
#include "aerolpv/lti/hinf_norm.h"

namespace aerolpv::studies::b747_control {

std::string_view to_string(DesignKind kind) {
  switch (kind) {
    case DesignKind::kLti: return "lti";
    case DesignKind::kPointwise: return "pointwise";
    case DesignKind::kLpvUnbounded: return "lpv_unbounded";
    case DesignKind::kLpvBounded: return "lpv_bounded";
  }
  return "unknown";
}

std::string_view describe(DesignKind kind) {
  switch (kind) {
    case DesignKind::kLti: return "LTI H-infinity at the paper's point (203 m/s, 7000 m)";
    case DesignKind::kPointwise: return "pointwise LTI H-infinity at every node, balanced and interpolated";
    case DesignKind::kLpvUnbounded: return "LPV, rate-unbounded (constant X, Y)";
    case DesignKind::kLpvBounded: return "LPV, rate-bounded, X(V), Y(V) on [1, (V-215)/45]";
  }
  return "unknown";
}

const ControllerDesign& DesignSet::get(DesignKind kind) const {
  for (const auto& d : designs)
    if (d.kind == kind) return d;
  throw InputError(fmt::format("design '{}' is not in the set", to_string(kind)));
}

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

// The controller's matrices at (speed, altitude), rates zero (frozen).
lti::StateSpace controller_at(const lpv::GriddedLpvSystem& k, double speed, double altitude) {
  Eigen::VectorXd point(k.num_parameters());
  for (int p = 0; p < k.num_parameters(); ++p) {
    const std::string& name = k.parameters()[p].name;
    if (name.ends_with("_rate")) point(p) = 0.0;
    else if (name == "speed") point(p) = speed;
    else if (name == "altitude") point(p) = altitude;
    else throw InputError(fmt::format("controller parameter '{}' is not speed, altitude or a rate", name));
  }
  return lpv::interpolate(k, point);
}

// The closed loop of plant and controller from the named plant inputs to the
// named plant outputs (measurements allowed): u = Ck xk + Dk y, y = C2 x + D21 d
// (D22 = 0, checked by the synthesis).
lti::StateSpace closed_loop_channels(const lti::StateSpace& P, const lti::StateSpace& K,
                                     const lpv::SynthesisChannels& ch, const std::vector<std::string>& in,
                                     const std::vector<std::string>& out) {
  const int n = P.num_states(), nk = K.num_states();
  Eigen::MatrixXd B2(n, ch.controls.size()), C2(ch.measurements.size(), n), D2d(ch.measurements.size(), in.size());
  for (std::size_t j = 0; j < ch.controls.size(); ++j) B2.col(j) = P.B.col(P.input_index(ch.controls[j]));
  for (std::size_t i = 0; i < ch.measurements.size(); ++i) {
    const int r = P.output_index(ch.measurements[i]);
    C2.row(i) = P.C.row(r);
    for (std::size_t j = 0; j < in.size(); ++j) D2d(i, j) = P.D(r, P.input_index(in[j]));
  }
  Eigen::MatrixXd Bd(n, in.size());
  for (std::size_t j = 0; j < in.size(); ++j) Bd.col(j) = P.B.col(P.input_index(in[j]));
  Eigen::MatrixXd Co(out.size(), n), Dod(out.size(), in.size()), Dou(out.size(), ch.controls.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    const int r = P.output_index(out[i]);
    Co.row(i) = P.C.row(r);
    for (std::size_t j = 0; j < in.size(); ++j) Dod(i, j) = P.D(r, P.input_index(in[j]));
    for (std::size_t j = 0; j < ch.controls.size(); ++j) Dou(i, j) = P.D(r, P.input_index(ch.controls[j]));
  }
  Eigen::MatrixXd A(n + nk, n + nk), B(n + nk, in.size()), C(out.size(), n + nk);
  A << P.A + B2 * K.D * C2, B2 * K.C, K.B * C2, K.A;
  B << Bd + B2 * K.D * D2d, K.B * D2d;
  C << Co + Dou * K.D * C2, Dou * K.C;
  const Eigen::MatrixXd D = Dod + Dou * K.D * D2d;
  return lti::make_state_space(A, B, C, D, {}, in, out);
}

// Lowest frequency where |1 - e(jw)/(R r(jw))| falls below 1/sqrt(2).
double tracking_bandwidth(const lti::StateSpace& cl_r_to_e, double scale) {
  auto t = [&](double w) { return std::abs(1.0 - lti::frequency_response(cl_r_to_e, w)(0, 0) / scale); };
  const double target = 1.0 / std::sqrt(2.0);
  double prev = 1e-4;
  if (t(prev) < target) return 0.0;
  for (int k = 1; k <= 400; ++k) {
    const double w = std::pow(10.0, -4.0 + 7.0 * k / 400.0);
    if (t(w) < target) {
      double lo = prev, hi = w;
      for (int it = 0; it < 60; ++it) {
        const double mid = std::sqrt(lo * hi);
        (t(mid) < target ? hi : lo) = mid;
      }
      return std::sqrt(lo * hi);
    }
    prev = w;
  }
  return std::numeric_limits<double>::infinity();
}

lpv::GriddedLpvSystem one_point(const lti::StateSpace& s, double speed, double altitude) {
  std::vector<lpv::SchedulingParameter> one = {{"speed", "m/s", {speed}}, {"altitude", "m", {altitude}}};
  return lpv::GriddedLpvSystem(one, {s});
}

// The synthesis options of a rate-unbounded design (constant X, Y).
lpv::SynthesisOptions rate_unbounded(lpv::SynthesisOptions so) {
  so.x_basis.clear();
  so.y_basis.clear();
  return so;
}

PointCheck check_point(const lti::StateSpace& plant, const lti::StateSpace& controller, double speed, double altitude,
                       bool margins) {
  const lpv::SynthesisChannels ch = study_channels();
  PointCheck c;
  c.speed_m_s = speed;
  c.altitude_m = altitude;
  const lti::StateSpace cl =
      lpv::close_loop(one_point(plant, speed, altitude), one_point(controller, speed, altitude), ch).node(0);
  const auto poles = lti::poles(cl);
  c.stable = lti::is_stable(cl);
  c.min_damping = 1.0;
  for (const auto& p : poles) c.min_damping = std::min(c.min_damping, p.damping);
  c.hinf_norm = c.stable ? lti::hinf_norm(cl).norm : std::numeric_limits<double>::infinity();
  if (margins) {
    c.margins = control::input_loop_margins(lti::select(plant, ch.controls, ch.measurements), controller);
    if (c.stable) {
      // e_meas = R r - y - noise: with the noise at zero, e/(R r) = 1 - T
      const double Rg = plant.D(plant.output_index("e_gamma_meas"), plant.input_index("r_gamma"));
      const double Rv = plant.D(plant.output_index("e_speed_meas"), plant.input_index("r_speed"));
      c.gamma_bandwidth_rad_s = tracking_bandwidth(closed_loop_channels(plant, controller, ch, {"r_gamma"}, {"e_gamma_meas"}), Rg);
      c.speed_bandwidth_rad_s = tracking_bandwidth(closed_loop_channels(plant, controller, ch, {"r_speed"}, {"e_speed_meas"}), Rv);
    }
  }
  return c;
}

void check_design(ControllerDesign& d, const DesignModel& dm, const lpv::GriddedLpvSystem& plant) {
  d.nodes.clear();
  d.midpoints.clear();
  d.worst_nodal_norm = 0.0;
  d.worst_midpoint_norm = 0.0;
  d.unstable_nodes = d.unstable_midpoints = 0;
  d.worst_damping = 1.0;
  d.min_gain_margin_db = std::numeric_limits<double>::infinity();
  d.min_phase_margin_deg = std::numeric_limits<double>::infinity();
  d.worst_lower_gain_margin_db = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < plant.num_nodes(); ++k) {
    if (!plant.active(k)) continue;
    const double v = dm.nodes[k].speed_m_s, h = dm.nodes[k].altitude_m;
    PointCheck c = check_point(plant.node(k), controller_at(d.controller, v, h), v, h, true);
    d.unstable_nodes += !c.stable;
    d.worst_nodal_norm = std::max(d.worst_nodal_norm, c.hinf_norm);
    d.worst_damping = std::min(d.worst_damping, c.min_damping);
    if (d.nodes.empty()) {
      d.min_gamma_bandwidth_rad_s = d.max_gamma_bandwidth_rad_s = c.gamma_bandwidth_rad_s;
      d.min_speed_bandwidth_rad_s = d.max_speed_bandwidth_rad_s = c.speed_bandwidth_rad_s;
    }
    d.min_gamma_bandwidth_rad_s = std::min(d.min_gamma_bandwidth_rad_s, c.gamma_bandwidth_rad_s);
    d.max_gamma_bandwidth_rad_s = std::max(d.max_gamma_bandwidth_rad_s, c.gamma_bandwidth_rad_s);
    d.min_speed_bandwidth_rad_s = std::min(d.min_speed_bandwidth_rad_s, c.speed_bandwidth_rad_s);
    d.max_speed_bandwidth_rad_s = std::max(d.max_speed_bandwidth_rad_s, c.speed_bandwidth_rad_s);
    for (const auto& m : c.margins) {
      d.min_gain_margin_db = std::min(d.min_gain_margin_db, m.gain_margin_db);
      d.min_phase_margin_deg = std::min(d.min_phase_margin_deg, m.phase_margin_deg);
      d.worst_lower_gain_margin_db = std::max(d.worst_lower_gain_margin_db, m.lower_gain_margin_db);
    }
    d.nodes.push_back(std::move(c));
  }
  const auto& vs = dm.envelope.speed_m_s;
  const auto& hs = dm.envelope.altitude_m;
  for (std::size_t j = 0; j + 1 < hs.size(); ++j) {
    for (std::size_t i = 0; i + 1 < vs.size(); ++i) {
      bool all_active = true;
      for (int c = 0; c < 4; ++c)
        all_active = all_active && plant.active(dm.node_index(static_cast<int>(i) + (c & 1), static_cast<int>(j) + (c >> 1)));
      if (!all_active) continue;
      const double v = 0.5 * (vs[i] + vs[i + 1]), h = 0.5 * (hs[j] + hs[j + 1]);
      Eigen::Vector2d pt(v, h);
      PointCheck c = check_point(lpv::interpolate(plant, pt), controller_at(d.controller, v, h), v, h, false);
      d.unstable_midpoints += !c.stable;
      d.worst_midpoint_norm = std::max(d.worst_midpoint_norm, c.hinf_norm);
      d.midpoints.push_back(std::move(c));
    }
  }
}

void take_synthesis(ControllerDesign& d, const lpv::SynthesisResult& r) {
  d.ok = r.ok();
  d.message = r.message;
  d.gamma_bound = r.gamma;
  d.gamma_optimal = r.gamma_optimal;
  d.controller = r.controller;
}

}  // namespace

nlohmann::json ControllerDesign::to_json() const {
  auto point_json = [](const PointCheck& c) {
    nlohmann::json m = nlohmann::json::array();
    for (const auto& x : c.margins) m.push_back(x.to_json());
    return nlohmann::json{{"speed_m_s", c.speed_m_s}, {"altitude_m", c.altitude_m}, {"stable", c.stable},
                          {"min_damping", c.min_damping}, {"hinf_norm", num(c.hinf_norm)}, {"margins", m},
                          {"gamma_bandwidth_rad_s", num(c.gamma_bandwidth_rad_s)},
                          {"speed_bandwidth_rad_s", num(c.speed_bandwidth_rad_s)}};
  };
  nlohmann::json nj = nlohmann::json::array(), mj = nlohmann::json::array();
  for (const auto& c : nodes) nj.push_back(point_json(c));
  for (const auto& c : midpoints) mj.push_back(point_json(c));
  return {{"kind", std::string(to_string(kind))},
          {"description", std::string(describe(kind))},
          {"ok", ok},
          {"message", message},
          {"order", order},
          {"gamma_bound", num(gamma_bound)},
          {"gamma_optimal", num(gamma_optimal)},
          {"worst_nodal_norm", num(worst_nodal_norm)},
          {"worst_midpoint_norm", num(worst_midpoint_norm)},
          {"unstable_nodes", unstable_nodes},
          {"unstable_midpoints", unstable_midpoints},
          {"worst_damping", worst_damping},
          {"min_gain_margin_db", num(min_gain_margin_db)},
          {"worst_lower_gain_margin_db", num(worst_lower_gain_margin_db)},
          {"min_phase_margin_deg", num(min_phase_margin_deg)},
          {"gamma_bandwidth_rad_s", {num(min_gamma_bandwidth_rad_s), num(max_gamma_bandwidth_rad_s)}},
          {"speed_bandwidth_rad_s", {num(min_speed_bandwidth_rad_s), num(max_speed_bandwidth_rad_s)}},
          {"syntheses", syntheses},
          {"note", note},
          {"nodes", nj},
          {"midpoints", mj}};
}

StudySyntheses study_syntheses(const Aircraft& ac, const AeroOptions& aero, const DesignModel& dm,
                               const Actuators& actuators, const DesignOptions& options) {
  StudySyntheses out;
  out.plant = generalized_plant(dm, actuators, options.weights);
  // 1. LTI at the paper's point
  {
    TrimRequest r;
    r.mode = TrimMode::kConventional;
    r.speed_m_s = kPaperSpeed_m_s;
    r.altitude_m = kPaperAltitude_m;
    r.fixed = FixedEffector::kElevator;
    const LinearModel lin = linearize_at_trim(ac, aero, r);
    out.paper_point_plant = generalized_plant_node(design_plant_node(lin), actuators, options.weights);
    out.lti_note = fmt::format("trim at the paper's point: alpha {:.2f} deg, stabilizer {:.2f} deg (elevator 0)",
                               lin.x0(StateIndex::kAlpha) * units::kRadToDeg,
                               lin.u0(InputIndex::kStabilizer) * units::kRadToDeg);
    out.syntheses.push_back({DesignKind::kLti, "lti", -1,
                             one_point(out.paper_point_plant, kPaperSpeed_m_s, kPaperAltitude_m),
                             rate_unbounded(options.synthesis)});
  }
  // 2. pointwise: one design at every active node
  for (int k = 0; k < out.plant.num_nodes(); ++k) {
    if (!out.plant.active(k)) continue;
    out.syntheses.push_back({DesignKind::kPointwise,
                             fmt::format("pointwise node {} ({})", k, out.plant.describe_node(k)), k,
                             one_point(out.plant.node(k), dm.nodes[k].speed_m_s, dm.nodes[k].altitude_m),
                             rate_unbounded(options.synthesis)});
  }
  // 3. LPV rate-unbounded
  out.syntheses.push_back({DesignKind::kLpvUnbounded, "lpv_unbounded", -1, out.plant, rate_unbounded(options.synthesis)});
  // 4. LPV rate-bounded, X(V), Y(V)
  {
    lpv::SynthesisOptions so = options.synthesis;
    const int iv = out.plant.parameter_index("speed");
    const int np = out.plant.num_parameters();
    so.x_basis = {lpv::constant_basis(np),
                  lpv::custom_basis(
                      "(V-215)/45", [iv](const Eigen::VectorXd& r) { return (r(iv) - 215.0) / 45.0; },
                      [iv, np](const Eigen::VectorXd&) {
                        Eigen::VectorXd g = Eigen::VectorXd::Zero(np);
                        g(iv) = 1.0 / 45.0;
                        return g;
                      })};
    so.y_basis.clear();
    so.same_basis_for_y = true;
    out.syntheses.push_back({DesignKind::kLpvBounded, "lpv_bounded", -1, out.plant, so});
  }
  return out;
}

DesignSet design_controllers(const Aircraft& ac, const AeroOptions& aero, const DesignModel& dm,
                             const Actuators& actuators, const DesignOptions& options) {
  const auto t_setup = Clock::now();
  const StudySyntheses all = study_syntheses(ac, aero, dm, actuators, options);
  const double setup_s = seconds_since(t_setup);  // the plant and the paper-point trim, counted with the LTI design
  DesignSet set;
  set.plant = all.plant;
  set.paper_point_plant = all.paper_point_plant;
  const lpv::SynthesisChannels ch = study_channels();
  const auto of_kind = [&](DesignKind kind) {
    std::vector<const StudySynthesis*> v;
    for (const auto& s : all.syntheses)
      if (s.kind == kind) v.push_back(&s);
    return v;
  };

  // 1. LTI at the paper's point
  {
    const auto t0 = Clock::now();
    ControllerDesign d;
    d.kind = DesignKind::kLti;
    const StudySynthesis& s = *of_kind(DesignKind::kLti).front();
    take_synthesis(d, lpv::synthesize_output_feedback(s.plant, ch, s.options));
    d.syntheses = 1;
    d.note = all.lti_note;
    d.synthesis_time_s = setup_s + seconds_since(t0);
    set.designs.push_back(std::move(d));
  }
  // 2. pointwise designs, balanced and interpolated
  {
    const auto t0 = Clock::now();
    ControllerDesign d;
    d.kind = DesignKind::kPointwise;
    std::vector<lti::StateSpace> nodal(set.plant.num_nodes());
    d.ok = true;
    d.gamma_bound = 0.0;
    d.gamma_optimal = 0.0;
    lti::StateSpace filler;
    for (const StudySynthesis* s : of_kind(DesignKind::kPointwise)) {
      const auto res = lpv::synthesize_output_feedback(s->plant, ch, s->options);
      ++d.syntheses;
      if (!res.ok()) {
        d.ok = false;
        d.message = fmt::format("node {}: {}", set.plant.describe_node(s->node), res.message);
      }
      d.gamma_bound = std::max(d.gamma_bound, res.gamma);
      d.gamma_optimal = std::max(d.gamma_optimal, res.gamma_optimal);
      nodal[s->node] = res.controller.num_nodes() > 0 ? res.controller.node(0) : lti::StateSpace{};
      if (filler.num_states() == 0 && res.controller.num_nodes() > 0) filler = res.controller.node(0);
    }
    for (int k = 0; k < set.plant.num_nodes(); ++k) {
      if (!set.plant.active(k) || nodal[k].A.size() == 0) {
        lti::StateSpace z = filler;
        z.A.setZero();
        z.B.setZero();
        z.C.setZero();
        z.D.setZero();
        nodal[k] = z;
      }
    }
    if (d.ok) {
      std::vector<lpv::SchedulingParameter> params = set.plant.parameters();
      const control::PointwiseSchedule sched = control::schedule_pointwise(params, nodal, set.plant.mask());
      d.controller = sched.controller;
      d.note = sched.note.empty() ? fmt::format("{} nodal designs, all in balanced realizations", sched.nodes_balanced)
                                  : sched.note;
      d.message = fmt::format("{} nodal syntheses verified", d.syntheses);
    }
    d.synthesis_time_s = seconds_since(t0);
    set.designs.push_back(std::move(d));
  }
  // 3. LPV rate-unbounded, 4. LPV rate-bounded, X(V), Y(V)
  for (DesignKind kind : {DesignKind::kLpvUnbounded, DesignKind::kLpvBounded}) {
    const auto t0 = Clock::now();
    ControllerDesign d;
    d.kind = kind;
    const StudySynthesis& s = *of_kind(kind).front();
    take_synthesis(d, lpv::synthesize_output_feedback(s.plant, ch, s.options));
    d.syntheses = 1;
    d.synthesis_time_s = seconds_since(t0);
    set.designs.push_back(std::move(d));
  }
  for (auto& d : set.designs) {
    if (d.controller.num_nodes() == 0) continue;
    d.order = d.controller.num_states() + 2;
    check_design(d, dm, set.plant);
  }
  return set;
}

}  // namespace aerolpv::studies::b747_control

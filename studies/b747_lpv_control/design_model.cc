// SPDX-License-Identifier: Apache-2.0
// The design model of the 747 flight-control study (design_model.h).

#include "b747_lpv_control/design_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/model/longitudinal_dynamics.h"

namespace aerolpv::studies::b747_control {

AeroOptions study_aero_options() { return AeroOptions::cr2144_configuration(); }

Actuators study_actuators(const Aircraft& ac) {
  const double inf = std::numeric_limits<double>::infinity();
  return Actuators{
      control::FirstOrderActuator{std::string("elevator"), std::string("rad"), 1.0 / 15.0, ac.limits.elevator_min_rad,
                                  ac.limits.elevator_max_rad, 37.0 * units::kDegToRad},
      control::FirstOrderActuator{std::string("thrust"), std::string("N"), 2.0, 0.0,
                                  ac.params.sls_thrust_per_engine_n, inf}};
}

void EnvelopeOptions::validate(const Aircraft& ac) const {
  const auto check = [](const std::vector<double>& g, const char* name, const char* unit) {
    if (g.size() < 2) throw InputError(fmt::format("design grid: {} needs at least 2 values (got {})", name, g.size()));
    for (std::size_t i = 0; i < g.size(); ++i) {
      if (!std::isfinite(g[i])) throw InputError(fmt::format("design grid: {}[{}] = {} {} is not finite", name, i, g[i], unit));
      if (i > 0 && !(g[i] > g[i - 1])) {
        throw InputError(fmt::format("design grid: {} must increase strictly ({}[{}] = {} {} after {})", name, name, i,
                                     g[i], unit, g[i - 1]));
      }
    }
  };
  check(speed_m_s, "speed", "m/s");
  check(altitude_m, "altitude", "m");
  for (double h : altitude_m)
    for (double v : speed_m_s) validate_speed_altitude(ac, v, h);
  if (!(speed_rate_bound_m_s2 > 0) || !(climb_rate_bound_m_s > 0)) {
    throw InputError(fmt::format("design grid: rate bounds {} m/s^2 and {} m/s must be > 0", speed_rate_bound_m_s2,
                                 climb_rate_bound_m_s));
  }
}

int DesignModel::num_active() const {
  return static_cast<int>(std::count(mask.begin(), mask.end(), true));
}

namespace {

// The five-state open-loop node: x' = A dx + B du, outputs the states.
lti::StateSpace open_loop_node(const LinearModel& lin) {
  std::vector<std::string> states(kStateNames.begin(), kStateNames.end());
  std::vector<std::string> inputs(kInputNames.begin(), kInputNames.end());
  return lti::make_state_space(lin.a, lin.b, Eigen::MatrixXd::Identity(kNumStates, kNumStates),
                               Eigen::MatrixXd::Zero(kNumStates, kNumInputs), states, inputs, states);
}

// The four-state design plant (alpha, q, V, theta), inputs elevator (rad) and
// thrust (kN per engine), outputs q, gamma, speed, theta, alpha.
}  // namespace

lti::StateSpace design_plant_node(const LinearModel& lin) {
  const int idx[4] = {StateIndex::kAlpha, StateIndex::kPitchRate, StateIndex::kSpeed, StateIndex::kPitch};
  Eigen::MatrixXd A(4, 4), B(4, 2);
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) A(r, c) = lin.a(idx[r], idx[c]);
    B(r, 0) = lin.b(idx[r], InputIndex::kElevator);
    B(r, 1) = lin.b(idx[r], InputIndex::kThrust) * kThrustScaleN;
  }
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(5, 4);
  C(0, 1) = 1.0;                 // q
  C(1, 3) = 1.0;                 // gamma = theta - alpha
  C(1, 0) = -1.0;
  C(2, 2) = 1.0;                 // speed
  C(3, 3) = 1.0;                 // theta
  C(4, 0) = 1.0;                 // alpha
  return lti::make_state_space(A, B, C, Eigen::MatrixXd::Zero(5, 2), {"alpha", "q", "speed", "theta"},
                               {"elevator", "thrust_kn"}, {"q", "gamma", "speed", "theta", "alpha"});
}

namespace {

std::vector<lpv::SchedulingParameter> scheduling_parameters(const EnvelopeOptions& e) {
  lpv::SchedulingParameter v{"speed", "m/s", e.speed_m_s, -e.speed_rate_bound_m_s2, e.speed_rate_bound_m_s2};
  lpv::SchedulingParameter h{"altitude", "m", e.altitude_m, -e.climb_rate_bound_m_s, e.climb_rate_bound_m_s};
  return {v, h};
}

}  // namespace

DesignModel build_design_model(const Aircraft& ac, const AeroOptions& aero, const EnvelopeOptions& envelope) {
  envelope.validate(ac);
  DesignModel m;
  m.envelope = envelope;
  std::vector<lti::StateSpace> open, design;
  for (double h : envelope.altitude_m) {
    std::optional<Input> guess;
    for (double v : envelope.speed_m_s) {
      DesignNode n;
      n.speed_m_s = v;
      n.altitude_m = h;
      TrimRequest r;
      r.mode = TrimMode::kConventional;
      r.speed_m_s = v;
      r.altitude_m = h;
      r.gamma_rad = 0.0;
      r.fixed = FixedEffector::kElevator;
      r.fixed_value_rad = 0.0;
      TrimOptions to;
      to.initial_guess = guess;
      n.linear = linearize_at_trim(ac, aero, r, to);
      n.trim = *n.linear.trim;
      n.active = n.trim.acceptable;
      if (n.trim.converged) guess = n.trim.controls;
      open.push_back(open_loop_node(n.linear));
      design.push_back(design_plant_node(n.linear));
      m.mask.push_back(n.active);
      m.nodes.push_back(std::move(n));
    }
  }
  const auto params = scheduling_parameters(envelope);
  m.open_loop = lpv::GriddedLpvSystem(params, std::move(open), m.mask);
  m.aircraft = lpv::GriddedLpvSystem(params, std::move(design), m.mask);
  return m;
}

nlohmann::json DesignModel::to_json() const {
  nlohmann::json nodes_json = nlohmann::json::array();
  for (const DesignNode& n : nodes) {
    const ModalAnalysis modes = n.linear.modes();
    nlohmann::json mj = modes.to_json();
    nodes_json.push_back({{"speed_m_s", n.speed_m_s},
                          {"altitude_m", n.altitude_m},
                          {"active", n.active},
                          {"trim_message", n.trim.message},
                          {"alpha_deg", n.trim.state.alpha_rad * units::kRadToDeg},
                          {"stabilizer_deg", n.trim.controls.stabilizer_rad * units::kRadToDeg},
                          {"thrust_n", n.trim.controls.thrust_n},
                          {"thrust_max_n", n.trim.thrust_max_n},
                          {"modes", mj}});
  }
  return {{"grid", {{"speed_m_s", envelope.speed_m_s}, {"altitude_m", envelope.altitude_m}}},
          {"rate_bounds", {{"speed_m_s2", envelope.speed_rate_bound_m_s2}, {"climb_rate_m_s", envelope.climb_rate_bound_m_s}}},
          {"active_nodes", num_active()},
          {"nodes", nodes_json}};
}

TrimRegion level_trim_region(const Aircraft& ac, const AeroOptions& aero, std::vector<double> speed_m_s,
                             std::vector<double> altitude_m) {
  TrimRegion r;
  r.speed_m_s = std::move(speed_m_s);
  r.altitude_m = std::move(altitude_m);
  for (double h : r.altitude_m) {
    std::optional<Input> guess;
    std::optional<double> alpha;
    for (double v : r.speed_m_s) {
      TrimOptions to;
      to.initial_guess = guess;
      to.initial_alpha_rad = alpha;
      const TrimResult t = trim_conventional(ac, aero, v, h, 0.0, FixedEffector::kElevator, 0.0, to);
      if (t.converged) {
        guess = t.controls;
        alpha = t.state.alpha_rad;
      }
      r.acceptable.push_back(t.acceptable ? 1 : 0);
    }
  }
  return r;
}

DesignJacobianModel::DesignJacobianModel(const DesignModel& model)
    : v_(model.envelope.speed_m_s), h_(model.envelope.altitude_m) {
  for (const DesignNode& n : model.nodes) {
    nodes_.push_back({n.linear.a, n.linear.b, n.linear.x0, n.linear.u0, n.active});
  }
}

GridCell grid_cell(const std::vector<double>& g, double x) {
  GridCell c;
  c.outside = x < g.front() || x > g.back();
  x = std::clamp(x, g.front(), g.back());
  c.lo = static_cast<int>(std::upper_bound(g.begin(), g.end(), x) - g.begin()) - 1;
  c.lo = std::clamp(c.lo, 0, static_cast<int>(g.size()) - 2);
  c.t = (x - g[c.lo]) / (g[c.lo + 1] - g[c.lo]);
  return c;
}

void DesignJacobianModel::derivatives(double, const StateVectord& x, const InputVectord& u, StateVectord& xdot,
                                      EvalDiagnostics& diag) const {
  ++diag.rhs_evaluations;
  const GridCell cv = grid_cell(v_, x(StateIndex::kSpeed));
  const GridCell ch = grid_cell(h_, x(StateIndex::kAltitude));
  const int iv = cv.lo, ih = ch.lo;
  const double tv = cv.t, th = ch.t;
  if (cv.outside || ch.outside) {
    OutsideLookup o;
    o.table = "design grid (speed, altitude)";
    diag.record_outside(1, o.table, o);
  }
  const int nv = static_cast<int>(v_.size());
  StateMatrix A = StateMatrix::Zero();
  InputMatrix B = InputMatrix::Zero();
  InputVectord u_eq = InputVectord::Zero();
  double alpha_eq = 0.0, wsum = 0.0;
  for (int c = 0; c < 4; ++c) {
    const int bv = c & 1, bh = (c >> 1) & 1;
    const double w = (bv ? tv : 1 - tv) * (bh ? th : 1 - th);
    if (w == 0.0) continue;
    const Node& n = nodes_[(iv + bv) + nv * (ih + bh)];
    if (!n.active) {
      ++diag.trim_failures;  // a corner without an acceptable trim: left out, weights renormalised
      continue;
    }
    A += w * n.a;
    B += w * n.b;
    u_eq += w * n.u0;
    alpha_eq += w * n.x0(StateIndex::kAlpha);
    wsum += w;
  }
  if (wsum <= 0.0) {
    diag.stop_requested = true;
    diag.stop_message = fmt::format("design grid: no active node around V = {:.1f} m/s, h = {:.0f} m",
                                    x(StateIndex::kSpeed), x(StateIndex::kAltitude));
    xdot.setZero();
    return;
  }
  A /= wsum;
  B /= wsum;
  u_eq /= wsum;
  alpha_eq /= wsum;
  // x_eq(rho) = [alpha_eq, 0, V, alpha_eq, h]: only alpha, q and theta deviate
  StateVectord dx = StateVectord::Zero();
  dx(StateIndex::kAlpha) = x(StateIndex::kAlpha) - alpha_eq;
  dx(StateIndex::kPitchRate) = x(StateIndex::kPitchRate);
  dx(StateIndex::kPitch) = x(StateIndex::kPitch) - alpha_eq;
  xdot = A * dx + B * (u - u_eq);
}

}  // namespace aerolpv::studies::b747_control

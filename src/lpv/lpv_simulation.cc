// SPDX-License-Identifier: Apache-2.0
// LPV simulation along a parameter trajectory, with multilinear
// interpolation between grid nodes and counted grid / rate violations.
#include "aerolpv/lpv/lpv_simulation.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include <fmt/format.h>

#include "aerolpv/core/error.h"

namespace aerolpv::lpv {

std::string_view to_string(LpvSimulationStatus status) { return enum_name(status); }

lti::StateSpace interpolate(const GriddedLpvSystem& system, const Eigen::VectorXd& point, bool* outside,
                            bool* masked) {
  const int np = system.num_parameters();
  if (point.size() != np) {
    throw InputError(fmt::format("LPV interpolation: {} parameter values for {} parameters", point.size(), np));
  }
  std::vector<int> lo(np);
  std::vector<double> t(np);
  bool out = false;
  for (int p = 0; p < np; ++p) {
    const auto& g = system.parameters()[p].grid;
    if (!std::isfinite(point(p))) {
      throw InputError(fmt::format("LPV interpolation: parameter '{}' = {} is not finite",
                                   system.parameters()[p].name, point(p)));
    }
    double v = point(p);
    if (v < g.front() || v > g.back()) {
      out = true;
      v = std::clamp(v, g.front(), g.back());
    }
    if (g.size() == 1) {
      lo[p] = 0;
      t[p] = 0.0;
      continue;
    }
    const auto it = std::upper_bound(g.begin(), g.end(), v);
    int i = static_cast<int>(it - g.begin()) - 1;
    i = std::clamp(i, 0, static_cast<int>(g.size()) - 2);
    lo[p] = i;
    t[p] = (v - g[i]) / (g[i + 1] - g[i]);
  }
  lti::StateSpace s = system.node(0);
  s.A.setZero();
  s.B.setZero();
  s.C.setZero();
  s.D.setZero();
  bool touched_mask = false;
  for (int c = 0; c < (1 << np); ++c) {
    double w = 1.0;
    int node = 0, stride = 1;
    for (int p = 0; p < np; ++p) {
      const int bit = (c >> p) & 1;
      const int n = static_cast<int>(system.parameters()[p].grid.size());
      w *= bit ? t[p] : 1.0 - t[p];
      node += stride * std::min(lo[p] + bit, n - 1);
      stride *= n;
    }
    if (w == 0.0) continue;
    touched_mask = touched_mask || !system.active(node);
    const auto& k = system.node(node);
    s.A += w * k.A;
    s.B += w * k.B;
    s.C += w * k.C;
    s.D += w * k.D;
  }
  if (outside != nullptr) *outside = out;
  if (masked != nullptr) *masked = touched_mask;
  return s;
}

namespace {
// Which trajectory entry feeds each system parameter: base parameter index
// b (value), or -(b + 1) (rate of base b).
std::vector<int> parameter_sources(const GriddedLpvSystem& system, std::vector<int>* base) {
  std::vector<int> src(system.num_parameters());
  for (int p = 0; p < system.num_parameters(); ++p) {
    const std::string& name = system.parameters()[p].name;
    if (name.size() > 5 && name.ends_with("_rate")) continue;
    src[p] = static_cast<int>(base->size());
    base->push_back(p);
  }
  for (int p = 0; p < system.num_parameters(); ++p) {
    const std::string& name = system.parameters()[p].name;
    if (!(name.size() > 5 && name.ends_with("_rate"))) continue;
    const std::string of = name.substr(0, name.size() - 5);
    int b = -1;
    for (size_t i = 0; i < base->size(); ++i)
      if (system.parameters()[(*base)[i]].name == of) b = static_cast<int>(i);
    if (b < 0) throw InputError(fmt::format("LPV simulation: parameter '{}' has no parameter '{}'", name, of));
    src[p] = -(b + 1);
  }
  return src;
}
}  // namespace

LpvSimulationResult simulate_lpv(const GriddedLpvSystem& system, const ParameterTrajectory& trajectory,
                                 const std::function<Eigen::VectorXd(double t)>& input,
                                 const Eigen::VectorXd& x0, const LpvSimulationOptions& options) {
  if (!(options.duration_s > 0.0) || !std::isfinite(options.duration_s)) {
    throw InputError(fmt::format("LPV simulation: duration_s = {} must be positive", options.duration_s));
  }
  if (!(options.output_step_s > 0.0) || options.output_step_s > options.duration_s) {
    throw InputError(fmt::format("LPV simulation: output_step_s = {} must be in (0, duration_s = {}]",
                                 options.output_step_s, options.duration_s));
  }
  if (x0.size() != system.num_states()) {
    throw InputError(fmt::format("LPV simulation: x0 has {} entries for {} states", x0.size(), system.num_states()));
  }
  if (!trajectory.value || !trajectory.rate || !input) {
    throw InputError("LPV simulation: the trajectory value, its rate and the input are all needed");
  }
  std::vector<int> base;
  const std::vector<int> src = parameter_sources(system, &base);
  auto full_point = [&](double t, Eigen::VectorXd* rho_base, Eigen::VectorXd* rate_base) {
    *rho_base = trajectory.value(t);
    *rate_base = trajectory.rate(t);
    if (rho_base->size() != static_cast<Eigen::Index>(base.size()) ||
        rate_base->size() != static_cast<Eigen::Index>(base.size())) {
      throw InputError(fmt::format("LPV simulation: the trajectory gives {} values and {} rates for {} "
                                   "parameters", rho_base->size(), rate_base->size(), base.size()));
    }
    Eigen::VectorXd point(system.num_parameters());
    for (int p = 0; p < system.num_parameters(); ++p) {
      point(p) = src[p] >= 0 ? (*rho_base)(src[p]) : (*rate_base)(-src[p] - 1);
    }
    return point;
  };
  auto check_input = [&](const Eigen::VectorXd& u, double t) {
    if (u.size() != system.num_inputs() || !u.allFinite()) {
      throw InputError(fmt::format("LPV simulation: input at t = {} s has {} entries (need {}) or is not "
                                   "finite", t, u.size(), system.num_inputs()));
    }
  };
  auto rhs = [&](double t, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) {
    Eigen::VectorXd rb, rr;
    const lti::StateSpace s = interpolate(system, full_point(t, &rb, &rr));
    const Eigen::VectorXd u = input(t);
    check_input(u, t);
    xdot = s.A * x + s.B * u;
  };
  const int samples = static_cast<int>(std::floor(options.duration_s / options.output_step_s + 1e-9)) + 1;
  std::vector<double> times(samples);
  for (int i = 0; i < samples; ++i) times[i] = i * options.output_step_s;
  LpvSimulationResult r;
  r.states.resize(system.num_states(), samples);
  r.outputs.resize(system.num_outputs(), samples);
  r.parameters.resize(static_cast<Eigen::Index>(base.size()), samples);
  int count = 0;
  bool stop = false;
  auto observer = [&](double t, const Eigen::VectorXd& x) {
    if (stop) return;
    Eigen::VectorXd rb, rr;
    bool outside = false, masked = false;
    const lti::StateSpace s = interpolate(system, full_point(t, &rb, &rr), &outside, &masked);
    bool rate_bad = false;
    for (size_t i = 0; i < base.size(); ++i) {
      const auto& sp = system.parameters()[base[i]];
      rate_bad = rate_bad || rr(i) < sp.rate_min * (1 + 1e-12) - 1e-12 || rr(i) > sp.rate_max * (1 + 1e-12) + 1e-12;
    }
    r.samples_outside_grid += outside;
    r.samples_on_masked_cell += masked;
    r.samples_rate_violation += rate_bad;
    if ((outside || masked || rate_bad) && r.first_violation_time_s < 0) r.first_violation_time_s = t;
    const Eigen::VectorXd u = input(t);
    check_input(u, t);
    r.time_s.push_back(t);
    r.states.col(count) = x;
    r.outputs.col(count) = s.C * x + s.D * u;
    r.parameters.col(count) = rb;
    ++count;
    if (options.stop_on_violation && (outside || masked || rate_bad)) stop = true;
  };
  Eigen::VectorXd x = x0;
  Dopri5<Eigen::Dynamic> stepper(options.integrator);
  options.integrator.Validate();
  const auto res = integrate_with_output<Dopri5Result>(stepper, rhs, 0.0, x, options.duration_s,
                                                       std::span<const double>(times), observer);
  r.rhs_evaluations = res.counters.rhs_evaluations;
  r.states.conservativeResize(Eigen::NoChange, count);
  r.outputs.conservativeResize(Eigen::NoChange, count);
  r.parameters.conservativeResize(Eigen::NoChange, count);
  if (stop) {
    r.status = LpvSimulationStatus::kStoppedOnViolation;
    r.message = fmt::format("stopped at t = {} s: the trajectory left the grid or its rate bounds",
                            r.first_violation_time_s);
  } else if (res.status != Dopri5Status::kOk) {
    r.status = LpvSimulationStatus::kIntegratorFailure;
    r.message = fmt::format("DOPRI5 stopped at t = {} s: {}", res.t_final, to_string(res.status));
  } else {
    r.message = fmt::format("completed; {} samples outside the grid, {} on masked cells, {} beyond a rate bound",
                            r.samples_outside_grid, r.samples_on_masked_cell, r.samples_rate_violation);
  }
  return r;
}

EmpiricalGain estimate_l2_gain(const GriddedLpvSystem& system, int trials, double duration_s, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::vector<int> base;
  (void)parameter_sources(system, &base);
  EmpiricalGain g;
  for (int trial = 0; trial < trials; ++trial) {
    // rho_i(t) = c + a sin(w t + phi), with |a w| inside the rate bounds.
    std::vector<double> c(base.size()), a(base.size()), w(base.size()), ph(base.size());
    for (size_t i = 0; i < base.size(); ++i) {
      const auto& sp = system.parameters()[base[i]];
      const double half = 0.5 * (sp.max() - sp.min());
      c[i] = 0.5 * (sp.max() + sp.min());
      a[i] = half * uni(rng);
      const double rate = std::min(std::abs(sp.rate_min), std::abs(sp.rate_max));
      const double wmax = (a[i] > 0 && std::isfinite(rate)) ? rate / a[i] : 5.0;
      w[i] = std::min(wmax, 5.0) * uni(rng);
      ph[i] = 2 * std::numbers::pi * uni(rng);
    }
    ParameterTrajectory traj{
        [&](double t) {
          Eigen::VectorXd v(base.size());
          for (size_t i = 0; i < base.size(); ++i) v(i) = c[i] + a[i] * std::sin(w[i] * t + ph[i]);
          return v;
        },
        [&](double t) {
          Eigen::VectorXd v(base.size());
          for (size_t i = 0; i < base.size(); ++i) v(i) = a[i] * w[i] * std::cos(w[i] * t + ph[i]);
          return v;
        }};
    // A sum of sinusoids in each input.
    const int m = system.num_inputs();
    Eigen::MatrixXd amp(m, 4), freq(m, 4), phase(m, 4);
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < 4; ++j) {
        amp(i, j) = uni(rng) - 0.5;
        freq(i, j) = std::pow(10.0, -1.0 + 3.0 * uni(rng));
        phase(i, j) = 2 * std::numbers::pi * uni(rng);
      }
    auto input = [&](double t) {
      Eigen::VectorXd u(m);
      for (int i = 0; i < m; ++i) {
        u(i) = 0.0;
        for (int j = 0; j < 4; ++j) u(i) += amp(i, j) * std::sin(freq(i, j) * t + phase(i, j));
      }
      return u;
    };
    LpvSimulationOptions opt;
    opt.duration_s = duration_s;
    opt.output_step_s = 0.005;
    opt.integrator.rtol = 1e-9;
    opt.integrator.atol = 1e-12;
    opt.integrator.max_step_s = 0.01;
    const auto r = simulate_lpv(system, traj, input, Eigen::VectorXd::Zero(system.num_states()), opt);
    g.violations += r.samples_outside_grid + r.samples_rate_violation;
    double num = 0.0, den = 0.0;
    for (int k = 0; k < static_cast<int>(r.time_s.size()); ++k) {
      num += r.outputs.col(k).squaredNorm();
      den += input(r.time_s[k]).squaredNorm();
    }
    if (den > 0) g.gain = std::max(g.gain, std::sqrt(num / den));
    ++g.trials;
  }
  return g;
}

}  // namespace aerolpv::lpv

// SPDX-License-Identifier: Apache-2.0
// A sampled, interpolated gridded LPV controller (control/sampled_controller.h).

#include "aerolpv/control/sampled_controller.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "aerolpv/core/error.h"
#include "aerolpv/lti/realization.h"

namespace aerolpv::control {

nlohmann::json SchedulingViolations::to_json(const std::vector<std::string>& parameter_names) const {
  nlohmann::json j = {{"samples", samples},
                      {"outside_grid", outside_grid},
                      {"rate_violation", rate_violation},
                      {"on_masked_cell", on_masked_cell},
                      {"first_violation_time_s", first_violation_time_s < 0 ? nlohmann::json(nullptr)
                                                                             : nlohmann::json(first_violation_time_s)},
                      {"first_violation", first_violation}};
  nlohmann::json per = nlohmann::json::object();
  for (std::size_t k = 0; k < parameter_names.size() && k < below.size(); ++k) {
    per[parameter_names[k]] = {{"below_grid", below[k]}, {"above_grid", above[k]}};
  }
  j["per_parameter"] = per;
  return j;
}

SampledLpvController::SampledLpvController(const lpv::GriddedLpvSystem& controller, double sample_time_s)
    : dt_(sample_time_s) {
  if (!(sample_time_s > 0.0) || !std::isfinite(sample_time_s)) {
    throw InputError(fmt::format("sampled controller: sample time {} s must be a finite number > 0", sample_time_s));
  }
  if (controller.num_nodes() == 0) throw InputError("sampled controller: the controller has no nodes");
  n_ = controller.num_states();
  m_ = controller.num_inputs();
  p_ = controller.num_outputs();
  const auto& ps = controller.parameters();
  for (const auto& sp : ps) {
    Param p;
    p.grid = sp.grid;
    p.is_rate = sp.name.size() > 5 && sp.name.ends_with("_rate");
    p.rate_min = sp.rate_min;
    p.rate_max = sp.rate_max;
    p.rate_bounded = sp.rate_bounded();
    params_.push_back(p);
  }
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (params_[i].is_rate) continue;
    params_[i].slot = static_cast<int>(base_index_.size());
    base_index_.push_back(static_cast<int>(i));
    base_names_.push_back(ps[i].name);
  }
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (!params_[i].is_rate) continue;
    const std::string base = ps[i].name.substr(0, ps[i].name.size() - 5);
    const auto it = std::find(base_names_.begin(), base_names_.end(), base);
    if (it == base_names_.end()) {
      throw InputError(fmt::format("sampled controller: rate parameter '{}' has no base parameter '{}'", ps[i].name, base));
    }
    params_[i].base = static_cast<int>(it - base_names_.begin());
  }
  nodes_.reserve(controller.num_nodes());
  for (int k = 0; k < controller.num_nodes(); ++k) {
    active_.push_back(controller.active(k));
    const lti::StateSpace d = lti::discretize_zoh(controller.node(k), dt_);
    Eigen::MatrixXd M(n_ + p_, n_ + m_);
    M << d.A, d.B, d.C, d.D;
    nodes_.push_back(std::move(M));
  }
  x_ = Eigen::VectorXd::Zero(n_);
  xy_ = Eigen::VectorXd::Zero(n_ + m_);
  acc_ = Eigen::VectorXd::Zero(n_ + p_);
  reset();
}

void SampledLpvController::reset() {
  x_.setZero();
  violations_ = {};
  violations_.below.assign(base_names_.size(), 0);
  violations_.above.assign(base_names_.size(), 0);
}

Eigen::VectorXd SampledLpvController::step(double t_s, const Eigen::VectorXd& rho, const Eigen::VectorXd& rho_rate,
                                           const Eigen::VectorXd& y) {
  const int nb = static_cast<int>(base_names_.size());
  if (rho.size() != nb || rho_rate.size() != nb || y.size() != m_) {
    throw InputError(fmt::format("sampled controller: got {} parameters, {} rates and {} measurements; expected {}, {} and {}",
                                 rho.size(), rho_rate.size(), y.size(), nb, nb, m_));
  }
  const int np = static_cast<int>(params_.size());
  int lo[8];
  double t[8];
  if (np > 8) throw InputError("sampled controller: more than 8 scheduling parameters");
  bool outside = false, rate_bad = false;
  std::string what;
  for (int b = 0; b < nb; ++b) {
    const Param& p = params_[base_index_[b]];
    if (p.rate_bounded && (rho_rate(b) < p.rate_min || rho_rate(b) > p.rate_max)) {
      rate_bad = true;
      if (what.empty()) what = fmt::format("{} rate = {:.4g} outside [{:.4g}, {:.4g}]", base_names_[b], rho_rate(b), p.rate_min, p.rate_max);
    }
  }
  for (int i = 0; i < np; ++i) {
    const Param& p = params_[i];
    double v = p.is_rate ? rho_rate(p.base) : rho(p.slot);
    if (!std::isfinite(v)) {
      throw InputError(fmt::format("sampled controller: scheduling value {} at t = {} s is not finite", v, t_s));
    }
    const auto& g = p.grid;
    if (g.size() == 1) {  // a one-point grid: the controller does not depend on it
      lo[i] = 0;
      t[i] = 0.0;
      continue;
    }
    if (v < g.front() || v > g.back()) {
      if (!p.is_rate) {
        outside = true;
        const int b = p.slot;
        (v < g.front() ? violations_.below : violations_.above)[b] += 1;
        if (what.empty()) what = fmt::format("{} = {:.5g} {} [{:.5g}, {:.5g}]", base_names_[b], v,
                                             "outside", g.front(), g.back());
      }
      v = std::clamp(v, g.front(), g.back());
    }
    if (g.size() == 1) {
      lo[i] = 0;
      t[i] = 0.0;
      continue;
    }
    int j = static_cast<int>(std::upper_bound(g.begin(), g.end(), v) - g.begin()) - 1;
    j = std::clamp(j, 0, static_cast<int>(g.size()) - 2);
    lo[i] = j;
    t[i] = (v - g[j]) / (g[j + 1] - g[j]);
  }
  xy_.head(n_) = x_;
  xy_.tail(m_) = y;
  acc_.setZero();
  double wsum = 0.0;
  bool masked = false;
  for (int c = 0; c < (1 << np); ++c) {
    double w = 1.0;
    int node = 0, stride = 1;
    for (int i = 0; i < np; ++i) {
      const int bit = (c >> i) & 1;
      const int n = static_cast<int>(params_[i].grid.size());
      w *= bit ? t[i] : 1.0 - t[i];
      node += stride * std::min(lo[i] + bit, n - 1);
      stride *= n;
    }
    if (w == 0.0) continue;
    if (!active_[node]) {
      masked = true;
      continue;
    }
    acc_.noalias() += w * (nodes_[node] * xy_);
    wsum += w;
  }
  if (masked && what.empty()) what = "interpolation touched a masked node";
  if (wsum <= 0.0) {
    // every corner masked: hold the state, command nothing from the controller
    acc_.setZero();
  } else if (wsum < 1.0) {
    acc_ /= wsum;
  }
  ++violations_.samples;
  violations_.outside_grid += outside;
  violations_.rate_violation += rate_bad;
  violations_.on_masked_cell += masked;
  if ((outside || rate_bad || masked) && violations_.first_violation_time_s < 0) {
    violations_.first_violation_time_s = t_s;
    violations_.first_violation = what;
  }
  x_ = acc_.head(n_);
  return acc_.tail(p_);
}

}  // namespace aerolpv::control

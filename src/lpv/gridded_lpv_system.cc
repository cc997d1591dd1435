// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/lpv/gridded_lpv_system.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "aerolpv/core/error.h"

namespace aerolpv::lpv {

namespace {

void validate_parameters(const std::vector<SchedulingParameter>& params) {
  if (params.empty()) throw InputError("LPV system: at least one scheduling parameter is needed");
  for (size_t p = 0; p < params.size(); ++p) {
    const auto& sp = params[p];
    if (sp.name.empty()) throw InputError(fmt::format("LPV system: parameter {} has no name", p + 1));
    for (size_t q = 0; q < p; ++q) {
      if (params[q].name == sp.name) {
        throw InputError(fmt::format("LPV system: parameter name '{}' is used twice", sp.name));
      }
    }
    if (sp.grid.empty()) throw InputError(fmt::format("LPV system: parameter '{}' has an empty grid", sp.name));
    for (size_t i = 0; i < sp.grid.size(); ++i) {
      if (!std::isfinite(sp.grid[i])) {
        throw InputError(fmt::format("LPV system: parameter '{}' grid point {} = {} is not finite",
                                     sp.name, i + 1, sp.grid[i]));
      }
      if (i > 0 && !(sp.grid[i] > sp.grid[i - 1])) {
        throw InputError(fmt::format("LPV system: parameter '{}' grid is not strictly increasing "
                                     "at point {} ({} after {})", sp.name, i + 1, sp.grid[i],
                                     sp.grid[i - 1]));
      }
    }
    if (std::isnan(sp.rate_min) || std::isnan(sp.rate_max) || sp.rate_min > sp.rate_max) {
      throw InputError(fmt::format("LPV system: parameter '{}' rate bounds [{}, {}] need "
                                   "rate_min <= rate_max", sp.name, sp.rate_min, sp.rate_max));
    }
  }
}

int grid_size(const std::vector<SchedulingParameter>& params) {
  int n = 1;
  for (const auto& p : params) n *= static_cast<int>(p.grid.size());
  return n;
}

void require_same_grid(const GriddedLpvSystem& a, const GriddedLpvSystem& b, std::string_view op) {
  bool same = a.num_parameters() == b.num_parameters();
  for (int p = 0; same && p < a.num_parameters(); ++p) {
    same = a.parameters()[p].name == b.parameters()[p].name &&
           a.parameters()[p].grid == b.parameters()[p].grid;
  }
  if (!same) throw InputError(fmt::format("LPV {}: the two systems are on different grids", op));
}

std::vector<bool> merged_mask(const GriddedLpvSystem& a, const GriddedLpvSystem& b) {
  if (a.mask().empty() && b.mask().empty()) return {};
  std::vector<bool> m(a.num_nodes());
  for (int k = 0; k < a.num_nodes(); ++k) m[k] = a.active(k) && b.active(k);
  return m;
}

template <class Op>
GriddedLpvSystem nodewise(const GriddedLpvSystem& a, const GriddedLpvSystem& b, std::string_view op,
                          Op&& f) {
  require_same_grid(a, b, op);
  std::vector<lti::StateSpace> nodes;
  nodes.reserve(a.num_nodes());
  for (int k = 0; k < a.num_nodes(); ++k) nodes.push_back(f(a.node(k), b.node(k)));
  auto params = a.parameters();
  for (int p = 0; p < a.num_parameters(); ++p) {  // the tighter rate bounds of the two
    params[p].rate_min = std::max(params[p].rate_min, b.parameters()[p].rate_min);
    params[p].rate_max = std::min(params[p].rate_max, b.parameters()[p].rate_max);
  }
  return GriddedLpvSystem(std::move(params), std::move(nodes), merged_mask(a, b));
}

}  // namespace

GriddedLpvSystem::GriddedLpvSystem(std::vector<SchedulingParameter> parameters,
                                   std::vector<lti::StateSpace> nodes, std::vector<bool> mask)
    : parameters_(std::move(parameters)), nodes_(std::move(nodes)), mask_(std::move(mask)) {
  validate_parameters(parameters_);
  const int n = grid_size(parameters_);
  if (static_cast<int>(nodes_.size()) != n) {
    throw InputError(fmt::format("LPV system: {} node systems given for a grid of {} nodes",
                                 nodes_.size(), n));
  }
  if (!mask_.empty() && static_cast<int>(mask_.size()) != n) {
    throw InputError(fmt::format("LPV system: the mask has {} entries for {} nodes", mask_.size(), n));
  }
  if (!mask_.empty() && std::none_of(mask_.begin(), mask_.end(), [](bool b) { return b; })) {
    throw InputError("LPV system: the mask drops every node");
  }
  const lti::StateSpace& ref = nodes_.front();
  for (int k = 0; k < n; ++k) {
    const auto& s = nodes_[k];
    s.validate(fmt::format("LPV system node {} ({})", k, describe_node(k)));
    if (s.num_states() != ref.num_states() || s.num_inputs() != ref.num_inputs() ||
        s.num_outputs() != ref.num_outputs()) {
      throw InputError(fmt::format(
          "LPV system node {} ({}): {} states, {} inputs, {} outputs; node 0 has {}, {}, {}", k,
          describe_node(k), s.num_states(), s.num_inputs(), s.num_outputs(), ref.num_states(),
          ref.num_inputs(), ref.num_outputs()));
    }
    if (s.state_names != ref.state_names || s.input_names != ref.input_names ||
        s.output_names != ref.output_names) {
      throw InputError(fmt::format("LPV system node {} ({}): its state, input or output names "
                                   "differ from node 0's", k, describe_node(k)));
    }
  }
}

GriddedLpvSystem GriddedLpvSystem::from_function(
    std::vector<SchedulingParameter> parameters,
    const std::function<lti::StateSpace(const Eigen::VectorXd& point)>& at, std::vector<bool> mask) {
  validate_parameters(parameters);
  GriddedLpvSystem shape;
  shape.parameters_ = parameters;
  const int n = grid_size(parameters);
  std::vector<lti::StateSpace> nodes;
  nodes.reserve(n);
  for (int k = 0; k < n; ++k) nodes.push_back(at(shape.node_point(k)));
  return GriddedLpvSystem(std::move(parameters), std::move(nodes), std::move(mask));
}

int GriddedLpvSystem::parameter_index(std::string_view name) const {
  for (int p = 0; p < num_parameters(); ++p) {
    if (parameters_[p].name == name) return p;
  }
  std::string known;
  for (const auto& p : parameters_) known += (known.empty() ? "" : ", ") + p.name;
  throw InputError(fmt::format("LPV system: no scheduling parameter '{}' (known: {})", name, known));
}

int GriddedLpvSystem::num_active_nodes() const {
  if (mask_.empty()) return num_nodes();
  return static_cast<int>(std::count(mask_.begin(), mask_.end(), true));
}

std::vector<int> GriddedLpvSystem::node_indices(int k) const {
  std::vector<int> idx(parameters_.size());
  for (size_t p = 0; p < parameters_.size(); ++p) {
    const int n = static_cast<int>(parameters_[p].grid.size());
    idx[p] = k % n;
    k /= n;
  }
  return idx;
}

Eigen::VectorXd GriddedLpvSystem::node_point(int k) const {
  const auto idx = node_indices(k);
  Eigen::VectorXd point(parameters_.size());
  for (size_t p = 0; p < parameters_.size(); ++p) point(p) = parameters_[p].grid[idx[p]];
  return point;
}

std::string GriddedLpvSystem::describe_node(int k) const {
  const Eigen::VectorXd point = node_point(k);
  std::string s;
  for (size_t p = 0; p < parameters_.size(); ++p) {
    s += fmt::format("{}{} = {:.6g}{}{}", p ? ", " : "", parameters_[p].name, point(p),
                     parameters_[p].unit.empty() ? "" : " ", parameters_[p].unit);
  }
  return s;
}

GriddedLpvSystem GriddedLpvSystem::with_rate_bounds(std::string_view parameter, double rate_min,
                                                    double rate_max) const {
  GriddedLpvSystem copy = *this;
  const int p = parameter_index(parameter);
  copy.parameters_[p].rate_min = rate_min;
  copy.parameters_[p].rate_max = rate_max;
  validate_parameters(copy.parameters_);
  return copy;
}

GriddedLpvSystem GriddedLpvSystem::map(
    const std::function<lti::StateSpace(const lti::StateSpace&, int node)>& op) const {
  std::vector<lti::StateSpace> nodes;
  nodes.reserve(nodes_.size());
  for (int k = 0; k < num_nodes(); ++k) nodes.push_back(op(nodes_[k], k));
  return GriddedLpvSystem(parameters_, std::move(nodes), mask_);
}

GriddedLpvSystem series(const GriddedLpvSystem& first, const GriddedLpvSystem& second) {
  return nodewise(first, second, "series",
                  [](const auto& a, const auto& b) { return lti::series(a, b); });
}
GriddedLpvSystem series(const GriddedLpvSystem& first, const lti::StateSpace& second) {
  return first.map([&](const lti::StateSpace& a, int) { return lti::series(a, second); });
}
GriddedLpvSystem series(const lti::StateSpace& first, const GriddedLpvSystem& second) {
  return second.map([&](const lti::StateSpace& b, int) { return lti::series(first, b); });
}
GriddedLpvSystem parallel(const GriddedLpvSystem& a, const GriddedLpvSystem& b) {
  return nodewise(a, b, "parallel", [](const auto& x, const auto& y) { return lti::parallel(x, y); });
}
GriddedLpvSystem append(const GriddedLpvSystem& a, const lti::StateSpace& b) {
  return a.map([&](const lti::StateSpace& x, int) { return lti::append(x, b); });
}
GriddedLpvSystem feedback(const GriddedLpvSystem& plant, const GriddedLpvSystem& controller,
                          double sign) {
  return nodewise(plant, controller, "feedback",
                  [&](const auto& g, const auto& k) { return lti::feedback(g, k, sign); });
}

GriddedLpvSystem connect(const std::vector<LpvBlock>& blocks, const std::vector<lti::Summation>& sums,
                         const std::vector<std::string>& inputs,
                         const std::vector<std::string>& outputs) {
  const GriddedLpvSystem* grid = nullptr;
  for (const auto& b : blocks) {
    if (b.lpv == nullptr) continue;
    if (grid == nullptr) {
      grid = b.lpv;
    } else {
      require_same_grid(*grid, *b.lpv, "connect");
    }
  }
  if (grid == nullptr) throw InputError("LPV connect: no block is an LPV system");
  std::vector<lti::StateSpace> nodes;
  nodes.reserve(grid->num_nodes());
  std::vector<bool> mask(grid->num_nodes(), true);
  bool masked = false;
  for (int k = 0; k < grid->num_nodes(); ++k) {
    std::vector<lti::StateSpace> at;
    at.reserve(blocks.size());
    for (const auto& b : blocks) {
      if (b.lpv != nullptr) {
        at.push_back(b.lpv->node(k));
        mask[k] = mask[k] && b.lpv->active(k);
        masked = masked || !b.lpv->mask().empty();
      } else {
        at.push_back(*b.lti);
      }
    }
    nodes.push_back(lti::connect(at, sums, inputs, outputs));
  }
  auto params = grid->parameters();
  for (const auto& b : blocks) {
    if (b.lpv == nullptr) continue;
    for (int p = 0; p < grid->num_parameters(); ++p) {
      params[p].rate_min = std::max(params[p].rate_min, b.lpv->parameters()[p].rate_min);
      params[p].rate_max = std::min(params[p].rate_max, b.lpv->parameters()[p].rate_max);
    }
  }
  return GriddedLpvSystem(std::move(params), std::move(nodes), masked ? mask : std::vector<bool>{});
}

}  // namespace aerolpv::lpv

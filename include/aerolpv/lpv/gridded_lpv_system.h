// SPDX-License-Identifier: Apache-2.0
/// @file
/// A gridded LPV system: named scheduling parameters with units, ranges and
/// rate bounds, a rectangular grid (optionally masked, since an acceptable
/// region need not be rectangular), and at each node an LTI system with named
/// states, inputs and outputs (lti/state_space.h), the same names at every
/// node. This is the object LPV analysis, synthesis and simulation work on
/// (lpv/lpv_norm.h, lpv/lpv_synthesis.h, lpv/lpv_simulation.h); it is
/// independent of the aircraft.
///
/// Nodes are numbered with the first parameter fastest:
/// `node = i_0 + n_0 (i_1 + n_1 (i_2 + ...))` (the layout of aerolpv's
/// exports and of a MATLAB array `A(:,:,i_0,i_1,...)`).
#pragma once

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "aerolpv/lti/state_space.h"

namespace aerolpv::lpv {

/// One scheduling parameter: its grid (strictly increasing) and the bounds
/// of its rate of change `[rate_min, rate_max]` (per second, in `unit`/s;
/// +-infinity for a rate-unbounded parameter).
struct SchedulingParameter {
  std::string name;
  std::string unit;
  std::vector<double> grid;
  double rate_min = -std::numeric_limits<double>::infinity();
  double rate_max = std::numeric_limits<double>::infinity();

  bool rate_bounded() const { return std::isfinite(rate_min) && std::isfinite(rate_max); }
  double min() const { return grid.front(); }
  double max() const { return grid.back(); }
};

class GriddedLpvSystem {
 public:
  GriddedLpvSystem() = default;
  /// `nodes` has one system per grid node (first parameter fastest); `mask`
  /// is empty (every node used) or has one entry per node (false: the node is
  /// dropped). Validates everything and throws InputError naming the node
  /// and the field: grids (finite, strictly increasing, >= 1 point), rate
  /// bounds (`rate_min <= rate_max`, not NaN), node count, equal dimensions
  /// and names at every node, finite entries.
  GriddedLpvSystem(std::vector<SchedulingParameter> parameters, std::vector<lti::StateSpace> nodes,
                   std::vector<bool> mask = {});

  /// Builds the system by evaluating `at(point)` at every node.
  static GriddedLpvSystem from_function(
      std::vector<SchedulingParameter> parameters,
      const std::function<lti::StateSpace(const Eigen::VectorXd& point)>& at,
      std::vector<bool> mask = {});

  const std::vector<SchedulingParameter>& parameters() const { return parameters_; }
  int num_parameters() const { return static_cast<int>(parameters_.size()); }
  int parameter_index(std::string_view name) const;
  int num_nodes() const { return static_cast<int>(nodes_.size()); }
  /// Whether node `k` is part of the system (not masked out).
  bool active(int k) const { return mask_.empty() || mask_[k]; }
  int num_active_nodes() const;
  const std::vector<bool>& mask() const { return mask_; }
  /// The LTI system at node `k`.
  const lti::StateSpace& node(int k) const { return nodes_.at(k); }
  const std::vector<lti::StateSpace>& nodes() const { return nodes_; }
  /// The parameter values at node `k`.
  Eigen::VectorXd node_point(int k) const;
  /// Grid indices of node `k`.
  std::vector<int> node_indices(int k) const;
  /// `name1 = v1 unit, name2 = v2 unit` for messages.
  std::string describe_node(int k) const;

  /// Sizes and names (those of every node); 0 / empty for a default-constructed system.
  int num_states() const { return nodes_.empty() ? 0 : nodes_.front().num_states(); }
  int num_inputs() const { return nodes_.empty() ? 0 : nodes_.front().num_inputs(); }
  int num_outputs() const { return nodes_.empty() ? 0 : nodes_.front().num_outputs(); }
  const std::vector<std::string>& state_names() const { return names(&lti::StateSpace::state_names); }
  const std::vector<std::string>& input_names() const { return names(&lti::StateSpace::input_names); }
  const std::vector<std::string>& output_names() const { return names(&lti::StateSpace::output_names); }

  /// A copy with other rate bounds for the named parameter.
  GriddedLpvSystem with_rate_bounds(std::string_view parameter, double rate_min,
                                    double rate_max) const;
  /// Applies `op` to every node (same grid and mask); the results must agree
  /// in names and sizes.
  GriddedLpvSystem map(const std::function<lti::StateSpace(const lti::StateSpace&, int node)>& op) const;

 private:
  const std::vector<std::string>& names(std::vector<std::string> lti::StateSpace::*field) const {
    static const std::vector<std::string> kNone;
    return nodes_.empty() ? kNone : nodes_.front().*field;
  }
  std::vector<SchedulingParameter> parameters_;
  std::vector<lti::StateSpace> nodes_;
  std::vector<bool> mask_;
};

/// Node-wise interconnections (lti/state_space.h) of LPV systems on the same
/// grid, and of an LPV system with an LTI one (broadcast to every node).
GriddedLpvSystem series(const GriddedLpvSystem& first, const GriddedLpvSystem& second);
GriddedLpvSystem series(const GriddedLpvSystem& first, const lti::StateSpace& second);
GriddedLpvSystem series(const lti::StateSpace& first, const GriddedLpvSystem& second);
GriddedLpvSystem parallel(const GriddedLpvSystem& a, const GriddedLpvSystem& b);
GriddedLpvSystem append(const GriddedLpvSystem& a, const lti::StateSpace& b);
GriddedLpvSystem feedback(const GriddedLpvSystem& plant, const GriddedLpvSystem& controller,
                          double sign = -1.0);

/// One block of an LPV `connect`: either LTI (the same at every node) or LPV.
struct LpvBlock {
  const GriddedLpvSystem* lpv = nullptr;
  const lti::StateSpace* lti = nullptr;
  LpvBlock(const GriddedLpvSystem& s) : lpv(&s) {}  // NOLINT: implicit on purpose
  LpvBlock(const lti::StateSpace& s) : lti(&s) {}   // NOLINT
};

/// `lti::connect` node by node. Every LPV block must share the grid of the
/// first one (same parameters and grids); the result has the union of their
/// masks' dropped nodes dropped.
GriddedLpvSystem connect(const std::vector<LpvBlock>& blocks,
                         const std::vector<lti::Summation>& sums,
                         const std::vector<std::string>& inputs,
                         const std::vector<std::string>& outputs);

}  // namespace aerolpv::lpv

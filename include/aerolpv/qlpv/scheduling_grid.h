// SPDX-License-Identifier: Apache-2.0
/// @file
/// A rectangular grid over the scheduling variables `z = [alpha, V, h]` and
/// multilinear (trilinear) interpolation on it, shared by the gridded
/// Jacobian model and the Function Substitution decomposition.
///
/// Points are numbered with alpha fastest, then speed, then altitude:
/// `p = i + n_alpha (j + n_speed k)` -- the convention of grid_neighbours()
/// in lp_decomposition.h. Inside a cell with fractional positions
/// `(t_a, t_V, t_h)` the value is
///
/// \f[
///   y(z) = \sum_{c \in \{0,1\}^3} \prod_d t_d^{c_d} (1 - t_d)^{1 - c_d}\; y_{corner(c)},
/// \f]
///
/// which reproduces every function linear in each variable separately (in
/// particular `z` itself). Outside the grid the position is clamped to the
/// boundary (values held) and the lookup is reported as clamped. Corners with
/// zero weight are not listed, so a point on a node or a face "touches" only
/// the corners that carry weight.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace aerolpv {

/// Where one coordinate falls on one axis.
struct AxisPosition {
  size_t lower = 0;   ///< index of the lower breakpoint of the segment
  size_t upper = 0;   ///< index of the upper breakpoint (== lower for a 1-point axis)
  double t = 0.0;     ///< fraction in [0, 1] from lower to upper
  bool below = false; ///< the coordinate is below the first breakpoint (clamped)
  bool above = false; ///< the coordinate is above the last breakpoint (clamped)
};

/// Position of `x` on the strictly increasing `axis` (at least one point).
AxisPosition locate_on_axis(const std::vector<double>& axis, double x);

/// The corners of the grid cell around a point and their weights.
struct GridCell {
  std::array<size_t, 8> index{};   ///< flat point indices (first `count` valid)
  std::array<double, 8> weight{};  ///< their weights (> 0, sum 1)
  int count = 0;
  bool clamped = false;            ///< some coordinate was outside the grid
  std::string clamped_axis;        ///< e.g. "alpha above the grid" (first clamped axis)
};

/// The cell corners and trilinear weights at z on the grid with these axes
/// (flat indices alpha fastest); see the file comment.
GridCell locate_cell(const std::vector<double>& alpha_rad, const std::vector<double>& speed_m_s,
                     const std::vector<double>& altitude_m, const Eigen::Vector3d& z);

/// A rectangular (alpha, V, h) grid.
struct SchedulingGrid {
  std::vector<double> alpha_rad;
  std::vector<double> speed_m_s;
  std::vector<double> altitude_m;

  size_t size() const { return alpha_rad.size() * speed_m_s.size() * altitude_m.size(); }
  /// Flat index of point (i, j, k) (alpha i, speed j, altitude k).
  size_t index(size_t i, size_t j, size_t k) const {
    return i + alpha_rad.size() * (j + speed_m_s.size() * k);
  }
  /// The (i, j, k) of flat index p.
  std::array<size_t, 3> subscripts(size_t p) const;
  /// z = [alpha, V, h] of flat index p.
  Eigen::Vector3d point(size_t p) const;
  /// Number of points along each axis.
  std::vector<int> dims() const {
    return {static_cast<int>(alpha_rad.size()), static_cast<int>(speed_m_s.size()),
            static_cast<int>(altitude_m.size())};
  }
  /// True if z lies inside the grid's bounds (boundary included).
  bool contains(const Eigen::Vector3d& z) const;
  /// The cell corners and trilinear weights at z (see the file comment).
  GridCell locate(const Eigen::Vector3d& z) const {
    return locate_cell(alpha_rad, speed_m_s, altitude_m, z);
  }

  /// Throws InputError unless every axis is non-empty, finite and strictly
  /// increasing, naming `owner` and the axis (e.g. "FunctionDecompositionOptions.alpha_rad").
  void Validate(std::string_view owner) const;
};

/// `first, first + step, ..., last` (last included when it falls on the
/// step to 1e-9 relative).
std::vector<double> linspace_step(double first, double last, double step);

/// `values` with `x` inserted in order (a value within 1e-9 relative of `x`
/// is replaced by `x` exactly instead).
std::vector<double> with_value_inserted(std::vector<double> values, double x);

}  // namespace aerolpv

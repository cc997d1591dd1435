// SPDX-License-Identifier: Apache-2.0
/// @file
/// A gridded Jacobian LPV model, the LPVTools way: paper-mode trims and AD
/// linearisations `A, B, x_eq, u_eq` precomputed on a rectangular
/// `(alpha, V, h)` grid, with the acceptable-trim mask, as a plain data
/// struct for simulation (jacobian_grid_model.h) and export (.mat / JSON).
///
/// At grid point `p` with scheduling value `z_p`:
/// `x_eq,p = [alpha_p, 0, V_p, alpha_p, h_p]`, `u_eq,p` the paper-mode trim
/// controls, `A_p = df/dx`, `B_p = df/du` at `(x_eq,p, u_eq,p)`, and
/// `xdot_eq,p = f(x_eq,p, u_eq,p)` (zero to the trim tolerance when the trim
/// converged). A point whose trim did not converge or violates a limit keeps
/// its (best-iterate) values and is marked in `acceptable` / `converged`; it
/// is never replaced by a neighbour.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "aerolpv/core/options_schema.h"
#include "aerolpv/aero/aero_options.h"
#include "aerolpv/model/aircraft.h"
#include "aerolpv/core/units.h"
#include "aerolpv/linear/jacobian.h"
#include "aerolpv/qlpv/scheduling_grid.h"
#include "aerolpv/trim/trim.h"

namespace aerolpv {

/// The grid of a gridded Jacobian model. Default: around the paper's
/// envelope, alpha -2:1:12 deg, V 150:10:260 m/s, h 5000:1000:11000 m.
struct LpvGridOptions {
  std::vector<double> alpha_rad = default_alpha_rad();
  std::vector<double> speed_m_s = linspace_step(150.0, 260.0, 10.0);
  std::vector<double> altitude_m = linspace_step(5000.0, 11000.0, 1000.0);
  TrimOptions trim;  ///< solver settings (neighbours give the warm starts)
  /// A point z = [alpha rad, V m/s, h m] whose coordinates are inserted into
  /// the axes (e.g. the trim point a simulation starts from). Between nodes
  /// the interpolated u_eq is not an exact trim, so a simulation started at a
  /// trim that is not a node is not at rest in this model.
  std::optional<Eigen::Vector3d> insert_point;

  /// The grid and the trim settings, described once (core/options_schema.h);
  /// alpha is shown in degrees. insert_point is per call and not listed.
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit(field("alpha_deg", &alpha_rad).shown_in_degrees().described("grid axis alpha, strictly increasing"));
    a->Visit(field("speed_m_s", &speed_m_s).in_unit("m/s").described("grid axis V, strictly increasing"));
    a->Visit(field("altitude_m", &altitude_m).in_unit("m").described("grid axis h, strictly increasing"));
    a->Visit(field("trim", &trim).described("trim solver settings at the nodes"));
  }

  /// @throws InputError naming the field: an axis empty, not finite or not
  /// strictly increasing, a non-finite insert_point, or invalid trim options.
  void Validate() const;

  static std::vector<double> default_alpha_rad() {
    std::vector<double> a = linspace_step(-2.0, 12.0, 1.0);
    for (double& v : a) v *= units::kDegToRad;
    return a;
  }
};

/// Precomputed trims and linearisations on an (alpha, V, h) grid.
struct GriddedLpvModel {
  std::vector<double> alpha_rad;   ///< grid axis, rad
  std::vector<double> speed_m_s;   ///< grid axis, m/s
  std::vector<double> altitude_m;  ///< grid axis, m
  std::vector<StateMatrix> a;      ///< per point (flat index)
  std::vector<InputMatrix> b;
  std::vector<StateVectord> x_eq;
  std::vector<InputVectord> u_eq;
  std::vector<StateVectord> xdot_eq;     ///< trim residual f(x_eq, u_eq)
  std::vector<uint8_t> acceptable;       ///< 1: converged inside every limit
  std::vector<uint8_t> converged;        ///< 1: the trim converged (maybe outside limits)
  std::vector<std::string> trim_message; ///< why a point is not acceptable (empty if it is)

  /// Flat index of (alpha i, speed j, altitude k): i fastest.
  size_t index(size_t i, size_t j, size_t k) const {
    return i + alpha_rad.size() * (j + speed_m_s.size() * k);
  }
  size_t size() const { return alpha_rad.size() * speed_m_s.size() * altitude_m.size(); }
  /// The axes as a SchedulingGrid (for locate()).
  SchedulingGrid grid() const { return {alpha_rad, speed_m_s, altitude_m}; }
  int num_acceptable() const;
  int num_converged() const;

  /// Every field: axes, per-point "A", "B", "x_eq", "u_eq", "xdot_eq",
  /// "acceptable", "converged", "trim_message" (points in flat order). For export.
  nlohmann::json to_json() const;
};

/// What building the grid did.
struct LpvGridSummary {
  int points = 0;
  int acceptable = 0;
  int converged = 0;
  /// Grid points whose trim looks a table up outside its data (its
  /// TrimResult::clamped_lookups > 0): the node's A, B are extrapolated.
  int outside_data = 0;
  /// The first of them: "alpha 2.29 deg, V 203 m/s, h 7000 m" ("" when none),
  /// and its first lookup outside the data.
  std::string first_outside_point;
  OutsideLookup first_outside;
  double build_time_s = 0.0;
  std::string message;
  std::string BriefReport() const;
  nlohmann::json to_json() const;
};

/// Trims and linearises at every grid point (warm-started from the
/// neighbour along alpha).
/// @throws InputError for invalid options or a grid point outside the
///   model's data range (alpha, altitude, Mach), naming the point.
GriddedLpvModel build_gridded_lpv_model(const Aircraft& ac, const AeroOptions& aero,
                                        const LpvGridOptions& options = {},
                                        LpvGridSummary* summary = nullptr);

}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
/// @file
/// The gridded Jacobian LPV model, the LPVTools way (`name() == "jacobian-grid"`):
/// trims and linearisations precomputed on an (alpha, V, h) grid
/// (gridded_lpv_model.h) and interpolated multilinearly in simulation.
///
/// ## The model
///
/// With `A(z)`, `B(z)`, `x_eq(z)`, `u_eq(z)`, `xdot_eq(z)` the trilinear
/// interpolants of the grid data at the current `z = (alpha, V, h)`:
///
/// \f[
///   \dot x = \dot x_{eq}(z) + A(z)\,(x - x_{eq}(z)) + B(z)\,(u - u_{eq}(z)).
/// \f]
///
/// Trilinear interpolation reproduces functions linear in each coordinate,
/// so `x_eq(z) = [alpha, 0, V, alpha, h]` exactly and, as in the re-trimming
/// Jacobian model, only the `q` and `theta - alpha` deviations act. What is
/// interpolated is `u_eq(z)` and the matrices: at a grid node the model equals
/// the re-trimming Jacobian model; between nodes `u_eq` is not an exact trim
/// (`xdot` at `q = 0, theta = alpha, u = u_eq(z)` is the interpolation error,
/// second order in the grid spacing). Outside the grid the values are held
/// at the boundary (counted as clamped lookups in the diagnostics).
///
/// ## Trim failures
///
/// A grid point that does not trim (or, with TrimFailureCriterion::
/// kNotAcceptable, trims outside a limit) is not replaced by a neighbour: it
/// is marked, and when the
/// interpolation gives it a positive weight the TrimFailurePolicy applies
/// (stop with a message naming the time, the state and the grid point, or go
/// on with its values and count the failure). With the paper's meagre trim map
/// most grid points off the 1-g line are unacceptable (they converge with a
/// control beyond its limit), which is why the default criterion here is
/// kNotConverged.
#pragma once

#include <memory>

#include "aerolpv/aero/aero_options.h"
#include "aerolpv/model/aircraft.h"
#include "aerolpv/model/dynamic_model.h"
#include "aerolpv/qlpv/gridded_lpv_model.h"
#include "aerolpv/qlpv/trim_failure_policy.h"

namespace aerolpv {

/// Options of JacobianGridModel.
struct JacobianGridModelOptions {
  LpvGridOptions grid;  ///< the grid and the trim solver settings
  TrimFailurePolicy policy = TrimFailurePolicy::kContinue;
  /// Which grid points count as failed. Default: only those whose trim did
  /// not converge. (With the paper's meagre trim map and the default 1 deg x
  /// 10 m/s spacing, every cell around the paper's trim point has a corner
  /// that converges outside a control limit, so kNotAcceptable would fail at
  /// t = 0; the acceptable mask is still exported in GriddedLpvModel.)
  TrimFailureCriterion criterion = TrimFailureCriterion::kNotConverged;
  /// @throws InputError naming the offending field.
  void Validate() const { grid.Validate(); }
};

/// The gridded Jacobian model (see the file comment).
class JacobianGridModel final : public DynamicModel {
 public:
  /// Builds the grid (build_gridded_lpv_model).
  /// @throws InputError for a null aircraft, invalid options or a grid point
  ///   outside the model's range.
  JacobianGridModel(std::shared_ptr<const Aircraft> aircraft, AeroOptions aero,
                    JacobianGridModelOptions options = {});
  /// Uses precomputed grid data.
  /// @throws InputError if the per-point arrays do not match the axes.
  JacobianGridModel(GriddedLpvModel grid, TrimFailurePolicy policy,
                    TrimFailureCriterion criterion = TrimFailureCriterion::kNotConverged);

  std::string name() const override { return "jacobian-grid"; }
  void derivatives(double t_s, const StateVectord& x, const InputVectord& u, StateVectord& xdot,
                   EvalDiagnostics& diag) const override;

  /// The interpolated model data at one z.
  struct Interpolated {
    StateMatrix a = StateMatrix::Zero();
    InputMatrix b = InputMatrix::Zero();
    StateVectord x_eq = StateVectord::Zero();
    InputVectord u_eq = InputVectord::Zero();
    StateVectord xdot_eq = StateVectord::Zero();
    bool touches_failed_point = false;  ///< a failed grid point has a positive weight
    size_t failed_point = 0;            ///< the first such point (flat index)
    bool clamped = false;               ///< z outside the grid (values held)
    std::string clamped_axis;
  };
  Interpolated interpolate(const Eigen::Vector3d& z) const;

  const GriddedLpvModel& grid() const { return grid_; }
  const LpvGridSummary& build_summary() const { return summary_; }

 private:
  void check_shapes() const;
  GriddedLpvModel grid_;
  SchedulingGrid axes_;  // copy of the grid axes (no allocation per lookup)
  LpvGridSummary summary_;
  TrimFailurePolicy policy_;
  TrimFailureCriterion criterion_;
};

}  // namespace aerolpv

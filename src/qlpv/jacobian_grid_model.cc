// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/qlpv/jacobian_grid_model.h"

#include <fmt/format.h>

#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "qlpv_internal.h"

namespace aerolpv {

JacobianGridModel::JacobianGridModel(std::shared_ptr<const Aircraft> aircraft, AeroOptions aero,
                                     JacobianGridModelOptions options)
    : policy_(options.policy), criterion_(options.criterion) {
  if (!aircraft) throw InputError("JacobianGridModel: the aircraft is null");
  options.Validate();
  grid_ = build_gridded_lpv_model(*aircraft, aero, options.grid, &summary_);
  axes_ = grid_.grid();
}

JacobianGridModel::JacobianGridModel(GriddedLpvModel grid, TrimFailurePolicy policy,
                                     TrimFailureCriterion criterion)
    : grid_(std::move(grid)), policy_(policy), criterion_(criterion) {
  grid_.grid().Validate("GriddedLpvModel");
  check_shapes();
  axes_ = grid_.grid();
  summary_.points = static_cast<int>(grid_.size());
  summary_.acceptable = grid_.num_acceptable();
  summary_.converged = grid_.num_converged();
  summary_.message = "precomputed grid";
}

void JacobianGridModel::check_shapes() const {
  const size_t n = grid_.size();
  const auto check = [n](const char* name, size_t got) {
    if (got != n) {
      throw InputError(fmt::format("GriddedLpvModel.{} has {} entries, the grid has {} points", name, got, n));
    }
  };
  check("a", grid_.a.size());
  check("b", grid_.b.size());
  check("x_eq", grid_.x_eq.size());
  check("u_eq", grid_.u_eq.size());
  check("xdot_eq", grid_.xdot_eq.size());
  check("acceptable", grid_.acceptable.size());
  check("converged", grid_.converged.size());
}

JacobianGridModel::Interpolated JacobianGridModel::interpolate(const Eigen::Vector3d& z) const {
  const GridCell cell = axes_.locate(z);
  Interpolated out;
  out.clamped = cell.clamped;
  out.clamped_axis = cell.clamped_axis;
  for (int c = 0; c < cell.count; ++c) {
    const size_t p = cell.index[static_cast<size_t>(c)];
    const double w = cell.weight[static_cast<size_t>(c)];
    out.a += w * grid_.a[p];
    out.b += w * grid_.b[p];
    out.x_eq += w * grid_.x_eq[p];
    out.u_eq += w * grid_.u_eq[p];
    out.xdot_eq += w * grid_.xdot_eq[p];
    const bool failed = criterion_ == TrimFailureCriterion::kNotAcceptable ? grid_.acceptable[p] == 0
                                                                            : grid_.converged[p] == 0;
    if (failed && !out.touches_failed_point) {
      out.touches_failed_point = true;
      out.failed_point = p;
    }
  }
  return out;
}

void JacobianGridModel::derivatives(double t_s, const StateVectord& x, const InputVectord& u,
                                    StateVectord& xdot, EvalDiagnostics& diag) const {
  ++diag.rhs_evaluations;
  const Eigen::Vector3d z = qlpv_internal::scheduling_of(x);
  const Interpolated m = interpolate(z);
  xdot = m.xdot_eq + m.a * (x - m.x_eq) + m.b * (u - m.u_eq);
  if (m.clamped) qlpv_internal::record_clamp("jacobian-grid: " + m.clamped_axis, diag);
  if (m.touches_failed_point) {
    const Eigen::Vector3d zp = axes_.point(m.failed_point);
    const std::string& why = grid_.trim_message[m.failed_point];
    record_trim_failure(policy_, t_s, z,
                        fmt::format("the interpolation uses grid point (alpha {:.2f} deg, V {:.1f} m/s, h {:.0f} m) "
                                    "whose trim is not acceptable: {}",
                                    zp(0) * units::kRadToDeg, zp(1), zp(2), why.empty() ? "not converged" : why),
                        diag);
  }
  if (diag.stop_requested) qlpv_internal::make_finite(xdot);
}

}  // namespace aerolpv

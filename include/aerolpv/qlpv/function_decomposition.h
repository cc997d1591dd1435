// SPDX-License-Identifier: Apache-2.0
/// @file
/// The Function Substitution decomposition over an envelope grid (Marcos &
/// Balas 2001, eqs. 12-13 and 33): writing a vector function `F(eta_z)` with
/// `F(0) = 0` as
///
/// \f[
///   F_r(\eta_z) = f_{r1}(z)\,\eta_{z1} + f_{r2}(z)\,\eta_{z2} + f_{r3}(z)\,\eta_{z3},
///   \qquad \eta_z = z - z_{eq},
/// \f]
///
/// row by row, at every point of an `(alpha, V, h)` grid, by the linear
/// program of qlpv/lp_decomposition.h (CLP): per point and row
///
/// \f[
///   \min\ \epsilon \quad \text{s.t.}\quad
///   |f_{ri} - f_{ri,eq}| \le \Gamma\,|f_{ri,eq}| + \epsilon,\qquad
///   \sum_i f_{ri}\,\eta_{zi} = F_r,
/// \f]
///
/// with `f_ri,eq` the reference coefficients (the Function Substitution model
/// passes `dF_r/dz_i` at `z_eq`, by AD). Alternatively one global LP per row
/// over the whole grid (decompose_grid_global: the same constraints plus a
/// smoothness penalty `lambda sum |f_i(p) - f_i(q)|` over neighbours).
///
/// The decomposition is exact at every grid point
/// (`|sum_i f_i eta_i - F| <= 1e-9 (1 + |F|)`); between points the model
/// interpolates the `f_i` trilinearly (interpolate()).
///
/// ## Degenerate points
///
/// At `eta_z = 0` (the trim point, a node when `insert_trim_point` is set)
/// every `f_i` is unidentified: the point is `Degenerate`, `f = f_eq`,
/// `eps = 0` (the limit eta -> 0 of the problem, which needs F(0) = 0). On the
/// grid planes through the trim point some components of eta are zero and
/// their coefficients are held at `f_eq` ("held components"). Both are counted
/// in the summary and flagged per point.
///
/// An LP that is not solved (infeasible, iteration limit, numerical failure)
/// is never hidden: the summary status is kFailed with a message naming the
/// grid point and the row, and the Function Substitution model refuses to be
/// built from it.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "aerolpv/core/options_schema.h"
#include "aerolpv/core/enum_names.h"
#include "aerolpv/core/units.h"
#include "aerolpv/model/state.h"
#include "aerolpv/qlpv/lp_decomposition.h"
#include "aerolpv/qlpv/scheduling_grid.h"

namespace aerolpv {

/// `f_i` of one point: rows StateIndex (the rows of F), columns SchedulingIndex.
using DecompositionCoefficients = Eigen::Matrix<double, kNumStates, 3>;

/// Per-point LPs or one global LP per row.
enum class DecompositionMethod {
  kPerPoint,  ///< decompose_point at every grid point and row (the paper)
  kGlobal,    ///< decompose_grid_global per row (smooth f_i over the grid)
};

template <>
struct EnumNames<DecompositionMethod> {
  static constexpr std::string_view kWhat = "decomposition method";
  static constexpr std::array<std::pair<DecompositionMethod, std::string_view>, 2> kNames{{
      {DecompositionMethod::kPerPoint, "per-point"}, {DecompositionMethod::kGlobal, "global"}}};
};

/// `per-point`, `global`.
std::string_view to_string(DecompositionMethod method);
/// Parses `per-point` / `global`. @throws InputError quoting the text.
DecompositionMethod parse_decomposition_method(std::string_view text);

/// Options of the decomposition. The default grid covers the envelope
/// alpha -5:2.5:20 deg, V 120:20:300 m/s, h 3000:1000:12000 m (11 x 10 x 10
/// points, plus the trim coordinates when inserted).
struct FunctionDecompositionOptions {
  std::vector<double> alpha_rad = default_alpha_rad();
  std::vector<double> speed_m_s = linspace_step(120.0, 300.0, 20.0);
  std::vector<double> altitude_m = linspace_step(3000.0, 12000.0, 1000.0);
  /// Insert the trim point's coordinates into the axes, so that the trim is a
  /// grid node (then f = f_eq there and the model's linearisation at the trim
  /// is exact).
  bool insert_trim_point = true;
  /// Relative band Gamma around f_eq, >= 0.
  double gamma = 0.1;
  DecompositionMethod method = DecompositionMethod::kPerPoint;
  /// Smoothness weight of the global LP (kGlobal only), >= 0.
  double lambda = 1e-3;
  /// Typical sizes s of eta_z = [alpha rad, V m/s, h m] (LP scaling, the
  /// meaning of "near zero" and, with `normalize`, the units of the LP), > 0.
  Eigen::Vector3d scales = Eigen::Vector3d(0.1, 50.0, 3000.0);
  /// Solve the LP in the normalised deviations eta~_i = eta_i / s_i (so
  /// f~_i = f_i s_i: every column in the units of F), then convert back.
  /// Without it the slack eps is shared by coefficients of different units
  /// (per rad, per m/s, per m) as in the paper's statement, and the optimum
  /// pushes the whole residual into the column with the largest |eta_i| in
  /// its own unit (altitude, in metres): see docs/qlpv.md. eps is reported in
  /// the units of the LP that was solved.
  bool normalize = true;
  /// A scaled component |eta_i / s_i| <= degenerate_tol counts as zero, >= 0.
  double degenerate_tol = 1e-12;

  /// The fields, described once (core/options_schema.h); alpha is shown in degrees.
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit(field("alpha_deg", &alpha_rad).shown_in_degrees().described("grid axis alpha, strictly increasing"));
    a->Visit(field("speed_m_s", &speed_m_s).in_unit("m/s").described("grid axis V, strictly increasing"));
    a->Visit(field("altitude_m", &altitude_m).in_unit("m").described("grid axis h, strictly increasing"));
    a->Visit(field("insert_trim_point", &insert_trim_point)
                 .described("insert the trim point's coordinates into the axes (the trim is then a node)"));
    a->Visit(field("gamma", &gamma).at_least(0).described("relative band Gamma around f_eq"));
    a->Visit(field("method", &method).described("per-point LPs or one global LP"));
    a->Visit(field("lambda", &lambda).at_least(0).described("smoothness weight of the global LP"));
    a->Visit(field("scales", &scales).above(0)
                 .described("typical sizes of eta_z = [alpha rad, V m/s, h m] (LP scaling)"));
    a->Visit(field("normalize", &normalize).described("solve the LP in eta_i / scales_i"));
    a->Visit(field("degenerate_tol", &degenerate_tol).at_least(0)
                 .described("|eta_i / s_i| at or below it counts as zero"));
  }

  /// @throws InputError naming the field (e.g. "FunctionDecompositionOptions.gamma").
  void Validate() const;

  static std::vector<double> default_alpha_rad() {
    std::vector<double> a = linspace_step(-5.0, 20.0, 2.5);
    for (double& v : a) v *= units::kDegToRad;
    return a;
  }
};

/// The decomposition data, per grid point (flat index, alpha fastest) and row:
/// the export struct (CSV: write_decomposition_csv; JSON: to_json).
struct FunctionDecomposition {
  std::vector<double> alpha_rad, speed_m_s, altitude_m;  ///< the axes actually used
  Eigen::Vector3d z_eq = Eigen::Vector3d::Zero();         ///< [alpha rad, V m/s, h m]
  DecompositionCoefficients f_eq = DecompositionCoefficients::Zero();
  double gamma = 0.0;
  bool normalized = true;   ///< the LP was solved in eta / scales (eps in units of F)
  Eigen::Vector3d scales = Eigen::Vector3d::Ones();
  std::vector<DecompositionCoefficients> f;  ///< f_i per point (per rad, per m/s, per m)
  std::vector<StateVectord> value;           ///< F(eta_z) per point (rows StateIndex)
  std::vector<StateVectord> eps;             ///< LP slack per point and row
  std::vector<StateVectord> equality_residual;  ///< |sum_i f_i eta_i - F| per point and row
  std::vector<std::array<LpStatus, kNumStates>> status;  ///< per point and row
  std::vector<uint8_t> degenerate;           ///< eta_z numerically zero at the point
  std::vector<uint8_t> held_components;      ///< bit i: component i of eta_z numerically zero

  size_t size() const { return alpha_rad.size() * speed_m_s.size() * altitude_m.size(); }
  size_t index(size_t i, size_t j, size_t k) const {
    return i + alpha_rad.size() * (j + speed_m_s.size() * k);
  }
  SchedulingGrid grid() const { return {alpha_rad, speed_m_s, altitude_m}; }

  /// Trilinear interpolation of the f_i at z (held outside the grid; `clamped`
  /// set then, if given).
  DecompositionCoefficients interpolate(const Eigen::Vector3d& z, bool* clamped = nullptr) const;

  /// Axes, z_eq, f_eq, gamma and per-point f, F, eps, residual, status, flags.
  nlohmann::json to_json() const;
};

/// What the decomposition did.
struct FunctionDecompositionSummary {
  enum class Status {
    kSuccess,  ///< every LP solved (Optimal or Degenerate)
    kFailed,   ///< some LP was not solved; `message` names the first point and row
  };
  Status status = Status::kFailed;
  std::string message = "decomposition was not run";
  DecompositionMethod method = DecompositionMethod::kPerPoint;
  double gamma = 0.0;
  bool normalized = true;
  int points = 0;
  int lps = 0;                        ///< LPs solved (per-point: points x rows; global: rows)
  int degenerate_points = 0;
  int held_component_points = 0;      ///< points with some (not all) eta components zero
  StateVectord max_eps = StateVectord::Zero();        ///< per row
  StateVectord max_equality_residual = StateVectord::Zero();  ///< per row, absolute
  /// max over points and rows of |sum_i f_i eta_i - F| / (1 + |F|)
  double max_relative_equality_residual = 0.0;
  std::array<int, 6> status_counts{};  ///< per LpStatus, in enum order (over points and rows)
  double setup_time_s = 0.0;           ///< evaluating F on the grid
  double solve_time_s = 0.0;           ///< the LPs

  bool ok() const { return status == Status::kSuccess; }
  std::string BriefReport() const;
  std::string FullReport() const;
  nlohmann::json to_json() const;
};

/// F(z) for z = [alpha, V, h] (the five rows, StateIndex order).
using DecompositionFunction = std::function<StateVectord(const Eigen::Vector3d& z)>;

/// Decomposes `F` on the grid of `options` (with the trim point's coordinates
/// inserted if asked) about `z_eq`, with reference coefficients `f_eq`.
/// LP failures are reported in `summary` (status kFailed), not thrown.
/// @throws InputError for invalid options, non-finite z_eq / f_eq, a z_eq
///   outside the grid bounds, or a non-finite F at a grid point (naming it).
FunctionDecomposition decompose_function(const DecompositionFunction& F,
                                         const Eigen::Vector3d& z_eq,
                                         const DecompositionCoefficients& f_eq,
                                         const FunctionDecompositionOptions& options,
                                         FunctionDecompositionSummary& summary);

/// Writes one CSV line per grid point and row: `point,i,j,k,alpha_deg,
/// speed_m_s,altitude_m,row,F,f_alpha,f_speed,f_altitude,f_eq_alpha,
/// f_eq_speed,f_eq_altitude,eps,equality_residual,status,degenerate,held` (f in
/// SI: per rad, per m/s, per m). Atomic (temporary file + rename).
/// @throws OutputError if the file cannot be written.
void write_decomposition_csv(const FunctionDecomposition& d, const std::filesystem::path& file);

}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
/// @file
/// The trim map: the paper-mode trim (level flight at a given alpha, V, h) over
/// a grid, with the reason each point is or is not an acceptable trim (Marcos
/// & Balas, Fig. 2: the acceptable region in the (alpha, V) plane is small).
///
/// The grid is swept in lines of constant (altitude, speed); each line sweeps
/// alpha upwards and warm-starts every point from the last converged point of
/// the same line. Lines are independent and run in parallel (OpenMP), so the
/// result is deterministic: identical for any number of threads.
///
/// Input checking: an empty or non-finite axis, a non-increasing axis, an
/// altitude or alpha outside the aero data, or a speed <= 0 throws
/// InputError naming the axis, the value and the allowed range. A speed whose
/// Mach number at that altitude is outside the data is not an error (a fixed
/// speed axis spans different Mach ranges at different altitudes): the point
/// gets reason kMachRange. A point that does not converge is kNotConverged.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <functional>
#include <iosfwd>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "aerolpv/core/enum_names.h"
#include "aerolpv/trim/trim.h"

namespace aerolpv {

/// The primary reason of a map point, for colouring. When several limits are
/// violated the primary one is the largest violation relative to the width of
/// its range (elevator 38 deg, stabilizer 15 deg, thrust max - idle, alpha
/// the data range).
enum class TrimMapReason {
  kAcceptable,       ///< converged inside all limits
  kNotConverged,     ///< the solver found no trim (residual above tolerance)
  kElevatorLimit,    ///< elevator beyond its travel
  kStabilizerLimit,  ///< stabilizer beyond its travel
  kThrustMax,        ///< more thrust than available at this Mach and altitude
  kThrustIdle,       ///< less thrust than idle
  kAlphaRange,       ///< alpha outside the aero data range
  kMachRange,        ///< the speed is outside the data's Mach range at this altitude (not trimmed)
  kNotComputed,      ///< not computed: the map was cancelled
};

template <>
struct EnumNames<TrimMapReason> {
  static constexpr std::string_view kWhat = "trim map reason";
  static constexpr std::array<std::pair<TrimMapReason, std::string_view>, 9> kNames{{
      {TrimMapReason::kAcceptable, "acceptable"}, {TrimMapReason::kNotConverged, "not_converged"},
      {TrimMapReason::kElevatorLimit, "elevator_limit"}, {TrimMapReason::kStabilizerLimit, "stabilizer_limit"},
      {TrimMapReason::kThrustMax, "thrust_max"}, {TrimMapReason::kThrustIdle, "thrust_idle"},
      {TrimMapReason::kAlphaRange, "alpha_range"}, {TrimMapReason::kMachRange, "mach_range"},
      {TrimMapReason::kNotComputed, "not_computed"}}};
};

/// Number of TrimMapReason values.
inline constexpr int kNumTrimMapReasons = 9;

/// `acceptable`, `not_converged`, `elevator_limit`, `stabilizer_limit`,
/// `thrust_max`, `thrust_idle`, `alpha_range`, `mach_range`, `not_computed`.
std::string_view to_string(TrimMapReason reason);

/// The primary reason of a trim result (see TrimMapReason).
TrimMapReason primary_reason(const Aircraft& ac, const TrimResult& result);

/// What to compute.
struct TrimMapOptions {
  std::vector<double> alpha_rad;   ///< strictly increasing, rad
  std::vector<double> speed_m_s;   ///< strictly increasing, m/s
  std::vector<double> altitude_m;  ///< strictly increasing, m
  int threads = 0;                 ///< OpenMP threads, 0 = all available, in [0, 1024]
  bool warm_start = true;          ///< warm-start each point from its converged alpha neighbour
  TrimOptions trim;                ///< per-point solver options (initial_guess must be unset)
  /// Called after every line that computed at least one point, with (points
  /// done, total points); `done` increases from call to call. Calls are
  /// serialised (never concurrent) but may come from any thread.
  /// An exception thrown by it cancels the map and is rethrown by
  /// compute_trim_map.
  std::function<void(size_t done, size_t total)> progress;
  /// When set and it becomes true, the remaining points are skipped
  /// (reason kNotComputed) and the result has `cancelled` set.
  const std::atomic<bool>* cancel = nullptr;

  /// Checks sizes, finiteness, ordering and the thread count (the aircraft
  /// ranges are checked by compute_trim_map). At most 1e7 points.
  /// @throws InputError naming the field.
  void Validate() const;
};

/// One grid point.
struct TrimMapPoint {
  double alpha_rad = 0.0;
  double speed_m_s = 0.0;
  double altitude_m = 0.0;
  bool converged = false;
  bool acceptable = false;
  TrimMapReason reason = TrimMapReason::kNotComputed;
  Input controls;               ///< trim controls (NaN when not computed)
  double residual_norm = 0.0;   ///< scaled residual, g (NaN when not computed)
  int iterations = 0;
  std::vector<TrimLimitViolation> violations;
};

/// The map.
struct TrimMapResult {
  std::vector<double> alpha_rad, speed_m_s, altitude_m;  ///< the grid axes
  /// Points, alpha fastest: index(ia, iv, ih) = (ih * n_speed + iv) * n_alpha + ia.
  std::vector<TrimMapPoint> points;
  std::array<size_t, kNumTrimMapReasons> reason_counts{};  ///< by TrimMapReason
  size_t converged = 0;   ///< points that converged (inside limits or not)
  size_t acceptable = 0;  ///< acceptable points
  int threads = 1;        ///< threads used
  double wall_time_s = 0.0;
  bool cancelled = false;
  std::string message;

  size_t index(size_t ia, size_t iv, size_t ih) const {
    return (ih * speed_m_s.size() + iv) * alpha_rad.size() + ia;
  }
  const TrimMapPoint& at(size_t ia, size_t iv, size_t ih) const { return points[index(ia, iv, ih)]; }
  /// The grid point nearest to (alpha, V, h) (each axis separately).
  const TrimMapPoint& nearest(double alpha_rad, double speed_m_s, double altitude_m) const;
  /// Points with `reason`.
  size_t count(TrimMapReason reason) const { return reason_counts[static_cast<size_t>(reason)]; }
  /// acceptable / total points (0 for an empty map).
  double acceptable_fraction() const;
  /// acceptable / points at altitude index `ih`.
  double acceptable_fraction(size_t ih) const;

  std::string BriefReport() const;  ///< one line
  std::string FullReport() const;   ///< counts by reason and per altitude, timing
  /// Grid, counts, fractions, timing; with `with_points`, every point too.
  /// Non-finite numbers are written as null.
  nlohmann::json to_json(bool with_points = false) const;
};

/// Computes the trim map (see the file comment).
/// @throws InputError for invalid options or axes outside the data range.
TrimMapResult compute_trim_map(const Aircraft& ac, const AeroOptions& aero,
                               const TrimMapOptions& options);

/// Writes the map as CSV, one row per point in index order, with header
/// `alpha_deg,speed_m_s,altitude_m,converged,acceptable,reason,elevator_deg,
/// stabilizer_deg,thrust_n,residual_norm,iterations,violations`. Booleans as
/// 0/1, reason as to_string(TrimMapReason), violations as the describe()
/// strings joined by "; " (quoted); non-finite numbers as empty fields.
void write_trim_map_csv(const TrimMapResult& map, std::ostream& out);

}  // namespace aerolpv

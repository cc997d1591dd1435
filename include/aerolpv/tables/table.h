/// @file
/// Lookup tables of aircraft data: 1-D linear and 2-D bilinear interpolation,
/// clamped at the ends as the source data (JSBSim, Hanke) intends, usable with
/// any scalar type (double or AD).
///
/// The segment is chosen from the value of the argument, and the
/// interpolation is done in the scalar type, so AD derivatives are exact
/// inside a segment. Linear interpolation has derivative kinks at
/// breakpoints; beyond the ends the value is held and the derivative is zero.
/// Every lookup outside the data range is counted in a `LookupCounter` when
/// one is given (clamping is never silent).
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

#include "aerolpv/core/scalar.h"

namespace aerolpv {

/// Counts lookups that fell outside a table's breakpoints. One per evaluation
/// context (a simulation, a trim), never shared between threads.
struct LookupCounter {
  long clamped = 0;
  std::string first_table;  ///< name of the first table that clamped

  void record(const std::string& table_name) {
    if (clamped == 0) first_table = table_name;
    ++clamped;
  }
};

/// One axis of breakpoints, strictly increasing, with its variable name (the
/// name carries the unit, e.g. `alpha_w_deg`, `mach`, `alt_ft`).
struct Axis {
  std::string name;
  std::vector<double> breakpoints;

  /// Index i of the segment [b_i, b_{i+1}] that holds x (clamped to the
  /// first and last segment) and whether x lies outside [b_0, b_last].
  struct Segment {
    int index;
    bool below;
    bool above;
  };
  Segment find(double x) const {
    const int n = static_cast<int>(breakpoints.size());
    if (n < 2) return {0, x < breakpoints.front(), x > breakpoints.front()};
    // NaN fails every comparison below (std::upper_bound would return end()
    // and the segment would be n - 1, one past the data): segment 0, and
    // the weight and the value come out NaN.
    if (x != x) return {0, false, false};
    if (x <= breakpoints.front()) return {0, x < breakpoints.front(), false};
    if (x >= breakpoints.back()) return {n - 2, false, x > breakpoints.back()};
    const auto it = std::upper_bound(breakpoints.begin(), breakpoints.end(), x);
    return {static_cast<int>(it - breakpoints.begin()) - 1, false, false};
  }
};

namespace detail {
/// Interpolation weight t in [0, 1] within segment s (0 or 1 when clamped).
template <class T>
T segment_weight(const Axis& axis, const Axis::Segment& s, const T& x) {
  // Held ends: a zero derivative of the argument's shape (0 * x keeps the
  // derivative vector's size for dynamically sized AD scalars).
  if (axis.breakpoints.size() < 2 || s.below) return x * 0.0;
  if (s.above) return x * 0.0 + 1.0;
  const double x0 = axis.breakpoints[static_cast<size_t>(s.index)];
  const double x1 = axis.breakpoints[static_cast<size_t>(s.index) + 1];
  return (x - x0) / (x1 - x0);
}

/// a + t (b - a) for t in [0, 1] (segment_weight's range), computed from
/// the nearer end: a + t d for t < 1/2, b - (1 - t) d otherwise (d = b - a;
/// 1 - t is exact there). So it is exact at t = 0 and t = 1, never outside
/// [min(a, b), max(a, b)] (each form moves at most d/2 from its end), and
/// NaN in gives NaN out. Both forms are computed and one is selected, so
/// there is no data-dependent branch: measured as fast as the plain
/// a + t d, where std::lerp (the same guarantees, with branches) made a
/// right-hand side about 15 % slower. Needs |a|, |b| <= 1e300
/// (kMaxTableMagnitude, checked by the CSV reader) so that d is finite.
inline double lerp_value(double a, double b, double t) {
  const double d = b - a;
  const double from_a = a + t * d;
  const double from_b = b - (1.0 - t) * d;
  return t < 0.5 ? from_a : from_b;
}

/// a + (b - a) t with the value of lerp_value (exact at the breakpoints, so
/// a lookup at the last breakpoint or beyond returns the data) and, for AD
/// scalars, the derivative of the segment, (b - a)' t + (b - a) t' + a'.
template <class A, class T>
T lerp(const A& a, const A& b, const T& t) {
  if constexpr (std::is_same_v<T, double>) {
    return lerp_value(a, b, t);
  } else {
    T r = a + (b - a) * t;
    set_value(r, lerp_value(value_of(a), value_of(b), value_of(t)));
    return r;
  }
}
}  // namespace detail

/// y(x): piecewise-linear, held constant beyond the ends.
class Table1D {
 public:
  Table1D() = default;
  Table1D(std::string name, Axis x, std::vector<double> values)
      : name_(std::move(name)), x_(std::move(x)), values_(std::move(values)) {}

  const std::string& name() const { return name_; }
  const Axis& x_axis() const { return x_; }
  const std::vector<double>& values() const { return values_; }

  template <class T>
  T operator()(const T& x, LookupCounter* counter = nullptr) const {
    const Axis::Segment s = x_.find(value_of(x));
    if (counter && (s.below || s.above)) counter->record(name_);
    if (values_.size() == 1) return make_constant<T>(values_[0]);
    const T t = detail::segment_weight(x_, s, x);
    const double y0 = values_[static_cast<size_t>(s.index)];
    const double y1 = values_[static_cast<size_t>(s.index) + 1];
    return detail::lerp(y0, y1, t);
  }

 private:
  std::string name_;
  Axis x_;
  std::vector<double> values_;
};

/// z(r, c): bilinear on a rectangular grid, row-major values
/// (`values[i * n_cols + j]` at row breakpoint i, column breakpoint j), held
/// constant beyond the ends of either axis.
class Table2D {
 public:
  Table2D() = default;
  Table2D(std::string name, Axis rows, Axis cols, std::vector<double> values)
      : name_(std::move(name)), rows_(std::move(rows)), cols_(std::move(cols)),
        values_(std::move(values)) {}

  const std::string& name() const { return name_; }
  const Axis& row_axis() const { return rows_; }
  const Axis& col_axis() const { return cols_; }
  const std::vector<double>& values() const { return values_; }
  double at(size_t i, size_t j) const { return values_[i * cols_.breakpoints.size() + j]; }

  template <class T>
  T operator()(const T& r, const T& c, LookupCounter* counter = nullptr) const {
    const Axis::Segment sr = rows_.find(value_of(r));
    const Axis::Segment sc = cols_.find(value_of(c));
    if (counter && (sr.below || sr.above || sc.below || sc.above)) counter->record(name_);
    const T tr = detail::segment_weight(rows_, sr, r);
    const T tc = detail::segment_weight(cols_, sc, c);
    const size_t i0 = static_cast<size_t>(sr.index);
    const size_t j0 = static_cast<size_t>(sc.index);
    const size_t i1 = rows_.breakpoints.size() > 1 ? i0 + 1 : i0;
    const size_t j1 = cols_.breakpoints.size() > 1 ? j0 + 1 : j0;
    const double z00 = at(i0, j0), z01 = at(i0, j1), z10 = at(i1, j0), z11 = at(i1, j1);
    const T z0 = detail::lerp(z00, z01, tc);
    const T z1 = detail::lerp(z10, z11, tc);
    return detail::lerp(z0, z1, tr);
  }

 private:
  std::string name_;
  Axis rows_;
  Axis cols_;
  std::vector<double> values_;
};

}  // namespace aerolpv

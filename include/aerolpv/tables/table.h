// SPDX-License-Identifier: Apache-2.0
/// @file
/// Lookup tables of aircraft data: 1-D and 2-D interpolation, linear
/// (the default, as the source data, JSBSim and the paper use it) or monotone
/// cubic per axis, clamped at the ends as the source data (JSBSim, Hanke)
/// intends, usable with any scalar type (double or AD).
///
/// The segment is chosen from the value of the argument, and the
/// interpolation is done in the scalar type, so AD derivatives are exact
/// inside a segment. Linear interpolation has derivative kinks at
/// breakpoints; the monotone cubic (Fritsch-Carlson "PCHIP", the slopes of
/// scipy's PchipInterpolator and MATLAB's pchip) is continuously
/// differentiable, passes through the data and adds no extremum the data do
/// not have; in 2-D it is the tensor product (columns first, then rows).
/// Beyond the ends the value is held and the derivative is zero with either.
/// Every lookup outside the data range is counted in a `LookupCounter` when
/// one is given (clamping is never silent), and the counter can also record
/// every lookup that sits on a breakpoint where the derivative has a kink.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "aerolpv/core/enum_names.h"
#include "aerolpv/core/scalar.h"
#include "aerolpv/tables/outside_lookup.h"

namespace aerolpv {

/// How a table interpolates between its breakpoints.
enum class Interpolation {
  kLinear,         ///< piecewise linear per axis (bilinear in 2-D): the data's and the paper's
  kMonotoneCubic,  ///< Fritsch-Carlson monotone cubic Hermite per axis (C1, no overshoot)
};

template <>
struct EnumNames<Interpolation> {
  static constexpr std::string_view kWhat = "interpolation";
  static constexpr std::array<std::pair<Interpolation, std::string_view>, 2> kNames{
      {{Interpolation::kLinear, "linear"}, {Interpolation::kMonotoneCubic, "monotone-cubic"}}};
};

/// A lookup whose argument sits on a breakpoint at which the table's
/// derivative is not defined (every breakpoint with linear interpolation,
/// the two ends with the cubic): an AD Jacobian there is one-sided.
struct BreakpointHit {
  std::string table;
  std::string axis;  ///< the axis name, with its unit (e.g. `mach`, `alpha_w_deg`)
  double value;
};

/// Counts lookups that fell outside a table's breakpoints. One per evaluation
/// context (a simulation, a trim), never shared between threads. With
/// `record_breakpoints` set it also lists the distinct (table, axis) pairs
/// whose argument sat on a breakpoint (within 1e-9 relative), which a
/// linearisation reports. With AD scalars only arguments that vary (a
/// non-zero derivative) are recorded; record from the AD evaluation.
///
/// The first lookup outside the data is kept in detail in `first` (table,
/// variable, its value and the table's range on that axis); later ones are
/// only counted, so a run that clamps often pays one out-of-line call each.
struct LookupCounter {
  long clamped = 0;
  std::string first_table;  ///< name of the first table that clamped
  OutsideLookup first;      ///< the first lookup outside the data, in detail
  bool record_breakpoints = false;
  std::vector<BreakpointHit> on_breakpoints;

  /// One lookup of a Table1D / Table2D / Table3D outside its data, at its
  /// argument(s). Out of line and with few arguments, so that a lookup's
  /// inlined code stays as small as before the first record existed
  /// (templates only so that the tables can be declared after the counter).
  template <class Table>
  [[gnu::noinline]] void record_1d(const Table& table, double x) {
    const auto& a = table.x_axis();
    record(table.name(), a.name, x, a.lo(), a.hi());
  }
  template <class Table>
  [[gnu::noinline]] void record_2d(const Table& table, double r, double c) {
    // The first axis outside: the rows, else the columns.
    const auto& rows = table.row_axis();
    const auto& cols = table.col_axis();
    if (r < rows.lo() || r > rows.hi()) {
      record(table.name(), rows.name, r, rows.lo(), rows.hi());
    } else {
      record(table.name(), cols.name, c, cols.lo(), cols.hi());
    }
  }
  template <class Table>
  [[gnu::noinline]] void record_3d(const Table& table, double s) {
    const auto& a = table.layer_axis();
    record(table.name(), a.name, s, a.lo(), a.hi());
  }
  /// One lookup of `table_name` outside its data: `axis_name` is the (first)
  /// axis whose argument `value` lies outside its breakpoints [lo, hi].
  [[gnu::noinline]] void record(const std::string& table_name, const std::string& axis_name,
                                double value, double lo, double hi) {
    if (clamped == 0) {
      first_table = table_name;
      first = {table_name, axis_name, value, lo, hi};
    }
    ++clamped;
  }
  /// One lookup outside the data known only by a name (a grid, a trim).
  [[gnu::noinline]] void record(const std::string& table_name) {
    if (clamped == 0) {
      first_table = table_name;
      first = OutsideLookup{};
      first.table = table_name;
    }
    ++clamped;
  }
  [[gnu::noinline]] void record_breakpoint(const std::string& table_name, const std::string& axis_name,
                                           double value) {
    for (const BreakpointHit& h : on_breakpoints) {
      if (h.table == table_name && h.axis == axis_name) return;
    }
    on_breakpoints.push_back({table_name, axis_name, value});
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
  [[gnu::always_inline]] Segment find(double x) const {
    const int n = static_cast<int>(breakpoints.size());
    if (n < 2) return {0, x < breakpoints.front(), x > breakpoints.front()};
    // NaN fails every comparison below (std::upper_bound would return end()
    // and the segment would be n - 1, one past the data): segment 0, and
    // the weight and the value come out NaN.
    if (x != x) return {0, false, false};
    if (x <= breakpoints.front()) return {0, x < breakpoints.front(), false};
    if (x >= breakpoints.back()) return {n - 2, false, x > breakpoints.back()};
    if (n <= 32) {
      // The segment is the count of breakpoints <= x, less one (what
      // upper_bound gives): without branches, faster on the short axes of
      // aircraft data.
      int count = 0;
      for (int k = 1; k < n - 1; ++k) count += breakpoints[static_cast<size_t>(k)] <= x;
      return {count, false, false};
    }
    const auto it = std::upper_bound(breakpoints.begin(), breakpoints.end(), x);
    return {static_cast<int>(it - breakpoints.begin()) - 1, false, false};
  }

  double lo() const { return breakpoints.front(); }
  double hi() const { return breakpoints.back(); }

  /// Whether x sits on a breakpoint at which `method`'s derivative has a
  /// kink (within 1e-9 relative): any breakpoint for linear, the ends for
  /// the monotone cubic.
  bool on_kink(double x, Interpolation method) const {
    auto near = [x](double b) { return std::abs(x - b) <= 1e-9 * std::max(1.0, std::abs(b)); };
    if (breakpoints.empty()) return false;
    if (method == Interpolation::kMonotoneCubic) return near(breakpoints.front()) || near(breakpoints.back());
    return std::any_of(breakpoints.begin(), breakpoints.end(), near);
  }
};

namespace detail {
/// Whether an argument varies with what is being differentiated: always for
/// a double (nothing is known), for an AD scalar when a derivative is non-zero
/// (a constant argument, like the flap angle held at 0, has no kink to report).
template <class T>
bool varies(const T& x) {
  if constexpr (is_autodiff_v<T>) {
    return x.derivatives().size() > 0 && !x.derivatives().isZero(0.0);
  } else {
    return true;
  }
}

/// Records in `counter` (when it records breakpoints) that argument `x` of
/// table `table` sits on a kink of `axis` (Axis::on_kink), if x varies.
template <class T>
void note_kink(LookupCounter& counter, const std::string& table, const Axis& axis, const T& x,
               Interpolation method) {
  if (counter.record_breakpoints && varies(x) && axis.on_kink(value_of(x), method)) {
    counter.record_breakpoint(table, axis.name, value_of(x));
  }
}

/// Interpolation weight t in [0, 1] within segment s (0 or 1 when clamped).
template <class T>
[[gnu::always_inline]] inline T segment_weight(const Axis& axis, const Axis::Segment& s, const T& x) {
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
[[gnu::always_inline]] inline T lerp(const A& a, const A& b, const T& t) {
  if constexpr (std::is_same_v<T, double>) {
    return lerp_value(a, b, t);
  } else {
    T r = a + (b - a) * t;
    set_value(r, lerp_value(value_of(a), value_of(b), value_of(t)));
    return r;
  }
}

/// Monotone (Fritsch-Carlson) slope at node k of the data y(0..n-1) on the
/// breakpoints x, exactly as scipy.interpolate.PchipInterpolator: zero where
/// the neighbouring secants differ in sign or one is zero, else their
/// weighted harmonic mean; at the ends the three-point formula, set to zero
/// if its sign differs from the end secant and limited to 3 times that
/// secant where the secants change sign. Two nodes: the secant. `y(k)` may
/// be double or an AD scalar (the 2-D case, where the row values depend on
/// the column argument).
template <class Y>
auto pchip_slope(const std::vector<double>& x, int n, int k, const Y& y) {
  using V = std::decay_t<decltype(y(0))>;
  auto h = [&](int j) { return x[static_cast<size_t>(j) + 1] - x[static_cast<size_t>(j)]; };
  auto secant = [&](int j) -> V { return V((y(j + 1) - y(j)) / h(j)); };
  auto sign = [](double v) { return (v > 0.0) - (v < 0.0); };
  if (n == 2) return secant(0);
  auto edge = [&](double h0, double h1, const V& m0, const V& m1) -> V {
    V d = V(((2.0 * h0 + h1) * m0 - h0 * m1) / (h0 + h1));
    if (sign(value_of(d)) != sign(value_of(m0))) return V(m0 * 0.0);
    if (sign(value_of(m0)) != sign(value_of(m1)) && std::abs(value_of(d)) > 3.0 * std::abs(value_of(m0))) {
      return V(3.0 * m0);
    }
    return d;
  };
  if (k == 0) return edge(h(0), h(1), secant(0), secant(1));
  if (k == n - 1) return edge(h(n - 2), h(n - 3), secant(n - 2), secant(n - 3));
  const V m0 = secant(k - 1);
  const V m1 = secant(k);
  if (value_of(m0) * value_of(m1) <= 0.0) return V(m0 * 0.0);
  const double w1 = 2.0 * h(k) + h(k - 1);
  const double w2 = h(k) + 2.0 * h(k - 1);
  return V((w1 + w2) / (w1 / m0 + w2 / m1));
}

/// The monotone cubic on segment [x_i, x_i+1] at weight t (segment_weight):
/// the cubic Hermite of the end values and their pchip_slope. Exact at
/// t = 0 and t = 1 (the data), so held ends return the data.
template <class Y, class T>
T cubic_segment(const std::vector<double>& x, int n, int i, const Y& y, const T& t) {
  using V = std::decay_t<decltype(y(0))>;
  if (n < 2) return T(t * 0.0 + y(0));
  const V y0 = y(i);
  const V y1 = y(i + 1);
  const V d0 = pchip_slope(x, n, i, y);
  const V d1 = pchip_slope(x, n, i + 1, y);
  const double hx = x[static_cast<size_t>(i) + 1] - x[static_cast<size_t>(i)];
  const T s = T(1.0 - t);
  const T h00 = T((1.0 + 2.0 * t) * s * s);
  const T h10 = T(t * s * s);
  const T h01 = T(t * t * (3.0 - 2.0 * t));
  const T h11 = T(t * t * (t - 1.0));
  return T(h00 * y0 + h10 * (hx * d0) + h01 * y1 + h11 * (hx * d1));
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
  T operator()(const T& x, LookupCounter* counter = nullptr,
               Interpolation method = Interpolation::kLinear) const {
    const Axis::Segment s = x_.find(value_of(x));
    if (counter) {
      if (s.below || s.above) counter->record_1d(*this, value_of(x));
      detail::note_kink(*counter, name_, x_, x, method);
    }
    if (values_.size() == 1) return make_constant<T>(values_[0]);
    const T t = detail::segment_weight(x_, s, x);
    if (method == Interpolation::kMonotoneCubic) return cubic(s.index, t);
    const double y0 = values_[static_cast<size_t>(s.index)];
    const double y1 = values_[static_cast<size_t>(s.index) + 1];
    return detail::lerp(y0, y1, t);
  }

 private:
  // Out of line, so that the linear lookup stays small enough to inline.
  template <class T>
  [[gnu::noinline]] T cubic(int i, const T& t) const {
    return detail::cubic_segment(x_.breakpoints, static_cast<int>(values_.size()), i,
                                 [this](int k) { return values_[static_cast<size_t>(k)]; }, t);
  }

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
  T operator()(const T& r, const T& c, LookupCounter* counter = nullptr,
               Interpolation method = Interpolation::kLinear) const {
    const Axis::Segment sr = rows_.find(value_of(r));
    const Axis::Segment sc = cols_.find(value_of(c));
    if (counter) {
      if (sr.below || sr.above || sc.below || sc.above) counter->record_2d(*this, value_of(r), value_of(c));
      detail::note_kink(*counter, name_, rows_, r, method);
      detail::note_kink(*counter, name_, cols_, c, method);
    }
    const T tr = detail::segment_weight(rows_, sr, r);
    const T tc = detail::segment_weight(cols_, sc, c);
    if (method == Interpolation::kMonotoneCubic) return cubic(sr.index, sc.index, tr, tc);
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
  /// Tensor-product monotone cubic: along the columns in each of the (at
  /// most four) rows the row segment's slopes need, then along the rows. Out
  /// of line, so that the linear lookup stays small enough to inline.
  template <class T>
  [[gnu::noinline]] T cubic(int i, int j, const T& tr, const T& tc) const {
    const int nr = static_cast<int>(rows_.breakpoints.size());
    const int nc = static_cast<int>(cols_.breakpoints.size());
    const int lo = std::max(0, i - 1);
    const int hi = std::min(nr - 1, i + 2);
    std::array<T, 4> along_cols;
    for (int k = lo; k <= hi; ++k) {
      along_cols[static_cast<size_t>(k - lo)] = detail::cubic_segment(
          cols_.breakpoints, nc, j,
          [this, k](int jj) { return at(static_cast<size_t>(k), static_cast<size_t>(jj)); }, tc);
    }
    return detail::cubic_segment(rows_.breakpoints, nr, i,
                                 [&along_cols, lo](int k) -> const T& { return along_cols[static_cast<size_t>(k - lo)]; },
                                 tr);
  }

  std::string name_;
  Axis rows_;
  Axis cols_;
  std::vector<double> values_;
};

}  // namespace aerolpv

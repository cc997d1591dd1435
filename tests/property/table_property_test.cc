// SPDX-License-Identifier: Apache-2.0
// Property tests of the table lookups (tables/table.h): on random tables and
// random points, 1-D linear and 2-D bilinear interpolation stay within the
// convex hull [min, max] of the data exactly (no rounding allowance) and
// return the data bit for bit at every breakpoint, the last included;
// lookups outside the breakpoints are counted and held at the edge value.
//
// Before bug 2 was fixed (docs/reliability.md) the lookup computed
// y0 + (y1 - y0) t, which is not y1 at t = 1 and could leave [min, max] by
// an ulp; these properties found it. It now interpolates with std::lerp's
// value (exact at both ends, monotone).
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "aerolpv/tables/table.h"
#include "property/property_generators.h"

namespace aerolpv {
namespace {

using property::breakpoints;
using property::table_value;
using property::uniform;

constexpr int kPointsPerTable = 50;

struct Random1D {
  std::vector<double> x, y;
  Table1D table() const { return Table1D("random", Axis{"x", x}, y); }
};
Random1D random_1d() {
  Random1D t;
  t.x = *breakpoints(12);
  t.y = *rc::gen::container<std::vector<double>>(t.x.size(), table_value());
  return t;
}

struct Random2D {
  std::vector<double> r, c, z;
  Table2D table() const { return Table2D("random", Axis{"r", r}, Axis{"c", c}, z); }
};
Random2D random_2d() {
  Random2D t;
  t.r = *breakpoints(8);
  t.c = *breakpoints(8);
  t.z = *rc::gen::container<std::vector<double>>(t.r.size() * t.c.size(), table_value());
  return t;
}

void check_1d_hull() {
  const Random1D d = random_1d();
  const Table1D t = d.table();
  const auto [lo, hi] = std::minmax_element(d.y.begin(), d.y.end());
  const double span = d.x.back() - d.x.front() + 1.0;
  for (int k = 0; k < kPointsPerTable; ++k) {
    const double xq = *uniform(d.x.front() - span, d.x.back() + span);
    const double v = t(xq);
    RC_ASSERT(v >= *lo);
    RC_ASSERT(v <= *hi);
  }
}

AEROLPV_PROP(PropertyTable, OneDimensionalLookupStaysInTheHullOfTheData, 1000, ()) { check_1d_hull(); }

AEROLPV_PROP(PropertyTable, OneDimensionalLookupIsExactAtEveryBreakpoint, 1000, ()) {
  const Random1D d = random_1d();
  const Table1D t = d.table();
  for (std::size_t i = 0; i < d.x.size(); ++i) RC_ASSERT(t(d.x[i]) == d.y[i]);
}

AEROLPV_PROP(PropertyTable, OneDimensionalLookupBeyondTheEndsIsHeldAndCounted, 1000, ()) {
  const Random1D d = random_1d();
  const Table1D t = d.table();
  LookupCounter counter;
  const double below = d.x.front() - *uniform(1e-6, 1e3);
  const double above = d.x.back() + *uniform(1e-6, 1e3);
  RC_ASSERT(t(below, &counter) == d.y.front());
  RC_ASSERT(t(above, &counter) == d.y.back());
  RC_ASSERT(counter.clamped == 2);
  RC_ASSERT(counter.first_table == "random");
  (void)t(d.x.front(), &counter);  // on the edge: not clamped
  (void)t(d.x.back(), &counter);
  RC_ASSERT(counter.clamped == 2);
}

void check_2d_hull() {
  const Random2D d = random_2d();
  const Table2D t = d.table();
  const auto [lo, hi] = std::minmax_element(d.z.begin(), d.z.end());
  const double rs = d.r.back() - d.r.front() + 1.0, cs = d.c.back() - d.c.front() + 1.0;
  for (int k = 0; k < kPointsPerTable; ++k) {
    const double rq = *uniform(d.r.front() - rs, d.r.back() + rs);
    const double cq = *uniform(d.c.front() - cs, d.c.back() + cs);
    const double v = t(rq, cq);
    RC_ASSERT(v >= *lo);
    RC_ASSERT(v <= *hi);
  }
}

AEROLPV_PROP(PropertyTable, BilinearLookupStaysInTheHullOfTheData, 1000, ()) { check_2d_hull(); }

AEROLPV_PROP(PropertyTable, BilinearLookupIsExactAtEveryGridPoint, 1000, ()) {
  const Random2D d = random_2d();
  const Table2D t = d.table();
  for (std::size_t i = 0; i < d.r.size(); ++i) {
    for (std::size_t j = 0; j < d.c.size(); ++j) RC_ASSERT(t(d.r[i], d.c[j]) == t.at(i, j));
  }
  // Beyond the corner: the corner value, held.
  RC_ASSERT(t(d.r.back() + 1.0, d.c.back() + 1.0) == t.at(d.r.size() - 1, d.c.size() - 1));
}

AEROLPV_PROP(PropertyTable, BilinearLookupBeyondTheEdgesIsCounted, 1000, ()) {
  const Random2D d = random_2d();
  const Table2D t = d.table();
  LookupCounter counter;
  (void)t(d.r.front() - *uniform(1e-6, 1e3), d.c.front(), &counter);
  (void)t(d.r.back(), d.c.back() + *uniform(1e-6, 1e3), &counter);
  RC_ASSERT(counter.clamped == 2);
  (void)t(d.r.back(), d.c.front(), &counter);
  RC_ASSERT(counter.clamped == 2);
}

}  // namespace
}  // namespace aerolpv

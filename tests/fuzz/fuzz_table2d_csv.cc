// SPDX-License-Identifier: Apache-2.0
// Fuzz target: parse_table2d_csv (the 2-D table CSV of data/b747/*/), with
// every (row, column) pair the aircraft loader asks for. On success the
// table is looked up at and between its grid points and beyond its edges:
// the value must lie within [min, max] of the data, with no rounding
// allowance, and be the data value, bit for bit, at every grid point.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string_view>
#include <utility>

#include "aerolpv/core/error.h"
#include "aerolpv/tables/table_csv.h"
#include "fuzz_common.h"

namespace {

void check_table(const aerolpv::Table2D& t) {
  const auto& r = t.row_axis().breakpoints;
  const auto& c = t.col_axis().breakpoints;
  const auto& z = t.values();
  FUZZ_CHECK(!r.empty() && !c.empty() && z.size() == r.size() * c.size(), "grid size");
  const auto [lo_it, hi_it] = std::minmax_element(z.begin(), z.end());
  const double lo = *lo_it, hi = *hi_it;
  double span = 0.0;
  for (double v : r) span = std::max(span, std::abs(v));
  for (double v : c) span = std::max(span, std::abs(v));
  auto in_hull = [&](double rq, double cq) {
    const double v = t(rq, cq);
    FUZZ_CHECK(v >= lo && v <= hi, "2-D lookup outside [min, max] of the data");
  };
  // Bounded work per input: at most 64 x 64 grid points are visited.
  const size_t ni = std::min<size_t>(r.size(), 64), nj = std::min<size_t>(c.size(), 64);
  for (size_t i = 0; i < ni; ++i) {
    for (size_t j = 0; j < nj; ++j) {
      in_hull(r[i], c[j]);
      FUZZ_CHECK(t(r[i], c[j]) == t.at(i, j), "2-D lookup at a grid point is not the data value");
      if (i + 1 < r.size() && j + 1 < c.size()) {
        in_hull(r[i] + 0.5 * (r[i + 1] - r[i]), c[j] + 0.5 * (c[j + 1] - c[j]));
      }
    }
  }
  if (span < 1e300) {
    aerolpv::LookupCounter counter;
    const double below = -1.0 - 2 * span, above = 1.0 + 2 * span;
    for (const auto& [rq, cq] : {std::pair{below, c.front()}, std::pair{above, c.back()},
                                 std::pair{r.front(), below}, std::pair{r.back(), above},
                                 std::pair{below, above}}) {
      const double v = t(rq, cq, &counter);
      FUZZ_CHECK(v >= lo && v <= hi, "clamped 2-D lookup outside [min, max]");
    }
    FUZZ_CHECK(counter.clamped == 5, "lookups beyond the edges are counted");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  static const std::pair<const char*, const char*> kAxes[] = {
      {"alpha_w_deg", "mach"}, {"mach", "alt_ft"}, {"alpha_w_deg", "flap_deg"},
      {"CL_star", "mach"},     {"alt_ft", "mach"}};
  for (const auto& [row, col] : kAxes) {
    try {
      check_table(aerolpv::parse_table2d_csv(text, "fuzz.csv", "fuzz", row, col));
    } catch (const aerolpv::Error&) {
      // the documented answer to bad data
    }
  }
  return 0;
}

// SPDX-License-Identifier: Apache-2.0
// Fuzz target: parse_table1d_csv (the 1-D table CSV of data/b747/*/).
// On success the table is looked up at and between its breakpoints and
// beyond its ends: the value must lie within [min, max] of the data, with no
// rounding allowance (std::lerp's value is bounded and monotone, and its
// mixed-sign form does not overflow), and be the data value, bit for bit,
// at every breakpoint and beyond the ends.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string_view>

#include "aerolpv/core/error.h"
#include "aerolpv/tables/table_csv.h"
#include "fuzz_common.h"

namespace {

void check_table(const aerolpv::Table1D& t) {
  const auto& x = t.x_axis().breakpoints;
  const auto& y = t.values();
  FUZZ_CHECK(!x.empty() && x.size() == y.size(), "axis and values sizes");
  const auto [lo_it, hi_it] = std::minmax_element(y.begin(), y.end());
  const double lo = *lo_it, hi = *hi_it;
  double span = 0.0;
  for (double v : x) span = std::max(span, std::abs(v));
  aerolpv::LookupCounter counter;
  auto in_hull = [&](double xq) {
    const double v = t(xq, &counter);
    FUZZ_CHECK(v >= lo && v <= hi, "1-D lookup outside [min, max] of the data");
  };
  for (size_t i = 0; i < x.size(); ++i) {
    in_hull(x[i]);
    FUZZ_CHECK(t(x[i]) == y[i], "1-D lookup at a breakpoint is not the data value");
    if (i + 1 < x.size()) in_hull(x[i] + 0.5 * (x[i + 1] - x[i]));
  }
  counter = {};
  if (span < 1e300) {
    in_hull(x.front() - 1.0 - span);
    in_hull(x.back() + 1.0 + span);
    FUZZ_CHECK(counter.clamped == 2, "lookups beyond the ends are counted");
    FUZZ_CHECK(t(x.front() - 1.0 - span) == y.front() && t(x.back() + 1.0 + span) == y.back(),
               "lookups beyond the ends hold the end values");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (const char* x_name : {"mach", "xcg_pct_mac"}) {
    try {
      check_table(aerolpv::parse_table1d_csv(text, "fuzz.csv", "fuzz", x_name));
    } catch (const aerolpv::Error&) {
      // the documented answer to bad data
    }
  }
  return 0;
}

// Fuzz target: parse_table1d_csv (the 1-D table CSV of data/b747/*/).
// On success the table is looked up at and between its breakpoints and
// beyond its ends: the value must lie within [min, max] of the data (up to
// rounding) and be the data value at the first and interior breakpoints.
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
  double scale = 0.0;
  for (double v : y) scale = std::max(scale, std::abs(v));
  // Differences of values above ~1e307 overflow; the hull check is for data
  // of a physical magnitude.
  if (scale > 1e300) return;
  double span = 0.0;
  for (double v : x) span = std::max(span, std::abs(v));
  const double tol = 4 * std::numeric_limits<double>::epsilon() * scale;
  aerolpv::LookupCounter counter;
  auto in_hull = [&](double xq) {
    const double v = t(xq, &counter);
    FUZZ_CHECK(v >= lo - tol && v <= hi + tol, "1-D lookup outside [min, max] of the data");
  };
  for (size_t i = 0; i < x.size(); ++i) {
    in_hull(x[i]);
    if (i + 1 < x.size()) {
      FUZZ_CHECK(t(x[i]) == y[i], "1-D lookup at a breakpoint is not the data value");
      in_hull(x[i] + 0.5 * (x[i + 1] - x[i]));
    }
  }
  counter = {};
  if (span < 1e300) {
    in_hull(x.front() - 1.0 - span);
    in_hull(x.back() + 1.0 + span);
    FUZZ_CHECK(counter.clamped == 2, "lookups beyond the ends are counted");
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

// SPDX-License-Identifier: Apache-2.0
// Fuzz target: read_signal_csv (the time series of `--input CHANNEL=csv:FILE`).
// The input is written to a scratch file and read back; on success the
// signal is evaluated at and between its samples: inside the range of the
// values (up to rounding), and its breakpoints are its sample times.
#include <algorithm>
#include <cmath>
#include <limits>

#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/sim/signals.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto file = aerolpv::fuzz::scratch_dir() / "series.csv";
  aerolpv::fuzz::write_bytes(file, data, size);
  try {
    const aerolpv::Signal s = aerolpv::read_signal_csv(file, aerolpv::units::kDegToRad);
    const auto& t = s.series_time_s();
    const auto& v = s.series_values();
    FUZZ_CHECK(!t.empty() && t.size() == v.size(), "series sizes");
    FUZZ_CHECK(std::is_sorted(t.begin(), t.end()), "series times sorted");
    FUZZ_CHECK(s.breakpoints() == t, "breakpoints of a series are its times");
    const auto [lo_it, hi_it] = std::minmax_element(v.begin(), v.end());
    double scale = 0.0;
    for (double x : v) scale = std::max(scale, std::abs(x));
    if (scale > 1e300) return 0;
    const double tol = 4 * std::numeric_limits<double>::epsilon() * scale;
    const size_t n = std::min<size_t>(t.size(), 256);
    for (size_t i = 0; i < n; ++i) {
      const double mid = i + 1 < t.size() ? t[i] + 0.5 * (t[i + 1] - t[i]) : t[i] + 1.0;
      for (double tq : {t[i], mid}) {
        const double y = s.value(tq);
        FUZZ_CHECK(y >= *lo_it - tol && y <= *hi_it + tol, "series value outside its range");
        FUZZ_CHECK(s.left_value(tq) == y, "a series is continuous");
      }
    }
  } catch (const aerolpv::Error&) {
    // the documented answer to bad data
  }
  return 0;
}

// SPDX-License-Identifier: Apache-2.0
// Fuzz target: parse_range (grid axes of the command line, trim/grid_range.h).
// On success the values must be finite, strictly increasing and at most
// kMaxRangePoints.
#include <cmath>
#include <string_view>

#include "aerolpv/core/error.h"
#include "aerolpv/trim/grid_range.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const std::vector<double> v = aerolpv::parse_range(text);
    FUZZ_CHECK(!v.empty() && v.size() <= aerolpv::kMaxRangePoints, "number of points");
    for (size_t i = 0; i < v.size(); ++i) {
      FUZZ_CHECK(std::isfinite(v[i]), "finite values");
      if (i > 0) FUZZ_CHECK(v[i] > v[i - 1], "strictly increasing values");
    }
  } catch (const aerolpv::Error&) {
    // the documented answer to bad input
  }
  return 0;
}

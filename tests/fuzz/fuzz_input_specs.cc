// SPDX-License-Identifier: Apache-2.0
// Fuzz target: parse_input_specs (the `--input` grammar, sim/signals.h).
// Each line of the input is one spec. Relative csv: paths are relative to a
// scratch directory holding a valid `series.csv` and a malformed `bad.csv`.
// On success every signal is evaluated at, just before and between its
// breakpoints. Specs that mention "proc" or "sys" are skipped so that the
// fuzzer does not read /proc or /sys (csv: only accepts regular files, and
// /proc/kcore is one).
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "aerolpv/core/error.h"
#include "aerolpv/sim/signals.h"
#include "fuzz_common.h"

namespace {

namespace fs = std::filesystem;

const fs::path& base_dir() {
  static const fs::path dir = [] {
    const fs::path d = aerolpv::fuzz::scratch_dir() / "inputs";
    fs::create_directories(d);
    const std::string good = "# test series\ntime_s,value\n0,0\n1.5,0.5\n3,-0.25\n";
    const std::string bad = "time_s,value\n0,0\n0,1\n";
    aerolpv::fuzz::write_bytes(d / "series.csv", reinterpret_cast<const uint8_t*>(good.data()), good.size());
    aerolpv::fuzz::write_bytes(d / "bad.csv", reinterpret_cast<const uint8_t*>(bad.data()), bad.size());
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> specs;
  size_t start = 0;
  while (start <= text.size() && specs.size() < 16) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    specs.emplace_back(text.substr(start, end - start));
    start = end + 1;
  }
  for (const std::string& s : specs) {
    if (s.find("proc") != std::string::npos || s.find("sys") != std::string::npos) return -1;
  }
  try {
    const aerolpv::InputSignals in = aerolpv::parse_input_specs(specs, base_dir());
    const std::vector<double> edges = in.discontinuities(-1e300, 1e300);
    FUZZ_CHECK(std::is_sorted(edges.begin(), edges.end()), "discontinuities sorted");
    size_t visited = 0;
    for (size_t i = 0; i < edges.size() && visited < 256; ++i, ++visited) {
      const double t = edges[i];
      (void)in.increment_at(t);
      (void)in.increment_left_of(t);
      if (i + 1 < edges.size()) (void)in.increment_at(t + 0.5 * (edges[i + 1] - t));
    }
    (void)in.increment_at(0.0);
    (void)in.piecewise_constant();
  } catch (const aerolpv::Error&) {
    // the documented answer to bad input
  }
  return 0;
}

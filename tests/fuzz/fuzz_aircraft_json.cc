// SPDX-License-Identifier: Apache-2.0
// Fuzz target: the aircraft description (aircraft.json) through
// load_aircraft(). The loader reads from a directory, so the input is written
// as <scratch>/aircraft.json next to links to the real tables
// (data/b747/{tables,engine,corrections}); the table files themselves are
// fuzzed by fuzz_table1d_csv / fuzz_table2d_csv.
//
// Inputs whose strings name a path outside the scratch directory (absolute,
// "..", or a device) are skipped: the loader opens whatever file the JSON
// names (docs/reliability.md: a FIFO or /dev/zero there blocks or exhausts
// memory), and the fuzzer must not read the machine's files.
#include <filesystem>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "aerolpv/aircraft/aircraft_loader.h"
#include "aerolpv/core/error.h"
#include "fuzz_common.h"

namespace {

namespace fs = std::filesystem;

const fs::path& aircraft_dir() {
  static const fs::path dir = [] {
    const fs::path d = aerolpv::fuzz::scratch_dir() / "b747";
    fs::create_directories(d);
    for (const char* sub : {"tables", "engine", "corrections"}) {
      fs::create_directory_symlink(fs::path(AEROLPV_FUZZ_DATA_DIR) / "b747" / sub, d / sub);
    }
    return d;
  }();
  return dir;
}

/// True when a string of the document could name a file outside the scratch directory.
bool names_outside_file(const nlohmann::json& j) {
  if (j.is_string()) {
    const std::string& s = j.get_ref<const std::string&>();
    return (!s.empty() && s.front() == '/') || s.find("..") != std::string::npos ||
           s.find("dev") != std::string::npos || s.find("proc") != std::string::npos ||
           s.find("sys") != std::string::npos;
  }
  if (j.is_structured()) {
    for (const auto& item : j) {
      if (names_outside_file(item)) return true;
    }
  }
  return false;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const fs::path& dir = aircraft_dir();
  {
    const nlohmann::json j = nlohmann::json::parse(data, data + size, nullptr, false);
    if (!j.is_discarded() && names_outside_file(j)) return -1;  // not added to the corpus
  }
  aerolpv::fuzz::write_bytes(dir / "aircraft.json", data, size);
  try {
    const aerolpv::Aircraft ac = aerolpv::load_aircraft(dir);
    FUZZ_CHECK(ac.params.mass_kg > 0 && ac.params.wing_area_m2 > 0, "validated mass and area");
    FUZZ_CHECK(ac.limits.alpha_min_rad < ac.limits.alpha_max_rad, "validated alpha range");
  } catch (const aerolpv::Error&) {
    // the documented answer to bad data
  }
  return 0;
}

// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/aircraft/aircraft_loader.h"

#include <cmath>
#include <cstdlib>
#include <memory>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "aerolpv/aircraft/hanke747/hanke_aero.h"
#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/tables/table_csv.h"

namespace aerolpv {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// Reads a JSON document, naming the file and position on a syntax error.
json read_json(const fs::path& path) {
  const std::string text = read_text_file(path);
  try {
    return json::parse(text);
  } catch (const json::exception& e) {
    // parse_error (syntax) and out_of_range (a number that overflows a
    // double, e.g. 1e400) alike: the file is bad, not the program.
    throw DataError(fmt::format("{}: invalid JSON: {}", path.string(), e.what()));
  }
}

/// The JSON value at dotted `key` ("mass.weight_lb"), which must exist.
const json& field(const json& root, std::string_view key, const fs::path& file) {
  const json* node = &root;
  size_t start = 0;
  while (true) {
    const size_t dot = key.find('.', start);
    const std::string part(key.substr(start, dot == std::string_view::npos ? key.npos : dot - start));
    if (!node->is_object() || !node->contains(part)) {
      throw DataError(fmt::format("{}: missing field '{}'", file.string(), key));
    }
    node = &(*node)[part];
    if (dot == std::string_view::npos) return *node;
    start = dot + 1;
  }
}

double number(const json& root, std::string_view key, const fs::path& file, double lo, double hi) {
  const json& v = field(root, key, file);
  if (!v.is_number()) throw DataError(fmt::format("{}: field '{}' must be a number", file.string(), key));
  const double x = v.get<double>();
  if (!std::isfinite(x) || x < lo || x > hi) {
    throw DataError(fmt::format("{}: field '{}' = {} is outside the allowed range [{}, {}]",
                                file.string(), key, x, lo, hi));
  }
  return x;
}

std::pair<double, double> range(const json& root, std::string_view key, const fs::path& file,
                                double lo, double hi) {
  const json& v = field(root, key, file);
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) {
    throw DataError(fmt::format("{}: field '{}' must be [min, max]", file.string(), key));
  }
  const double a = v[0].get<double>(), b = v[1].get<double>();
  if (!std::isfinite(a) || !std::isfinite(b) || a >= b || a < lo || b > hi) {
    throw DataError(fmt::format("{}: field '{}' = [{}, {}] must be increasing within [{}, {}]",
                                file.string(), key, a, b, lo, hi));
  }
  return {a, b};
}

fs::path table_path(const json& root, std::string_view key, const fs::path& dir,
                    const fs::path& file) {
  const json& v = field(root, key, file);
  if (!v.is_string()) throw DataError(fmt::format("{}: field '{}' must be a file name", file.string(), key));
  return dir / v.get<std::string>();
}

bool has_data(const fs::path& dir) {
  std::error_code ec;
  return fs::exists(dir / "b747" / "aircraft.json", ec);
}

}  // namespace

fs::path default_data_dir() {
  std::vector<fs::path> tried;
  if (const char* env = std::getenv("AEROLPV_DATA_DIR"); env && *env) {
    const fs::path p(env);
    if (has_data(p)) return p;
    throw DataError(fmt::format("AEROLPV_DATA_DIR={}: no b747/aircraft.json there", p.string()));
  }
  // Next to the running binary first (<prefix>/bin/x -> <prefix>/share/aerolpv/data),
  // so a relocated install (an unpacked .deb, a --prefix install) uses its own
  // data, then the prefix configured at build time, then the source tree.
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) tried.push_back(exe.parent_path().parent_path() / "share" / "aerolpv" / "data");
  tried.emplace_back(AEROLPV_INSTALL_DATA_DIR);
  tried.emplace_back(AEROLPV_SOURCE_DATA_DIR);
  for (const fs::path& p : tried) {
    if (has_data(p)) return p;
  }
  std::string list;
  for (const fs::path& p : tried) list += (list.empty() ? "" : ", ") + p.string();
  throw DataError(fmt::format(
      "built-in aircraft data not found (tried {}); set AEROLPV_DATA_DIR or pass --data-dir", list));
}

Aircraft load_aircraft(const fs::path& dir) {
  using namespace units;
  const fs::path file = dir / "aircraft.json";
  const json root = read_json(file);
  Aircraft ac;
  ac.data_dir = dir.string();

  AircraftParams& p = ac.params;
  p.name = field(root, "name", file).is_string() ? field(root, "name", file).get<std::string>() : "";
  p.wing_area_m2 = number(root, "geometry.wing_area_ft2", file, 1.0, 1e6) * kFt2ToM2;
  p.mean_chord_m = number(root, "geometry.mean_chord_ft", file, 0.1, 1e3) * kFtToM;
  p.span_m = number(root, "geometry.span_ft", file, 0.1, 1e4) * kFtToM;
  p.alpha_w_offset_rad = number(root, "geometry.alpha_w_offset_deg", file, -10, 10) * kDegToRad;
  p.moment_reference_mac = number(root, "geometry.moment_reference_mac", file, -1, 2);
  p.mass_kg = number(root, "mass.weight_lb", file, 1.0, 1e7) * kLbToKg;
  p.iyy_kg_m2 = number(root, "mass.iyy_slug_ft2", file, 1.0, 1e12) * kSlugFt2ToKgM2;
  p.xcg_mac = number(root, "mass.xcg_mac", file, -1, 2);
  p.engines = static_cast<int>(number(root, "propulsion.engines", file, 1, 16));
  p.thrust_arm_m = number(root, "propulsion.thrust_arm_ft", file, -100, 100) * kFtToM;
  p.thrust_inclination_rad = number(root, "propulsion.thrust_inclination_deg", file, -30, 30) * kDegToRad;
  p.sls_thrust_per_engine_n =
      number(root, "propulsion.sls_thrust_per_engine_lbf", file, 1.0, 1e7) * kLbfToN;

  AircraftLimits& l = ac.limits;
  auto [emin, emax] = range(root, "limits.elevator_deg", file, -90, 90);
  auto [smin, smax] = range(root, "limits.stabilizer_deg", file, -90, 90);
  auto [amin, amax] = range(root, "limits.alpha_deg", file, -90, 90);
  auto [hmin, hmax] = range(root, "limits.altitude_m", file, -2000, 32000);
  auto [mmin, mmax] = range(root, "limits.mach", file, 0, 5);
  l.elevator_min_rad = emin * kDegToRad;
  l.elevator_max_rad = emax * kDegToRad;
  l.stabilizer_min_rad = smin * kDegToRad;
  l.stabilizer_max_rad = smax * kDegToRad;
  l.alpha_min_rad = amin * kDegToRad;
  l.alpha_max_rad = amax * kDegToRad;
  l.altitude_min_m = hmin;
  l.altitude_max_m = hmax;
  l.mach_min = mmin;
  l.mach_max = mmax;

  AeroTables t;
  // A table named by the field `<section>.<key>` of aircraft.json.
  auto t2 = [&](std::string_view key, const char* row, const char* col,
                std::string_view section = "tables") {
    const std::string k = std::string(section) + "." + std::string(key);
    return read_table2d_csv(table_path(root, k, dir, file), std::string(key), row, col);
  };
  auto t1 = [&](std::string_view key, const char* x) {
    const std::string k = "tables." + std::string(key);
    return read_table1d_csv(table_path(root, k, dir, file), std::string(key), x);
  };
  t.cl_basic = t2("cl_basic", "alpha_w_deg", "mach");
  t.cl_q = t2("cl_q", "mach", "alt_ft");
  t.cl_q_cg_factor = t1("cl_q_cg_factor", "xcg_pct_mac");
  t.cl_elevator_inboard = t2("cl_elevator_inboard", "mach", "alt_ft");
  t.cl_elevator_outboard = t2("cl_elevator_outboard", "mach", "alt_ft");
  t.k_alpha = t2("k_alpha", "alpha_w_deg", "flap_deg");
  t.cd_mach = t2("cd_mach", "CL_star", "mach");
  t.cm_basic = t2("cm_basic", "alpha_w_deg", "flap_deg");
  t.cm_q = t2("cm_q", "mach", "alt_ft");
  t.cm_stabilizer = t2("cm_stabilizer", "alt_ft", "mach");
  t.cm_elevator_inboard = t2("cm_elevator_inboard", "alt_ft", "mach");
  t.cm_elevator_outboard = t2("cm_elevator_outboard", "alt_ft", "mach");
  t.cm_alphadot = t2("cm_alphadot", "mach", "alt_ft");
  t.cm_alphadot_cg_factor = t1("cm_alphadot_cg_factor", "xcg_pct_mac");
  t.cl_alphadot = t1("cl_alphadot", "mach");
  t.cl_aeroelastic = t2("cl_aeroelastic", "mach", "alt_ft");
  t.cl_alpha_aeroelastic = t2("cl_alpha_aeroelastic", "mach", "alt_ft");
  t.cm_aeroelastic = t2("cm_aeroelastic", "mach", "alt_ft");
  t.cm_alpha_aeroelastic = t2("cm_alpha_aeroelastic", "mach", "alt_ft");
  t.cl_nz = t2("cl_nz", "mach", "alt_ft");
  t.cm_nz = t2("cm_nz", "alt_ft", "mach");
  t.cl_stabilizer = t2("cl_stabilizer", "mach", "alt_ft");
  t.cd_stabilizer = t2("cd_stabilizer", "alpha_w_deg", "flap_deg");
  t.max_thrust_fraction = t2("max_thrust_fraction_table", "mach", "alt_ft", "propulsion");
  t.idle_thrust_fraction = t2("idle_thrust_fraction_table", "mach", "alt_ft", "propulsion");
  // Optional corrections fitted to CR-2144 (docs/data.md); switched on per run.
  if (root.contains("corrections")) {
    const json& c = root["corrections"];
    if (c.contains("cd_cruise")) {
      t.cd_cruise_correction = t2("cd_cruise", "CL_star", "mach", "corrections");
    }
    if (c.contains("cm_mach")) {
      t.cm_mach_correction = t2("cm_mach", "alpha_w_deg", "mach", "corrections");
    }
    if (c.contains("cm_mach_slope")) {
      t.cm_mach_slope_correction = t2("cm_mach_slope", "mach", "alt_ft", "corrections");
    }
  }
  auto aero = std::make_shared<const HankeAero>(std::move(t));
  ac.propulsion = std::make_shared<const HankeThrust>(aero);
  ac.aero = std::move(aero);
  return ac;
}

Aircraft load_b747(const fs::path& data_dir_override) {
  const fs::path base = data_dir_override.empty() ? default_data_dir() : data_dir_override;
  if (!has_data(base)) {
    throw DataError(fmt::format("{}: no b747/aircraft.json in this data directory", base.string()));
  }
  return load_aircraft(base / "b747");
}

}  // namespace aerolpv

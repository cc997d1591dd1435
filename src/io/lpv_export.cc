// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/io/lpv_export.h"

#include <cctype>
#include <chrono>
#include <cmath>
#include <limits>
#include <ostream>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/io/atomic_file.h"
#include "aerolpv/io/mat_export.h"
#include "aerolpv/tables/table_csv.h"
#include "aerolpv/core/json_number.h"
#include "aerolpv/version.h"

namespace aerolpv {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using units::kRadToDeg;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Names of the fixed members; a field may not reuse them.
const std::set<std::string>& reserved_names() {
  static const std::set<std::string> names = {
      "A", "B", "x_eq", "u_eq", "mask", "alpha_deg", "alpha_rad", "speed_m_s", "altitude_m",
      "state_names", "state_units", "input_names", "input_units", "scheduling_names",
      "scheduling_units", "model", "description", "aircraft", "aero", "index_order",
      "field_names", "field_units", "field_descriptions", "field_kinds", "format", "version", "aerolpv_version"};
  return names;
}

bool valid_identifier(const std::string& s) {
  if (s.empty() || s.size() > 63 || !std::isalpha(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  return true;
}

json num(double v) { return json_number(v); }

double num_of(const json& j, const std::string& where) {
  if (j.is_null()) return kNaN;
  if (!j.is_number()) throw DataError(fmt::format("LPV export JSON: {} must be a number or null", where));
  return j.get<double>();
}

const json& key(const json& j, const char* name) {
  if (!j.is_object() || !j.contains(name)) {
    throw DataError(fmt::format("LPV export JSON: missing key '{}'", name));
  }
  return j.at(name);
}

std::vector<double> number_list(const json& j, const std::string& where) {
  if (!j.is_array()) throw DataError(fmt::format("LPV export JSON: {} must be an array", where));
  std::vector<double> out;
  for (size_t i = 0; i < j.size(); ++i) out.push_back(num_of(j[i], fmt::format("{}[{}]", where, i)));
  return out;
}

std::vector<std::string> string_list(const json& j, const std::string& where) {
  if (!j.is_array()) throw DataError(fmt::format("LPV export JSON: {} must be an array", where));
  std::vector<std::string> out;
  for (const auto& e : j) {
    if (!e.is_string()) throw DataError(fmt::format("LPV export JSON: {} must hold strings", where));
    out.push_back(e.get<std::string>());
  }
  return out;
}

/// One value (element shape `shape`, column-major data at `d`) as nested JSON.
json element_json(const std::vector<int>& shape, const double* d, bool logical) {
  auto one = [&](double v) { return logical ? json(v != 0.0) : num(v); };
  if (shape.empty()) return one(d[0]);
  if (shape.size() == 1) {
    json a = json::array();
    for (int i = 0; i < shape[0]; ++i) a.push_back(one(d[i]));
    return a;
  }
  json rows = json::array();
  for (int r = 0; r < shape[0]; ++r) {
    json row = json::array();
    for (int c = 0; c < shape[1]; ++c) row.push_back(one(d[r + shape[0] * c]));
    rows.push_back(row);
  }
  return rows;
}

/// Reads one nested value back into `d` (column-major).
void element_from_json(const json& j, const std::vector<int>& shape, double* d, const std::string& where) {
  auto one = [&](const json& v, const std::string& w) {
    if (v.is_boolean()) return v.get<bool>() ? 1.0 : 0.0;
    return num_of(v, w);
  };
  if (shape.empty()) {
    d[0] = one(j, where);
    return;
  }
  if (!j.is_array() || static_cast<int>(j.size()) != shape[0]) {
    throw DataError(fmt::format("LPV export JSON: {} must be an array of {} entries", where, shape[0]));
  }
  if (shape.size() == 1) {
    for (int i = 0; i < shape[0]; ++i) d[i] = one(j[static_cast<size_t>(i)], fmt::format("{}[{}]", where, i));
    return;
  }
  for (int r = 0; r < shape[0]; ++r) {
    const json& row = j[static_cast<size_t>(r)];
    if (!row.is_array() || static_cast<int>(row.size()) != shape[1]) {
      throw DataError(fmt::format("LPV export JSON: {}[{}] must be an array of {} entries", where, r, shape[1]));
    }
    for (int c = 0; c < shape[1]; ++c) {
      d[r + shape[0] * c] = one(row[static_cast<size_t>(c)], fmt::format("{}[{}][{}]", where, r, c));
    }
  }
}

size_t product(const std::vector<int>& shape) {
  size_t n = 1;
  for (int s : shape) n *= static_cast<size_t>(s);
  return n;
}

/// A per-point array (points x element, column-major elements) nested [a][v][h][...].
json grid_json(const LpvExport& e, const std::vector<int>& shape, const std::vector<double>& data, bool logical) {
  const size_t ne = product(shape);
  json out = json::array();
  for (size_t i = 0; i < e.alpha_rad.size(); ++i) {
    json ja = json::array();
    for (size_t j = 0; j < e.speed_m_s.size(); ++j) {
      json jv = json::array();
      for (size_t k = 0; k < e.altitude_m.size(); ++k) {
        jv.push_back(element_json(shape, data.data() + ne * e.index(i, j, k), logical));
      }
      ja.push_back(jv);
    }
    out.push_back(ja);
  }
  return out;
}

std::vector<double> grid_from_json(const LpvExport& e, const json& j, const std::vector<int>& shape,
                                   const std::string& where) {
  const size_t ne = product(shape);
  std::vector<double> data(ne * e.size(), kNaN);
  auto check = [&](const json& a, size_t n, const std::string& w) {
    if (!a.is_array() || a.size() != n) {
      throw DataError(fmt::format("LPV export JSON: {} must be an array of {} entries", w, n));
    }
  };
  check(j, e.alpha_rad.size(), where);
  for (size_t i = 0; i < e.alpha_rad.size(); ++i) {
    const std::string wi = fmt::format("{}[{}]", where, i);
    check(j[i], e.speed_m_s.size(), wi);
    for (size_t jj = 0; jj < e.speed_m_s.size(); ++jj) {
      const std::string wj = fmt::format("{}[{}]", wi, jj);
      check(j[i][jj], e.altitude_m.size(), wj);
      for (size_t k = 0; k < e.altitude_m.size(); ++k) {
        element_from_json(j[i][jj][k], shape, data.data() + ne * e.index(i, jj, k), fmt::format("{}[{}]", wj, k));
      }
    }
  }
  return data;
}

template <class M>
std::vector<double> flatten(const std::vector<M>& v) {
  std::vector<double> out;
  out.reserve(v.size() * static_cast<size_t>(M::SizeAtCompileTime));
  for (const M& m : v) out.insert(out.end(), m.data(), m.data() + m.size());
  return out;
}

template <class M>
std::vector<M> unflatten(const std::vector<double>& d, size_t n) {
  std::vector<M> out(n);
  const auto ne = static_cast<size_t>(M::SizeAtCompileTime);
  for (size_t p = 0; p < n; ++p) out[p] = Eigen::Map<const M>(d.data() + ne * p);
  return out;
}

std::string shape_text(const std::vector<int>& shape) {
  if (shape.empty()) return "scalar";
  if (shape.size() == 1) return std::to_string(shape[0]);
  return fmt::format("{}x{}", shape[0], shape[1]);
}

json names_json(const auto& arr) {
  json out = json::array();
  for (auto s : arr) out.push_back(std::string(s));
  return out;
}

std::string csv_number(double v) { return std::isfinite(v) ? fmt::format("{:.17g}", v) : std::string(); }

}  // namespace

// ------------------------------------------------------------------ formats

std::string_view to_string(LpvExportFormat format) { return enum_name(format); }

LpvExportFormat parse_lpv_export_format(std::string_view name) { return parse_enum<LpvExportFormat>(name); }

LpvExportFormat lpv_export_format_for_path(const fs::path& path) {
  const std::string ext = path.extension().string();
  if (ext == ".mat") return LpvExportFormat::kMat5;
  if (ext == ".json") return LpvExportFormat::kJson;
  if (ext == ".csv") return LpvExportFormat::kCsv;
  throw InputError(fmt::format(
      "cannot tell the export format from the file name '{}' (use .mat, .json or .csv, or give the format)",
      path.string()));
}

// ------------------------------------------------------------------ LpvExport

size_t LpvExportField::element_count() const { return product(shape); }

size_t LpvExport::add_field(std::string field_name, std::vector<int> shape, bool per_point, std::string unit,
                            std::string field_description, bool logical) {
  LpvExportField f;
  f.name = std::move(field_name);
  f.shape = std::move(shape);
  f.per_point = per_point;
  f.logical = logical;
  f.unit = std::move(unit);
  f.description = std::move(field_description);
  f.data.assign(f.element_count() * (per_point ? size() : 1), kNaN);
  fields.push_back(std::move(f));
  return fields.size() - 1;
}

const LpvExportField* LpvExport::field(std::string_view name) const {
  for (const auto& f : fields) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

size_t LpvExport::num_usable() const {
  size_t n = 0;
  for (uint8_t m : mask) n += m != 0;
  return n;
}

void LpvExport::Validate() const {
  auto axis = [](const char* name, const std::vector<double>& v) {
    if (v.empty()) throw InputError(fmt::format("LpvExport.{} is empty", name));
    for (size_t i = 0; i < v.size(); ++i) {
      if (!std::isfinite(v[i])) throw InputError(fmt::format("LpvExport.{}[{}] = {} is not finite", name, i, v[i]));
      if (i > 0 && !(v[i] > v[i - 1])) {
        throw InputError(fmt::format("LpvExport.{} is not strictly increasing at index {}", name, i));
      }
    }
  };
  axis("alpha_rad", alpha_rad);
  axis("speed_m_s", speed_m_s);
  axis("altitude_m", altitude_m);
  const size_t n = size();
  auto count = [&](const char* name, size_t got) {
    if (got != n) {
      throw InputError(fmt::format("LpvExport.{} has {} entries, the grid has {} points", name, got, n));
    }
  };
  count("a", a.size());
  count("b", b.size());
  count("x_eq", x_eq.size());
  count("u_eq", u_eq.size());
  count("mask", mask.size());
  std::set<std::string> seen;
  for (const auto& f : fields) {
    if (!valid_identifier(f.name)) {
      throw InputError(fmt::format("LpvExport field name '{}' is not a valid identifier", f.name));
    }
    if (reserved_names().count(f.name) || !seen.insert(f.name).second) {
      throw InputError(fmt::format("LpvExport field name '{}' is reserved or used twice", f.name));
    }
    if (f.shape.size() > 2) throw InputError(fmt::format("LpvExport field '{}' has more than 2 dimensions", f.name));
    for (int s : f.shape) {
      if (s < 1) throw InputError(fmt::format("LpvExport field '{}' has a dimension < 1", f.name));
    }
    const size_t want = f.element_count() * (f.per_point ? n : 1);
    if (f.data.size() != want) {
      throw InputError(fmt::format("LpvExport field '{}' has {} values, expected {}", f.name, f.data.size(), want));
    }
  }
}

json LpvExport::to_json() const {
  json j;
  j["format"] = "aerolpv-lpv-export";
  j["version"] = 1;
  j["aerolpv_version"] = std::string(kVersion);
  j["model"] = model;
  j["description"] = description;
  j["aircraft"] = aircraft;
  j["aero"] = aero;
  j["state_names"] = names_json(kStateNames);
  j["state_units"] = names_json(kStateUnits);
  j["input_names"] = names_json(kInputNames);
  j["input_units"] = names_json(kInputUnits);
  j["scheduling_names"] = json::array({"alpha", "speed", "altitude"});
  j["scheduling_units"] = json::array({"deg", "m/s", "m"});
  json ad = json::array();
  for (double v : alpha_rad) ad.push_back(v * kRadToDeg);
  j["alpha_deg"] = ad;
  j["alpha_rad"] = alpha_rad;
  j["speed_m_s"] = speed_m_s;
  j["altitude_m"] = altitude_m;
  j["index_order"] =
      "grid arrays nested [alpha][speed][altitude][row][col]; numpy shape (Na, Nv, Nh, ...)";
  j["A"] = grid_json(*this, {kNumStates, kNumStates}, flatten(a), false);
  j["B"] = grid_json(*this, {kNumStates, kNumInputs}, flatten(b), false);
  j["x_eq"] = grid_json(*this, {kNumStates}, flatten(x_eq), false);
  j["u_eq"] = grid_json(*this, {kNumInputs}, flatten(u_eq), false);
  j["mask"] = grid_json(*this, {}, std::vector<double>(mask.begin(), mask.end()), true);
  json jf = json::array();  // in order (a JSON object would sort the names)
  for (const auto& f : fields) {
    json o;
    o["name"] = f.name;
    o["shape"] = f.shape;
    o["per_point"] = f.per_point;
    o["logical"] = f.logical;
    o["unit"] = f.unit;
    o["description"] = f.description;
    o["data"] = f.per_point ? grid_json(*this, f.shape, f.data, f.logical)
                            : element_json(f.shape, f.data.data(), f.logical);
    jf.push_back(o);
  }
  j["fields"] = jf;
  return j;
}

/// LpvExport::from_json without the translation of nlohmann's exceptions
/// (defined below; from_json is the API).
LpvExport lpv_export_from_json_unchecked(const json& j);

LpvExport LpvExport::from_json(const json& j) {
  // A value of the wrong JSON type (a string where a bool is due, ...) makes
  // nlohmann throw type_error: bad data, not a program error.
  try {
    return lpv_export_from_json_unchecked(j);
  } catch (const json::exception& err) {
    throw DataError(fmt::format("LPV export JSON: {}", err.what()));
  }
}

LpvExport read_lpv_export_json(const std::filesystem::path& path) {
  const std::string text = read_text_file(path);
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& err) {
    throw DataError(fmt::format("{}: invalid JSON: {}", path.string(), err.what()));
  }
  try {
    return LpvExport::from_json(j);
  } catch (const DataError& err) {
    throw DataError(fmt::format("{}: {}", path.string(), err.what()));
  }
}

LpvExport read_lpv_export(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  if (ext == ".mat") return read_lpv_mat(path);
  if (ext == ".json") return read_lpv_export_json(path);
  throw InputError(fmt::format("read_lpv_export: '{}' is not a .mat or .json file", path.string()));
}

LpvExport lpv_export_from_json_unchecked(const json& j) {
  if (!j.is_object() || !j.contains("format") || !j["format"].is_string() ||
      j["format"].get<std::string>() != "aerolpv-lpv-export") {
    const std::string found = !j.is_object() || !j.contains("format") ? std::string("missing")
                              : j["format"].is_string()                ? j["format"].dump()
                                                                       : std::string(j["format"].type_name());
    throw DataError(fmt::format("LPV export JSON: not an aerolpv LPV export (key 'format' is {}, not "
                                "\"aerolpv-lpv-export\")", found));
  }
  auto text = [&](const char* name) {
    const json& v = key(j, name);
    if (!v.is_string()) throw DataError(fmt::format("LPV export JSON: '{}' must be a string", name));
    return v.get<std::string>();
  };
  LpvExport e;
  e.model = text("model");
  e.description = text("description");
  e.aircraft = text("aircraft");
  e.aero = text("aero");
  e.alpha_rad = number_list(key(j, "alpha_rad"), "alpha_rad");
  e.speed_m_s = number_list(key(j, "speed_m_s"), "speed_m_s");
  e.altitude_m = number_list(key(j, "altitude_m"), "altitude_m");
  if (string_list(key(j, "state_names"), "state_names").size() != kNumStates ||
      string_list(key(j, "input_names"), "input_names").size() != kNumInputs) {
    throw DataError("LPV export JSON: state_names / input_names do not match the model's 5 states and 3 inputs");
  }
  const size_t n = e.size();
  e.a = unflatten<StateMatrix>(grid_from_json(e, key(j, "A"), {kNumStates, kNumStates}, "A"), n);
  e.b = unflatten<InputMatrix>(grid_from_json(e, key(j, "B"), {kNumStates, kNumInputs}, "B"), n);
  e.x_eq = unflatten<StateVectord>(grid_from_json(e, key(j, "x_eq"), {kNumStates}, "x_eq"), n);
  e.u_eq = unflatten<InputVectord>(grid_from_json(e, key(j, "u_eq"), {kNumInputs}, "u_eq"), n);
  const std::vector<double> mask = grid_from_json(e, key(j, "mask"), {}, "mask");
  e.mask.resize(n);
  for (size_t p = 0; p < n; ++p) e.mask[p] = mask[p] != 0.0 ? 1 : 0;
  const json& jf = key(j, "fields");
  if (!jf.is_array()) throw DataError("LPV export JSON: 'fields' must be an array");
  for (const json& o : jf) {
    LpvExportField f;
    const json& name = key(o, "name");
    if (!name.is_string()) throw DataError("LPV export JSON: a field's 'name' must be a string");
    f.name = name.get<std::string>();
    const std::string where = "fields." + f.name;
    const json& shape = key(o, "shape");
    if (!shape.is_array()) throw DataError(fmt::format("LPV export JSON: {}.shape must be an array", where));
    // Bounded before anything is allocated: a shape read from a file must
    // not ask for terabytes.
    constexpr long long kMaxElements = 10'000'000;
    long long elements = 1;
    for (const auto& s : shape) {
      if (!s.is_number_integer() || s.get<long long>() < 1 || s.get<long long>() > kMaxElements) {
        throw DataError(fmt::format("LPV export JSON: {}.shape must hold integers in [1, 1e7]", where));
      }
      elements *= s.get<long long>();
      if (elements > kMaxElements) {
        throw DataError(fmt::format("LPV export JSON: {}.shape has more than 1e7 elements", where));
      }
      f.shape.push_back(static_cast<int>(s.get<long long>()));
    }
    f.per_point = key(o, "per_point").get<bool>();
    if (f.per_point && static_cast<double>(elements) * static_cast<double>(e.size()) > 1e8) {
      throw DataError(fmt::format("LPV export JSON: {} has more than 1e8 values over the grid", where));
    }
    f.logical = key(o, "logical").get<bool>();
    f.unit = key(o, "unit").get<std::string>();
    f.description = key(o, "description").get<std::string>();
    if (f.per_point) {
      f.data = grid_from_json(e, key(o, "data"), f.shape, where);
    } else {
      f.data.assign(f.element_count(), kNaN);
      element_from_json(key(o, "data"), f.shape, f.data.data(), where);
    }
    e.fields.push_back(std::move(f));
  }
  try {
    e.Validate();
  } catch (const InputError& err) {
    throw DataError(fmt::format("LPV export JSON: {}", err.what()));
  }
  return e;
}

// ------------------------------------------------------------------ builders

void write_lpv_csv(const LpvExport& e, std::ostream& out) {
  e.Validate();
  auto one_line = [](std::string s) {
    for (char& c : s) {
      if (c == '\n' || c == '\r') c = ' ';
    }
    return s;
  };
  out << "# aerolpv " << kVersion << " LPV export (docs/export.md), one row per grid point, alpha fastest\n";
  out << "# model: " << e.model << "\n";
  out << "# description: " << one_line(e.description) << "\n";
  out << "# aircraft: " << one_line(e.aircraft) << "\n";
  out << "# aero: " << e.aero << "\n";
  out << "# states (SI):";
  for (int i = 0; i < kNumStates; ++i) out << " " << kStateNames[static_cast<size_t>(i)] << " [" << kStateUnits[static_cast<size_t>(i)] << "]";
  out << "\n# inputs (SI):";
  for (int i = 0; i < kNumInputs; ++i) out << " " << kInputNames[static_cast<size_t>(i)] << " [" << kInputUnits[static_cast<size_t>(i)] << "]";
  out << "\n# A_<row>_<col>, B_<row>_<col>: matrix entries; <field>_<r>_<c>: field entries (0-based)\n";
  for (const auto& f : e.fields) {
    out << "# field " << f.name << " (" << shape_text(f.shape) << (f.per_point ? ", per point" : ", constant")
        << (f.unit.empty() ? "" : ", " + f.unit) << "): " << one_line(f.description);
    if (!f.per_point) {
      out << " = [";
      for (size_t i = 0; i < f.data.size(); ++i) out << (i ? " " : "") << csv_number(f.data[i]);
      out << "] (column-major)";
    }
    out << "\n";
  }
  // Header.
  std::vector<std::string> cols = {"i_alpha", "i_speed", "i_altitude", "alpha_deg", "speed_m_s", "altitude_m", "mask"};
  for (auto s : kStateNames) cols.push_back("x_eq_" + std::string(s));
  for (auto s : kInputNames) cols.push_back("u_eq_" + std::string(s));
  for (auto r : kStateNames) {
    for (auto c : kStateNames) cols.push_back(fmt::format("A_{}_{}", r, c));
  }
  for (auto r : kStateNames) {
    for (auto c : kInputNames) cols.push_back(fmt::format("B_{}_{}", r, c));
  }
  for (const auto& f : e.fields) {
    if (!f.per_point) continue;
    if (f.shape.empty()) {
      cols.push_back(f.name);
    } else if (f.shape.size() == 1) {
      for (int i = 0; i < f.shape[0]; ++i) cols.push_back(fmt::format("{}_{}", f.name, i));
    } else {
      for (int r = 0; r < f.shape[0]; ++r) {
        for (int c = 0; c < f.shape[1]; ++c) cols.push_back(fmt::format("{}_{}_{}", f.name, r, c));
      }
    }
  }
  for (size_t i = 0; i < cols.size(); ++i) out << (i ? "," : "") << cols[i];
  out << "\n";
  for (size_t k = 0; k < e.altitude_m.size(); ++k) {
    for (size_t j = 0; j < e.speed_m_s.size(); ++j) {
      for (size_t i = 0; i < e.alpha_rad.size(); ++i) {
        const size_t p = e.index(i, j, k);
        out << i << "," << j << "," << k << "," << csv_number(e.alpha_rad[i] * kRadToDeg) << ","
            << csv_number(e.speed_m_s[j]) << "," << csv_number(e.altitude_m[k]) << "," << int(e.mask[p]);
        for (int s = 0; s < kNumStates; ++s) out << "," << csv_number(e.x_eq[p](s));
        for (int s = 0; s < kNumInputs; ++s) out << "," << csv_number(e.u_eq[p](s));
        for (int r = 0; r < kNumStates; ++r) {
          for (int c = 0; c < kNumStates; ++c) out << "," << csv_number(e.a[p](r, c));
        }
        for (int r = 0; r < kNumStates; ++r) {
          for (int c = 0; c < kNumInputs; ++c) out << "," << csv_number(e.b[p](r, c));
        }
        for (const auto& f : e.fields) {
          if (!f.per_point) continue;
          const size_t ne = f.element_count();
          const double* d = f.data.data() + ne * p;
          if (f.shape.size() == 2) {
            for (int r = 0; r < f.shape[0]; ++r) {
              for (int c = 0; c < f.shape[1]; ++c) out << "," << csv_number(d[r + f.shape[0] * c]);
            }
          } else {
            for (size_t x = 0; x < ne; ++x) out << "," << (f.logical ? std::to_string(d[x] != 0.0 ? 1 : 0) : csv_number(d[x]));
          }
        }
        out << "\n";
      }
    }
  }
}

std::string LpvExportSummary::BriefReport() const {
  return fmt::format("exported {} model ({} points, {} usable) as {} to {} ({} bytes, built in {:.3f} s, written in {:.3f} s)",
                     model, points, usable, format, path.string(), bytes, build_time_s, write_time_s);
}

json LpvExportSummary::to_json() const {
  return {{"model", model},   {"format", format}, {"path", path.string()},          {"points", points},
          {"usable", usable}, {"bytes", bytes},   {"build_time_s", build_time_s}, {"write_time_s", write_time_s}};
}

LpvExportSummary write_lpv_export(const LpvExport& data, LpvExportFormat format, const fs::path& path) {
  const auto t0 = std::chrono::steady_clock::now();
  data.Validate();
  switch (format) {
    case LpvExportFormat::kMat5:
      write_lpv_mat(data, path, MatVersion::kV5);
      break;
    case LpvExportFormat::kMat73:
      write_lpv_mat(data, path, MatVersion::kV73);
      break;
    case LpvExportFormat::kJson: {
      if (data.size() > kMaxJsonExportPoints) {
        throw InputError(fmt::format("a JSON export of {} grid points is too large (at most {}); use mat or csv",
                                     data.size(), kMaxJsonExportPoints));
      }
      write_file_atomically(path, data.to_json().dump(1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
      break;
    }
    case LpvExportFormat::kCsv: {
      AtomicFile file(path);
      write_lpv_csv(data, file.stream());
      file.commit();
      break;
    }
  }
  LpvExportSummary s;
  s.model = data.model;
  s.format = std::string(to_string(format));
  s.path = path;
  s.points = data.size();
  s.usable = data.num_usable();
  std::error_code ec;
  s.bytes = fs::file_size(path, ec);
  if (ec) s.bytes = 0;
  s.write_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
/// @file
/// Reading the paper's published numbers (marcos_balas_2001/paper_data.h).

#include "marcos_balas_2001/paper_data.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "aerolpv/aircraft/aircraft_loader.h"
#include "aerolpv/core/error.h"
#include "aerolpv/tables/table_csv.h"

namespace aerolpv {

namespace {

constexpr const char* kTable3File = "marcos_balas_2001_table3.csv";
constexpr const char* kExperimentsFile = "marcos_balas_2001_experiments.json";

std::string read_text(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) {
    throw DataError(fmt::format("{}: cannot open the paper data file", file.string()));
  }
  return read_text_file(file);
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  for (char c : line) {
    if (c == ',') {
      out.push_back(cell);
      cell.clear();
    } else if (c != '\r') {
      cell.push_back(c);
    }
  }
  out.push_back(cell);
  for (std::string& s : out) {
    const auto b = s.find_first_not_of(" \t");
    const auto e = s.find_last_not_of(" \t");
    s = b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  }
  return out;
}

std::optional<double> parse_cell(const std::string& cell, const std::filesystem::path& file, int line,
                                 const std::string& column) {
  if (cell.empty()) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (end == cell.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v)) {
    throw DataError(fmt::format("{}:{}: column {}: '{}' is not a finite number", file.string(), line, column, cell));
  }
  return v;
}

std::vector<PaperTable3Row> read_table3(const std::filesystem::path& file) {
  std::istringstream in(read_text(file));
  std::string line;
  int number = 0;
  std::vector<std::string> header;
  std::vector<PaperTable3Row> rows;
  const std::vector<std::string> expected = {"model", "deflection", "J1", "J2", "J3", "J4", "J5", "sum"};
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#' || line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::vector<std::string> cells = split_csv_line(line);
    if (header.empty()) {
      header = cells;
      if (header != expected) {
        throw DataError(fmt::format("{}:{}: header must be '{}'", file.string(), number, fmt::join(expected, ",")));
      }
      continue;
    }
    if (cells.size() != expected.size()) {
      throw DataError(fmt::format("{}:{}: {} cells, expected {}", file.string(), number, cells.size(), expected.size()));
    }
    PaperTable3Row r;
    r.model = cells[0];
    r.deflection = cells[1];
    if (r.model.empty() || r.deflection.empty()) {
      throw DataError(fmt::format("{}:{}: empty model or deflection", file.string(), number));
    }
    for (size_t i = 0; i < 5; ++i) r.j[i] = parse_cell(cells[2 + i], file, number, expected[2 + i]);
    r.sum = parse_cell(cells[7], file, number, "sum");
    rows.push_back(std::move(r));
  }
  if (rows.empty()) throw DataError(fmt::format("{}: no data rows", file.string()));
  return rows;
}

const nlohmann::json& field(const nlohmann::json& j, const char* key, const std::filesystem::path& file,
                            const std::string& where) {
  if (!j.is_object() || !j.contains(key)) {
    throw DataError(fmt::format("{}: missing field '{}{}'", file.string(), where, key));
  }
  return j.at(key);
}

double number_field(const nlohmann::json& j, const char* key, const std::filesystem::path& file,
                    const std::string& where) {
  const nlohmann::json& v = field(j, key, file, where);
  if (!v.is_number() || !std::isfinite(v.get<double>())) {
    throw DataError(fmt::format("{}: field '{}{}' must be a finite number", file.string(), where, key));
  }
  return v.get<double>();
}

std::string string_field(const nlohmann::json& j, const char* key, const std::filesystem::path& file,
                         const std::string& where) {
  const nlohmann::json& v = field(j, key, file, where);
  if (!v.is_string()) throw DataError(fmt::format("{}: field '{}{}' must be a string", file.string(), where, key));
  return v.get<std::string>();
}

PaperDeflection read_deflection(const std::string& id, const nlohmann::json& j, const std::filesystem::path& file,
                                const std::string& where) {
  PaperDeflection d;
  d.id = id;
  d.label = string_field(j, "label", file, where);
  const nlohmann::json& inputs = field(j, "inputs", file, where);
  if (!inputs.is_array() || inputs.empty()) {
    throw DataError(fmt::format("{}: field '{}inputs' must be a non-empty array of strings", file.string(), where));
  }
  for (const auto& s : inputs) {
    if (!s.is_string()) throw DataError(fmt::format("{}: '{}inputs' must hold strings", file.string(), where));
    d.inputs.push_back(s.get<std::string>());
  }
  return d;
}

PaperTrimPoint read_point(const nlohmann::json& j, const std::filesystem::path& file, const std::string& where) {
  PaperTrimPoint p;
  p.alpha_deg = number_field(j, "alpha_deg", file, where);
  p.speed_m_s = number_field(j, "speed_m_s", file, where);
  p.altitude_m = number_field(j, "altitude_m", file, where);
  return p;
}

}  // namespace

const PaperDeflection& PaperData::deflection(const std::string& id) const {
  for (const PaperDeflection& d : deflections) {
    if (d.id == id) return d;
  }
  std::string ids;
  for (const PaperDeflection& d : deflections) ids += (ids.empty() ? "" : ", ") + d.id;
  throw InputError(fmt::format("the paper data has no deflection '{}' (has: {})", id, ids));
}

const PaperTable3Row* PaperData::table3_row(const std::string& model, const std::string& defl) const {
  for (const PaperTable3Row& r : table3) {
    if (r.model == model && r.deflection == defl) return &r;
  }
  return nullptr;
}

PaperData load_paper_data(const std::filesystem::path& dir) {
  PaperData p;
  p.table3_file = kTable3File;
  p.experiments_file = kExperimentsFile;
  p.table3 = read_table3(dir / kTable3File);
  const std::filesystem::path file = dir / kExperimentsFile;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_text(file));
  } catch (const nlohmann::json::parse_error& e) {
    throw DataError(fmt::format("{}: malformed JSON: {}", file.string(), e.what()));
  }
  if (j.contains("_source") && j["_source"].is_string()) p.source = j["_source"].get<std::string>();
  p.trim_point = read_point(field(j, "trim_point", file, ""), file, "trim_point.");
  const nlohmann::json& defl = field(j, "deflections", file, "");
  if (!defl.is_object() || defl.empty()) {
    throw DataError(fmt::format("{}: 'deflections' must be a non-empty object", file.string()));
  }
  for (const auto& [id, d] : defl.items()) {
    p.deflections.push_back(read_deflection(id, d, file, "deflections." + id + "."));
  }
  p.figure1 = read_deflection("figure1", field(j, "figure1", file, ""), file, "figure1.");
  const nlohmann::json& pts = field(j, "function_substitution_trim_points", file, "");
  if (!pts.is_array() || pts.empty()) {
    throw DataError(fmt::format("{}: 'function_substitution_trim_points' must be a non-empty array", file.string()));
  }
  for (size_t i = 0; i < pts.size(); ++i) {
    const std::string where = fmt::format("function_substitution_trim_points[{}].", i);
    PaperTrimPoint tp = read_point(pts[i], file, where);
    tp.model = string_field(pts[i], "model", file, where);
    p.function_trim_points.push_back(tp);
  }
  p.duration_s = number_field(j, "duration_s", file, "");
  if (!(p.duration_s > 0.0)) throw DataError(fmt::format("{}: 'duration_s' must be positive", file.string()));
  const nlohmann::json& claims = field(j, "claims", file, "");
  if (!claims.is_array()) throw DataError(fmt::format("{}: 'claims' must be an array", file.string()));
  for (size_t i = 0; i < claims.size(); ++i) {
    const std::string where = fmt::format("claims[{}].", i);
    p.claims.push_back({string_field(claims[i], "id", file, where), string_field(claims[i], "text", file, where)});
  }
  return p;
}

std::filesystem::path default_paper_dir(const std::filesystem::path& data_dir_override) {
  return (data_dir_override.empty() ? default_data_dir() : data_dir_override) / "paper";
}

}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/lpv/lpv_system_file.h"

#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "aerolpv/core/error.h"
#include "aerolpv/core/json_number.h"
#include "aerolpv/io/atomic_file.h"
#include "aerolpv/io/mat_file.h"
#include "aerolpv/tables/table_csv.h"
#include "aerolpv/version.h"
#include "json_read.h"

namespace aerolpv::lpv {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
constexpr double kUnbounded = std::numeric_limits<double>::infinity();

std::string lower_extension(const fs::path& p) {
  std::string e = p.extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

double number_or_inf(const json& j, double if_null, const std::string& where) {
  if (j.is_null()) return if_null;
  if (!j.is_number()) throw InputError(fmt::format("{} = {} must be a number or null", where, j.dump()));
  return j.get<double>();
}

Eigen::MatrixXd matrix(const json& j, int rows, int cols, const std::string& where) {
  // An empty dimension may be written as [] or as rows of [].
  Eigen::MatrixXd m(rows, cols);
  if (rows == 0 || cols == 0) {
    if (!j.is_array()) throw InputError(fmt::format("{} must be an array of rows", where));
    return m;
  }
  if (!j.is_array() || static_cast<int>(j.size()) != rows) {
    throw InputError(fmt::format("{} must be an array of {} rows", where, rows));
  }
  for (int i = 0; i < rows; ++i) {
    const json& row = j[i];
    if (!row.is_array() || static_cast<int>(row.size()) != cols) {
      throw InputError(fmt::format("{} row {} must have {} entries", where, i + 1, cols));
    }
    for (int c = 0; c < cols; ++c) {
      if (!row[c].is_number()) {
        throw InputError(fmt::format("{}({}, {}) = {} must be a finite number", where, i + 1, c + 1, row[c].dump()));
      }
      m(i, c) = row[c].get<double>();
    }
  }
  return m;
}

std::vector<size_t> grid_dims(const GriddedLpvSystem& s) {
  std::vector<size_t> dims;
  for (const auto& p : s.parameters()) dims.push_back(p.grid.size());
  if (dims.size() == 1) dims.push_back(1);
  return dims;
}

void write_mat(const GriddedLpvSystem& s, const fs::path& path) {
  MatFileWriter w(path, fmt::format("MATLAB 5.0 MAT-file, written by aerolpv {}: gridded LPV system", kVersion));
  const size_t n = s.num_states(), m = s.num_inputs(), p = s.num_outputs(), N = s.num_nodes();
  auto stack = [&](auto get, size_t r, size_t c) {
    std::vector<double> data;
    data.reserve(r * c * N);
    for (size_t k = 0; k < N; ++k) {
      const Eigen::MatrixXd& M = get(s.node(static_cast<int>(k)));
      for (size_t j = 0; j < c; ++j)
        for (size_t i = 0; i < r; ++i) data.push_back(M(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)));
    }
    std::vector<size_t> dims = {r, c};
    for (const auto& q : s.parameters()) dims.push_back(q.grid.size());
    return std::pair{dims, data};
  };
  auto put = [&](const char* name, auto get, size_t r, size_t c) {
    auto [dims, data] = stack(get, r, c);
    w.doubles(name, dims, data);
  };
  put("A", [](const lti::StateSpace& x) -> const Eigen::MatrixXd& { return x.A; }, n, n);
  put("B", [](const lti::StateSpace& x) -> const Eigen::MatrixXd& { return x.B; }, n, m);
  put("C", [](const lti::StateSpace& x) -> const Eigen::MatrixXd& { return x.C; }, p, n);
  put("D", [](const lti::StateSpace& x) -> const Eigen::MatrixXd& { return x.D; }, p, m);
  std::vector<uint8_t> mask(N);
  for (size_t k = 0; k < N; ++k) mask[k] = s.active(static_cast<int>(k)) ? 1 : 0;
  w.logicals("mask", grid_dims(s), mask);
  std::vector<std::string> names, units;
  std::vector<double> rmin, rmax;
  for (size_t i = 0; i < s.parameters().size(); ++i) {
    const auto& q = s.parameters()[i];
    names.push_back(q.name);
    units.push_back(q.unit);
    rmin.push_back(q.rate_min);
    rmax.push_back(q.rate_max);
    w.doubles(fmt::format("grid_{}", i + 1), {q.grid.size(), 1}, q.grid);
  }
  w.cellstr("parameter_names", names);
  w.cellstr("parameter_units", units);
  w.doubles("rate_min", {rmin.size(), 1}, rmin);
  w.doubles("rate_max", {rmax.size(), 1}, rmax);
  w.cellstr("state_names", s.state_names());
  w.cellstr("input_names", s.input_names());
  w.cellstr("output_names", s.output_names());
  w.text("format", kLpvSystemFormat);
  w.text("aerolpv_version", std::string(kVersion));
  w.text("index_order", "A(:,:,i1,i2,...) at grid_1(i1), grid_2(i2), ...; rates in parameter unit per second");
  w.commit();
}

GriddedLpvSystem read_mat(const fs::path& path) {
  MatFileReader r(path, "an LPV system file");
  const std::string where = path.string();
  if (r.text("format") != kLpvSystemFormat) {
    throw DataError(fmt::format("{}: variable 'format' is not '{}'", where, kLpvSystemFormat));
  }
  const auto names = r.cellstr("parameter_names");
  const auto units = r.cellstr("parameter_units");
  const auto rmin = r.doubles("rate_min", names.size());
  const auto rmax = r.doubles("rate_max", names.size());
  if (units.size() != names.size()) throw DataError(fmt::format("{}: parameter_units has the wrong length", where));
  std::vector<SchedulingParameter> params;
  size_t N = 1;
  for (size_t i = 0; i < names.size(); ++i) {
    const auto grid = r.axis(fmt::format("grid_{}", i + 1).c_str());
    N *= grid.size();
    params.push_back({names[i], units[i], grid, rmin[i], rmax[i]});
  }
  const auto xs = r.cellstr("state_names"), us = r.cellstr("input_names"), ys = r.cellstr("output_names");
  const size_t n = xs.size(), m = us.size(), p = ys.size();
  auto unstack = [&](const char* name, size_t rows, size_t cols) {
    const auto d = r.doubles(name, rows * cols * N);
    std::vector<Eigen::MatrixXd> out(N);
    for (size_t k = 0; k < N; ++k) {
      out[k] = Eigen::Map<const Eigen::MatrixXd>(d.data() + rows * cols * k, static_cast<Eigen::Index>(rows),
                                                 static_cast<Eigen::Index>(cols));
    }
    return out;
  };
  const auto A = unstack("A", n, n), B = unstack("B", n, m), C = unstack("C", p, n), D = unstack("D", p, m);
  std::vector<bool> mask;
  for (double v : r.doubles("mask", N)) mask.push_back(v != 0.0);
  std::vector<lti::StateSpace> nodes;
  for (size_t k = 0; k < N; ++k) nodes.push_back({A[k], B[k], C[k], D[k], xs, us, ys});
  try {
    return GriddedLpvSystem(std::move(params), std::move(nodes), std::move(mask));
  } catch (const InputError& e) {
    throw DataError(fmt::format("{}: {}", where, e.what()));
  }
}

}  // namespace

json lpv_system_to_json(const GriddedLpvSystem& s) {
  json j;
  j["format"] = kLpvSystemFormat;
  j["version"] = 1;
  j["parameters"] = json::array();
  for (const auto& p : s.parameters()) {
    j["parameters"].push_back({{"name", p.name}, {"unit", p.unit}, {"grid", p.grid},
                               {"rate_min", json_number(p.rate_min)}, {"rate_max", json_number(p.rate_max)}});
  }
  j["state_names"] = s.state_names();
  j["input_names"] = s.input_names();
  j["output_names"] = s.output_names();
  if (!s.mask().empty()) {
    j["mask"] = json::array();
    for (bool b : s.mask()) j["mask"].push_back(b);
  }
  j["nodes"] = json::array();
  for (int k = 0; k < s.num_nodes(); ++k) {
    const auto& x = s.node(k);
    j["nodes"].push_back({{"A", json_matrix(x.A)}, {"B", json_matrix(x.B)}, {"C", json_matrix(x.C)},
                          {"D", json_matrix(x.D)}});
  }
  return j;
}

GriddedLpvSystem lpv_system_from_json(const json& j, const std::string& context) {
  if (!j.is_object() || !j.contains("format") || !j["format"].is_string() ||
      j["format"].get<std::string>() != kLpvSystemFormat) {
    throw InputError(fmt::format("{}: not an LPV system (\"format\" must be \"{}\")", context, kLpvSystemFormat));
  }
  std::vector<SchedulingParameter> params;
  const json& jp = internal::required(j, "parameters", context);
  if (!jp.is_array()) throw InputError(fmt::format("{}: 'parameters' must be an array", context));
  for (size_t i = 0; i < jp.size(); ++i) {
    const std::string where = fmt::format("{}: parameters[{}]", context, i);
    SchedulingParameter p;
    const json& name = internal::required(jp[i], "name", where);
    if (!name.is_string()) throw InputError(fmt::format("{}.name must be a string", where));
    p.name = name.get<std::string>();
    p.unit = internal::optional_string(jp[i], "unit", std::string(), where);
    const json& grid = internal::required(jp[i], "grid", where);
    if (!grid.is_array()) throw InputError(fmt::format("{}.grid must be an array of numbers", where));
    for (const auto& g : grid) {
      if (!g.is_number()) throw InputError(fmt::format("{}.grid has {}, not a number", where, g.dump()));
      p.grid.push_back(g.get<double>());
    }
    p.rate_min = jp[i].contains("rate_min") ? number_or_inf(jp[i]["rate_min"], -kUnbounded, where + ".rate_min") : -kUnbounded;
    p.rate_max = jp[i].contains("rate_max") ? number_or_inf(jp[i]["rate_max"], kUnbounded, where + ".rate_max") : kUnbounded;
    params.push_back(std::move(p));
  }
  const auto xs = internal::string_list(internal::required(j, "state_names", context), context + ": state_names");
  const auto us = internal::string_list(internal::required(j, "input_names", context), context + ": input_names");
  const auto ys = internal::string_list(internal::required(j, "output_names", context), context + ": output_names");
  const int n = static_cast<int>(xs.size()), m = static_cast<int>(us.size()), p = static_cast<int>(ys.size());
  std::vector<bool> mask;
  if (j.contains("mask")) {
    if (!j["mask"].is_array()) throw InputError(fmt::format("{}: mask must be an array of booleans", context));
    for (const auto& b : j["mask"]) {
      if (!b.is_boolean()) throw InputError(fmt::format("{}: mask has {}, not true/false", context, b.dump()));
      mask.push_back(b.get<bool>());
    }
  }
  const json& jn = internal::required(j, "nodes", context);
  if (!jn.is_array()) throw InputError(fmt::format("{}: 'nodes' must be an array", context));
  std::vector<lti::StateSpace> nodes;
  for (size_t k = 0; k < jn.size(); ++k) {
    const std::string where = fmt::format("{}: nodes[{}]", context, k);
    nodes.push_back({matrix(internal::required(jn[k], "A", where), n, n, where + ".A"),
                     matrix(internal::required(jn[k], "B", where), n, m, where + ".B"),
                     matrix(internal::required(jn[k], "C", where), p, n, where + ".C"),
                     matrix(internal::required(jn[k], "D", where), p, m, where + ".D"), xs, us, ys});
  }
  return GriddedLpvSystem(std::move(params), std::move(nodes), std::move(mask));
}

void write_lpv_system(const GriddedLpvSystem& system, const fs::path& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".json") {
    write_file_atomically(path, lpv_system_to_json(system).dump(1) + "\n");
  } else if (ext == ".mat") {
    write_mat(system, path);
  } else {
    throw InputError(fmt::format("{}: an LPV system file must end in .json or .mat", path.string()));
  }
}

bool is_lpv_system_file(const fs::path& path) {
  const std::string ext = lower_extension(path);
  try {
    if (ext == ".json") {
      const json j = json::parse(read_text_file(path));
      return j.is_object() && j.contains("format") && j["format"].is_string() &&
             j["format"].get<std::string>() == kLpvSystemFormat;
    }
    if (ext == ".mat") {
      MatFileReader r(path, "an LPV system file");
      return r.has("format") && r.text("format") == kLpvSystemFormat;
    }
  } catch (const std::exception&) {
    return false;
  }
  return false;
}

GriddedLpvSystem read_lpv_system_file(const fs::path& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".mat") return read_mat(path);
  if (ext != ".json") throw DataError(fmt::format("{}: an LPV system file must end in .json or .mat", path.string()));
  json j;
  try {
    j = json::parse(read_text_file(path));
  } catch (const json::exception& e) {
    throw DataError(fmt::format("{}: invalid JSON: {}", path.string(), e.what()));
  }
  try {
    return lpv_system_from_json(j, path.string());
  } catch (const InputError& e) {
    throw DataError(e.what());
  }
}

}  // namespace aerolpv::lpv

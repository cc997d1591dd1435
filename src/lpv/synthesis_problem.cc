// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/lpv/synthesis_problem.h"

#include <algorithm>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "aerolpv/core/error.h"
#include "aerolpv/core/options_json.h"
#include "aerolpv/lpv/basis.h"
#include "aerolpv/lpv/lpv_from_export.h"
#include "aerolpv/lpv/lpv_system_file.h"
#include "aerolpv/tables/table_csv.h"
#include "json_read.h"

namespace aerolpv::lpv {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using internal::required;
using internal::string_list;

double number(const json& j, const std::string& where) {
  if (!j.is_number()) throw InputError(fmt::format("{} = {} must be a number", where, j.dump()));
  return j.get<double>();
}

std::vector<double> numbers(const json& j, const std::string& where) {
  if (!j.is_array()) throw InputError(fmt::format("{} must be an array of numbers", where));
  std::vector<double> out;
  for (size_t i = 0; i < j.size(); ++i) out.push_back(number(j[i], fmt::format("{}[{}]", where, i)));
  return out;
}

Eigen::MatrixXd matrix(const json& j, const std::string& where) {
  if (j.is_number()) return Eigen::MatrixXd::Constant(1, 1, j.get<double>());
  if (!j.is_array() || j.empty() || !j[0].is_array()) {
    throw InputError(fmt::format("{} must be a number or an array of rows", where));
  }
  const auto cols = j[0].size();
  Eigen::MatrixXd m(static_cast<Eigen::Index>(j.size()), static_cast<Eigen::Index>(cols));
  for (size_t r = 0; r < j.size(); ++r) {
    if (!j[r].is_array() || j[r].size() != cols) {
      throw InputError(fmt::format("{} row {} must have {} entries", where, r + 1, cols));
    }
    for (size_t c = 0; c < cols; ++c) {
      m(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) =
          number(j[r][c], fmt::format("{}({}, {})", where, r + 1, c + 1));
    }
  }
  return m;
}

GriddedLpvSystem load_plant(const json& j, const fs::path& base_dir, const std::string& where) {
  GriddedLpvSystem plant;
  if (j.is_object() && j.contains("format")) {
    plant = lpv_system_from_json(j, where);
  } else {
    const json& file = required(j, "file", where);
    if (!file.is_string()) throw InputError(fmt::format("{}.file must be a file name", where));
    fs::path path = file.get<std::string>();
    if (path.is_relative()) path = base_dir / path;
    plant = load_lpv_system(path);
    if (j.contains("rates")) {
      const json& rates = j["rates"];
      if (!rates.is_object()) throw InputError(fmt::format("{}.rates must map parameter names to [min, max]", where));
      for (const auto& [name, bounds] : rates.items()) {
        const std::string w = fmt::format("{}.rates.{}", where, name);
        const auto b = numbers(bounds, w);
        if (b.size() != 2) throw InputError(fmt::format("{} must be [min, max]", w));
        plant = plant.with_rate_bounds(name, b[0], b[1]);
      }
    }
    for (const auto& [key, value] : j.items()) {
      if (key != "file" && key != "rates") throw InputError(fmt::format("{}: unknown entry '{}'", where, key));
    }
  }
  return plant;
}

lti::StateSpace block(const json& j, const std::string& where) {
  const auto inputs = string_list(required(j, "inputs", where), where + ".inputs");
  const auto outputs = string_list(required(j, "outputs", where), where + ".outputs");
  const std::string name = internal::optional_string(j, "name", std::string(), where);
  if (j.contains("transfer_function")) {
    const json& tf = j["transfer_function"];
    if (inputs.size() != 1 || outputs.size() != 1) {
      throw InputError(fmt::format("{}: a transfer_function block has one input and one output", where));
    }
    return lti::transfer_function(numbers(required(tf, "num", where + ".transfer_function"), where + ".num"),
                                  numbers(required(tf, "den", where + ".transfer_function"), where + ".den"),
                                  inputs[0], outputs[0], name.empty() ? "" : name + "_x");
  }
  if (j.contains("gain")) {
    Eigen::MatrixXd D = matrix(j["gain"], where + ".gain");
    if (D.size() == 1 && inputs.size() == outputs.size() && inputs.size() > 1) {
      D = D(0, 0) * Eigen::MatrixXd::Identity(static_cast<Eigen::Index>(inputs.size()),
                                              static_cast<Eigen::Index>(inputs.size()));
    }
    if (D.rows() != static_cast<Eigen::Index>(outputs.size()) || D.cols() != static_cast<Eigen::Index>(inputs.size())) {
      throw InputError(fmt::format("{}: gain is {}x{}, but the block has {} outputs and {} inputs", where, D.rows(),
                                   D.cols(), outputs.size(), inputs.size()));
    }
    return lti::static_gain(D, inputs, outputs);
  }
  if (j.contains("state_space")) {
    const json& ss = j["state_space"];
    const std::string w = where + ".state_space";
    const Eigen::MatrixXd A = matrix(required(ss, "A", w), w + ".A");
    std::vector<std::string> states;
    for (Eigen::Index i = 0; i < A.rows(); ++i) states.push_back(fmt::format("{}_x{}", name.empty() ? outputs[0] : name, i + 1));
    return lti::make_state_space(A, matrix(required(ss, "B", w), w + ".B"), matrix(required(ss, "C", w), w + ".C"),
                                 matrix(required(ss, "D", w), w + ".D"), states, inputs, outputs);
  }
  throw InputError(fmt::format("{}: a block needs transfer_function, gain or state_space", where));
}

ControllerKind parse_controller(const json& j, const std::string& where) {
  const std::string s = j.is_string() ? j.get<std::string>() : "";
  if (s == "output_feedback") return ControllerKind::kOutputFeedback;
  if (s == "state_feedback") return ControllerKind::kStateFeedback;
  throw InputError(fmt::format("{} = {} must be \"output_feedback\" or \"state_feedback\"", where, j.dump()));
}

}  // namespace

std::string_view to_string(ControllerKind kind) { return enum_name(kind); }

SynthesisProblem synthesis_problem_from_json(const json& j, const fs::path& base_dir, const std::string& context) {
  if (!j.is_object()) throw InputError(fmt::format("{}: a synthesis problem is a JSON object", context));
  static const std::vector<std::string> kKeys = {"plant", "blocks", "sums", "inputs", "outputs", "channels",
                                                 "controller", "x_basis", "y_basis", "options", "description"};
  for (const auto& [key, value] : j.items()) {
    if (std::find(kKeys.begin(), kKeys.end(), key) == kKeys.end()) {
      throw InputError(fmt::format("{}: unknown entry '{}'", context, key));
    }
  }
  SynthesisProblem p;
  p.name = context;
  GriddedLpvSystem plant = load_plant(required(j, "plant", context), base_dir, context + ": plant");
  if (j.contains("blocks") || j.contains("sums")) {
    std::vector<lti::StateSpace> blocks;
    const json empty = json::array();
    const json& jb = j.contains("blocks") ? j["blocks"] : empty;
    if (!jb.is_array()) throw InputError(fmt::format("{}: blocks must be an array", context));
    for (size_t i = 0; i < jb.size(); ++i) blocks.push_back(block(jb[i], fmt::format("{}: blocks[{}]", context, i)));
    std::vector<lti::Summation> sums;
    const json& js = j.contains("sums") ? j["sums"] : empty;
    if (!js.is_array()) throw InputError(fmt::format("{}: sums must be an array", context));
    for (size_t i = 0; i < js.size(); ++i) {
      const std::string w = fmt::format("{}: sums[{}]", context, i);
      const json& out = required(js[i], "output", w);
      if (!out.is_string()) throw InputError(fmt::format("{}.output must be a signal name", w));
      lti::Summation s{out.get<std::string>(), {}};
      const json& terms = required(js[i], "terms", w);
      if (!terms.is_array()) throw InputError(fmt::format("{}.terms must be an array of [signal, gain]", w));
      for (const auto& t : terms) {
        if (!t.is_array() || t.size() != 2 || !t[0].is_string() || !t[1].is_number()) {
          throw InputError(fmt::format("{}.terms has {}, not [signal, gain]", w, t.dump()));
        }
        s.terms.emplace_back(t[0].get<std::string>(), t[1].get<double>());
      }
      sums.push_back(std::move(s));
    }
    std::vector<LpvBlock> all = {LpvBlock(plant)};
    for (const auto& b : blocks) all.emplace_back(b);
    p.plant = connect(all, sums, string_list(required(j, "inputs", context), context + ": inputs"),
                      string_list(required(j, "outputs", context), context + ": outputs"));
  } else {
    p.plant = std::move(plant);
  }
  const json& ch = required(j, "channels", context);
  const std::string cw = context + ": channels";
  p.channels.disturbances = string_list(required(ch, "disturbances", cw), cw + ".disturbances");
  p.channels.controls = string_list(required(ch, "controls", cw), cw + ".controls");
  p.channels.errors = string_list(required(ch, "errors", cw), cw + ".errors");
  if (j.contains("controller")) p.controller = parse_controller(j["controller"], context + ": controller");
  if (p.controller == ControllerKind::kOutputFeedback) {
    p.channels.measurements = string_list(required(ch, "measurements", cw), cw + ".measurements");
  } else if (ch.contains("measurements")) {
    throw InputError(fmt::format("{}: a state-feedback problem has no measurements (the controller sees the states)", cw));
  }
  if (j.contains("x_basis")) p.x_basis = string_list(j["x_basis"], context + ": x_basis");
  if (j.contains("y_basis")) p.y_basis = string_list(j["y_basis"], context + ": y_basis");
  if (j.contains("options")) options_from_json(j["options"], &p.options, "options");
  try {
    p.options.x_basis = parse_basis(p.x_basis, p.plant);
    p.options.y_basis = parse_basis(p.y_basis, p.plant);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", context, e.what()));
  }
  return p;
}

SynthesisProblem read_synthesis_problem(const fs::path& path) {
  json j;
  try {
    j = json::parse(read_text_file(path));
  } catch (const json::exception& e) {
    throw DataError(fmt::format("{}: invalid JSON: {}", path.string(), e.what()));
  }
  return synthesis_problem_from_json(j, path.parent_path(), path.string());
}

SynthesisResult solve_synthesis_problem(const SynthesisProblem& p) {
  return p.controller == ControllerKind::kStateFeedback ? synthesize_state_feedback(p.plant, p.channels, p.options)
                                                        : synthesize_output_feedback(p.plant, p.channels, p.options);
}

}  // namespace aerolpv::lpv

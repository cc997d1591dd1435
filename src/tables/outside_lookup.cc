// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/tables/outside_lookup.h"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "aerolpv/core/json_number.h"

namespace aerolpv {

namespace {
std::string number_or_na(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : std::string("n/a"); }
}  // namespace

std::string OutsideLookup::describe_variable() const {
  if (variable.empty()) return "";
  // The value with the digits that tell it from the end it passed (6 unless
  // it would print as that end: 0.5000000001 outside [-1, 0.5]).
  std::string v = number_or_na(value);
  const double end = std::abs(value - lo) < std::abs(value - hi) ? lo : hi;
  for (int digits = 7; digits <= 17 && std::isfinite(value) && std::isfinite(end) && value != end &&
                       v == fmt::format("{:.6g}", end);
       ++digits) {
    v = fmt::format("{:.{}g}", value, digits);
  }
  return fmt::format("{} = {} outside [{}, {}]", variable, v, number_or_na(lo), number_or_na(hi));
}

std::string OutsideLookup::describe() const {
  if (!found()) return "none";
  std::string out = fmt::format("table {}", table);
  if (!variable.empty()) out += ": " + describe_variable();
  return out;
}

nlohmann::json OutsideLookup::to_json() const {
  nlohmann::json j;
  j["table"] = found() ? nlohmann::json(table) : nlohmann::json(nullptr);
  j["variable"] = variable.empty() ? nlohmann::json(nullptr) : nlohmann::json(variable);
  j["value"] = json_number(value);
  j["lo"] = json_number(lo);
  j["hi"] = json_number(hi);
  return j;
}

}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
// Internal: reading the entries of the LPV files (system files, synthesis
// problems) with errors that name the entry, for lpv_system_file.cc and
// synthesis_problem.cc.
#pragma once

#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "aerolpv/core/error.h"

namespace aerolpv::lpv::internal {

/// `j[key]`, or InputError "<where>: '<key>' is missing".
inline const nlohmann::json& required(const nlohmann::json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key)) throw InputError(fmt::format("{}: '{}' is missing", where, key));
  return j.at(key);
}

/// `j[key]` as a string, `fallback` when the entry is absent; InputError
/// "<where>.<key> = <value> must be a string" for anything else (null too).
inline std::string optional_string(const nlohmann::json& j, const char* key, const std::string& fallback,
                                   const std::string& where) {
  if (!j.is_object() || !j.contains(key)) return fallback;
  const nlohmann::json& v = j.at(key);
  if (!v.is_string()) throw InputError(fmt::format("{}.{} = {} must be a string", where, key, v.dump()));
  return v.get<std::string>();
}

/// An array of strings (names), or InputError naming `where`.
inline std::vector<std::string> string_list(const nlohmann::json& j, const std::string& where) {
  if (!j.is_array()) throw InputError(fmt::format("{} must be an array of names", where));
  std::vector<std::string> out;
  for (const auto& s : j) {
    if (!s.is_string()) throw InputError(fmt::format("{} has {}, not a name", where, s.dump()));
    out.push_back(s.get<std::string>());
  }
  return out;
}

}  // namespace aerolpv::lpv::internal

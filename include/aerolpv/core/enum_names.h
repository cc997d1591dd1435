// SPDX-License-Identifier: Apache-2.0
/// @file
/// One table of names per enum, from which its `to_string`, its parser (with
/// the allowed names in the error), the CLI's choices and the option schema's
/// text form all come (core/options_schema.h accepts such enums as fields).
///
/// An enum opts in by specialising `EnumNames`:
///
/// \code
///   template <>
///   struct EnumNames<Interpolation> {
///     static constexpr std::string_view kWhat = "interpolation";
///     static constexpr std::array<std::pair<Interpolation, std::string_view>, 2> kNames{{
///         {Interpolation::kLinear, "linear"}, {Interpolation::kMonotoneCubic, "monotone-cubic"}}};
///   };
/// \endcode
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "aerolpv/core/error.h"

namespace aerolpv {

/// Specialise with `kWhat` (what the enum names, for messages) and `kNames`;
/// optionally `kAliases`, further names the parser accepts (e.g. `level` for
/// the conventional trim), never written.
template <class E>
struct EnumNames;

/// Enums with a name table.
template <class E>
concept NamedEnum = std::is_enum_v<E> && requires {
  EnumNames<E>::kNames;
  EnumNames<E>::kWhat;
};

/// The name of `e` ("?" for a value outside the table, which a valid
/// program never holds).
template <NamedEnum E>
constexpr std::string_view enum_name(E e) {
  for (const auto& [value, name] : EnumNames<E>::kNames) {
    if (value == e) return name;
  }
  return "?";
}

/// Enums whose table also has aliases.
template <class E>
concept EnumWithAliases = NamedEnum<E> && requires { EnumNames<E>::kAliases; };

/// The allowed names, comma-separated (aliases not included).
template <NamedEnum E>
std::string enum_choices() {
  std::string out;
  for (const auto& entry : EnumNames<E>::kNames) {
    if (!out.empty()) out += ", ";
    out += entry.second;
  }
  return out;
}

/// The names as strings, in table order (e.g. the CLI's `IsMember` choices).
template <NamedEnum E>
std::vector<std::string> enum_name_list() {
  std::vector<std::string> out;
  for (const auto& entry : EnumNames<E>::kNames) out.emplace_back(entry.second);
  return out;
}

/// The enum named `text` (a name or an alias), or nothing.
template <NamedEnum E>
std::optional<E> find_enum(std::string_view text) {
  for (const auto& [value, name] : EnumNames<E>::kNames) {
    if (name == text) return value;
  }
  if constexpr (EnumWithAliases<E>) {
    for (const auto& [value, name] : EnumNames<E>::kAliases) {
      if (name == text) return value;
    }
  }
  return std::nullopt;
}

/// The enum named `text` (a name or an alias). @throws InputError naming the
/// allowed names and aliases.
template <NamedEnum E>
E parse_enum(std::string_view text) {
  if (const std::optional<E> e = find_enum<E>(text)) return *e;
  std::string aliases;
  if constexpr (EnumWithAliases<E>) {
    for (const auto& entry : EnumNames<E>::kAliases) {
      aliases += (aliases.empty() ? "; aliases " : ", ") + std::string(entry.second);
    }
  }
  throw InputError(
      fmt::format("{} '{}' is unknown (allowed: {}{})", EnumNames<E>::kWhat, text, enum_choices<E>(), aliases));
}

}  // namespace aerolpv

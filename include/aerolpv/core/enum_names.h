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
#include <string>
#include <string_view>
#include <utility>

#include <fmt/format.h>

#include "aerolpv/core/error.h"

namespace aerolpv {

/// Specialise with `kWhat` (what the enum names, for messages) and `kNames`.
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

/// The allowed names, comma-separated.
template <NamedEnum E>
std::string enum_choices() {
  std::string out;
  for (const auto& entry : EnumNames<E>::kNames) {
    if (!out.empty()) out += ", ";
    out += entry.second;
  }
  return out;
}

/// The enum named `text`. @throws InputError naming the allowed names.
template <NamedEnum E>
E parse_enum(std::string_view text) {
  for (const auto& [value, name] : EnumNames<E>::kNames) {
    if (name == text) return value;
  }
  throw InputError(fmt::format("{} '{}' is unknown (allowed: {})", EnumNames<E>::kWhat, text, enum_choices<E>()));
}

}  // namespace aerolpv

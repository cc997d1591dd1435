// SPDX-License-Identifier: Apache-2.0
/// @file
/// One description of an Options struct's fields — name, unit, allowed
/// range and doc — from which the CLI flags (apps/aerolpv/cli_options.h), the
/// Python classes (python/src/bind_options.h), JSON in and out
/// (core/options_json.h) and validation all come, so that a field is described
/// once (Drake's `Serialize()` pattern).
///
/// An Options struct lists its fields in a member template:
///
/// \code
///   template <class Archive>
///   void Serialize(Archive* a) {
///     a->Visit(field("backoff", &backoff).at_least(0).at_most(10)
///                  .described("re-solve at (1 + backoff) gamma_opt; 0: no back-off"));
///     a->Visit(field("sdp", &sdp).described("SDP solver options"));  // nested Options
///   }
/// \endcode
///
/// Field types: `bool`, `int`, `double`, `std::string`, `std::filesystem::path`,
/// enums with a name table (core/enum_names.h; text form the enum's name),
/// number lists (`std::vector<double>`, e.g. a grid axis, and
/// `Eigen::Vector3d`; the range applies to each element) and nested structs
/// with their own `Serialize`. A field that has no textual form (a callable,
/// a basis) is simply not listed. `validate_options` checks every range and
/// throws an InputError naming the field (`synthesis.backoff = -1 is outside
/// [0, 10]`).
///
/// Units: members are SI. An angle that people read in degrees is declared
/// `.shown_in_degrees()` under a `_deg` name (`field("trim_alpha_deg",
/// &trim_alpha_rad)`): every front end (JSON, CLI, Python) then shows and
/// reads degrees, the range is in degrees, and the member stays in radians.
/// `.on_command_line("trim-alpha")` gives the flag a name other than the one
/// derived from the field name (`--trim-alpha-deg`), for flags that predate
/// the schema.
#pragma once

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include <vector>

#include <Eigen/Core>
#include <fmt/format.h>

#include "aerolpv/core/enum_names.h"
#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"

namespace aerolpv {

/// Description of one field: a pointer to it plus its metadata. Built with
/// `field(name, &member)` and the chainable setters below.
template <class T>
struct Field {
  std::string_view name;
  T* value = nullptr;
  std::string_view unit;  ///< "" for dimensionless; SI ("m", "s", "rad/s", ...)
  std::string_view doc;
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;  ///< the range is (min, max] instead of [min, max]
  /// Shown value = member * to_display; member = shown value * from_display
  /// (two constants, so that a value read in degrees is converted exactly as
  /// `deg * kDegToRad` everywhere).
  double to_display = 1.0;
  double from_display = 1.0;
  /// The command-line flag without `--` and prefix; empty: derived from `name`.
  std::string_view flag;

  constexpr Field& in_unit(std::string_view u) { unit = u; return *this; }
  /// The member is in rad (rad/s); front ends show and read deg (deg/s).
  constexpr Field& shown_in_degrees() {
    to_display = units::kRadToDeg;
    from_display = units::kDegToRad;
    if (unit.empty()) unit = "deg";
    return *this;
  }
  constexpr Field& on_command_line(std::string_view f) { flag = f; return *this; }
  constexpr Field& described(std::string_view d) { doc = d; return *this; }
  constexpr Field& at_least(double m) { min = m; min_exclusive = false; return *this; }
  constexpr Field& above(double m) { min = m; min_exclusive = true; return *this; }
  constexpr Field& at_most(double m) { max = m; return *this; }
};

template <class T>
constexpr Field<T> field(std::string_view name, T* value) {
  Field<T> f;
  f.name = name;
  f.value = value;
  return f;
}

/// Whether a field type is a list of numbers (`std::vector<double>`,
/// `Eigen::Vector3d`).
template <class T>
inline constexpr bool kIsNumberList = std::is_same_v<T, std::vector<double>> || std::is_same_v<T, Eigen::Vector3d>;

/// The elements of a number-list field, as shown (to_display applied).
template <class T>
std::vector<double> shown_list(const Field<T>& f) {
  std::vector<double> out;
  for (size_t i = 0; i < static_cast<size_t>(f.value->size()); ++i) out.push_back((*f.value)[i] * f.to_display);
  return out;
}

/// Sets a number-list field from shown values (from_display applied).
/// @throws InputError naming `path` when an Eigen::Vector3d gets other than 3.
template <class T>
void set_shown_list(const Field<T>& f, const std::vector<double>& shown, const std::string& path) {
  if constexpr (std::is_same_v<T, Eigen::Vector3d>) {
    if (shown.size() != 3) {
      throw InputError(fmt::format("{} must have 3 elements, not {}", path, shown.size()));
    }
  } else {
    f.value->resize(shown.size());
  }
  for (size_t i = 0; i < shown.size(); ++i) (*f.value)[i] = shown[i] * f.from_display;
}

/// A visitor that does nothing: lets `SerializableOptions` be checked.
struct OptionsProbe {
  template <class T>
  void Visit(const Field<T>&) {}
};

/// Whether `T` describes its fields with `Serialize`.
template <class T>
concept SerializableOptions = requires(T t, OptionsProbe* probe) { t.Serialize(probe); };

/// `[min, max]` or `(min, max]` as text, with the unit.
template <class T>
std::string describe_range(const Field<T>& f) {
  auto num = [](double v) { return std::isinf(v) ? std::string(v < 0 ? "-inf" : "inf") : fmt::format("{:g}", v); };
  return fmt::format("{}{}, {}]{}", f.min_exclusive ? "(" : "[", num(f.min), num(f.max),
                     f.unit.empty() ? "" : fmt::format(" {}", f.unit));
}

/// Whether the value of an arithmetic field lies in its range. Values must be
/// finite: NaN and +-inf never do (an open end of a range means "unbounded").
template <class T>
bool in_range(const Field<T>& f, double v) {
  if (!std::isfinite(v)) return false;
  return (f.min_exclusive ? v > f.min : v >= f.min) && v <= f.max;
}

/// Checks every field's range, recursing into nested Options. `prefix` names
/// the struct in the message (`synthesis` gives `synthesis.backoff`).
class OptionsValidator {
 public:
  explicit OptionsValidator(std::string prefix) : prefix_(std::move(prefix)) {}

  template <class T>
  void Visit(const Field<T>& f) {
    // The path is only built for a message or a nested struct: trims validate
    // their options on every call, so the common case allocates nothing.
    const auto path = [&] { return prefix_.empty() ? std::string(f.name) : prefix_ + "." + std::string(f.name); };
    if constexpr (SerializableOptions<T>) {
      OptionsValidator inner(path());
      f.value->Serialize(&inner);
    } else if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
      const double v = static_cast<double>(*f.value) * f.to_display;
      if (!in_range(f, v)) {
        throw InputError(fmt::format("{} = {:g} is outside {}", path(), v, describe_range(f)));
      }
    } else if constexpr (NamedEnum<T>) {
      if (enum_name(*f.value) == "?") {
        throw InputError(fmt::format("{} = {} is not a known {} (allowed: {})", path(), static_cast<int>(*f.value),
                                     EnumNames<T>::kWhat, enum_choices<T>()));
      }
    } else if constexpr (kIsNumberList<T>) {
      for (size_t i = 0; i < static_cast<size_t>(f.value->size()); ++i) {
        const double shown = (*f.value)[i] * f.to_display;
        if (!in_range(f, shown)) {
          throw InputError(fmt::format("{}[{}] = {:g} is outside {}", path(), i, shown, describe_range(f)));
        }
      }
    }
  }

 private:
  std::string prefix_;
};

/// Throws InputError for the first field outside its range.
template <SerializableOptions T>
void validate_options(T& options, std::string prefix) {
  OptionsValidator v(std::move(prefix));
  options.Serialize(&v);
}
template <SerializableOptions T>
void validate_options(const T& options, std::string prefix) {
  // Serialize is not const (other visitors write through the field
  // pointers); the validator only reads, so no copy is needed.
  validate_options(const_cast<T&>(options), std::move(prefix));
}

}  // namespace aerolpv

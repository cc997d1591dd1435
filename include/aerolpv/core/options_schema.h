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
/// enums with a name table (core/enum_names.h; text form the enum's name) and
/// nested structs with their own `Serialize`. A field that has no textual
/// form (a callable, a basis) is simply not listed. `validate_options` checks
/// every range and throws an InputError naming the field
/// (`synthesis.backoff = -1 is outside [0, 10]`).
#pragma once

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include <fmt/format.h>

#include "aerolpv/core/enum_names.h"
#include "aerolpv/core/error.h"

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

  constexpr Field& in_unit(std::string_view u) { unit = u; return *this; }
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

/// Whether the value of an arithmetic field lies in its range (NaN never does).
template <class T>
bool in_range(const Field<T>& f, double v) {
  if (std::isnan(v)) return false;
  return (f.min_exclusive ? v > f.min : v >= f.min) && v <= f.max;
}

/// Checks every field's range, recursing into nested Options. `prefix` names
/// the struct in the message (`synthesis` gives `synthesis.backoff`).
class OptionsValidator {
 public:
  explicit OptionsValidator(std::string prefix) : prefix_(std::move(prefix)) {}

  template <class T>
  void Visit(const Field<T>& f) {
    const std::string path = prefix_.empty() ? std::string(f.name) : prefix_ + "." + std::string(f.name);
    if constexpr (SerializableOptions<T>) {
      OptionsValidator inner(path);
      f.value->Serialize(&inner);
    } else if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
      const double v = static_cast<double>(*f.value);
      if (!in_range(f, v)) {
        throw InputError(fmt::format("{} = {:g} is outside {}", path, v, describe_range(f)));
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
  T copy = options;
  validate_options(copy, std::move(prefix));
}

}  // namespace aerolpv

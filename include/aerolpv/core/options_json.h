// SPDX-License-Identifier: Apache-2.0
/// @file
/// JSON in and out for any Options struct that describes its fields with
/// `Serialize` (core/options_schema.h). Reading checks each value's type and
/// range and rejects unknown keys; every error names the field's full path
/// (`synthesis.sdp.gap_tolerance`) and what is allowed.
#pragma once

#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <type_traits>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "aerolpv/core/json_number.h"
#include "aerolpv/core/options_schema.h"

namespace aerolpv {

/// Writes every field (nested Options as nested objects).
class OptionsJsonWriter {
 public:
  explicit OptionsJsonWriter(nlohmann::json* out) : out_(out) {}

  template <class T>
  void Visit(const Field<T>& f) {
    const std::string key(f.name);
    if constexpr (SerializableOptions<T>) {
      nlohmann::json inner = nlohmann::json::object();
      OptionsJsonWriter w(&inner);
      f.value->Serialize(&w);
      (*out_)[key] = inner;
    } else if constexpr (std::is_same_v<T, std::filesystem::path>) {
      (*out_)[key] = f.value->string();
    } else if constexpr (std::is_floating_point_v<T>) {
      (*out_)[key] = json_number(*f.value * f.to_display);
    } else if constexpr (kIsNumberList<T>) {
      nlohmann::json arr = nlohmann::json::array();
      for (double v : shown_list(f)) arr.push_back(json_number(v));
      (*out_)[key] = std::move(arr);
    } else if constexpr (NamedEnum<T>) {
      (*out_)[key] = std::string(enum_name(*f.value));
    } else {
      (*out_)[key] = *f.value;
    }
  }

 private:
  nlohmann::json* out_;
};

/// Reads the fields present in a JSON object; absent fields keep their value.
class OptionsJsonReader {
 public:
  OptionsJsonReader(const nlohmann::json& in, std::string prefix) : in_(in), prefix_(std::move(prefix)) {}

  template <class T>
  void Visit(const Field<T>& f) {
    const std::string key(f.name);
    known_.insert(key);
    if (!in_.contains(key)) return;
    const nlohmann::json& v = in_.at(key);
    const std::string path = prefix_.empty() ? key : prefix_ + "." + key;
    if constexpr (SerializableOptions<T>) {
      read_options(v, f.value, path);
    } else if constexpr (std::is_same_v<T, bool>) {
      if (!v.is_boolean()) fail(path, v, "true or false");
      *f.value = v.get<bool>();
    } else if constexpr (std::is_integral_v<T>) {
      if (!v.is_number() || v.get<double>() != std::floor(v.get<double>())) {
        fail(path, v, fmt::format("an integer in {}", describe_range(f)));
      }
      const double d = v.get<double>();
      if (!in_range(f, d)) fail(path, v, fmt::format("an integer in {}", describe_range(f)));
      *f.value = static_cast<T>(d);
    } else if constexpr (std::is_floating_point_v<T>) {
      if (!v.is_number()) fail(path, v, fmt::format("a number in {}", describe_range(f)));
      const double d = v.get<double>();
      if (!in_range(f, d)) fail(path, v, fmt::format("a number in {}", describe_range(f)));
      *f.value = static_cast<T>(d * f.from_display);
    } else if constexpr (kIsNumberList<T>) {
      const std::string allowed = fmt::format("a list of numbers in {}", describe_range(f));
      if (!v.is_array()) fail(path, v, allowed);
      std::vector<double> shown;
      for (const nlohmann::json& e : v) {
        if (!e.is_number() || !in_range(f, e.get<double>())) fail(path, v, allowed);
        shown.push_back(e.get<double>());
      }
      set_shown_list(f, shown, path);
    } else if constexpr (std::is_same_v<T, std::filesystem::path>) {
      if (!v.is_string()) fail(path, v, "a file name (string)");
      *f.value = v.get<std::string>();
    } else if constexpr (NamedEnum<T>) {
      const std::optional<T> e = v.is_string() ? find_enum<T>(v.get<std::string>()) : std::nullopt;
      if (!e) fail(path, v, fmt::format("one of {}", enum_choices<T>()));
      *f.value = *e;
    } else {
      static_assert(std::is_same_v<T, std::string>, "unsupported option field type");
      if (!v.is_string()) fail(path, v, "a string");
      *f.value = v.get<std::string>();
    }
  }

  /// Throws InputError naming the first key that no field has.
  void reject_unknown_keys() const {
    for (const auto& [key, value] : in_.items()) {
      if (known_.count(key) == 0) {
        std::string names;
        for (const auto& k : known_) names += (names.empty() ? "" : ", ") + k;
        throw InputError(fmt::format("unknown option '{}{}'; known here: {}",
                                     prefix_.empty() ? "" : prefix_ + ".", key, names));
      }
    }
  }

  template <SerializableOptions T>
  static void read_options(const nlohmann::json& j, T* options, const std::string& path) {
    if (!j.is_object()) {
      throw InputError(fmt::format("{} must be a JSON object of options, not {}", path.empty() ? "options" : path,
                                   j.dump()));
    }
    OptionsJsonReader r(j, path);
    options->Serialize(&r);
    r.reject_unknown_keys();
  }

 private:
  [[noreturn]] static void fail(const std::string& path, const nlohmann::json& v, const std::string& allowed) {
    throw InputError(fmt::format("{} = {} must be {}", path, v.dump(), allowed));
  }

  const nlohmann::json& in_;
  std::string prefix_;
  std::set<std::string> known_;
};

/// The options as a JSON object.
template <SerializableOptions T>
nlohmann::json options_to_json(const T& options) {
  T copy = options;
  nlohmann::json out = nlohmann::json::object();
  OptionsJsonWriter w(&out);
  copy.Serialize(&w);
  return out;
}

/// Overwrites the fields present in `j` (validated; unknown keys rejected).
/// `prefix` names the struct in messages.
template <SerializableOptions T>
void options_from_json(const nlohmann::json& j, T* options, const std::string& prefix = "") {
  OptionsJsonReader::read_options(j, options, prefix);
}

}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
/// @file
/// Command-line flags for any Options struct that describes its fields with
/// `Serialize` (core/options_schema.h): one flag per field, named
/// `--<prefix><field>` with `_` written `-` (nested Options add their name:
/// `--sdp-gap-tolerance`), its help text from the field's doc, unit, range
/// and default; a field's `on_command_line` name replaces the derived one.
/// Angles shown in degrees are given in degrees, number lists comma-separated
/// (`--jacobian-grid-speed-m-s 150,200,250`). The flags are parsed into a
/// scratch copy; `apply()` then copies only the flags the user gave onto the
/// target (so a flag overrides a value from a file, or a default the command
/// computed, and an absent flag leaves it alone) and validates the result,
/// naming the field. Flags listed in `omit` are not offered.
#pragma once

#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <type_traits>
#include <typeindex>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "aerolpv/core/options_schema.h"

namespace aerolpv::cli {

template <SerializableOptions T>
class OptionFlags {
 public:
  /// Adds the flags of `T` to `app` (group `group` in --help).
  OptionFlags(CLI::App* app, std::string prefix, std::string group, std::set<std::string> omit = {})
      : scratch_(std::make_shared<T>()) {
    Binder b{app, std::move(prefix), std::move(group), &bound_, &omit};
    scratch_->Serialize(&b);
  }

  /// Copies the given flags onto `target` and validates it (`context` names
  /// it in messages).
  void apply(T* target, const std::string& context) const {
    Applier a{&bound_, 0};
    target->Serialize(&a);
    validate_options(*target, context);
  }

 private:
  struct Bound {
    CLI::Option* option;
    void* value;
    std::type_index type;
  };

  static std::string flag_name(std::string_view name) {
    std::string s(name);
    for (char& c : s) c = c == '_' ? '-' : c;
    return s;
  }

  struct Binder {
    CLI::App* app;
    std::string prefix;
    std::string group;
    std::vector<Bound>* bound;
    const std::set<std::string>* omit;

    template <class F>
    void Visit(const Field<F>& f) {
      if constexpr (SerializableOptions<F>) {
        Binder inner{app, prefix + flag_name(f.name) + "-", group, bound, omit};
        f.value->Serialize(&inner);
      } else {
        const std::string flag = prefix + (f.flag.empty() ? flag_name(f.name) : std::string(f.flag));
        if (std::is_same_v<F, Eigen::Vector3d> || omit->count(flag) > 0) {
          bound->push_back({nullptr, f.value, std::type_index(typeid(F))});
          return;
        }
        // The scratch holds the shown value (deg for an angle), so that the
        // default printed in --help is what the user would type.
        if constexpr (std::is_arithmetic_v<F> && !std::is_same_v<F, bool>) {
          *f.value = static_cast<F>(*f.value * f.to_display);
        } else if constexpr (std::is_same_v<F, std::vector<double>>) {
          for (double& v : *f.value) v *= f.to_display;
        }
        std::string help(f.doc);
        const bool bounded = !std::isinf(f.min) || !std::isinf(f.max);
        if constexpr (std::is_arithmetic_v<F> && !std::is_same_v<F, bool>) {
          if (bounded) {
            help += fmt::format(" {}", describe_range(f));
          } else if (!f.unit.empty()) {
            help += fmt::format(", {}", f.unit);
          }
        } else if (!f.unit.empty()) {
          help += fmt::format(" [{}]", f.unit);
        }
        CLI::Option* o = nullptr;
        if constexpr (std::is_same_v<F, Eigen::Vector3d>) {
          return;  // not offered (see above)
        } else if constexpr (std::is_same_v<F, bool>) {
          // A flag: `--name` sets it, `--name=false` clears it.
          o = app->add_flag("--" + flag, *f.value, help);
        } else if constexpr (NamedEnum<F>) {
          // By name (CLI11 cannot assign an enum class directly).
          F* target = f.value;
          o = app->add_option_function<std::string>(
                     "--" + flag, [target](const std::string& text) { *target = parse_enum<F>(text); }, help)
                  ->check(CLI::IsMember(enum_name_list<F>()));
        } else if constexpr (std::is_same_v<F, std::vector<double>>) {
          o = app->add_option("--" + flag, *f.value, help + " (comma-separated)")->delimiter(',');
        } else {
          o = app->add_option("--" + flag, *f.value, help);
        }
        if constexpr (NamedEnum<F>) {
          o->default_str(std::string(enum_name(*f.value)))->group(group);
        } else {
          o->capture_default_str()->group(group);
        }
        bound->push_back({o, f.value, std::type_index(typeid(F))});
      }
    }
  };

  struct Applier {
    const std::vector<Bound>* bound;
    size_t next;

    template <class F>
    void Visit(const Field<F>& f) {
      if constexpr (SerializableOptions<F>) {
        f.value->Serialize(this);
      } else {
        const Bound& b = (*bound)[next++];
        if (b.type != std::type_index(typeid(F))) throw std::logic_error("OptionFlags: field order changed");
        if (b.option == nullptr || b.option->count() == 0) return;
        const F& given = *static_cast<const F*>(b.value);
        if constexpr (std::is_arithmetic_v<F> && !std::is_same_v<F, bool>) {
          *f.value = static_cast<F>(given * f.from_display);
        } else if constexpr (std::is_same_v<F, std::vector<double>>) {
          *f.value = given;
          for (double& v : *f.value) v *= f.from_display;
        } else {
          *f.value = given;
        }
      }
    }
  };

  std::shared_ptr<T> scratch_;
  std::vector<Bound> bound_;
};

}  // namespace aerolpv::cli

/// @file
/// Command-line flags for any Options struct that describes its fields with
/// `Serialize` (core/options_schema.h): one flag per field, named
/// `--<prefix><field>` with `_` written `-` (nested Options add their name:
/// `--sdp-gap-tolerance`), its help text from the field's doc, unit, range
/// and default. The flags are parsed into a scratch copy; `apply()` then
/// copies only the flags the user gave onto the target (so a flag overrides
/// a value from a file, and an absent flag leaves it alone) and validates
/// the result, naming the flag.
#pragma once

#include <map>
#include <memory>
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
  OptionFlags(CLI::App* app, std::string prefix, std::string group) : scratch_(std::make_shared<T>()) {
    Binder b{app, std::move(prefix), std::move(group), &bound_};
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

    template <class F>
    void Visit(const Field<F>& f) {
      if constexpr (SerializableOptions<F>) {
        Binder inner{app, prefix + flag_name(f.name) + "-", group, bound};
        f.value->Serialize(&inner);
      } else {
        std::string help(f.doc);
        if constexpr (std::is_arithmetic_v<F> && !std::is_same_v<F, bool>) {
          help += fmt::format(" {}", describe_range(f));
        } else if (!f.unit.empty()) {
          help += fmt::format(" [{}]", f.unit);
        }
        const std::string flag = "--" + prefix + flag_name(f.name);
        CLI::Option* o = nullptr;
        if constexpr (std::is_same_v<F, bool>) {
          o = app->add_option(flag, *f.value, help + " (true/false)");
        } else if constexpr (NamedEnum<F>) {
          std::map<std::string, F> names;
          for (const auto& [value, name] : EnumNames<F>::kNames) names.emplace(std::string(name), value);
          o = app->add_option(flag, *f.value, help + fmt::format(" ({})", enum_choices<F>()))
                  ->transform(CLI::CheckedTransformer(names));
        } else {
          o = app->add_option(flag, *f.value, help);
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
        if (b.option->count() > 0) *f.value = *static_cast<const F*>(b.value);
      }
    }
  };

  std::shared_ptr<T> scratch_;
  std::vector<Bound> bound_;
};

}  // namespace aerolpv::cli

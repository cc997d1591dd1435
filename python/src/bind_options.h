// SPDX-License-Identifier: Apache-2.0
// Python classes for Options structs that describe their fields with
// Serialize (core/options_schema.h): keyword construction that rejects
// unknown names, one property per field (doc with unit and range), range
// validation on every assignment, repr, and to_dict/from_dict through the
// same JSON schema as the CLI and files (core/options_json.h). Nested Options
// are properties returning the nested object (by reference); they accept the
// nested class or a dict of its fields. Angles shown in degrees are read and
// written in degrees (the `_deg` names), number lists as lists. A field named
// like a Python keyword gets a trailing underscore (`lambda_`, PEP 8).
#pragma once

#include <string>
#include <type_traits>
#include <vector>

#include <fmt/format.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "aerolpv/core/options_schema.h"
#include "aerolpv/core/options_json.h"
#include "bind_common.h"

namespace aerolpv::python {

namespace py = pybind11;

template <class T>
void set_from_kwargs(T& options, const py::dict& kwargs, const std::vector<std::string>& extra = {});

namespace options_detail {

/// The attribute name of a field: its name, with `_` appended to a Python keyword.
inline std::string python_name(std::string_view name) {
  const std::string n(name);
  // Looked up once; leaked on purpose (no Python object destroyed after the interpreter).
  static const py::object* const iskeyword = new py::object(py::module_::import("keyword").attr("iskeyword"));
  const bool keyword = (*iskeyword)(n).cast<bool>();
  return keyword ? n + "_" : n;
}

template <class Fn>
struct FieldFinder {
  std::string_view name;
  Fn* fn;
  bool found = false;
  template <class F>
  void Visit(const Field<F>& f) {
    if (!found && f.name == name) {
      found = true;
      (*fn)(f);
    }
  }
};

struct FieldLister {
  std::string* out;
  template <class F>
  void Visit(const Field<F>& f) {
    std::string extra;
    // fmt, not `"..." + std::string`: GCC 12 warns falsely (-Wstringop-overflow) on the latter here.
    if constexpr (std::is_arithmetic_v<F> && !std::is_same_v<F, bool>) extra = fmt::format(" {}", describe_range(f));
    if constexpr (kIsNumberList<F>) extra = fmt::format(" (list, each in {})", describe_range(f));
    *out += fmt::format("  {}: {}{}\n", python_name(f.name), f.doc, extra);
  }
};

struct NameLister {
  std::string* out;
  template <class F>
  void Visit(const Field<F>& f) {
    *out += fmt::format("{}{}", out->empty() ? "" : ", ", python_name(f.name));
  }
};

}  // namespace options_detail

/// Calls `fn(field)` on the field named `name` of `options` (top level only).
template <class T, class Fn>
bool with_field(T& options, std::string_view name, Fn&& fn) {
  options_detail::FieldFinder<std::remove_reference_t<Fn>> finder{name, &fn};
  options.Serialize(&finder);
  return finder.found;
}

namespace options_detail {
template <class T>
struct PropertyBinder {
  py::class_<T>* cls;
  template <class F>
  void Visit(const Field<F>& f) {
    const std::string field_name(f.name);
    const std::string attr = python_name(f.name);
    std::string help(f.doc);
    if constexpr (std::is_arithmetic_v<F> && !std::is_same_v<F, bool>) help += fmt::format(" {}", describe_range(f));
    if constexpr (SerializableOptions<F>) {
      cls->def_property(
          attr.c_str(),
          py::cpp_function(
              [field_name](T& self) -> F& {
                F* out = nullptr;
                with_field(self, field_name, [&](const auto& g) {
                  if constexpr (std::is_same_v<std::remove_pointer_t<decltype(g.value)>, F>) out = g.value;
                });
                return *out;
              },
              py::return_value_policy::reference_internal),
          [field_name](T& self, const py::object& v) {
            F value;
            if (py::isinstance<py::dict>(v)) {
              set_from_kwargs(value, v.cast<py::dict>());  // a dict of the nested fields, on the defaults
            } else {
              value = v.cast<F>();
            }
            with_field(self, field_name, [&](const auto& g) {
              if constexpr (std::is_same_v<std::remove_pointer_t<decltype(g.value)>, F>) *g.value = value;
            });
          },
          fmt::format("{} (an object of its class or a dict of its fields)", help).c_str());
    } else if constexpr (kIsNumberList<F>) {
      help += fmt::format(" (list, each in {})", describe_range(f));
      cls->def_property(
          attr.c_str(),
          [field_name](T& self) {
            std::vector<double> out;
            with_field(self, field_name, [&](const auto& g) {
              if constexpr (std::is_same_v<std::remove_pointer_t<decltype(g.value)>, F>) out = shown_list(g);
            });
            return out;
          },
          [field_name](T& self, const py::object& v) {
            if (py::isinstance<py::str>(v) || !py::isinstance<py::sequence>(v)) {
              throw InputError(fmt::format("{} must be a list of numbers", field_name));
            }
            const std::vector<double> shown = v.cast<std::vector<double>>();
            with_field(self, field_name, [&](const auto& g) {
              if constexpr (std::is_same_v<std::remove_pointer_t<decltype(g.value)>, F>) {
                for (size_t i = 0; i < shown.size(); ++i) {
                  if (!in_range(g, shown[i])) {
                    throw InputError(fmt::format("{}[{}] = {:g} is outside {}", g.name, i, shown[i],
                                                 describe_range(g)));
                  }
                }
                set_shown_list(g, shown, field_name);
              }
            });
          },
          help.c_str());
    } else if constexpr (NamedEnum<F>) {
      // Enums are their names in Python, as in JSON and on the command line.
      help += fmt::format(" (one of {})", enum_choices<F>());
      cls->def_property(
          attr.c_str(),
          [field_name](T& self) {
            std::string out;
            with_field(self, field_name, [&](const auto& g) {
              if constexpr (std::is_same_v<std::remove_pointer_t<decltype(g.value)>, F>) {
                out = std::string(enum_name(*g.value));
              }
            });
            return out;
          },
          [field_name](T& self, const std::string& v) {
            with_field(self, field_name, [&](const auto& g) {
              if constexpr (std::is_same_v<std::remove_pointer_t<decltype(g.value)>, F>) {
                *g.value = parse_enum<F>(v);
              }
            });
          },
          help.c_str());
    } else {
      cls->def_property(
          attr.c_str(),
          [field_name](T& self) {
            F out{};
            with_field(self, field_name, [&](const auto& g) {
              if constexpr (std::is_same_v<std::remove_pointer_t<decltype(g.value)>, F>) {
                if constexpr (std::is_arithmetic_v<F> && !std::is_same_v<F, bool>) {
                  out = static_cast<F>(*g.value * g.to_display);
                } else {
                  out = *g.value;
                }
              }
            });
            return out;
          },
          [field_name](T& self, const F& v) {
            with_field(self, field_name, [&](const auto& g) {
              if constexpr (std::is_same_v<std::remove_pointer_t<decltype(g.value)>, F>) {
                if constexpr (std::is_arithmetic_v<F> && !std::is_same_v<F, bool>) {
                  if (!in_range(g, static_cast<double>(v))) {
                    throw InputError(fmt::format("{} = {:g} is outside {}", g.name, static_cast<double>(v),
                                                 describe_range(g)));
                  }
                  *g.value = static_cast<F>(v * g.from_display);
                } else {
                  *g.value = v;
                }
              }
            });
          },
          help.c_str());
    }
  }
};
}  // namespace options_detail

/// Sets the fields named by `kwargs` (keyword arguments or any dict) on
/// `options` through their bound properties (so each value is converted and
/// range-checked as on assignment). @throws TypeError for a name that is no
/// field, listing the fields.
/// `extra`: names of properties the caller bound besides the schema's (per-call
/// values such as a warm start).
template <class T>
void set_from_kwargs(T& options, const py::dict& kwargs, const std::vector<std::string>& extra) {
  if (kwargs.empty()) return;  // simulate() passes none most of the time
  py::object self = py::cast(&options, py::return_value_policy::reference);
  std::string known;
  options_detail::NameLister lister{&known};
  T probe;
  probe.Serialize(&lister);
  for (const std::string& e : extra) known += fmt::format(", {}", e);
  const std::string padded = fmt::format(", {}, ", known);
  for (const auto& [key, value] : kwargs) {
    const std::string k = py::str(key);
    if (k.empty() || padded.find(fmt::format(", {}, ", k)) == std::string::npos) {
      throw py::type_error(fmt::format("{}: unknown option '{}' (known: {})",
                                       py::str(self.get_type().attr("__name__")).cast<std::string>(), k, known));
    }
    self.attr(k.c_str()) = value;
  }
}

/// `obj` as options of type T: None gives `defaults`, an object of the bound
/// class a copy, a dict its fields set on `defaults`; then `overrides` (keyword
/// arguments) on top. Not validated (the caller's Validate() names the struct).
/// @throws TypeError for anything else or an unknown field.
template <class T>
T options_from(py::handle obj, const py::dict& overrides, T defaults, const char* what) {
  T out = std::move(defaults);
  if (py::isinstance<T>(obj)) {
    out = obj.cast<T>();
  } else if (py::isinstance<py::dict>(obj)) {
    set_from_kwargs(out, obj.cast<py::dict>());
  } else if (!obj.is_none()) {
    throw py::type_error(fmt::format("{} must be a {}, a dict of its fields or None, not {}", what,
                                     py::str(py::type::of<T>().attr("__name__")).cast<std::string>(),
                                     py::str(py::type::handle_of(obj).attr("__name__")).cast<std::string>()));
  }
  set_from_kwargs(out, overrides);
  return out;
}

/// `extra_keywords`: properties the caller adds to the class that the
/// constructor accepts too (not part of the schema: no JSON, no CLI flag).
template <SerializableOptions T>
py::class_<T> bind_options(py::module_& m, const char* name, const char* doc,
                           std::vector<std::string> extra_keywords = {}) {
  // The class doc lists the fields.
  std::string full = std::string(doc) + "\n\nFields (keyword arguments of the constructor):\n";
  options_detail::FieldLister lister{&full};
  T probe;
  probe.Serialize(&lister);

  py::class_<T> cls(m, name, full.c_str());
  cls.def(py::init([extra_keywords](py::kwargs kwargs) {
    T options;
    set_from_kwargs(options, kwargs, extra_keywords);
    return options;
  }));
  options_detail::PropertyBinder<T> binder{&cls};
  probe.Serialize(&binder);
  cls.def("to_dict", [](const T& self) { return json_to_py(options_to_json(self)); },
          "The options as a dict (the JSON schema of files and the CLI).");
  cls.def_static("from_dict", [name](const py::dict& d) {
    T options;
    const std::string text = py::module_::import("json").attr("dumps")(d).cast<std::string>();
    options_from_json(nlohmann::json::parse(text), &options, name);
    return options;
  }, py::arg("d"), "Options from a dict; unknown keys and out-of-range values raise ValueError.");
  cls.def("__repr__", [name](const T& self) {
    std::string s = std::string(name) + "(";
    bool first = true;
    const nlohmann::json j = options_to_json(self);
    for (auto it = j.begin(); it != j.end(); ++it) {
      const std::string& k = it.key();
      const nlohmann::json& v = it.value();
      s += fmt::format("{}{}={}", first ? "" : ", ", options_detail::python_name(k),
                       std::string(py::str(py::repr(json_to_py(v)))));
      first = false;
    }
    return s + ")";
  });
  return cls;
}

}  // namespace aerolpv::python

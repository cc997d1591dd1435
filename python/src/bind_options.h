// Python classes for Options structs that describe their fields with
// Serialize (core/options_schema.h): keyword construction that rejects
// unknown names, one property per field (doc with unit and range), range
// validation on every assignment, repr, and to_dict/from_dict through the
// same JSON schema as the CLI and files (core/options_json.h). Nested Options
// are properties returning the nested object (by reference).
#pragma once

#include <string>
#include <type_traits>

#include <fmt/format.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "aerolpv/core/options_schema.h"
#include "aerolpv/core/options_json.h"
#include "bind_common.h"

namespace aerolpv::python {

namespace py = pybind11;

namespace options_detail {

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
    if constexpr (std::is_arithmetic_v<F> && !std::is_same_v<F, bool>) extra = " " + describe_range(f);
    *out += fmt::format("  {}: {}{}\n", f.name, f.doc, extra);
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
    std::string help(f.doc);
    if constexpr (std::is_arithmetic_v<F> && !std::is_same_v<F, bool>) help += " " + describe_range(f);
    if constexpr (SerializableOptions<F>) {
      cls->def_property(
          field_name.c_str(),
          py::cpp_function(
              [field_name](T& self) -> F& {
                F* out = nullptr;
                with_field(self, field_name, [&](const auto& g) {
                  if constexpr (std::is_same_v<std::remove_pointer_t<decltype(g.value)>, F>) out = g.value;
                });
                return *out;
              },
              py::return_value_policy::reference_internal),
          [field_name](T& self, const F& v) {
            with_field(self, field_name, [&](const auto& g) {
              if constexpr (std::is_same_v<std::remove_pointer_t<decltype(g.value)>, F>) *g.value = v;
            });
          },
          help.c_str());
    } else if constexpr (NamedEnum<F>) {
      // Enums are their names in Python, as in JSON and on the command line.
      help += fmt::format(" (one of {})", enum_choices<F>());
      cls->def_property(
          field_name.c_str(),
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
          field_name.c_str(),
          [field_name](T& self) {
            F out{};
            with_field(self, field_name, [&](const auto& g) {
              if constexpr (std::is_same_v<std::remove_pointer_t<decltype(g.value)>, F>) out = *g.value;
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
                }
                *g.value = v;
              }
            });
          },
          help.c_str());
    }
  }
};
}  // namespace options_detail

/// Sets the fields named by `kwargs` on `options` through their bound
/// properties (so each value is converted and range-checked as on
/// assignment). @throws TypeError for a name that is no field.
template <class T>
void set_from_kwargs(T& options, const py::kwargs& kwargs) {
  py::object self = py::cast(&options, py::return_value_policy::reference);
  for (const auto& [key, value] : kwargs) {
    const std::string k = py::str(key);
    if (!py::hasattr(self, k.c_str())) {
      throw py::type_error(fmt::format("{}: unknown option '{}'", py::str(self.get_type().attr("__name__")).cast<std::string>(), k));
    }
    self.attr(k.c_str()) = value;
  }
}

template <SerializableOptions T>
py::class_<T> bind_options(py::module_& m, const char* name, const char* doc) {
  // The class doc lists the fields.
  std::string full = std::string(doc) + "\n\nFields (keyword arguments of the constructor):\n";
  options_detail::FieldLister lister{&full};
  T probe;
  probe.Serialize(&lister);

  py::class_<T> cls(m, name, full.c_str());
  cls.def(py::init([](py::kwargs kwargs) {
    T options;
    set_from_kwargs(options, kwargs);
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
      s += (first ? "" : ", ") + k + "=" + std::string(py::str(py::repr(json_to_py(v))));
      first = false;
    }
    return s + ")";
  });
  return cls;
}

}  // namespace aerolpv::python

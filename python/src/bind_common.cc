// SPDX-License-Identifier: Apache-2.0
// Checked conversions between Python objects and the C++ types, the
// exception classes, and json -> Python.

#include "bind_common.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "aerolpv/core/error.h"

namespace aerolpv::python {

namespace {

std::string shape_of(const py::array& a) {
  std::ostringstream s;
  s << "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) {
    s << a.shape(i);
    if (a.ndim() == 1 || i + 1 < a.ndim()) s << (i + 1 < a.ndim() ? ", " : ",");
  }
  s << ")";
  return s.str();
}

std::string type_name(py::handle obj) {
  return py::str(py::type::handle_of(obj).attr("__name__")).cast<std::string>();
}

// The Python exception types (owned by the module; set once by bind_errors).
PyObject* g_error = nullptr;
PyObject* g_input_error = nullptr;
PyObject* g_data_error = nullptr;
PyObject* g_output_error = nullptr;

}  // namespace

py::array_t<double, py::array::c_style | py::array::forcecast> to_array(py::handle obj,
                                                                        const char* name) {
  using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
  if (obj.is_none()) throw InputError(fmt::format("{} is None; expected numbers", name));
  if (py::isinstance<py::str>(obj) || py::isinstance<py::bytes>(obj)) {
    throw InputError(fmt::format("{} is a string; expected numbers", name));
  }
  Array a = Array::ensure(obj);
  if (!a) {
    throw InputError(fmt::format("{} (a {}) cannot be converted to an array of numbers", name,
                                 type_name(obj)));
  }
  return a;
}

Eigen::VectorXd to_vector(py::handle obj, const char* name, int n, const char* what) {
  const auto a = to_array(obj, name);
  const std::string expected =
      n >= 0 ? fmt::format("shape ({},){}{}", n, *what ? " " : "", what) : "a 1-D array";
  if (a.ndim() != 1 || (n >= 0 && a.shape(0) != n) || a.shape(0) < 1) {
    throw InputError(fmt::format("{} must have {}, got shape {}", name, expected, shape_of(a)));
  }
  Eigen::VectorXd v(a.shape(0));
  const double* data = a.data();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    if (!std::isfinite(data[i])) {
      throw InputError(fmt::format("{}[{}] = {} is not a finite number", name, i, data[i]));
    }
    v(i) = data[i];
  }
  return v;
}

namespace {

/// A fixed-size vector: a fast path for a contiguous float64 numpy array of
/// the right size (no copy of the Python object, no heap allocation), else the
/// general checked conversion.
template <int N>
Eigen::Matrix<double, N, 1> to_fixed(py::handle obj, const char* name, const char* what) {
  using Plain = py::array_t<double, py::array::c_style>;
  if (py::isinstance<Plain>(obj)) {
    const auto a = py::reinterpret_borrow<Plain>(obj);
    if (a.ndim() == 1 && a.shape(0) == N) {
      Eigen::Matrix<double, N, 1> v;
      const double* d = a.data();
      for (int i = 0; i < N; ++i) {
        if (!std::isfinite(d[i])) {
          throw InputError(fmt::format("{}[{}] = {} is not a finite number", name, i, d[i]));
        }
        v(i) = d[i];
      }
      return v;
    }
  }
  return to_vector(obj, name, N, what);
}

}  // namespace

StateVectord to_state(py::handle obj, const char* name) {
  const StateVectord v = to_fixed<kNumStates>(obj, name, "[alpha rad, q rad/s, V m/s, theta rad, h m]");
  if (!(v(StateIndex::kSpeed) > 0.0)) {
    throw InputError(fmt::format("{}[2] (speed) = {} m/s must be positive", name,
                                 v(StateIndex::kSpeed)));
  }
  return v;
}

InputVectord to_input(py::handle obj, const char* name) {
  return to_fixed<kNumInputs>(obj, name, "[elevator rad, stabilizer rad, thrust N per engine]");
}

py::array_t<double> to_numpy(const double* data, int n) {
  py::array_t<double> out(n);
  std::copy(data, data + n, out.mutable_data());
  return out;
}

py::array_t<double> to_numpy(const Eigen::Ref<const Eigen::MatrixXd>& m) {
  py::array_t<double> out({static_cast<py::ssize_t>(m.rows()), static_cast<py::ssize_t>(m.cols())});
  double* o = out.mutable_data();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) o[r * m.cols() + c] = m(r, c);
  }
  return out;
}

Eigen::MatrixXd to_matrix(py::handle obj, const char* name, int rows, int cols) {
  const auto a = to_array(obj, name);
  if (a.ndim() != 2 || a.shape(0) != rows || a.shape(1) != cols) {
    throw InputError(
        fmt::format("{} must have shape ({}, {}), got shape {}", name, rows, cols, shape_of(a)));
  }
  Eigen::MatrixXd m(rows, cols);
  const double* data = a.data();
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) {
      const double v = data[i * cols + j];
      if (!std::isfinite(v)) {
        throw InputError(fmt::format("{}[{}, {}] = {} is not a finite number", name, i, j, v));
      }
      m(i, j) = v;
    }
  }
  return m;
}

std::vector<double> to_axis(py::handle obj, const char* name) {
  // A scalar is a one-point axis.
  if (py::isinstance<py::float_>(obj) || py::isinstance<py::int_>(obj)) {
    return {finite(name, obj.cast<double>())};
  }
  auto a = to_array(obj, name);
  if (a.ndim() == 0) return {finite(name, *a.data())};
  const Eigen::VectorXd v = to_vector(obj, name);
  std::vector<double> out(v.data(), v.data() + v.size());
  for (std::size_t i = 1; i < out.size(); ++i) {
    if (!(out[i] > out[i - 1])) {
      throw InputError(fmt::format("{} must be strictly increasing, but {}[{}] = {} <= {}[{}] = {}",
                                   name, name, i, out[i], name, i - 1, out[i - 1]));
    }
  }
  return out;
}

AeroOptions to_aero(py::handle obj) {
  if (obj.is_none()) return AeroOptions{};
  if (py::isinstance<py::str>(obj)) {
    AeroOptions o;
    o.model = parse_aero_model_kind(obj.cast<std::string>());
    return o;
  }
  try {
    return obj.cast<AeroOptions>();
  } catch (const py::cast_error&) {
    throw InputError(fmt::format(
        "aero must be 'reduced', 'complete' or an aerolpv.AeroOptions, got a {}", type_name(obj)));
  }
}

double finite(const char* name, double value) {
  if (!std::isfinite(value)) throw InputError(fmt::format("{} = {} is not a finite number", name, value));
  return value;
}

py::object json_to_py(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(j.get<long long>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(j.get<unsigned long long>());
    case nlohmann::json::value_t::number_float:
      return py::float_(j.get<double>());
    case nlohmann::json::value_t::string:
      return py::str(j.get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list out;
      for (const auto& e : j) out.append(json_to_py(e));
      return out;
    }
    case nlohmann::json::value_t::object: {
      py::dict out;
      for (auto it = j.begin(); it != j.end(); ++it) out[py::str(it.key())] = json_to_py(it.value());
      return out;
    }
    default:
      return py::none();
  }
}

void bind_errors(py::module_& m) {
  // aerolpv.Error (RuntimeError) is the base of everything aerolpv raises on
  // purpose; InputError is also a ValueError and OutputError an OSError, so
  // `except ValueError` catches bad arguments as a Python user expects. The
  // exception objects live as long as the interpreter (never destroyed after
  // it finalises), hence the intentional `new`.
  auto* error = new py::exception<Error>(m, "Error", PyExc_RuntimeError);
  error->doc() = "Base class of the errors aerolpv raises on purpose (a RuntimeError).";
  auto* input_error = new py::exception<InputError>(
      m, "InputError", py::make_tuple(*error, py::handle(PyExc_ValueError)));
  input_error->doc() =
      "An argument is out of range, of the wrong shape, not finite or an unknown name "
      "(aerolpv::InputError; also a ValueError).";
  auto* data_error = new py::exception<DataError>(m, "DataError", *error);
  data_error->doc() =
      "A data file is missing or malformed (aerolpv::DataError; a RuntimeError). The message "
      "names the file and the line or field.";
  auto* output_error = new py::exception<OutputError>(
      m, "OutputError", py::make_tuple(*error, py::handle(PyExc_OSError)));
  output_error->doc() =
      "An output file could not be written (aerolpv::OutputError; also an OSError).";
  g_error = error->ptr();
  g_input_error = input_error->ptr();
  g_data_error = data_error->ptr();
  g_output_error = output_error->ptr();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(g_input_error, e.what());
    } catch (const DataError& e) {
      PyErr_SetString(g_data_error, e.what());
    } catch (const OutputError& e) {
      PyErr_SetString(g_output_error, e.what());
    } catch (const Error& e) {
      PyErr_SetString(g_error, e.what());
    }
  });
}

}  // namespace aerolpv::python

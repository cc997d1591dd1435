// SPDX-License-Identifier: Apache-2.0
/// @file
/// Helpers shared by the `aerolpv._core` bindings: checked conversion of
/// Python objects (numpy arrays, lists, names) to the C++ types, with an
/// `aerolpv::InputError` (Python `aerolpv.InputError`, a ValueError) that
/// names the argument, the expected shape and units and what was given;
/// conversion of nlohmann::json to Python objects (the `to_dict()` of every
/// result); and the declarations of the per-area binding functions.
///
/// Units at the Python boundary: arrays are SI in index order (state
/// `[alpha rad, q rad/s, V m/s, theta rad, h m]`, input `[elevator rad,
/// stabilizer rad, thrust N per engine]`, as in the C++), scalar arguments
/// carry their unit in the name and angles are in degrees (`alpha_deg`,
/// `gamma_deg`), as on the command line.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "aerolpv/aero/aero_options.h"
#include "aerolpv/model/aircraft.h"
#include "aerolpv/model/state.h"

namespace aerolpv::python {

namespace py = pybind11;

/// A C-contiguous float64 copy (or view) of `obj`.
/// @throws InputError naming `name` if `obj` is not convertible to numbers.
py::array_t<double, py::array::c_style | py::array::forcecast> to_array(py::handle obj,
                                                                        const char* name);

/// A 1-D array of `n` finite numbers (n < 0: any length >= 1).
/// `what` describes the components (e.g. "[alpha rad, q rad/s, ...]").
Eigen::VectorXd to_vector(py::handle obj, const char* name, int n = -1, const char* what = "");

/// The state vector `[alpha rad, q rad/s, V m/s, theta rad, h m]`, finite, V > 0.
StateVectord to_state(py::handle obj, const char* name = "x");

/// The input vector `[elevator rad, stabilizer rad, thrust N]`, finite.
InputVectord to_input(py::handle obj, const char* name = "u");

/// A new 1-D numpy array with a copy of `data[0..n)`.
py::array_t<double> to_numpy(const double* data, int n);

/// A new C-ordered 2-D numpy array with a copy of `m`.
py::array_t<double> to_numpy(const Eigen::Ref<const Eigen::MatrixXd>& m);

/// A `rows x cols` matrix of finite numbers.
Eigen::MatrixXd to_matrix(py::handle obj, const char* name, int rows, int cols);

/// A strictly increasing 1-D axis of finite numbers (at least one).
std::vector<double> to_axis(py::handle obj, const char* name);

/// `None` (the default), a name (`"reduced"`, `"complete"`) or an AeroOptions.
AeroOptions to_aero(py::handle obj);

/// Requires a finite scalar; returns it.
double finite(const char* name, double value);

/// nlohmann::json to dict / list / float / int / bool / str / None.
py::object json_to_py(const nlohmann::json& j);

/// A C++ report string (or to_json) as a Python dict.
inline py::dict json_to_dict(const nlohmann::json& j) { return json_to_py(j); }

/// The aircraft as held by Python: shared and immutable.
using AircraftPtr = std::shared_ptr<const Aircraft>;

// Per-area binding functions (one file each, like the C++ areas).
void bind_errors(py::module_& m);
void bind_aircraft(py::module_& m);
void bind_lpv(py::module_& m);
void bind_control_study(py::module_& m);
void bind_trim(py::module_& m);
void bind_linear(py::module_& m);
void bind_sim(py::module_& m);
void bind_qlpv(py::module_& m);
void bind_io(py::module_& m);

}  // namespace aerolpv::python

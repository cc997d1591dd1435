// SPDX-License-Identifier: Apache-2.0
/// @file
/// Numpy views of gridded data: per-point arrays stored with the flat index
/// `p = i + n_alpha (j + n_speed k)` (alpha fastest, as in
/// qlpv/scheduling_grid.h) become arrays of shape `(n_alpha, n_speed,
/// n_altitude, ...)`, the JSON export's nesting. Also the parser of the
/// make_model options given from Python (a ModelFactoryOptions, a dict or keywords).
#pragma once

#include <vector>

#include "aerolpv/core/units.h"
#include "aerolpv/qlpv/model_factory.h"
#include "bind_common.h"

namespace aerolpv::python {

/// `(na, nv, nh, rows[, cols])` array of per-point Eigen matrices / vectors.
template <class M>
py::array_t<double> grid_array(size_t na, size_t nv, size_t nh, const std::vector<M>& v) {
  const auto rows = static_cast<py::ssize_t>(M::RowsAtCompileTime);
  const auto cols = static_cast<py::ssize_t>(M::ColsAtCompileTime);
  std::vector<py::ssize_t> shape = {static_cast<py::ssize_t>(na), static_cast<py::ssize_t>(nv),
                                    static_cast<py::ssize_t>(nh), rows};
  if (cols != 1) shape.push_back(cols);
  py::array_t<double> out(shape);
  double* d = out.mutable_data();
  for (size_t i = 0; i < na; ++i) {
    for (size_t j = 0; j < nv; ++j) {
      for (size_t k = 0; k < nh; ++k) {
        const M& m = v.at(i + na * (j + nv * k));
        double* o = d + ((i * nv + j) * nh + k) * static_cast<size_t>(rows * cols);
        for (py::ssize_t r = 0; r < rows; ++r) {
          for (py::ssize_t c = 0; c < cols; ++c) o[r * cols + c] = m(r, c);
        }
      }
    }
  }
  return out;
}

/// `(na, nv, nh)` array of per-point scalars.
template <class T, class V>
py::array_t<T> grid_scalars(size_t na, size_t nv, size_t nh, const V& v) {
  py::array_t<T> out({static_cast<py::ssize_t>(na), static_cast<py::ssize_t>(nv), static_cast<py::ssize_t>(nh)});
  T* d = out.mutable_data();
  for (size_t i = 0; i < na; ++i) {
    for (size_t j = 0; j < nv; ++j) {
      for (size_t k = 0; k < nh; ++k) d[(i * nv + j) * nh + k] = static_cast<T>(v.at(i + na * (j + nv * k)));
    }
  }
  return out;
}

/// A vector in degrees from radians.
inline Eigen::VectorXd degrees(const std::vector<double>& rad) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(rad.size()));
  for (size_t i = 0; i < rad.size(); ++i) out(static_cast<Eigen::Index>(i)) = rad[i] * units::kRadToDeg;
  return out;
}

inline Eigen::VectorXd as_vector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

/// make_model options from Python: `options` a ModelFactoryOptions, a dict of
/// its fields or None (then `defaults`), with `overrides` (keyword arguments)
/// set on top; validated. @throws TypeError for an unknown field (listing
/// them), InputError for a bad value (naming it).
ModelFactoryOptions model_options_from(py::handle options, const py::dict& overrides,
                                       const ModelFactoryOptions& defaults);

}  // namespace aerolpv::python

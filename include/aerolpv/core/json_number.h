// SPDX-License-Identifier: Apache-2.0
/// @file
/// Numbers in JSON output: a finite double is a number, NaN or infinity is
/// null, so that a non-finite value is never printed as if it were a result
/// (nlohmann::json would dump it as null anyway; being explicit keeps the
/// in-memory document equal to the parsed one). Eigen matrices and vectors
/// become arrays (of rows) of such numbers. Every to_json() uses these.
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace aerolpv {

/// `v` as a JSON number, or null if it is NaN or infinite.
inline nlohmann::json json_number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

/// An Eigen matrix as a JSON array of rows of json_number.
template <class Derived>
nlohmann::json json_matrix(const Eigen::DenseBase<Derived>& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(json_number(m(i, j)));
    rows.push_back(row);
  }
  return rows;
}

/// An Eigen vector as a JSON array of json_number.
template <class Derived>
nlohmann::json json_vector(const Eigen::DenseBase<Derived>& v) {
  nlohmann::json out = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(json_number(v(i)));
  return out;
}

}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/sdp/lmi_problem.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "aerolpv/core/error.h"

namespace aerolpv::sdp {

AffineMatrix SymmetricVariable::expr() const {
  AffineMatrix e(size, size);
  int k = first_index;
  for (int j = 0; j < size; ++j) {
    for (int i = j; i < size; ++i, ++k) {
      Eigen::MatrixXd unit = Eigen::MatrixXd::Zero(size, size);
      unit(i, j) = 1.0;
      unit(j, i) = 1.0;
      e.add_term(k, unit);
    }
  }
  return e;
}

Eigen::MatrixXd SymmetricVariable::value(const Eigen::VectorXd& x) const {
  Eigen::MatrixXd v(size, size);
  int k = first_index;
  for (int j = 0; j < size; ++j) {
    for (int i = j; i < size; ++i, ++k) {
      v(i, j) = x(k);
      v(j, i) = x(k);
    }
  }
  return v;
}

AffineMatrix MatrixVariable::expr() const {
  AffineMatrix e(rows, cols);
  int k = first_index;
  for (int j = 0; j < cols; ++j) {
    for (int i = 0; i < rows; ++i, ++k) {
      Eigen::MatrixXd unit = Eigen::MatrixXd::Zero(rows, cols);
      unit(i, j) = 1.0;
      e.add_term(k, unit);
    }
  }
  return e;
}

Eigen::MatrixXd MatrixVariable::value(const Eigen::VectorXd& x) const {
  Eigen::MatrixXd v(rows, cols);
  int k = first_index;
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i, ++k) v(i, j) = x(k);
  return v;
}

int LmiProblem::add_scalar(std::string name) {
  variable_names_.push_back(std::move(name));
  return num_variables() - 1;
}

SymmetricVariable LmiProblem::add_symmetric(std::string name, int size) {
  if (size <= 0) throw InputError(fmt::format("symmetric variable '{}': size {} must be positive", name, size));
  SymmetricVariable v{name, size, num_variables()};
  for (int j = 0; j < size; ++j)
    for (int i = j; i < size; ++i) variable_names_.push_back(fmt::format("{}({},{})", name, i + 1, j + 1));
  return v;
}

MatrixVariable LmiProblem::add_matrix(std::string name, int rows, int cols) {
  if (rows <= 0 || cols <= 0) {
    throw InputError(fmt::format("matrix variable '{}': size {}x{} must be positive", name, rows, cols));
  }
  MatrixVariable v{name, rows, cols, num_variables()};
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) variable_names_.push_back(fmt::format("{}({},{})", name, i + 1, j + 1));
  return v;
}

namespace {
// Empty if every entry of `m` is finite and `m` equals its transpose to 1e-9
// relative to its largest entry; else what is wrong, with the entry.
std::string finite_symmetric_problem(const Eigen::MatrixXd& m) {
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      if (!std::isfinite(m(i, j))) return fmt::format("entry ({}, {}) is {}; every entry must be finite", i + 1, j + 1, m(i, j));
  const double scale = std::max(1.0, m.cwiseAbs().maxCoeff());
  for (Eigen::Index j = 0; j < m.cols(); ++j) {
    for (Eigen::Index i = j + 1; i < m.rows(); ++i) {
      if (std::abs(m(i, j) - m(j, i)) > 1e-9 * scale) {
        return fmt::format("it is not symmetric: entry ({}, {}) = {} but ({}, {}) = {} (allowed difference "
                           "1e-9 * max(1, largest |entry|) = {:.3g})", i + 1, j + 1, m(i, j), j + 1, i + 1,
                           m(j, i), 1e-9 * scale);
      }
    }
  }
  return {};
}
}  // namespace

void LmiProblem::add_lmi(std::string name, const AffineMatrix& F, double margin) {
  if (F.rows() != F.cols() || F.rows() == 0) {
    throw InputError(fmt::format("LMI '{}': the matrix is {}x{}, it must be square and non-empty",
                                 name, F.rows(), F.cols()));
  }
  if (!std::isfinite(margin) || margin < 0.0) {
    throw InputError(fmt::format("LMI '{}': margin = {} must be finite and >= 0", name, margin));
  }
  if (const std::string bad = finite_symmetric_problem(F.constant()); !bad.empty()) {
    throw InputError(fmt::format("LMI '{}': the constant term: {}", name, bad));
  }
  AffineMatrix sym(Eigen::MatrixXd(0.5 * (F.constant() + F.constant().transpose())));
  for (const auto& [var, coeff] : F.terms()) {
    if (var < 0 || var >= num_variables()) {
      throw InputError(fmt::format("LMI '{}': variable index {} is not one of the {} variables", name,
                                   var, num_variables()));
    }
    if (const std::string bad = finite_symmetric_problem(coeff); !bad.empty()) {
      throw InputError(fmt::format("LMI '{}': the coefficient of {}: {}", name, variable_names_[var], bad));
    }
    if (coeff.cwiseAbs().maxCoeff() > 0.0) sym.add_term(var, 0.5 * (coeff + coeff.transpose()));
  }
  lmis_.push_back(Lmi{std::move(name), std::move(sym), margin});
}

void LmiProblem::set_objective(Eigen::VectorXd c) {
  if (!c.allFinite()) throw InputError("LMI problem: the objective has a non-finite coefficient");
  if (c.size() > num_variables()) {
    throw InputError(fmt::format("LMI problem: objective has {} coefficients for {} variables",
                                 c.size(), num_variables()));
  }
  c_ = std::move(c);
}

void LmiProblem::set_objective_coefficient(int variable, double coefficient) {
  if (variable < 0 || variable >= num_variables()) {
    throw InputError(fmt::format("LMI problem: objective variable {} is not one of the {} variables",
                                 variable, num_variables()));
  }
  if (!std::isfinite(coefficient)) throw InputError("LMI problem: non-finite objective coefficient");
  if (c_.size() < num_variables()) c_.conservativeResizeLike(Eigen::VectorXd::Zero(num_variables()));
  c_(variable) = coefficient;
}

Eigen::VectorXd LmiProblem::objective() const {
  Eigen::VectorXd c = Eigen::VectorXd::Zero(num_variables());
  c.head(c_.size()) = c_;
  return c;
}

std::vector<Eigen::MatrixXd> LmiProblem::evaluate(const Eigen::VectorXd& x) const {
  std::vector<Eigen::MatrixXd> values;
  values.reserve(lmis_.size());
  for (const auto& lmi : lmis_) {
    Eigen::MatrixXd v = lmi.F.evaluate(x);
    v.diagonal().array() += lmi.margin;
    values.push_back(std::move(v));
  }
  return values;
}

}  // namespace aerolpv::sdp

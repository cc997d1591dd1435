// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/sdp/affine_matrix.h"

#include <algorithm>

#include <fmt/format.h>

#include "aerolpv/core/error.h"

namespace aerolpv::sdp {

AffineMatrix::AffineMatrix(int rows, int cols) : constant_(Eigen::MatrixXd::Zero(rows, cols)) {}

AffineMatrix::AffineMatrix(Eigen::MatrixXd constant) : constant_(std::move(constant)) {}

void AffineMatrix::add_term(int variable, const Eigen::MatrixXd& coefficient) {
  if (coefficient.rows() != rows() || coefficient.cols() != cols()) {
    throw InputError(fmt::format("affine matrix: term of variable {} is {}x{}, expected {}x{}",
                                 variable, coefficient.rows(), coefficient.cols(), rows(), cols()));
  }
  auto it = std::lower_bound(terms_.begin(), terms_.end(), variable,
                             [](const Term& t, int v) { return t.first < v; });
  if (it != terms_.end() && it->first == variable) {
    it->second += coefficient;
  } else {
    terms_.insert(it, Term{variable, coefficient});
  }
}

Eigen::MatrixXd AffineMatrix::evaluate(const Eigen::VectorXd& x) const {
  Eigen::MatrixXd value = constant_;
  for (const auto& [var, coeff] : terms_) {
    if (var >= x.size()) {
      throw InputError(fmt::format("affine matrix: variable {} but x has only {} entries", var,
                                   x.size()));
    }
    value += x(var) * coeff;
  }
  return value;
}

AffineMatrix AffineMatrix::transpose() const {
  AffineMatrix t(Eigen::MatrixXd(constant_.transpose()));
  t.terms_.reserve(terms_.size());
  for (const auto& [var, coeff] : terms_) t.terms_.emplace_back(var, coeff.transpose());
  return t;
}

AffineMatrix AffineMatrix::plus_transpose() const {
  if (rows() != cols()) {
    throw InputError(fmt::format("affine matrix: F + F' needs a square F, not {}x{}", rows(),
                                 cols()));
  }
  AffineMatrix s(Eigen::MatrixXd(constant_ + constant_.transpose()));
  s.terms_.reserve(terms_.size());
  for (const auto& [var, coeff] : terms_) s.terms_.emplace_back(var, coeff + coeff.transpose());
  return s;
}

void AffineMatrix::check_same_size(const AffineMatrix& other, std::string_view op) const {
  if (other.rows() != rows() || other.cols() != cols()) {
    throw InputError(fmt::format("affine matrix: {} of a {}x{} and a {}x{} expression", op, rows(),
                                 cols(), other.rows(), other.cols()));
  }
}

AffineMatrix& AffineMatrix::operator+=(const AffineMatrix& other) {
  check_same_size(other, "sum");
  constant_ += other.constant_;
  for (const auto& [var, coeff] : other.terms_) add_term(var, coeff);
  return *this;
}

AffineMatrix& AffineMatrix::operator-=(const AffineMatrix& other) {
  check_same_size(other, "difference");
  constant_ -= other.constant_;
  for (const auto& [var, coeff] : other.terms_) add_term(var, -coeff);
  return *this;
}

AffineMatrix& AffineMatrix::operator*=(double scale) {
  constant_ *= scale;
  for (auto& term : terms_) term.second *= scale;
  return *this;
}

AffineMatrix operator+(AffineMatrix a, const Eigen::MatrixXd& c) {
  a.check_same_size(AffineMatrix(c), "sum");
  a.constant_ += c;
  return a;
}

AffineMatrix operator-(AffineMatrix a, const Eigen::MatrixXd& c) {
  a.check_same_size(AffineMatrix(c), "difference");
  a.constant_ -= c;
  return a;
}

AffineMatrix operator*(const Eigen::MatrixXd& left, const AffineMatrix& a) {
  if (left.cols() != a.rows()) {
    throw InputError(fmt::format("affine matrix: product of a {}x{} constant and a {}x{} expression",
                                 left.rows(), left.cols(), a.rows(), a.cols()));
  }
  AffineMatrix p(Eigen::MatrixXd(left * a.constant_));
  p.terms_.reserve(a.terms_.size());
  for (const auto& [var, coeff] : a.terms_) p.terms_.emplace_back(var, left * coeff);
  return p;
}

AffineMatrix operator*(const AffineMatrix& a, const Eigen::MatrixXd& right) {
  if (a.cols() != right.rows()) {
    throw InputError(fmt::format("affine matrix: product of a {}x{} expression and a {}x{} constant",
                                 a.rows(), a.cols(), right.rows(), right.cols()));
  }
  AffineMatrix p(Eigen::MatrixXd(a.constant_ * right));
  p.terms_.reserve(a.terms_.size());
  for (const auto& [var, coeff] : a.terms_) p.terms_.emplace_back(var, coeff * right);
  return p;
}

BlockMatrix::BlockMatrix(std::vector<int> row_sizes, std::vector<int> col_sizes)
    : rows_(std::move(row_sizes)),
      cols_(std::move(col_sizes)),
      blocks_(rows_.size(), std::vector<AffineMatrix>(cols_.size())),
      present_(rows_.size(), std::vector<bool>(cols_.size(), false)) {}

BlockMatrix& BlockMatrix::set(int i, int j, const AffineMatrix& block) {
  if (i < 0 || j < 0 || i >= static_cast<int>(rows_.size()) ||
      j >= static_cast<int>(cols_.size())) {
    throw InputError(fmt::format("block matrix: block ({}, {}) outside a {}x{} block grid", i, j,
                                 rows_.size(), cols_.size()));
  }
  if (block.rows() != rows_[i] || block.cols() != cols_[j]) {
    throw InputError(fmt::format("block matrix: block ({}, {}) is {}x{}, its slot is {}x{}", i, j,
                                 block.rows(), block.cols(), rows_[i], cols_[j]));
  }
  blocks_[i][j] = block;
  present_[i][j] = true;
  return *this;
}

BlockMatrix& BlockMatrix::set(int i, int j, const Eigen::MatrixXd& block) {
  return set(i, j, AffineMatrix(block));
}

BlockMatrix& BlockMatrix::set_symmetric(int i, int j, const AffineMatrix& block) {
  set(i, j, block);
  if (i != j) set(j, i, block.transpose());
  return *this;
}

AffineMatrix BlockMatrix::build() const {
  std::vector<int> row_off(rows_.size() + 1, 0), col_off(cols_.size() + 1, 0);
  for (size_t i = 0; i < rows_.size(); ++i) row_off[i + 1] = row_off[i] + rows_[i];
  for (size_t j = 0; j < cols_.size(); ++j) col_off[j + 1] = col_off[j] + cols_[j];
  const int R = row_off.back(), C = col_off.back();
  // Gather the variables first so that every coefficient is allocated once.
  std::vector<int> vars;
  for (size_t i = 0; i < rows_.size(); ++i)
    for (size_t j = 0; j < cols_.size(); ++j)
      if (present_[i][j])
        for (const auto& t : blocks_[i][j].terms()) vars.push_back(t.first);
  std::sort(vars.begin(), vars.end());
  vars.erase(std::unique(vars.begin(), vars.end()), vars.end());
  std::vector<Eigen::MatrixXd> coeffs(vars.size(), Eigen::MatrixXd::Zero(R, C));
  Eigen::MatrixXd constant = Eigen::MatrixXd::Zero(R, C);
  for (size_t i = 0; i < rows_.size(); ++i) {
    for (size_t j = 0; j < cols_.size(); ++j) {
      if (!present_[i][j]) continue;
      const AffineMatrix& b = blocks_[i][j];
      constant.block(row_off[i], col_off[j], rows_[i], cols_[j]) = b.constant();
      for (const auto& [var, coeff] : b.terms()) {
        const auto k = std::lower_bound(vars.begin(), vars.end(), var) - vars.begin();
        coeffs[k].block(row_off[i], col_off[j], rows_[i], cols_[j]) = coeff;
      }
    }
  }
  AffineMatrix out(std::move(constant));
  for (size_t k = 0; k < vars.size(); ++k) out.add_term(vars[k], coeffs[k]);
  return out;
}

}  // namespace aerolpv::sdp

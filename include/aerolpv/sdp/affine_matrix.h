// SPDX-License-Identifier: Apache-2.0
/// @file
/// Matrix expressions affine in the decision variables of an SDP:
///
/// \f[ F(x) = F_0 + \sum_i x_i F_i , \f]
///
/// with dense coefficient matrices. They are the building blocks of LMIs
/// (sdp/lmi_problem.h): a symmetric or full matrix variable is an
/// AffineMatrix whose terms are unit matrices, and products with constant
/// matrices, sums, transposes and block assembly stay affine.
#pragma once

#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace aerolpv::sdp {

/// `constant + sum_k x[terms[k].first] * terms[k].second`, every coefficient
/// of size rows() x cols(). Terms are kept sorted by variable index with one
/// term per variable.
class AffineMatrix {
 public:
  using Term = std::pair<int, Eigen::MatrixXd>;

  AffineMatrix() = default;
  /// The zero expression of a given size.
  AffineMatrix(int rows, int cols);
  /// A constant expression.
  explicit AffineMatrix(Eigen::MatrixXd constant);

  int rows() const { return static_cast<int>(constant_.rows()); }
  int cols() const { return static_cast<int>(constant_.cols()); }
  const Eigen::MatrixXd& constant() const { return constant_; }
  const std::vector<Term>& terms() const { return terms_; }

  /// Adds `coefficient * x[variable]` (merged with an existing term).
  void add_term(int variable, const Eigen::MatrixXd& coefficient);
  /// The value at a point `x` of all decision variables.
  Eigen::MatrixXd evaluate(const Eigen::VectorXd& x) const;

  AffineMatrix transpose() const;
  /// `(F + F')` for square F, or F' + F written once: the symmetric part times two.
  AffineMatrix plus_transpose() const;

  AffineMatrix& operator+=(const AffineMatrix& other);
  AffineMatrix& operator-=(const AffineMatrix& other);
  AffineMatrix& operator*=(double scale);

  friend AffineMatrix operator+(AffineMatrix a, const AffineMatrix& b) { return a += b; }
  friend AffineMatrix operator-(AffineMatrix a, const AffineMatrix& b) { return a -= b; }
  friend AffineMatrix operator-(AffineMatrix a) { return a *= -1.0; }
  friend AffineMatrix operator*(double s, AffineMatrix a) { return a *= s; }
  friend AffineMatrix operator+(AffineMatrix a, const Eigen::MatrixXd& c);
  friend AffineMatrix operator-(AffineMatrix a, const Eigen::MatrixXd& c);
  /// Constant times expression, expression times constant.
  friend AffineMatrix operator*(const Eigen::MatrixXd& left, const AffineMatrix& a);
  friend AffineMatrix operator*(const AffineMatrix& a, const Eigen::MatrixXd& right);

 private:
  void check_same_size(const AffineMatrix& other, std::string_view op) const;
  Eigen::MatrixXd constant_;
  std::vector<Term> terms_;
};

/// Assembles a block matrix from a grid of blocks; empty slots are zero.
/// Row heights and column widths are taken from the blocks given (every
/// block row and column needs at least one block, or an explicit size).
class BlockMatrix {
 public:
  BlockMatrix(std::vector<int> row_sizes, std::vector<int> col_sizes);
  /// Places `block` at block position (i, j); throws InputError on a size mismatch.
  BlockMatrix& set(int i, int j, const AffineMatrix& block);
  BlockMatrix& set(int i, int j, const Eigen::MatrixXd& block);
  /// For a symmetric assembly: places `block` at (i, j) and its transpose at (j, i).
  BlockMatrix& set_symmetric(int i, int j, const AffineMatrix& block);
  AffineMatrix build() const;

 private:
  std::vector<int> rows_, cols_;
  std::vector<std::vector<AffineMatrix>> blocks_;
  std::vector<std::vector<bool>> present_;
};

}  // namespace aerolpv::sdp

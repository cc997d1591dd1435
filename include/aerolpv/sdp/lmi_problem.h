// SPDX-License-Identifier: Apache-2.0
/// @file
/// A semidefinite program written as linear matrix inequalities:
///
/// \f[ \min_x\; c^T x \quad \text{s.t.} \quad F^{(l)}(x) = F^{(l)}_0 + \sum_i x_i F^{(l)}_i \preceq -\epsilon_l I,
///     \quad l = 1..L, \f]
///
/// with named scalar, symmetric-matrix and full-matrix variables. A strict
/// LMI (`F < 0`) is imposed with a margin `epsilon_l > 0`; a non-strict one
/// with `epsilon_l = 0`. The problem is solver-independent: sdp/sdp_solver.h
/// solves it with DSDP, and sdp/sdpa_format.h writes it for any SDPA reader
/// (csdp, SDPA, ...). Model data only; solving never changes it.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "aerolpv/sdp/affine_matrix.h"

namespace aerolpv::sdp {

/// A symmetric n x n matrix variable: n(n+1)/2 scalar variables, the
/// lower triangle column by column starting at `first_index`.
struct SymmetricVariable {
  std::string name;
  int size = 0;
  int first_index = 0;
  /// The variable as an expression (unit symmetric matrices as coefficients).
  AffineMatrix expr() const;
  /// Its value at x.
  Eigen::MatrixXd value(const Eigen::VectorXd& x) const;
};

/// A full rows x cols matrix variable, column-major from `first_index`.
struct MatrixVariable {
  std::string name;
  int rows = 0;
  int cols = 0;
  int first_index = 0;
  AffineMatrix expr() const;
  Eigen::MatrixXd value(const Eigen::VectorXd& x) const;
};

/// One LMI `F(x) <= -margin I` with a name that says where it comes from
/// (for example `node 3 (rho = 1.047), rate vertex (+5)`).
struct Lmi {
  std::string name;
  AffineMatrix F;
  double margin = 0.0;
};

class LmiProblem {
 public:
  /// A scalar variable; returns its index.
  int add_scalar(std::string name);
  SymmetricVariable add_symmetric(std::string name, int size);
  MatrixVariable add_matrix(std::string name, int rows, int cols);

  /// Adds `F(x) <= -margin I`. F must be square and symmetric in every
  /// coefficient (checked to 1e-9 relative; the symmetric part is stored).
  /// Throws InputError naming the LMI otherwise.
  void add_lmi(std::string name, const AffineMatrix& F, double margin = 0.0);

  /// Minimise `sum_i c_i x_i`; `c` has one entry per variable (the vector
  /// grows with later variables, padded with zeros).
  void set_objective(Eigen::VectorXd c);
  /// Sets one objective coefficient.
  void set_objective_coefficient(int variable, double coefficient);

  int num_variables() const { return static_cast<int>(variable_names_.size()); }
  const std::vector<Lmi>& lmis() const { return lmis_; }
  /// The objective padded to num_variables().
  Eigen::VectorXd objective() const;
  const std::string& variable_name(int i) const { return variable_names_.at(i); }

  /// `F_l(x) + margin_l I` of every LMI at x (each must be <= 0 to hold).
  std::vector<Eigen::MatrixXd> evaluate(const Eigen::VectorXd& x) const;

 private:
  std::vector<std::string> variable_names_;
  std::vector<Lmi> lmis_;
  Eigen::VectorXd c_;
};

}  // namespace aerolpv::sdp

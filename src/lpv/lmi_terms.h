// SPDX-License-Identifier: Apache-2.0
// Internal: the pieces every LPV LMI is built from -- parameter-dependent
// matrix variables over a basis, and the vertices of the rate box.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "aerolpv/lpv/basis.h"
#include "aerolpv/lpv/gridded_lpv_system.h"
#include "aerolpv/sdp/lmi_problem.h"

namespace aerolpv::lpv::internal {

/// `X(rho) = sum_k f_k(rho) X_k` with symmetric X_k (one for an empty basis).
struct BasisMatrixVariable {
  std::vector<sdp::SymmetricVariable> coeffs;
  /// X(rho) for basis values `f`.
  sdp::AffineMatrix at(const Eigen::VectorXd& f) const;
  /// sum_i rate_i dX/drho_i for basis gradients `grad` (num_parameters x K).
  sdp::AffineMatrix rate(const Eigen::MatrixXd& grad, const Eigen::VectorXd& rate) const;
  Eigen::MatrixXd value(const Eigen::VectorXd& x, const Eigen::VectorXd& f) const;
  Eigen::MatrixXd rate_value(const Eigen::VectorXd& x, const Eigen::MatrixXd& grad,
                             const Eigen::VectorXd& rate) const;
  std::vector<Eigen::MatrixXd> coefficient_values(const Eigen::VectorXd& x) const;
};

BasisMatrixVariable add_basis_variable(sdp::LmiProblem& problem, const std::string& name, int size,
                                       int num_basis);

/// The basis at every node (constant basis when `basis` is empty).
std::vector<BasisEvaluation> evaluate_on_grid(const GriddedLpvSystem& system,
                                              const std::vector<BasisFunction>& basis);

/// The parameters a basis depends on (non-zero gradient at some node); each
/// must be rate-bounded (InputError naming the parameter and basis otherwise).
std::vector<int> rate_parameters(const GriddedLpvSystem& system,
                                 const std::vector<BasisFunction>& basis,
                                 const std::vector<BasisEvaluation>& evals, const std::string& what);

/// Every vertex of the rate box of `params` (full-length rate vectors, zero
/// in the other parameters); one zero vector when `params` is empty.
std::vector<Eigen::VectorXd> rate_vertices(const GriddedLpvSystem& system, const std::vector<int>& params);

/// `rho_dot = (+5)` style label of a vertex.
std::string describe_rate(const GriddedLpvSystem& system, const std::vector<int>& params,
                          const Eigen::VectorXd& rate);

/// Orthonormal basis of the null space of `M` (columns), by SVD.
Eigen::MatrixXd null_space(const Eigen::MatrixXd& M);

/// Largest eigenvalue of a symmetric matrix.
double max_eigenvalue(const Eigen::MatrixXd& M);

}  // namespace aerolpv::lpv::internal

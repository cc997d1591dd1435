// SPDX-License-Identifier: Apache-2.0
/// @file
/// Basis functions for parameter-dependent matrices,
///
/// \f[ P(\rho) = \sum_k f_k(\rho) P_k , \qquad
///     \dot P = \sum_k \sum_i \frac{\partial f_k}{\partial \rho_i} \dot\rho_i P_k , \f]
///
/// each given by its value and gradient at a parameter point (LPVTools'
/// `basis`). Built-ins: the constant, each parameter, products and powers;
/// users supply their own as callables or tables at the nodes.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "aerolpv/lpv/gridded_lpv_system.h"

namespace aerolpv::lpv {

struct BasisFunction {
  std::string name;
  /// f(rho)
  std::function<double(const Eigen::VectorXd& rho)> value;
  /// grad f(rho), one entry per scheduling parameter
  std::function<Eigen::VectorXd(const Eigen::VectorXd& rho)> gradient;
};

/// f = 1.
BasisFunction constant_basis(int num_parameters);
/// f = rho_i (`parameter` is the parameter's index in the system).
BasisFunction parameter_basis(int parameter, int num_parameters, std::string name);
/// f = a * b.
BasisFunction product(const BasisFunction& a, const BasisFunction& b);
/// f = a^k, k >= 1.
BasisFunction power(const BasisFunction& a, int k);
/// A basis function given by callables.
BasisFunction custom_basis(std::string name,
                           std::function<double(const Eigen::VectorXd&)> value,
                           std::function<Eigen::VectorXd(const Eigen::VectorXd&)> gradient);
/// A basis function given as a table: its value and gradient at every node of
/// `system` (values: one per node; gradients: num_parameters x num_nodes).
/// Evaluating it away from a node is an InputError.
BasisFunction tabulated_basis(std::string name, const GriddedLpvSystem& system,
                              std::vector<double> values, Eigen::MatrixXd gradients);

/// `[1, rho, rho^2, ..., rho^degree]` in the named parameter.
std::vector<BasisFunction> polynomial_basis(const GriddedLpvSystem& system,
                                            std::string_view parameter, int degree);

/// A basis function from its text, for files and the command line
/// (`1`, `rho`, `rho^2`, `cos(rho)`, `sin(rho)^2`, `alpha*speed`,
/// `exp(rho)`): a product (`*`) of factors, each `1`, a parameter name or
/// `cos|sin|exp(<parameter>)`, optionally raised to a positive integer power
/// `^k`. The parameter names are those of `system`. InputError names the
/// text, the offending part and what is allowed.
BasisFunction parse_basis_function(std::string_view text, const GriddedLpvSystem& system);
/// Each entry of `texts` through parse_basis_function.
std::vector<BasisFunction> parse_basis(const std::vector<std::string>& texts, const GriddedLpvSystem& system);

/// Values (K) and gradients (num_parameters x K) of a basis at a point.
struct BasisEvaluation {
  Eigen::VectorXd value;
  Eigen::MatrixXd gradient;
};
/// Evaluates and validates (finite values, gradient sizes) a basis at a point;
/// InputError names the function.
BasisEvaluation evaluate_basis(const std::vector<BasisFunction>& basis, const Eigen::VectorXd& rho);

}  // namespace aerolpv::lpv

// SPDX-License-Identifier: Apache-2.0
#include "lmi_terms.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <fmt/format.h>

#include "aerolpv/core/error.h"

namespace aerolpv::lpv::internal {

sdp::AffineMatrix BasisMatrixVariable::at(const Eigen::VectorXd& f) const {
  const int n = coeffs.front().size;
  sdp::AffineMatrix X(n, n);
  for (size_t k = 0; k < coeffs.size(); ++k) {
    if (f(k) != 0.0) X += f(k) * coeffs[k].expr();
  }
  return X;
}

sdp::AffineMatrix BasisMatrixVariable::rate(const Eigen::MatrixXd& grad, const Eigen::VectorXd& r) const {
  const int n = coeffs.front().size;
  sdp::AffineMatrix dX(n, n);
  const Eigen::VectorXd w = grad.transpose() * r;  // d f_k / dt
  for (size_t k = 0; k < coeffs.size(); ++k) {
    if (w(k) != 0.0) dX += w(k) * coeffs[k].expr();
  }
  return dX;
}

Eigen::MatrixXd BasisMatrixVariable::value(const Eigen::VectorXd& x, const Eigen::VectorXd& f) const {
  const int n = coeffs.front().size;
  Eigen::MatrixXd X = Eigen::MatrixXd::Zero(n, n);
  for (size_t k = 0; k < coeffs.size(); ++k) X += f(k) * coeffs[k].value(x);
  return X;
}

Eigen::MatrixXd BasisMatrixVariable::rate_value(const Eigen::VectorXd& x, const Eigen::MatrixXd& grad,
                                                const Eigen::VectorXd& r) const {
  return value(x, grad.transpose() * r);
}

std::vector<Eigen::MatrixXd> BasisMatrixVariable::coefficient_values(const Eigen::VectorXd& x) const {
  std::vector<Eigen::MatrixXd> v;
  for (const auto& c : coeffs) v.push_back(c.value(x));
  return v;
}

BasisMatrixVariable add_basis_variable(sdp::LmiProblem& problem, const std::string& name, int size,
                                       int num_basis) {
  BasisMatrixVariable v;
  for (int k = 0; k < std::max(1, num_basis); ++k) {
    v.coeffs.push_back(problem.add_symmetric(fmt::format("{}_{}", name, k), size));
  }
  return v;
}

std::vector<BasisEvaluation> evaluate_on_grid(const GriddedLpvSystem& system,
                                              const std::vector<BasisFunction>& basis) {
  std::vector<BasisEvaluation> evals(system.num_nodes());
  for (int k = 0; k < system.num_nodes(); ++k) {
    if (!system.active(k)) continue;
    if (basis.empty()) {
      evals[k] = {Eigen::VectorXd::Ones(1), Eigen::MatrixXd::Zero(system.num_parameters(), 1)};
    } else {
      evals[k] = evaluate_basis(basis, system.node_point(k));
    }
  }
  return evals;
}

std::vector<int> rate_parameters(const GriddedLpvSystem& system, const std::vector<BasisFunction>& basis,
                                 const std::vector<BasisEvaluation>& evals, const std::string& what) {
  std::vector<int> params;
  for (int p = 0; p < system.num_parameters(); ++p) {
    bool depends = false;
    int culprit = -1;
    for (int k = 0; k < system.num_nodes() && !depends; ++k) {
      if (!system.active(k)) continue;
      for (int b = 0; b < evals[k].gradient.cols(); ++b) {
        if (evals[k].gradient(p, b) != 0.0) {
          depends = true;
          culprit = b;
          break;
        }
      }
    }
    if (!depends) continue;
    const auto& sp = system.parameters()[p];
    if (!sp.rate_bounded()) {
      throw InputError(fmt::format(
          "{}: basis function '{}' depends on parameter '{}', whose rate bounds [{}, {}] are not "
          "finite; give the parameter rate bounds or drop the dependence", what,
          basis.empty() ? std::string("1") : basis[culprit].name, sp.name, sp.rate_min, sp.rate_max));
    }
    params.push_back(p);
  }
  return params;
}

std::vector<Eigen::VectorXd> rate_vertices(const GriddedLpvSystem& system, const std::vector<int>& params) {
  std::vector<Eigen::VectorXd> vertices;
  const int count = 1 << params.size();
  for (int mask = 0; mask < count; ++mask) {
    Eigen::VectorXd r = Eigen::VectorXd::Zero(system.num_parameters());
    for (size_t i = 0; i < params.size(); ++i) {
      const auto& sp = system.parameters()[params[i]];
      r(params[i]) = (mask >> i) & 1 ? sp.rate_max : sp.rate_min;
    }
    vertices.push_back(r);
  }
  return vertices;
}

std::string describe_rate(const GriddedLpvSystem& system, const std::vector<int>& params,
                          const Eigen::VectorXd& rate) {
  if (params.empty()) return "";
  std::string s = ", rate vertex (";
  for (size_t i = 0; i < params.size(); ++i) {
    s += fmt::format("{}d{}/dt = {:+g}", i ? ", " : "", system.parameters()[params[i]].name,
                     rate(params[i]));
  }
  return s + ")";
}

Eigen::MatrixXd null_space(const Eigen::MatrixXd& M) {
  const int n = static_cast<int>(M.cols());
  if (M.rows() == 0) return Eigen::MatrixXd::Identity(n, n);
  // Full-pivoting LU keeps the kernel basis sparse (unit vectors for the
  // columns M does not touch), which keeps the projected LMIs sparse for
  // the solver; its columns are then scaled to unit length.
  Eigen::FullPivLU<Eigen::MatrixXd> lu(M);
  lu.setThreshold(1e-12);
  Eigen::MatrixXd K = lu.kernel();
  if (lu.rank() == n) return Eigen::MatrixXd::Zero(n, 0);
  for (int j = 0; j < K.cols(); ++j) K.col(j).normalize();
  return K;
}

double max_eigenvalue(const Eigen::MatrixXd& M) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (M + M.transpose()), Eigen::EigenvaluesOnly);
  return es.eigenvalues().maxCoeff();
}

}  // namespace aerolpv::lpv::internal

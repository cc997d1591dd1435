// SPDX-License-Identifier: Apache-2.0
// Lyapunov equations, balanced realizations and ZOH discretization
// (lti/realization.h).

#include "aerolpv/lti/realization.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <fmt/format.h>
#include <unsupported/Eigen/MatrixFunctions>

#include "aerolpv/core/error.h"
#include "aerolpv/lti/hinf_norm.h"

namespace aerolpv::lti {

Eigen::MatrixXd solve_lyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q) {
  const Eigen::Index n = A.rows();
  if (A.cols() != n || Q.rows() != n || Q.cols() != n) {
    throw InputError(fmt::format("solve_lyapunov: A is {}x{} and Q {}x{}; both must be square of one size",
                                 A.rows(), A.cols(), Q.rows(), Q.cols()));
  }
  if (n == 0) return Eigen::MatrixXd(0, 0);
  // Bartels-Stewart on the complex Schur form A = U T U^H: with Y = U^H X U
  // and C = U^H Q U, T Y + Y T^H + C = 0 is solved entry by entry from the
  // bottom right, since T is upper triangular.
  Eigen::ComplexSchur<Eigen::MatrixXd> schur(A);
  const Eigen::MatrixXcd& T = schur.matrixT();
  const Eigen::MatrixXcd& U = schur.matrixU();
  const Eigen::MatrixXcd C = U.adjoint() * Q.cast<std::complex<double>>() * U;
  Eigen::MatrixXcd Y = Eigen::MatrixXcd::Zero(n, n);
  const double scale = std::max(1.0, A.cwiseAbs().maxCoeff());
  for (Eigen::Index i = n - 1; i >= 0; --i) {
    for (Eigen::Index j = n - 1; j >= 0; --j) {
      std::complex<double> rhs = -C(i, j);
      for (Eigen::Index k = i + 1; k < n; ++k) rhs -= T(i, k) * Y(k, j);
      for (Eigen::Index k = j + 1; k < n; ++k) rhs -= Y(i, k) * std::conj(T(j, k));
      const std::complex<double> d = T(i, i) + std::conj(T(j, j));
      if (std::abs(d) <= 1e-13 * scale) {
        throw InputError(fmt::format("solve_lyapunov: singular equation (eigenvalues {:.3g}{:+.3g}i and {:.3g}{:+.3g}i sum to zero)",
                                     T(i, i).real(), T(i, i).imag(), T(j, j).real(), T(j, j).imag()));
      }
      Y(i, j) = rhs / d;
    }
  }
  Eigen::MatrixXd X = (U * Y * U.adjoint()).real();
  return 0.5 * (X + X.transpose());
}

namespace {

// Upper Cholesky-like square root R with R^T R = M for a symmetric positive
// semidefinite M (eigen-decomposition, robust to tiny negative rounding).
Eigen::MatrixXd psd_square_root(const Eigen::MatrixXd& M) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(M);
  const Eigen::VectorXd d = es.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  return d.asDiagonal() * es.eigenvectors().transpose();
}

}  // namespace

BalancedRealization balanced_realization(const StateSpace& sys, std::string_view context) {
  sys.validate(context);
  const Eigen::Index n = sys.A.rows();
  BalancedRealization out;
  if (n == 0) {
    out.system = sys;
    return out;
  }
  if (!is_stable(sys)) {
    throw InputError(fmt::format("{}: a balanced realization needs a stable system (largest real part of a pole is {:.3g})",
                                 context, sys.A.eigenvalues().real().maxCoeff()));
  }
  const Eigen::MatrixXd P = solve_lyapunov(sys.A, sys.B * sys.B.transpose());
  const Eigen::MatrixXd Q = solve_lyapunov(sys.A.transpose(), sys.C.transpose() * sys.C);
  const Eigen::MatrixXd Lp = psd_square_root(P).transpose();  // P = Lp Lp^T
  const Eigen::MatrixXd Lq = psd_square_root(Q).transpose();  // Q = Lq Lq^T
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(Lq.transpose() * Lp, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::VectorXd s = svd.singularValues();
  if (s(n - 1) <= 1e-12 * s(0)) {
    throw InputError(fmt::format("{}: not minimal (Hankel singular values {:.3g} .. {:.3g})", context, s(0), s(n - 1)));
  }
  const Eigen::VectorXd s_inv_sqrt = s.cwiseSqrt().cwiseInverse();
  // T = Sigma^{-1/2} U^T Lq^T, T^{-1} = Lp V Sigma^{-1/2}
  Eigen::MatrixXd T = s_inv_sqrt.asDiagonal() * svd.matrixU().transpose() * Lq.transpose();
  Eigen::MatrixXd Ti = Lp * svd.matrixV() * s_inv_sqrt.asDiagonal();
  StateSpace b = sys;
  b.A = T * sys.A * Ti;
  b.B = T * sys.B;
  b.C = sys.C * Ti;
  for (Eigen::Index i = 0; i < n; ++i) {
    Eigen::Index j = 0;
    b.B.row(i).cwiseAbs().maxCoeff(&j);
    if (b.B(i, j) < 0) {
      b.A.row(i) *= -1.0;
      b.A.col(i) *= -1.0;
      b.B.row(i) *= -1.0;
      b.C.col(i) *= -1.0;
    }
  }
  out.system = std::move(b);
  out.hankel_singular_values = s;
  return out;
}

StateSpace discretize_zoh(const StateSpace& sys, double dt_s) {
  sys.validate("discretize_zoh");
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) {
    throw InputError(fmt::format("discretize_zoh: sample time {} s must be a finite number > 0", dt_s));
  }
  const Eigen::Index n = sys.A.rows(), m = sys.B.cols();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + m, n + m);
  M.topLeftCorner(n, n) = sys.A * dt_s;
  M.topRightCorner(n, m) = sys.B * dt_s;
  const Eigen::MatrixXd E = M.exp();
  StateSpace d = sys;
  d.A = E.topLeftCorner(n, n);
  d.B = E.topRightCorner(n, m);
  return d;
}

}  // namespace aerolpv::lti

// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/lti/hinf_norm.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <fmt/format.h>

#include "aerolpv/core/error.h"

namespace aerolpv::lti {
namespace {

using Complex = std::complex<double>;
using Eigen::Index;
using Eigen::MatrixXcd;
using Eigen::MatrixXd;

constexpr double kInf = std::numeric_limits<double>::infinity();
/// A pole with Re(p) >= -this * |p| (damping <= this, or p = 0) counts as on
/// the imaginary axis (hinf_norm).
constexpr double kMarginalDamping = 1e-12;
/// A Hamiltonian eigenvalue with |Re| <= this * ||H||_1 is purely imaginary.
constexpr double kImaginaryTolerance = 1e-8;

/// Evaluates G(j omega) and its largest singular value with preallocated
/// workspace, so the H-infinity iteration does not allocate per frequency.
class FrequencyEvaluator {
 public:
  explicit FrequencyEvaluator(const StateSpace& sys)
      : sys_(sys),
        A_(sys.A.cast<Complex>()),
        B_(sys.B.cast<Complex>()),
        C_(sys.C.cast<Complex>()),
        M_(sys.A.rows(), sys.A.rows()),
        X_(sys.B.rows(), sys.B.cols()),
        G_(sys.D.rows(), sys.D.cols()),
        lu_(sys.A.rows()),
        svd_(sys.D.rows(), sys.D.cols()) {}

  /// G(j omega); omega = +-infinity gives D.
  const MatrixXcd& response(double omega) {
    G_ = sys_.D.cast<Complex>();
    if (std::isinf(omega) || sys_.A.rows() == 0) return G_;
    M_ = -A_;
    M_.diagonal().array() += Complex(0.0, omega);
    lu_.compute(M_);
    X_.noalias() = lu_.solve(B_);
    G_.noalias() += C_ * X_;
    return G_;
  }

  double sigma_max(double omega) {
    if (G_.size() == 0) return 0.0;
    svd_.compute(response(omega));
    return svd_.singularValues()(0);
  }

 private:
  const StateSpace& sys_;
  MatrixXcd A_, B_, C_, M_, X_, G_;
  Eigen::PartialPivLU<MatrixXcd> lu_;
  Eigen::JacobiSVD<MatrixXcd> svd_;
};

/// The Hamiltonian whose imaginary eigenvalues j omega are the frequencies at
/// which gamma (> sigma_max(D)) is a singular value of G(j omega). With
/// R = gamma^2 I - D'D (positive definite):
///
///   H = [ A + B R^-1 D' C            B R^-1 B'                 ]
///       [ -C' (I + D R^-1 D') C      -(A + B R^-1 D' C)'        ].
///
/// This is the Bruinsma-Steinbuch form [A - B Rb^-1 D'C, -gamma B Rb^-1 B';
/// gamma C' S^-1 C, -A' + C'D Rb^-1 B'] (Rb = D'D - gamma^2 I = -R,
/// S = DD' - gamma^2 I) under the similarity diag(I, I/gamma), using
/// I + D R^-1 D' = gamma^2 (gamma^2 I - DD')^-1; it has the same eigenvalues.
class Hamiltonian {
 public:
  explicit Hamiltonian(const StateSpace& sys)
      : sys_(sys),
        n_(sys.A.rows()),
        DtC_(sys.D.transpose() * sys.C),
        H_(2 * n_, 2 * n_),
        eig_(2 * n_) {}

  /// Sorted frequencies omega >= 0 of the imaginary eigenvalues of H(gamma).
  const std::vector<double>& crossings(double gamma) {
    const MatrixXd& B = sys_.B;
    const MatrixXd& C = sys_.C;
    const MatrixXd& D = sys_.D;
    R_ = -D.transpose() * D;
    R_.diagonal().array() += gamma * gamma;
    llt_.compute(R_);
    RiBt_ = llt_.solve(B.transpose());  // R^-1 B'
    RiDtC_ = llt_.solve(DtC_);          // R^-1 D' C
    H_.topLeftCorner(n_, n_) = sys_.A;
    H_.topLeftCorner(n_, n_).noalias() += B * RiDtC_;
    H_.topRightCorner(n_, n_).noalias() = B * RiBt_;
    // C'(I + D R^-1 D')C = C'C + (D'C)' R^-1 (D'C).
    H_.bottomLeftCorner(n_, n_).noalias() = -C.transpose() * C;
    H_.bottomLeftCorner(n_, n_).noalias() -= DtC_.transpose() * RiDtC_;
    H_.bottomRightCorner(n_, n_) = -H_.topLeftCorner(n_, n_).transpose();
    eig_.compute(H_, /*computeEigenvectors=*/false);
    const double tol = kImaginaryTolerance * H_.cwiseAbs().colwise().sum().maxCoeff();
    omegas_.clear();
    const auto& ev = eig_.eigenvalues();
    for (Index i = 0; i < ev.size(); ++i) {
      if (std::abs(ev(i).real()) <= tol && ev(i).imag() >= 0.0) omegas_.push_back(ev(i).imag());
    }
    std::sort(omegas_.begin(), omegas_.end());
    return omegas_;
  }

  bool ok() const { return eig_.info() == Eigen::Success && llt_.info() == Eigen::Success; }

 private:
  const StateSpace& sys_;
  Index n_;
  MatrixXd DtC_, R_, RiBt_, RiDtC_, H_;
  Eigen::LLT<MatrixXd> llt_;
  Eigen::EigenSolver<MatrixXd> eig_;
  std::vector<double> omegas_;
};

/// Brent's parabolic/golden-section search for a local maximum of `f` in
/// [a, b], started from an interior x with known f(x) = fx. Returns the best
/// (x, f(x)) seen; x is located to about 1e-8 relative.
template <typename F>
std::pair<double, double> local_max(F&& f, double a, double b, double x, double fx) {
  constexpr double kGold = 0.3819660112501051, kRelTol = 1e-8;
  // Minimise g = -f.
  double w = x, v = x, gx = -fx, gw = gx, gv = gx, d = 0.0, e = 0.0;
  for (int iter = 0; iter < 60; ++iter) {
    const double xm = 0.5 * (a + b), tol1 = kRelTol * std::abs(x) + 1e-300, tol2 = 2.0 * tol1;
    if (std::abs(x - xm) <= tol2 - 0.5 * (b - a)) break;
    bool golden = true;
    if (std::abs(e) > tol1) {
      const double r = (x - w) * (gx - gv);
      double q = (x - v) * (gx - gw);
      double p = (x - v) * q - (x - w) * r;
      q = 2.0 * (q - r);
      if (q > 0.0) p = -p;
      q = std::abs(q);
      const double e_old = e;
      if (std::abs(p) < std::abs(0.5 * q * e_old) && p > q * (a - x) && p < q * (b - x)) {
        e = d;
        d = p / q;
        const double u = x + d;
        if (u - a < tol2 || b - u < tol2) d = std::copysign(tol1, xm - x);
        golden = false;
      }
    }
    if (golden) {
      e = (x >= xm ? a : b) - x;
      d = kGold * e;
    }
    const double u = std::abs(d) >= tol1 ? x + d : x + std::copysign(tol1, d);
    const double gu = -f(u);
    if (gu <= gx) {
      (u >= x ? a : b) = x;
      v = w, gv = gw, w = x, gw = gx, x = u, gx = gu;
    } else {
      (u < x ? a : b) = u;
      if (gu <= gw || w == x) {
        v = w, gv = gw, w = u, gw = gu;
      } else if (gu <= gv || v == x || v == w) {
        v = u, gv = gu;
      }
    }
  }
  return {x, -gx};
}

}  // namespace

std::vector<Pole> poles(const StateSpace& sys) {
  sys.validate("poles");
  std::vector<Pole> out;
  if (sys.A.rows() == 0) return out;
  const Eigen::EigenSolver<MatrixXd> eig(sys.A, /*computeEigenvectors=*/false);
  if (eig.info() != Eigen::Success) {
    throw InputError(fmt::format("poles: the eigenvalue iteration of the {}x{} A did not converge",
                                 sys.A.rows(), sys.A.cols()));
  }
  for (Index i = 0; i < eig.eigenvalues().size(); ++i) {
    const Complex p = eig.eigenvalues()(i);
    const double w = std::abs(p);
    out.push_back({p, w > 0.0 ? -p.real() / w : 1.0, w});
  }
  std::sort(out.begin(), out.end(), [](const Pole& a, const Pole& b) {
    if (a.natural_frequency_rad_s != b.natural_frequency_rad_s) {
      return a.natural_frequency_rad_s < b.natural_frequency_rad_s;
    }
    return a.value.imag() < b.value.imag();
  });
  return out;
}

bool is_stable(const StateSpace& sys, double tolerance) {
  for (const Pole& p : poles(sys)) {
    if (!(p.value.real() < -tolerance)) return false;
  }
  return true;
}

Eigen::MatrixXcd frequency_response(const StateSpace& sys, double omega_rad_s) {
  sys.validate("frequency_response");
  if (std::isnan(omega_rad_s)) throw InputError("frequency_response: omega_rad_s is NaN");
  FrequencyEvaluator eval(sys);
  return eval.response(omega_rad_s);
}

double max_singular_value(const StateSpace& sys, double omega_rad_s) {
  sys.validate("max_singular_value");
  if (std::isnan(omega_rad_s)) throw InputError("max_singular_value: omega_rad_s is NaN");
  FrequencyEvaluator eval(sys);
  return eval.sigma_max(omega_rad_s);
}

HinfNormResult hinf_norm(const StateSpace& sys, const HinfNormOptions& options) {
  sys.validate("hinf_norm");
  if (!(options.relative_tolerance > 0.0) || !std::isfinite(options.relative_tolerance)) {
    throw InputError(fmt::format("hinf_norm: relative_tolerance = {} must be positive",
                                 options.relative_tolerance));
  }
  if (options.max_iterations < 1) {
    throw InputError(fmt::format("hinf_norm: max_iterations = {} must be at least 1",
                                 options.max_iterations));
  }
  HinfNormResult result;
  FrequencyEvaluator eval(sys);
  const Index n = sys.A.rows();
  if (n == 0) {
    result.norm = eval.sigma_max(0.0);
    return result;
  }
  const std::vector<Pole> ps = poles(sys);
  for (const Pole& p : ps) {
    if (!(p.value.real() < -kMarginalDamping * std::abs(p.value))) {
      result.stable = false;
      result.norm = kInf;
      result.message = fmt::format(
          "hinf_norm: unstable (pole {}{:+}j, damping {:.3g}): the H-infinity norm is infinite",
          p.value.real(), p.value.imag(), p.damping);
      return result;
    }
  }
  if (sys.D.size() == 0) return result;  // no inputs or no outputs: the zero map

  // Lower bound from omega = 0, infinity (D) and the pole magnitudes.
  std::vector<double> w0{0.0};
  for (const Pole& p : ps) {
    if (p.natural_frequency_rad_s > w0.back()) w0.push_back(p.natural_frequency_rad_s);
  }
  w0.push_back(10.0 * std::max(w0.back(), 1.0));
  double lower = eval.sigma_max(kInf), peak = kInf;
  std::size_t best_sample = w0.size();
  for (std::size_t i = 0; i < w0.size(); ++i) {
    const double s = eval.sigma_max(w0[i]);
    if (s > lower || (i == 0 && s == lower)) lower = s, peak = w0[i], best_sample = i;
  }
  if (lower == 0.0) {
    // G vanishes at all these frequencies. Each entry's numerator has at most
    // n roots, so n + 1 more samples that are all zero prove G == 0.
    for (Index k = 1; k <= n + 1 && lower == 0.0; ++k) {
      peak = w0.back() * std::pow(1.37, double(k));
      lower = eval.sigma_max(peak);
    }
    if (lower == 0.0) return result;
  }
  auto sigma = [&](double w) { return eval.sigma_max(w); };
  // Acceleration (not needed for correctness): move the lower bound to the
  // local maximum bracketed by the neighbouring samples, so the level-set
  // iteration usually certifies it at the first Hamiltonian.
  if (best_sample > 0 && best_sample + 1 < w0.size()) {
    std::tie(peak, lower) = local_max(sigma, w0[best_sample - 1], w0[best_sample + 1], peak, lower);
  }

  Hamiltonian ham(sys);
  double upper = kInf;
  const double tol = options.relative_tolerance;
  while (result.iterations < options.max_iterations) {
    ++result.iterations;
    const double gamma = (1.0 + 2.0 * tol) * lower;
    const std::vector<double>& w = ham.crossings(gamma);
    if (!ham.ok()) {
      result.converged = false;
      result.message = fmt::format(
          "hinf_norm: the Hamiltonian eigenvalues at gamma = {} did not converge", gamma);
      break;
    }
    double best = 0.0, best_w = 0.0;
    std::size_t best_i = 0;
    for (std::size_t i = 0; i + 1 < w.size(); ++i) {
      const double mid = 0.5 * (w[i] + w[i + 1]);
      const double s = eval.sigma_max(mid);
      if (s > best) best = s, best_w = mid, best_i = i;
    }
    // No crossing above gamma (or, numerically, no midpoint above it): gamma
    // is an upper bound.
    if (!(best > gamma)) {
      if (best > lower) lower = best, peak = best_w;
      upper = gamma;
      break;
    }
    std::tie(peak, lower) = local_max(sigma, w[best_i], w[best_i + 1], best_w, best);
  }
  if (std::isinf(upper)) {
    if (result.message.empty()) {
      result.message = fmt::format(
          "hinf_norm: no convergence in {} iterations; norm {} is a lower bound",
          result.iterations, lower);
    }
    result.converged = false;
    result.norm = lower;
  } else {
    result.norm = 0.5 * (lower + upper);
  }
  result.peak_frequency_rad_s = peak;
  return result;
}

}  // namespace aerolpv::lti

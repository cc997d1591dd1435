// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/qlpv/lp_decomposition.h"

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "aerolpv/core/error.h"
#include "aerolpv/core/json_number.h"

// CLP's headers are third-party: keep their warnings (if any, with a given
// compiler) out of our -Werror build.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wpedantic"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#include <coin/ClpSimplex.hpp>
#include <coin/ClpDualRowDantzig.hpp>
#include <coin/ClpSolve.hpp>
#include <coin/CoinFinite.hpp>
#include <coin/CoinPackedMatrix.hpp>
#pragma GCC diagnostic pop

namespace aerolpv {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// Polish when the equality misses by more than this (relative, 1 + |F|):
/// well inside the 1e-9 contract, so rounding never pushes a result over it.
constexpr double kPolishTol = 1e-12;
/// Simplex tolerances on the scaled LP (right-hand sides O(1)). Tighter than
/// CLP's 1e-7 default so the basis CLP accepts is the exact optimal vertex.
constexpr double kPrimalTol = 1e-9;
constexpr double kDualTol = 1e-9;
/// decompose_point() takes the closed form for the unique optimum when
/// W = 0 or |r| - W > kUniqueMargin (|r| + W): far outside the LP's
/// tolerances, so CLP would find the same vertex.
constexpr double kUniqueMargin = 1e-6;

double equality_tolerance(double F) { return kDecompositionEqualityTol * (1.0 + std::abs(F)); }

double elapsed_s(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}


nlohmann::json json_vector(const Eigen::VectorXd& v) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(json_number(v[i]));
  return a;
}

void require_finite_vector(std::string_view name, const Eigen::VectorXd& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) {
      throw InputError(fmt::format("{}[{}] = {} is not a finite number", name, i, v[i]));
    }
  }
}

void require_finite_matrix(std::string_view name, const Eigen::MatrixXd& m) {
  for (Eigen::Index c = 0; c < m.cols(); ++c) {
    for (Eigen::Index r = 0; r < m.rows(); ++r) {
      if (!std::isfinite(m(r, c))) {
        throw InputError(fmt::format("{}({}, {}) = {} is not a finite number", name, r, c, m(r, c)));
      }
    }
  }
}

void validate_common(std::string_view owner, double gamma, double degenerate_tol,
                     const Eigen::VectorXd& scales) {
  if (!std::isfinite(gamma) || gamma < 0.0) {
    throw InputError(fmt::format("{}::gamma = {} must be finite and >= 0", owner, gamma));
  }
  if (!std::isfinite(degenerate_tol) || degenerate_tol < 0.0) {
    throw InputError(
        fmt::format("{}::degenerate_tol = {} must be finite and >= 0", owner, degenerate_tol));
  }
  for (Eigen::Index i = 0; i < scales.size(); ++i) {
    if (!std::isfinite(scales[i]) || !(scales[i] > 0.0)) {
      throw InputError(
          fmt::format("{}::scales[{}] = {} must be finite and > 0", owner, i, scales[i]));
    }
  }
}

Eigen::VectorXd resolve_scales(std::string_view owner, const Eigen::VectorXd& scales,
                               Eigen::Index n) {
  if (scales.size() == 0) return Eigen::VectorXd::Ones(n);
  if (scales.size() != n) {
    throw InputError(fmt::format("{}::scales has {} entries but eta has {} components (or pass "
                                 "no scales for all ones)",
                                 owner, scales.size(), n));
  }
  return scales;
}

/// sum_i f_i eta_i - F, accumulated in long double.
template <class A, class B>
double signed_residual(const A& f, const B& eta, double F) {
  long double s = 0.0L;
  for (Eigen::Index i = 0; i < f.size(); ++i) {
    s += static_cast<long double>(f[i]) * static_cast<long double>(eta[i]);
  }
  return static_cast<double>(s - static_cast<long double>(F));
}

/// Component i is identified (enters the LP) iff |eta_i / s_i| > tol.
template <class B>
bool is_active(const B& eta, const Eigen::VectorXd& s, Eigen::Index i, double tol) {
  return std::abs(eta[i] / s[i]) > tol;
}

/// Projects the active components of f onto sum_i f_i eta_i = F by the minimal
/// correction in the scaled metric (file comment of the header). Returns true if
/// f was changed. f, eta, f_eq are vectors of one point.
bool polish_point(Eigen::VectorXd& f, const Eigen::VectorXd& eta, double F,
                  const Eigen::VectorXd& s, double tol) {
  bool changed = false;
  for (int pass = 0; pass < 2; ++pass) {
    const double res = -signed_residual(f, eta, F);  // F - f.eta
    if (!(std::abs(res) > kPolishTol * (1.0 + std::abs(F)))) break;
    double norm2 = 0.0;
    for (Eigen::Index i = 0; i < f.size(); ++i) {
      if (is_active(eta, s, i, tol)) norm2 += (eta[i] / s[i]) * (eta[i] / s[i]);
    }
    if (!(norm2 > 0.0)) break;
    for (Eigen::Index i = 0; i < f.size(); ++i) {
      if (is_active(eta, s, i, tol)) f[i] += (eta[i] / (s[i] * s[i])) * (res / norm2);
    }
    changed = true;
  }
  return changed;
}

/// Smallest eps >= 0 with |f_i - f_eq,i| <= gamma |f_eq,i| + eps for all i.
double certifying_eps(const Eigen::VectorXd& f, const Eigen::VectorXd& f_eq, double gamma) {
  double eps = 0.0;
  for (Eigen::Index i = 0; i < f.size(); ++i) {
    eps = std::max(eps, std::abs(f[i] - f_eq[i]) - gamma * std::abs(f_eq[i]));
  }
  return eps;
}

void validate_point_input(const Eigen::VectorXd& eta, double F, const Eigen::VectorXd& f_eq,
                          const DecompositionPointOptions& options) {
  options.Validate();
  if (eta.size() < 1) throw InputError("eta is empty: it needs at least one component");
  if (f_eq.size() != eta.size()) {
    throw InputError(fmt::format("f_eq has {} components but eta has {}: they must match",
                                 f_eq.size(), eta.size()));
  }
  require_finite_vector("eta", eta);
  require_finite_vector("f_eq", f_eq);
  if (!std::isfinite(F)) throw InputError(fmt::format("F = {} is not a finite number", F));
}

/// The result for a point whose eta is numerically zero everywhere.
DecompositionPointResult degenerate_result(const Eigen::VectorXd& eta, double F,
                                           const Eigen::VectorXd& f_eq, const Eigen::VectorXd& s,
                                           double tol) {
  DecompositionPointResult result;
  result.f = f_eq;
  const double res = std::abs(signed_residual(f_eq, eta, F));
  result.equality_residual = res;
  const double scaled_norm = (eta.array() / s.array()).abs().maxCoeff();
  if (res <= equality_tolerance(F)) {
    result.status = LpStatus::Degenerate;
    result.eps = 0.0;
    result.message = fmt::format(
        "eta is numerically zero (max |eta_i / s_i| = {:.3g} <= degenerate_tol = {:.3g}): "
        "f = f_eq, eps = 0",
        scaled_norm, tol);
  } else {
    result.status = LpStatus::Infeasible;
    result.eps = kInf;
    result.message = fmt::format(
        "eta is numerically zero (max |eta_i / s_i| = {:.3g} <= degenerate_tol = {:.3g}) but "
        "|F - f_eq . eta| = {:.6g} exceeds the equality tolerance {:.3g}: no bounded f exists "
        "(the data violate F(0) = 0); f = f_eq reported",
        scaled_norm, tol, res, equality_tolerance(F));
  }
  return result;
}

bool point_is_degenerate(const Eigen::VectorXd& eta, const Eigen::VectorXd& s, double tol) {
  for (Eigen::Index i = 0; i < eta.size(); ++i) {
    if (is_active(eta, s, i, tol)) return false;
  }
  return true;
}

LpStatus map_clp_status(int clp_status) {
  switch (clp_status) {
    case 0: return LpStatus::Optimal;
    case 1: return LpStatus::Infeasible;
    case 2: return LpStatus::Unbounded;
    case 3: return LpStatus::IterationLimit;
    default: return LpStatus::SolverError;
  }
}

std::string clp_status_text(int status, int secondary) {
  std::string text;
  switch (status) {
    case 0: text = "CLP: optimal"; break;
    case 1: text = "CLP: primal infeasible"; break;
    case 2: text = "CLP: dual infeasible (unbounded)"; break;
    case 3: text = "CLP: stopped on the iteration or time limit"; break;
    case 4: text = "CLP: stopped on numerical difficulties"; break;
    case 5: text = "CLP: stopped by an event handler"; break;
    default: text = fmt::format("CLP: status {}", status); break;
  }
  if (secondary != 0) text += fmt::format(" (secondary status {})", secondary);
  return text;
}

/// The quantities of the closed form (header comment): r = F - f_eq . eta
/// (inactive terms included), W = sum w_i |eta_i| and E = sum |eta_i| over the
/// active components.
struct Band {
  double r = 0.0;
  double W = 0.0;
  double E = 0.0;
};

Band band_of(const Eigen::VectorXd& eta, double F, const Eigen::VectorXd& f_eq, double gamma,
             const Eigen::VectorXd& s, double tol) {
  Band b;
  b.r = -signed_residual(f_eq, eta, F);
  for (Eigen::Index i = 0; i < eta.size(); ++i) {
    if (!is_active(eta, s, i, tol)) continue;
    b.W += gamma * std::abs(f_eq[i]) * std::abs(eta[i]);
    b.E += std::abs(eta[i]);
  }
  return b;
}

/// The closed form (header comment) for validated input.
DecompositionPointResult closed_form(const Eigen::VectorXd& eta, double F,
                                     const Eigen::VectorXd& f_eq, double gamma,
                                     const Eigen::VectorXd& s, double tol) {
  if (point_is_degenerate(eta, s, tol)) return degenerate_result(eta, F, f_eq, s, tol);
  const Eigen::Index n = eta.size();
  const auto [r, W, E] = band_of(eta, F, f_eq, gamma, s, tol);
  const double eps = std::max(0.0, (std::abs(r) - W) / E);
  // t = |r| / (W + eps E): exactly 1 when |r| > W (then W + eps E = |r|).
  double t = 0.0;
  if (std::abs(r) > W) {
    t = 1.0;
  } else if (W > 0.0) {
    t = std::abs(r) / W;
  }
  const double sign_r = r > 0.0 ? 1.0 : (r < 0.0 ? -1.0 : 0.0);
  DecompositionPointResult result;
  result.f = f_eq;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!is_active(eta, s, i, tol)) continue;
    const double sign_eta = eta[i] > 0.0 ? 1.0 : -1.0;
    result.f[i] += t * sign_r * sign_eta * (gamma * std::abs(f_eq[i]) + eps);
  }
  result.polished = polish_point(result.f, eta, F, s, tol);
  result.eps = eps;
  result.equality_residual = std::abs(signed_residual(result.f, eta, F));
  result.status = LpStatus::Optimal;
  result.message = fmt::format("closed form: r = {:.6g}, W = {:.6g}, E = {:.6g}{}", r, W, E,
                               std::abs(r) <= W ? " (|r| <= W: eps = 0, f not unique)" : "");
  if (result.equality_residual > equality_tolerance(F)) {
    result.status = LpStatus::SolverError;
    result.message += fmt::format("; the equality misses by {:.3g} (> tolerance {:.3g})",
                                  result.equality_residual, equality_tolerance(F));
  }
  return result;
}

/// A default ClpSimplex with logging off. Each LP starts from a copy of it:
/// the same state as a newly constructed model (so the same iterations and
/// solution), without rebuilding CLP's message tables each time, which
/// dominated the per-point LP (15 us of about 40 us, against 2 us for the copy).
const ClpSimplex& pristine_clp_model() {
  static const ClpSimplex model = [] {
    ClpSimplex m;
    m.setLogLevel(0);
    return m;
  }();
  return model;
}

/// Input of the shared LP, already validated. f_eq has P rows or 1 row.
struct GridInput {
  const Eigen::MatrixXd& eta;
  const Eigen::VectorXd& F;
  const Eigen::MatrixXd& f_eq;
  const std::vector<std::pair<int, int>>& edges;
  double gamma;
  double lambda;
  double tol;
  Eigen::VectorXd s;
  int max_iterations;  // 0 = CLP default
  double max_seconds;  // 0 = none
  bool presolve;
};

Eigen::VectorXd f_eq_row(const Eigen::MatrixXd& f_eq, Eigen::Index p) {
  return f_eq.rows() == 1 ? Eigen::VectorXd(f_eq.row(0).transpose())
                          : Eigen::VectorXd(f_eq.row(p).transpose());
}

/// Builds and solves the grid LP (P = 1 and no edges is the per-point LP).
///
/// Implementation notes (measured on tensor grids of the lift-like row of the
/// tests, 1000-2000 points):
///  * Scaled variables and rows as in the header comment.
///  * Every free column gets a box that is never active at an optimum:
///    |f_i - f_eq,i| <= w_i + B and eps <= B, with B >= J(f0), the objective of
///    the closed-form per-point solution f0 (feasible, so any optimum has
///    eps_p <= J* <= J(f0)). Boxed columns let the dual simplex start dual
///    feasible without a composite phase for free variables.
///  * Dual pricing: Dantzig for the decoupled LP (P = 1 and lambda = 0; kept
///    so those results stay as they were), CLP's default dual steepest edge for
///    the coupled grid LP. On the Function Substitution rows of the default
///    grid (1320 points, 20,033 rows, 26,868 columns) steepest edge with
///    presolve takes 0.36-0.45 s of CPU per row against 1.4-1.6 s for Dantzig
///    with presolve, the primal simplex 1.5-3.4 s and the barrier (CLP's native
///    Cholesky) 3.7 s with crossover; the iteration counts are alike (~15,000),
///    Dantzig's iterations are just slower once the basis fills in
///    (docs/performance.md).
///  * CLP solves its internally scaled copy; if the unscaled solution then
///    violates a tolerance (secondary status 2-4), it is cleaned up by the
///    primal simplex on the unscaled problem from the optimal basis.
GridDecompositionSummary solve_grid(const GridInput& in) {
  const auto t_setup = std::chrono::steady_clock::now();
  GridDecompositionSummary out;
  const Eigen::Index P = in.eta.rows();
  const Eigen::Index n = in.eta.cols();
  const bool with_edges = in.lambda > 0.0 && !in.edges.empty();
  const Eigen::Index E = with_edges ? static_cast<Eigen::Index>(in.edges.size()) : 0;
  out.lambda = in.lambda;
  out.num_points = static_cast<int>(P);
  out.num_components = static_cast<int>(n);
  out.num_neighbours = static_cast<int>(in.edges.size());
  out.f = Eigen::MatrixXd::Constant(P, n, kNaN);
  out.eps = Eigen::VectorXd::Constant(P, kNaN);
  out.equality_residual = Eigen::VectorXd::Constant(P, kNaN);
  out.degenerate.assign(static_cast<std::size_t>(P), false);

  const Eigen::VectorXd& s = in.s;
  const double s_max = s.maxCoeff();

  // Degenerate points, and their consistency (F ~ f_eq . eta).
  std::vector<Eigen::Index> inconsistent;
  for (Eigen::Index p = 0; p < P; ++p) {
    const Eigen::VectorXd eta_p = in.eta.row(p).transpose();
    if (point_is_degenerate(eta_p, s, in.tol)) {
      out.degenerate[static_cast<std::size_t>(p)] = true;
      ++out.num_degenerate_points;
      const double res = std::abs(signed_residual(f_eq_row(in.f_eq, p), eta_p, in.F[p]));
      if (res > equality_tolerance(in.F[p])) inconsistent.push_back(p);
    }
  }
  if (!inconsistent.empty()) {
    out.status = LpStatus::Infeasible;
    std::vector<Eigen::Index> first(inconsistent.begin(),
                                    inconsistent.begin() +
                                        static_cast<std::ptrdiff_t>(std::min<std::size_t>(
                                            inconsistent.size(), 10)));
    out.message = fmt::format(
        "{} point(s) have eta numerically zero (<= degenerate_tol) but F !~ f_eq . eta, so no "
        "bounded f exists (the data violate F(0) = 0): points {}{}",
        inconsistent.size(), fmt::join(first, ", "), inconsistent.size() > 10 ? ", ..." : "");
    out.setup_time_s = elapsed_s(t_setup);
    return out;
  }

  // Value scale c: every row's right-hand side becomes O(1).
  double c = 0.0;
  double max_f_eq = 0.0;
  for (Eigen::Index p = 0; p < P; ++p) {
    c = std::max(c, std::abs(in.F[p]));
    for (Eigen::Index i = 0; i < n; ++i) {
      const double fe = in.f_eq.rows() == 1 ? in.f_eq(0, i) : in.f_eq(p, i);
      c = std::max(c, std::abs(fe) * s[i]);
      max_f_eq = std::max(max_f_eq, std::abs(fe));
    }
  }
  if (!(c > 0.0) || !std::isfinite(c)) c = 1.0;

  // The a-priori box B >= J(f0) (see above), with a margin for rounding.
  double B = 0.0;
  {
    Eigen::MatrixXd f0(P, n);
    double sum_eps0 = 0.0;
    for (Eigen::Index p = 0; p < P; ++p) {
      const Eigen::VectorXd eta_p = in.eta.row(p).transpose();
      const DecompositionPointResult r0 =
          closed_form(eta_p, in.F[p], f_eq_row(in.f_eq, p), in.gamma, s, in.tol);
      f0.row(p) = r0.f.transpose();
      sum_eps0 += r0.eps;
    }
    const double J0 = sum_eps0 + (with_edges ? in.lambda * total_variation(f0, in.edges) : 0.0);
    B = 1.01 * J0 + 1e-6 * (1.0 + max_f_eq);
  }
  const bool box = std::isfinite(B);

  // Layout. Columns: per point [x_f (n), x_eps]; per edge and component [d+, d-].
  // Rows: per point [equality, n upper, n lower]; per edge and component one equality.
  const long long ncols_ll = static_cast<long long>(P) * (n + 1) + 2LL * E * n;
  const long long nrows_ll = static_cast<long long>(P) * (2 * n + 1) + static_cast<long long>(E) * n;
  const long long nnz_ll = static_cast<long long>(P) * (n + 4 * n) + 4LL * E * n;
  if (ncols_ll > INT_MAX || nrows_ll > INT_MAX || nnz_ll > INT_MAX) {
    throw InputError(fmt::format("the grid LP would have {} rows and {} columns: too large for CLP",
                                 nrows_ll, ncols_ll));
  }
  const int ncols = static_cast<int>(ncols_ll);
  const int nrows = static_cast<int>(nrows_ll);
  const int ni = static_cast<int>(n);
  const int Pi = static_cast<int>(P);
  auto fcol = [ni](Eigen::Index p, Eigen::Index i) {
    return static_cast<int>(p) * (ni + 1) + static_cast<int>(i);
  };
  auto ecol = [ni](Eigen::Index p) { return static_cast<int>(p) * (ni + 1) + ni; };
  auto dcol = [ni, Pi](Eigen::Index e, Eigen::Index i) {
    return Pi * (ni + 1) + 2 * (static_cast<int>(e) * ni + static_cast<int>(i));
  };
  const double big = COIN_DBL_MAX;

  std::vector<int> trow;
  std::vector<int> tcol;
  std::vector<double> tval;
  trow.reserve(static_cast<std::size_t>(nnz_ll));
  tcol.reserve(static_cast<std::size_t>(nnz_ll));
  tval.reserve(static_cast<std::size_t>(nnz_ll));
  auto add = [&](int r, int col, double v) {
    trow.push_back(r);
    tcol.push_back(col);
    tval.push_back(v);
  };
  std::vector<double> collb(static_cast<std::size_t>(ncols), -big);
  std::vector<double> colub(static_cast<std::size_t>(ncols), big);
  std::vector<double> obj(static_cast<std::size_t>(ncols), 0.0);
  std::vector<double> rowlb(static_cast<std::size_t>(nrows), -big);
  std::vector<double> rowub(static_cast<std::size_t>(nrows), big);

  for (Eigen::Index p = 0; p < P; ++p) {
    const int base_r = static_cast<int>(p) * (2 * ni + 1);
    const int ec = ecol(p);
    const auto ecu = static_cast<std::size_t>(ec);
    collb[ecu] = 0.0;
    colub[ecu] = out.degenerate[static_cast<std::size_t>(p)] ? 0.0 : (box ? B * s_max / c : big);
    obj[ecu] = 1.0;
    double rhs = in.F[p];
    bool any_active = false;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double fe = in.f_eq.rows() == 1 ? in.f_eq(0, i) : in.f_eq(p, i);
      const double w = in.gamma * std::abs(fe);
      const int fc = fcol(p, i);
      const auto fcu = static_cast<std::size_t>(fc);
      const double eta_pi = in.eta(p, i);
      if (std::abs(eta_pi / s[i]) > in.tol) {
        add(base_r, fc, eta_pi / s[i]);
        any_active = true;
        if (box) {
          collb[fcu] = (fe - w - B) * s[i] / c;
          colub[fcu] = (fe + w + B) * s[i] / c;
        }
      } else {
        collb[fcu] = colub[fcu] = fe * s[i] / c;  // held at f_eq
        rhs -= fe * eta_pi;
      }
      const int ru = base_r + 1 + static_cast<int>(i);
      add(ru, fc, 1.0);
      add(ru, ec, -s[i] / s_max);
      rowub[static_cast<std::size_t>(ru)] = (fe + w) * s[i] / c;
      const int rl = base_r + 1 + ni + static_cast<int>(i);
      add(rl, fc, 1.0);
      add(rl, ec, s[i] / s_max);
      rowlb[static_cast<std::size_t>(rl)] = (fe - w) * s[i] / c;
    }
    if (any_active) {
      rowlb[static_cast<std::size_t>(base_r)] = rowub[static_cast<std::size_t>(base_r)] = rhs / c;
    }
  }
  for (Eigen::Index e = 0; e < E; ++e) {
    const auto [p, q] = in.edges[static_cast<std::size_t>(e)];
    for (Eigen::Index i = 0; i < n; ++i) {
      const int r = Pi * (2 * ni + 1) + static_cast<int>(e) * ni + static_cast<int>(i);
      const int dp = dcol(e, i);
      add(r, fcol(p, i), 1.0);
      add(r, fcol(q, i), -1.0);
      add(r, dp, -1.0);
      add(r, dp + 1, 1.0);
      rowlb[static_cast<std::size_t>(r)] = rowub[static_cast<std::size_t>(r)] = 0.0;
      for (int k = 0; k < 2; ++k) {
        const auto du = static_cast<std::size_t>(dp + k);
        collb[du] = 0.0;
        obj[du] = in.lambda * s_max / s[i];
      }
    }
  }

  const CoinPackedMatrix matrix(true, trow.data(), tcol.data(), tval.data(),
                                static_cast<CoinBigIndex>(tval.size()));
  ClpSimplex model(pristine_clp_model());
  model.loadProblem(matrix, collb.data(), colub.data(), obj.data(), rowlb.data(), rowub.data());
  model.setPrimalTolerance(kPrimalTol);
  model.setDualTolerance(kDualTol);
  if (in.max_iterations > 0) model.setMaximumIterations(in.max_iterations);
  if (in.max_seconds > 0.0) model.setMaximumSeconds(in.max_seconds);
  if (!with_edges) {
    ClpDualRowDantzig dantzig;
    model.setDualRowPivotAlgorithm(dantzig);  // CLP keeps a clone
  }
  out.num_rows = nrows;
  out.num_columns = ncols;
  out.num_nonzeros = static_cast<long>(matrix.getNumElements());
  out.setup_time_s = elapsed_s(t_setup);

  const auto t_solve = std::chrono::steady_clock::now();
  if (in.presolve) {
    ClpSolve solve_options;
    solve_options.setSolveType(ClpSolve::useDual);
    solve_options.setPresolveType(ClpSolve::presolveOn);
    model.initialSolve(solve_options);
  } else {
    model.dual();
  }
  int iterations = model.numberIterations();
  bool cleaned = false;
  if (model.status() == 0 && model.secondaryStatus() != 0) {
    model.scaling(0);
    model.primal();
    iterations += model.numberIterations();
    cleaned = true;
  }
  out.solve_time_s = elapsed_s(t_solve);
  out.iterations = iterations;
  const int clp_status = model.status();
  out.status = map_clp_status(clp_status);
  std::string clp_text = clp_status_text(clp_status, model.secondaryStatus());
  if (cleaned) clp_text += " after an unscaled clean-up";

  const double* x = model.primalColumnSolution();
  if (x == nullptr) {
    out.status = LpStatus::SolverError;
    out.message = clp_text + "; no solution available";
    return out;
  }

  // Unscale, polish, recompute eps.
  out.max_equality_residual = 0.0;
  double sum_eps = 0.0;
  double max_eps = 0.0;
  for (Eigen::Index p = 0; p < P; ++p) {
    const Eigen::VectorXd eta_p = in.eta.row(p).transpose();
    const Eigen::VectorXd fe = f_eq_row(in.f_eq, p);
    Eigen::VectorXd f(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      f[i] = is_active(eta_p, s, i, in.tol) ? x[fcol(p, i)] * c / s[i] : fe[i];
    }
    if (!out.degenerate[static_cast<std::size_t>(p)] && polish_point(f, eta_p, in.F[p], s, in.tol)) {
      ++out.num_polished_points;
    }
    const double eps = certifying_eps(f, fe, in.gamma);
    const double res = std::abs(signed_residual(f, eta_p, in.F[p]));
    out.f.row(p) = f.transpose();
    out.eps[p] = eps;
    out.equality_residual[p] = res;
    sum_eps += eps;
    max_eps = std::max(max_eps, eps);
    out.max_equality_residual = std::max(out.max_equality_residual, res);
  }
  out.sum_eps = sum_eps;
  out.max_eps = max_eps;
  out.total_variation = total_variation(out.f, in.edges);
  out.objective = sum_eps + in.lambda * out.total_variation;

  std::string note;
  Eigen::Index worst = 0;
  double worst_ratio = 0.0;
  for (Eigen::Index p = 0; p < P; ++p) {
    const double ratio = out.equality_residual[p] / equality_tolerance(in.F[p]);
    if (ratio > worst_ratio) {
      worst_ratio = ratio;
      worst = p;
    }
  }
  if (worst_ratio > 1.0 && out.status == LpStatus::Optimal) {
    out.status = LpStatus::SolverError;
    note = fmt::format("; the equality at point {} misses by {:.3g} (> tolerance {:.3g}) even after "
                       "polishing",
                       worst, out.equality_residual[worst], equality_tolerance(in.F[worst]));
  }
  out.message = clp_text;
  if (out.num_polished_points > 0) {
    out.message += fmt::format("; equality polished at {} point(s)", out.num_polished_points);
  }
  if (out.num_degenerate_points > 0) {
    out.message += fmt::format("; {} degenerate point(s) held at f_eq", out.num_degenerate_points);
  }
  out.message += note;
  return out;
}

std::string format_vector(const Eigen::VectorXd& v) {
  return fmt::format("[{:.10g}]", fmt::join(v.begin(), v.end(), ", "));
}

}  // namespace

// ------------------------------------------------------------------ status

std::string_view to_string(LpStatus status) { return enum_name(status); }

// ------------------------------------------------------------------ options

void DecompositionPointOptions::Validate() const {
  validate_common("DecompositionPointOptions", gamma, degenerate_tol, scales);
  if (max_iterations < 1) {
    throw InputError(fmt::format("DecompositionPointOptions::max_iterations = {} must be >= 1",
                                 max_iterations));
  }
}

void GridDecompositionOptions::Validate() const {
  validate_common("GridDecompositionOptions", gamma, degenerate_tol, scales);
  if (!std::isfinite(lambda) || lambda < 0.0) {
    throw InputError(
        fmt::format("GridDecompositionOptions::lambda = {} must be finite and >= 0", lambda));
  }
  if (max_iterations < 0) {
    throw InputError(fmt::format(
        "GridDecompositionOptions::max_iterations = {} must be >= 0 (0 = no limit)", max_iterations));
  }
  if (!std::isfinite(max_seconds) || max_seconds < 0.0) {
    throw InputError(fmt::format(
        "GridDecompositionOptions::max_seconds = {} must be finite and >= 0 (0 = no limit)",
        max_seconds));
  }
}

// ------------------------------------------------------------------ per point

DecompositionPointResult decompose_point(const Eigen::VectorXd& eta, double F,
                                         const Eigen::VectorXd& f_eq,
                                         const DecompositionPointOptions& options) {
  validate_point_input(eta, F, f_eq, options);
  const Eigen::VectorXd s = resolve_scales("DecompositionPointOptions", options.scales, eta.size());
  if (point_is_degenerate(eta, s, options.degenerate_tol)) {
    return degenerate_result(eta, F, f_eq, s, options.degenerate_tol);
  }
  if (options.closed_form_when_unique) {
    const Band b = band_of(eta, F, f_eq, options.gamma, s, options.degenerate_tol);
    if (b.W == 0.0 || std::abs(b.r) - b.W > kUniqueMargin * (std::abs(b.r) + b.W)) {
      // The optimum is unique (header comment; with W = 0 the band is
      // [f_eq - eps, f_eq + eps] and eps = |r| / E fixes f): it is the closed
      // form. Its eps is certified from the polished f, as after the LP.
      DecompositionPointResult result = closed_form(eta, F, f_eq, options.gamma, s, options.degenerate_tol);
      if (result.status == LpStatus::Optimal) {
        result.eps = certifying_eps(result.f, f_eq, options.gamma);
        result.message = "the unique optimum (|r| > W), in closed form; " + result.message;
        return result;
      }
    }
  }
  const Eigen::MatrixXd eta_m = eta.transpose();
  const Eigen::VectorXd F_v = Eigen::VectorXd::Constant(1, F);
  const Eigen::MatrixXd f_eq_m = f_eq.transpose();
  const std::vector<std::pair<int, int>> no_edges;
  const GridInput in{eta_m, F_v, f_eq_m, no_edges, options.gamma, 0.0, options.degenerate_tol,
                     s, options.max_iterations, 0.0, false};
  const GridDecompositionSummary g = solve_grid(in);

  DecompositionPointResult result;
  result.status = g.status;
  result.message = g.message;
  result.iterations = g.iterations;
  result.f = g.f.row(0).transpose();
  result.eps = g.eps[0];
  result.equality_residual = g.equality_residual[0];
  result.polished = g.num_polished_points > 0;
  return result;
}

DecompositionPointResult decompose_point_closed_form(const Eigen::VectorXd& eta, double F,
                                                     const Eigen::VectorXd& f_eq,
                                                     const DecompositionPointOptions& options) {
  validate_point_input(eta, F, f_eq, options);
  const Eigen::VectorXd s = resolve_scales("DecompositionPointOptions", options.scales, eta.size());
  return closed_form(eta, F, f_eq, options.gamma, s, options.degenerate_tol);
}

std::string DecompositionPointResult::BriefReport() const {
  return fmt::format("decompose_point: {}, eps = {:.6g}, |sum f_i eta_i - F| = {:.3g}, {} iteration(s)",
                     to_string(status), eps, equality_residual, iterations);
}

std::string DecompositionPointResult::FullReport() const {
  std::string s;
  s += fmt::format("Decomposition point result\n");
  s += fmt::format("  status             {}\n", to_string(status));
  s += fmt::format("  message            {}\n", message);
  s += fmt::format("  eps                {:.10g}\n", eps);
  s += fmt::format("  f                  {}\n", format_vector(f));
  s += fmt::format("  equality residual  {:.3g}\n", equality_residual);
  s += fmt::format("  polished           {}\n", polished ? "yes" : "no");
  s += fmt::format("  iterations         {}\n", iterations);
  return s;
}

nlohmann::json DecompositionPointResult::to_json() const {
  return nlohmann::json{{"status", std::string(to_string(status))},
                        {"message", message},
                        {"f", json_vector(f)},
                        {"eps", json_number(eps)},
                        {"equality_residual", json_number(equality_residual)},
                        {"polished", polished},
                        {"iterations", iterations}};
}

// ------------------------------------------------------------------ grid

GridDecompositionSummary decompose_grid_global(const GridDecompositionProblem& problem,
                                               const GridDecompositionOptions& options) {
  options.Validate();
  const Eigen::Index P = problem.eta.rows();
  const Eigen::Index n = problem.eta.cols();
  if (P < 1 || n < 1) {
    throw InputError(fmt::format(
        "problem.eta is {} x {}: it needs at least one point (row) and one component (column)", P,
        n));
  }
  if (P > INT_MAX / 8) throw InputError(fmt::format("problem.eta has {} points: too many", P));
  if (problem.F.size() != P) {
    throw InputError(fmt::format("problem.F has {} values but problem.eta has {} points (rows)",
                                 problem.F.size(), P));
  }
  if (problem.f_eq.cols() != n || (problem.f_eq.rows() != P && problem.f_eq.rows() != 1)) {
    throw InputError(fmt::format("problem.f_eq is {} x {} but must be {} x {} (or 1 x {})",
                                 problem.f_eq.rows(), problem.f_eq.cols(), P, n, n));
  }
  require_finite_matrix("problem.eta", problem.eta);
  require_finite_vector("problem.F", problem.F);
  require_finite_matrix("problem.f_eq", problem.f_eq);
  for (std::size_t k = 0; k < problem.neighbours.size(); ++k) {
    const auto [p, q] = problem.neighbours[k];
    if (p < 0 || q < 0 || p >= P || q >= P || p == q) {
      throw InputError(fmt::format(
          "problem.neighbours[{}] = ({}, {}): indices must be distinct and in [0, {})", k, p, q, P));
    }
  }
  const Eigen::VectorXd s = resolve_scales("GridDecompositionOptions", options.scales, n);
  const GridInput in{problem.eta,     problem.F,      problem.f_eq,           problem.neighbours,
                     options.gamma,   options.lambda, options.degenerate_tol, s,
                     options.max_iterations, options.max_seconds, options.presolve};
  return solve_grid(in);
}

double total_variation(const Eigen::MatrixXd& f, const std::vector<std::pair<int, int>>& neighbours) {
  double tv = 0.0;
  for (const auto& [p, q] : neighbours) tv += (f.row(p) - f.row(q)).cwiseAbs().sum();
  return tv;
}

std::vector<std::pair<int, int>> grid_neighbours(const std::vector<int>& dims) {
  long long total = 1;
  for (std::size_t k = 0; k < dims.size(); ++k) {
    if (dims[k] < 1) {
      throw InputError(fmt::format("grid_neighbours: dims[{}] = {} must be >= 1", k, dims[k]));
    }
    total *= dims[k];
    if (total > INT_MAX) {
      throw InputError(fmt::format("grid_neighbours: the grid has more than {} points", INT_MAX));
    }
  }
  std::vector<std::pair<int, int>> pairs;
  if (dims.empty()) return pairs;
  const int count = static_cast<int>(total);
  std::vector<int> stride(dims.size(), 1);
  for (std::size_t k = 1; k < dims.size(); ++k) stride[k] = stride[k - 1] * dims[k - 1];
  for (int p = 0; p < count; ++p) {
    for (std::size_t k = 0; k < dims.size(); ++k) {
      const int ik = (p / stride[k]) % dims[k];
      if (ik + 1 < dims[k]) pairs.emplace_back(p, p + stride[k]);
    }
  }
  return pairs;
}

std::string GridDecompositionSummary::BriefReport() const {
  return fmt::format(
      "decompose_grid_global: {}, objective = {:.6g} (sum eps = {:.6g}, TV = {:.6g}, lambda = "
      "{:.3g}), {} points, {} iterations, {:.3f} s",
      to_string(status), objective, sum_eps, total_variation, lambda, num_points, iterations,
      setup_time_s + solve_time_s);
}

std::string GridDecompositionSummary::FullReport() const {
  std::string s;
  s += "Global grid decomposition (Function Substitution LP)\n";
  s += fmt::format("  status                  {}\n", to_string(status));
  s += fmt::format("  message                 {}\n", message);
  s += fmt::format("  points x components     {} x {}\n", num_points, num_components);
  s += fmt::format("  neighbour pairs         {}\n", num_neighbours);
  s += fmt::format("  LP rows / columns / nnz {} / {} / {}\n", num_rows, num_columns, num_nonzeros);
  s += fmt::format("  degenerate points       {}\n", num_degenerate_points);
  s += fmt::format("  polished points         {}\n", num_polished_points);
  s += fmt::format("  lambda                  {:.6g}\n", lambda);
  s += fmt::format("  objective               {:.10g}\n", objective);
  s += fmt::format("  sum eps                 {:.10g}\n", sum_eps);
  s += fmt::format("  max eps                 {:.10g}\n", max_eps);
  s += fmt::format("  total variation         {:.10g}\n", total_variation);
  s += fmt::format("  max equality residual   {:.3g}\n", max_equality_residual);
  s += fmt::format("  iterations              {}\n", iterations);
  s += fmt::format("  setup time              {:.6f} s\n", setup_time_s);
  s += fmt::format("  solve time              {:.6f} s\n", solve_time_s);
  return s;
}

nlohmann::json GridDecompositionSummary::to_json() const {
  nlohmann::json f_rows = nlohmann::json::array();
  for (Eigen::Index p = 0; p < f.rows(); ++p) f_rows.push_back(json_vector(f.row(p).transpose()));
  return nlohmann::json{{"status", std::string(to_string(status))},
                        {"message", message},
                        {"objective", json_number(objective)},
                        {"sum_eps", json_number(sum_eps)},
                        {"max_eps", json_number(max_eps)},
                        {"total_variation", json_number(total_variation)},
                        {"max_equality_residual", json_number(max_equality_residual)},
                        {"lambda", lambda},
                        {"num_points", num_points},
                        {"num_components", num_components},
                        {"num_neighbours", num_neighbours},
                        {"num_rows", num_rows},
                        {"num_columns", num_columns},
                        {"num_nonzeros", num_nonzeros},
                        {"num_degenerate_points", num_degenerate_points},
                        {"num_polished_points", num_polished_points},
                        {"iterations", iterations},
                        {"setup_time_s", setup_time_s},
                        {"solve_time_s", solve_time_s},
                        {"eps", json_vector(eps)},
                        {"equality_residual", json_vector(equality_residual)},
                        {"degenerate", degenerate},
                        {"f", f_rows}};
}

}  // namespace aerolpv

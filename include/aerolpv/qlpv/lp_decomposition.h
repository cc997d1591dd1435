// SPDX-License-Identifier: Apache-2.0
/// @file
/// The linear programs of the Function Substitution decomposition (Marcos &
/// Balas, eq. 13/33): writing one row `F_r(eta)` of a vector function with
/// `F(0) = 0` as `F_r(eta) = sum_i f_i * eta_i` at each grid point, with the
/// coefficients `f_i` kept close to reference values `f_i,eq`, solved with
/// COIN-OR CLP. Also the closed-form solution of the single-point problem (to
/// cross-check the LP), and a global grid LP that trades the per-point slack
/// against the smoothness of the `f_i` over the grid.
///
/// ## The per-point problem
///
/// At a grid point with `eta = z - z_eq` in R^n, scalar `F = F_r(eta)` and
/// reference coefficients `f_eq` (the paper: the values at the trim point, e.g.
/// the partial derivatives dF_r/dz_i at z_eq), with widths
/// `w_i = Gamma * |f_eq,i|`:
///
/// \f[
///   \min_{f, \epsilon} \epsilon \quad\text{s.t.}\quad
///   \sum_i f_i \eta_i = F,\qquad
///   |f_i - f_{eq,i}| \le w_i + \epsilon \;\;\forall i,\qquad \epsilon \ge 0 .
/// \f]
///
/// As an LP in `(f_1..f_n, eps)`: `f` free, `eps >= 0`, one equality row and
/// the `2n` rows `f_i - eps <= f_eq,i + w_i`, `f_i + eps >= f_eq,i - w_i`.
///
/// ## Closed form (derivation)
///
/// Write `f_i = f_eq,i + d_i`. For a fixed `eps >= 0` each `d_i` ranges over
/// `[-(w_i + eps), w_i + eps]`, so `eta_i * d_i` ranges over
/// `[-|eta_i|(w_i + eps), |eta_i|(w_i + eps)]` and (the sum of intervals being
/// the interval of the sums) `sum_i eta_i f_i` ranges over exactly
///
/// \f[
///   \Big[\, c - W - \epsilon E,\; c + W + \epsilon E \,\Big],\qquad
///   c = \sum_i f_{eq,i}\eta_i,\quad W = \sum_i w_i|\eta_i|,\quad E = \sum_i |\eta_i| .
/// \f]
///
/// Hence `eps` is feasible iff `|r| <= W + eps * E` with `r = F - c`, the
/// feasible set of `eps` is `[eps*, inf)` and (for `E > 0`)
///
/// \f[
///   \epsilon^* = \max\!\Big(0,\; \frac{|r| - W}{E}\Big).
/// \f]
///
/// A minimiser: `d_i = t * sign(r * eta_i) * (w_i + eps*)` gives
/// `sum_i eta_i d_i = t * sign(r) * (W + eps* E)`, so
/// `t = |r| / (W + eps* E)` (and `t = 0` if that denominator is 0, which forces
/// `r = 0`) hits the equality exactly, with `0 <= t <= 1` so every bound holds:
///
/// \f[
///   f_i = f_{eq,i} + t\,\mathrm{sign}(r\,\eta_i)\,(w_i + \epsilon^*),\qquad
///   t = \frac{|r|}{W + \epsilon^* E}.
/// \f]
///
/// If `|r| > W` then `eps* > 0`, `t = 1` and, because the equality is met at an
/// end point of the interval above, every `f_i` with `eta_i != 0` must sit at
/// its bound: the optimum is unique in those components. If `|r| <= W` then
/// `eps* = 0` and the optimal set is a polytope (any `f` in the box with the
/// right sum): the closed form picks the point with all `d_i` at the same
/// fraction `t` of their widths, the LP some vertex. Compare `eps` and the
/// equality, not `f`, in that case. Components with `eta_i = 0` are free within
/// their box in the LP; both solvers set them to `f_eq,i`.
///
/// ## Degenerate and near-degenerate points
///
/// Let `eta~_i = eta_i / s_i` (the scaled components, `s` = `scales`).
///  * A component with `|eta~_i| <= degenerate_tol` is treated as zero: its
///    coefficient is not identified by the data at this point and is held at
///    `f_i = f_eq,i`; its (tiny) contribution `f_eq,i * eta_i` is moved to the
///    right-hand side, so the equality stays exact. Only the other components
///    enter the LP (and `W`, `E` in the closed form).
///  * If every component is treated as zero (`||eta~||_inf <= degenerate_tol`,
///    e.g. the trim point itself), the point is `Degenerate`: `f = f_eq`,
///    `eps = 0` (the limit of the problem as `eta -> 0`). This needs
///    `F ~ f_eq . eta` (i.e. `F(0) = 0`) to the equality tolerance; otherwise no
///    bounded `f` exists and the status is `Infeasible` with `eps = +inf`.
///
/// ## Scaling
///
/// The components of `eta` have different units (rad, m/s, m) and the `f_i` the
/// inverse units, so the raw LP mixes magnitudes over many decades. The LP is
/// solved in the variables `x_i = f_i s_i / c` and `x_eps = eps * s_max / c`
/// (`c` a magnitude of `F` and `f_eq,i s_i` over the problem, `s_max = max s_i`)
/// with every row divided so that its right-hand side is `O(1)`; the solution is
/// then unscaled. Scaling changes only the numerics (and what "near zero" means
/// for `degenerate_tol`), never the problem: `eps` is still in the units of the
/// `f_i` as in the paper. A good choice of `s_i` is the typical size of
/// `eta_i` over the envelope. (If `eps` and the smoothness term should measure
/// contributions to `F` instead, pass `eta` in normalised units and read the
/// `f_i` in the matching units.)
///
/// ## Polishing and the reported eps
///
/// CLP meets constraints to its primal tolerance only. After the solve, if
/// `|sum_i f_i eta_i - F| > 1e-12 (1 + |F|)` the free coefficients are projected
/// onto the equality by the minimal correction in the scaled metric,
/// `f_i += (eta_i / s_i^2) * res / sum_j (eta_j / s_j)^2` (at most twice), so the
/// result meets `|sum_i f_i eta_i - F| <= 1e-9 (1 + |F|)`
/// (kDecompositionEqualityTol). The reported `eps` is then recomputed from the
/// final `f` as `max(0, max_i(|f_i - f_eq,i| - w_i))`, the smallest slack that
/// certifies it, so `(f, eps)` is always exactly consistent with the bounds.
#pragma once

#include <array>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "aerolpv/core/enum_names.h"

namespace aerolpv {

/// The equality `sum_i f_i eta_i = F` is met to `kDecompositionEqualityTol * (1 + |F|)`.
inline constexpr double kDecompositionEqualityTol = 1e-9;

/// Outcome of a decomposition LP. Only `Optimal` and `Degenerate` results are
/// solutions; the others are reported, never thrown.
enum class LpStatus {
  Optimal,         ///< CLP proved optimality (after polishing, see the file comment)
  Degenerate,      ///< eta is numerically zero: f = f_eq, eps = 0, no LP solved
  Infeasible,      ///< no solution (eta ~ 0 with F !~ 0, or CLP proved infeasibility)
  Unbounded,       ///< CLP reported dual infeasibility (cannot happen for valid input)
  IterationLimit,  ///< stopped on the iteration or time limit; f is CLP's last iterate, polished
  SolverError,     ///< CLP stopped on numerical difficulties, or the equality could not be met
};

template <>
struct EnumNames<LpStatus> {
  static constexpr std::string_view kWhat = "LP status";
  static constexpr std::array<std::pair<LpStatus, std::string_view>, 6> kNames{{
      {LpStatus::Optimal, "Optimal"}, {LpStatus::Degenerate, "Degenerate"}, {LpStatus::Infeasible, "Infeasible"},
      {LpStatus::Unbounded, "Unbounded"}, {LpStatus::IterationLimit, "IterationLimit"},
      {LpStatus::SolverError, "SolverError"}}};
};

/// Name of a status (`"Optimal"`, ...).
std::string_view to_string(LpStatus status);

/// True for the statuses that carry a solution (`Optimal`, `Degenerate`).
inline bool is_solution(LpStatus status) {
  return status == LpStatus::Optimal || status == LpStatus::Degenerate;
}

/// Options of decompose_point() and decompose_point_closed_form().
struct DecompositionPointOptions {
  /// Relative width Gamma of the band around f_eq: w_i = gamma * |f_eq,i|. >= 0.
  double gamma = 0.1;
  /// A scaled component |eta_i / s_i| <= degenerate_tol is treated as zero. >= 0.
  double degenerate_tol = 1e-12;
  /// Per-component scales s_i > 0 (typical size of eta_i); empty = all ones.
  Eigen::VectorXd scales;
  /// CLP iteration limit (the per-point LP needs a handful). >= 1.
  int max_iterations = 1000;
  /// decompose_point(): where the optimum is unique (`W = 0`, or `|r| > W` by a
  /// relative margin of 1e-6, file comment) return the closed form instead of
  /// calling CLP (the same f and eps to rounding, about 50x faster). false:
  /// always CLP.
  bool closed_form_when_unique = true;

  /// Throws InputError naming the offending field (e.g. `gamma`).
  void Validate() const;
};

/// Result of one per-point decomposition.
struct DecompositionPointResult {
  Eigen::VectorXd f;  ///< the coefficients f_1..f_n (f_eq for degenerate/infeasible points)
  double eps = std::numeric_limits<double>::quiet_NaN();  ///< slack (+inf when Infeasible)
  LpStatus status = LpStatus::SolverError;
  std::string message;  ///< what happened, in words
  double equality_residual = std::numeric_limits<double>::quiet_NaN();  ///< |sum f_i eta_i - F|
  bool polished = false;  ///< the equality was restored by projection (see the file comment)
  int iterations = 0;     ///< simplex iterations (0 for the closed form and degenerate points)

  /// One line: status, eps, residual.
  std::string BriefReport() const;
  /// Several lines, including f.
  std::string FullReport() const;
  /// All fields (non-finite numbers become null).
  nlohmann::json to_json() const;
};

/// Solves the per-point LP (file comment): in closed form where the optimum
/// is unique (`options.closed_form_when_unique`), else with CLP's dual simplex
/// (where `|r| <= W` the optimal set is a polytope and CLP picks a vertex).
///
/// @param eta   eta = z - z_eq (n components, finite)
/// @param F     F_r(eta) (finite)
/// @param f_eq  reference coefficients (n components, finite)
/// @throws InputError for mismatched sizes, non-finite values or invalid options.
DecompositionPointResult decompose_point(const Eigen::VectorXd& eta, double F,
                                         const Eigen::VectorXd& f_eq,
                                         const DecompositionPointOptions& options = {});

/// The closed-form solution of the same problem (file comment), with the same
/// degenerate handling; for cross-checking decompose_point(). `eps` is the exact
/// optimum `max(0, (|r| - W) / E)`; `f` is the minimiser derived there (unique
/// when `|r| > W`).
DecompositionPointResult decompose_point_closed_form(const Eigen::VectorXd& eta, double F,
                                                     const Eigen::VectorXd& f_eq,
                                                     const DecompositionPointOptions& options = {});

/// One row of F over a whole grid, for decompose_grid_global().
struct GridDecompositionProblem {
  /// P x n: row p is eta at grid point p.
  Eigen::MatrixXd eta;
  /// P values F_r(eta_p).
  Eigen::VectorXd F;
  /// P x n reference coefficients (row p for point p), or 1 x n for the same at every point.
  Eigen::MatrixXd f_eq;
  /// Undirected neighbour pairs (p, q), p != q, each listed once (a pair listed
  /// twice counts twice in the smoothness term). See grid_neighbours().
  std::vector<std::pair<int, int>> neighbours;
};

/// Options of decompose_grid_global().
struct GridDecompositionOptions {
  /// Relative band width Gamma, as in DecompositionPointOptions. >= 0.
  double gamma = 0.1;
  /// Weight lambda of the smoothness term. >= 0. 0 = independent per-point optima.
  /// Dimensionless (eps and |f_i(p) - f_i(q)| are both in the units of f_i).
  /// Below a problem-dependent threshold the penalty is exact: the LP returns
  /// the smoothest f among those with the minimal sum of eps; above it, lambda
  /// trades eps for smoothness (sum eps is non-decreasing and the total
  /// variation non-increasing in lambda). The threshold depends strongly on
  /// the units of eta: for the lift-like test row in (rad, m/s, m) it is about
  /// 1e-6, and lambda = 1e-3 gives a 400x smaller total variation for a 50%
  /// larger sum of eps. Compare with a lambda = 0 run to choose it.
  double lambda = 1e-3;
  /// As in DecompositionPointOptions. >= 0.
  double degenerate_tol = 1e-12;
  /// Per-component scales (n, > 0); empty = all ones.
  Eigen::VectorXd scales;
  /// CLP iteration limit; 0 = CLP's default (no practical limit). >= 0.
  int max_iterations = 0;
  /// CLP time limit in seconds; 0 = none. >= 0.
  double max_seconds = 0.0;
  /// Use CLP's presolve (removes the fixed columns of degenerate points, ...).
  bool presolve = true;

  /// Throws InputError naming the offending field (e.g. `lambda`).
  void Validate() const;
};

/// Result of decompose_grid_global().
struct GridDecompositionSummary {
  LpStatus status = LpStatus::SolverError;  ///< of the whole LP (degenerate points are flagged below)
  std::string message;

  Eigen::MatrixXd f;                  ///< P x n coefficients (NaN when no LP was solved)
  Eigen::VectorXd eps;                ///< P slacks, recomputed from f
  Eigen::VectorXd equality_residual;  ///< P values |sum_i f_i eta_i - F|
  std::vector<bool> degenerate;       ///< P flags: eta_p numerically zero (f = f_eq, eps = 0)

  double objective = std::numeric_limits<double>::quiet_NaN();  ///< sum eps + lambda * TV, from f
  double sum_eps = std::numeric_limits<double>::quiet_NaN();
  double max_eps = std::numeric_limits<double>::quiet_NaN();
  double total_variation = std::numeric_limits<double>::quiet_NaN();  ///< sum_pq sum_i |f_i(p) - f_i(q)|
  double max_equality_residual = std::numeric_limits<double>::quiet_NaN();
  double lambda = 0.0;

  int num_points = 0;
  int num_components = 0;
  int num_neighbours = 0;
  int num_rows = 0;
  int num_columns = 0;
  long num_nonzeros = 0;
  int num_degenerate_points = 0;
  int num_polished_points = 0;
  int iterations = 0;
  double setup_time_s = 0.0;  ///< building the LP
  double solve_time_s = 0.0;  ///< CLP

  /// One line: status, objective, iterations, time.
  std::string BriefReport() const;
  /// A table of every scalar field.
  std::string FullReport() const;
  /// Every field, including per-point eps, residuals, degenerate flags and f (rows).
  nlohmann::json to_json() const;
};

/// Solves, for one row of F over a grid of P points, the LP
///
/// \f[
///   \min \sum_p \epsilon_p + \lambda \sum_{(p,q)} \sum_i |f_i(p) - f_i(q)|
/// \f]
///
/// subject to every point's equality and band constraints (file comment). The
/// absolute values are split as `f_i(p) - f_i(q) = d+ - d-`, `d+, d- >= 0`,
/// with `lambda (d+ + d-)` in the objective (equivalent at the optimum to
/// `d >= +-(f_i(p) - f_i(q))`, with half the rows). With `lambda = 0` the edge
/// variables are left out and the LP splits into the per-point LPs. Degenerate
/// points and near-zero components are held at f_eq as in decompose_point().
/// The LP is sparse (P(2n + 1) + En rows and P(n + 1) + 2En columns for E
/// pairs) and is solved by CLP's dual simplex with steepest-edge pricing and
/// presolve (implementation notes in the .cc). Cost (one core, bench/bench_lp.cc,
/// docs/performance.md): with lambda > 0 the LP is coupled and its basis fills
/// in like a 3-D grid, growing faster than linearly in the points: about 0.4 s
/// of CPU per row of the 1320-point Function Substitution grid; lambda = 0
/// splits it into per-point LPs (decompose_point(): about 25 us per CLP solve,
/// under 1 us in closed form).
///
/// @throws InputError for inconsistent shapes, non-finite data, neighbour indices
///   out of range or invalid options.
GridDecompositionSummary decompose_grid_global(const GridDecompositionProblem& problem,
                                               const GridDecompositionOptions& options = {});

/// sum over pairs (p, q) of sum_i |f(p, i) - f(q, i)| (f is P x n).
double total_variation(const Eigen::MatrixXd& f,
                       const std::vector<std::pair<int, int>>& neighbours);

/// Axis neighbours of a full tensor grid with `dims[k]` points along axis k,
/// points numbered with the first axis fastest:
/// `p = i_0 + dims[0] * (i_1 + dims[1] * (i_2 + ...))`. Each pair once, p < q.
/// @throws InputError if a dimension is < 1 or the grid has more than INT_MAX points.
std::vector<std::pair<int, int>> grid_neighbours(const std::vector<int>& dims);

}  // namespace aerolpv

/// @file
/// Trim of the nonlinear model: find the controls (and, in some modes, the
/// angle of attack) that make the aircraft an equilibrium.
///
/// Options in, result out (Ceres style): a trim that fails to converge or
/// lands outside the limits is a `TrimResult` with diagnostics (converged,
/// residual, iterations, each limit violated and by how much), never an
/// exception. Only invalid arguments (NaN, negative speed, altitude outside
/// the atmosphere) throw `InputError`.
///
/// The paper's mode (Marcos & Balas, Section 6): straight and level flight at
/// a given `(alpha, V, h)`: `q = 0`, `theta = alpha`, and `(delta_e, sigma,
/// T_n)` zero `(alpha', q', V')`. Solved by Newton's method on the exact AD
/// Jacobian with a backtracking line search, restarted from several initial
/// guesses before it reports failure.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "aerolpv/aero/aero_options.h"
#include "aerolpv/aircraft/aircraft.h"
#include "aerolpv/model/state.h"

namespace aerolpv {

/// Options of the trim solver. Defaults work for the B747 envelope.
struct TrimOptions {
  int max_iterations = 60;          ///< Newton iterations per start
  double tolerance = 1e-11;         ///< on the scaled residual norm (g units)
  int max_restarts = 6;             ///< extra initial guesses tried after a failed start
  std::optional<Input> initial_guess;  ///< warm start (e.g. a converged neighbour)
  void Validate() const;            ///< @throws InputError naming the bad field
};

/// One limit a trim violates: which, the value, the bound and the excess.
struct TrimLimitViolation {
  std::string limit;   ///< "elevator_max", "stabilizer_min", "thrust_max", "thrust_idle", "alpha_max", ...
  double value = 0.0;  ///< in the unit below
  double bound = 0.0;
  double excess = 0.0;  ///< |value - bound| > 0
  std::string unit;     ///< "deg" or "N"
  std::string describe() const;  ///< e.g. "stabilizer 3.52 deg above its maximum 3.00 deg by 0.52 deg"
};

/// The outcome of a trim.
struct TrimResult {
  bool converged = false;   ///< residual below tolerance
  bool acceptable = false;  ///< converged and inside every limit
  State state;              ///< the trimmed state (alpha, q, V, theta, h)
  Input controls;           ///< the trim controls (thrust per engine)
  double residual_norm = 0.0;  ///< scaled residual at the solution (g units), see docs/trim.md
  int iterations = 0;          ///< Newton iterations of the successful (or last) start
  int starts = 0;              ///< initial guesses tried
  std::vector<TrimLimitViolation> violations;
  double thrust_idle_n = 0.0;  ///< thrust range available at this Mach and altitude
  double thrust_max_n = 0.0;
  std::string message;         ///< what happened, one line

  std::string BriefReport() const;
  std::string FullReport() const;
  /// JSON object with `converged`, `acceptable`, `alpha_deg`, `speed_m_s`,
  /// `altitude_m`, `elevator_deg`, `stabilizer_deg`, `thrust_n`,
  /// `residual_norm`, `iterations`, `violations` (strings), ... (no NaN).
  nlohmann::json to_json() const;
};

/// The scaled trim residual of the nonlinear model at (x, u): the three
/// accelerations `[V'/g, alpha' V/g, q' Iyy/(m g cbar)]` (in g), which are zero
/// exactly when the state is an equilibrium with q = 0 and theta = alpha.
Eigen::Vector3d scaled_trim_residual(const Aircraft& ac, const AeroOptions& aero,
                                     const StateVectord& x, const InputVectord& u);

/// The paper's trim: level flight at `(alpha, V, h)`, solving `(delta_e, sigma, T_n)`.
/// @throws InputError if an argument is not finite or is outside the model's range.
TrimResult trim_level_flight(const Aircraft& ac, const AeroOptions& aero, double alpha_rad,
                             double speed_m_s, double altitude_m, const TrimOptions& options = {});

/// Checks the controls and alpha of a converged trim against the aircraft
/// limits and the thrust available; fills `violations`, `thrust_*`, `acceptable`.
void check_trim_limits(const Aircraft& ac, TrimResult& result);

/// Throws InputError unless `(alpha, V, h)` lie in the model's range (the
/// atmosphere and the aero data) and are finite.
void validate_flight_point(const Aircraft& ac, double alpha_rad, double speed_m_s,
                           double altitude_m);

}  // namespace aerolpv

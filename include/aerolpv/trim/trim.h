// SPDX-License-Identifier: Apache-2.0
/// @file
/// Trim of the nonlinear model: find the controls (and, in some modes, the
/// angle of attack) that make the aircraft an equilibrium.
///
/// Options in, result out (Ceres style): a trim that fails to converge or
/// lands outside the limits is a `TrimResult` with diagnostics (converged,
/// residual, iterations, each limit violated and by how much), never an
/// exception. Only invalid arguments (NaN, negative speed, altitude outside
/// the atmosphere, Mach outside the data) throw `InputError`.
///
/// Every mode solves the same three equations, written as the scaled residual
///
///     r = [ V' / g,  alpha' V / g,  q' Iyy / (m g cbar) ]      (all in g)
///
/// for three unknowns, with the rest of the state fixed by the mode:
///
/// | mode           | given                     | unknowns                    | q                      | theta         |
/// |----------------|---------------------------|-----------------------------|------------------------|---------------|
/// | paper          | alpha, V, h               | elevator, stabilizer, T     | 0                      | alpha         |
/// | conventional   | V, h, gamma, one effector | alpha, other effector, T    | 0                      | alpha + gamma |
/// | climb/descent  | as conventional, gamma!=0 | alpha, other effector, T    | 0                      | alpha + gamma |
/// | pull-up        | V, h, gamma, n (or q)     | alpha, other effector, T    | g (n - cos gamma) / V  | alpha + gamma |
/// | at-alpha       | alpha, V, h, stabilizer   | elevator, q, T              | solved (n = 1 + qV/g)  | alpha         |
///
/// Solved by Newton's method on the exact AD Jacobian (AutoDiffN<3>) with a
/// backtracking line search and a Levenberg-Marquardt fallback step, from a
/// warm start (TrimOptions::initial_guess / initial_alpha_rad) or a physics
/// estimate, restarted from several initial guesses before it reports failure.
/// See docs/trim.md for the derivation, the scaling and measured numbers.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "aerolpv/core/enum_names.h"
#include "aerolpv/core/options_schema.h"
#include "aerolpv/aero/aero_options.h"
#include "aerolpv/model/aircraft.h"
#include "aerolpv/core/error.h"  // InputError, thrown for invalid arguments
#include "aerolpv/model/state.h"
#include "aerolpv/tables/outside_lookup.h"

namespace aerolpv {

/// The trim modes (see the table in the file comment).
enum class TrimMode {
  kPaper,         ///< level flight at given (alpha, V, h); solve (elevator, stabilizer, thrust)
  kConventional,  ///< given (V, h, gamma) and one fixed pitch effector; solve (alpha, other effector, thrust)
  kClimb,         ///< kConventional with gamma != 0 (climb > 0, descent < 0)
  kPullUp,        ///< steady pitch rate q = g (n - cos gamma) / V at the bottom (n > cos gamma) or top of a manoeuvre
  kAtAlpha,       ///< given (alpha, V, h), gamma = 0, stabilizer fixed; solve (elevator, q, thrust): pull-up or push-over
};

template <>
struct EnumNames<TrimMode> {
  static constexpr std::string_view kWhat = "trim mode";
  static constexpr std::array<std::pair<TrimMode, std::string_view>, 5> kNames{{
      {TrimMode::kPaper, "paper"}, {TrimMode::kConventional, "conventional"}, {TrimMode::kClimb, "climb"},
      {TrimMode::kPullUp, "pull-up"}, {TrimMode::kAtAlpha, "at-alpha"}}};
  static constexpr std::array<std::pair<TrimMode, std::string_view>, 6> kAliases{{
      {TrimMode::kPaper, "level-at-alpha"}, {TrimMode::kConventional, "level"}, {TrimMode::kClimb, "descent"},
      {TrimMode::kPullUp, "pullup"}, {TrimMode::kPullUp, "push-over"}, {TrimMode::kPullUp, "pushover"}}};
};

/// The pitch effector held fixed in the alpha-free modes.
enum class FixedEffector {
  kElevator,    ///< elevator fixed (e.g. at 0: the stabilizer trims, as the B747 does)
  kStabilizer,  ///< stabilizer fixed; the elevator trims
};

template <>
struct EnumNames<FixedEffector> {
  static constexpr std::string_view kWhat = "fixed effector";
  static constexpr std::array<std::pair<FixedEffector, std::string_view>, 2> kNames{{
      {FixedEffector::kElevator, "elevator"}, {FixedEffector::kStabilizer, "stabilizer"}}};
  static constexpr std::array<std::pair<FixedEffector, std::string_view>, 1> kAliases{{
      {FixedEffector::kStabilizer, "stabiliser"}}};
};

/// `paper`, `conventional`, `climb`, `pull-up`.
std::string_view to_string(TrimMode mode);
/// `elevator`, `stabilizer`.
std::string_view to_string(FixedEffector effector);

/// Options of the trim solver. Defaults work for the B747 envelope.
struct TrimOptions {
  int max_iterations = 60;          ///< Newton iterations per start
  double tolerance = 1e-11;         ///< on the scaled residual norm (g units)
  int max_restarts = 6;             ///< extra initial guesses tried after a failed start
  /// Warm start of the controls (e.g. a converged neighbour). In the
  /// alpha-free modes only the free effector and the thrust are used.
  /// Per call, not a setting: not in the schema.
  std::optional<Input> initial_guess;
  /// Warm start of alpha (rad) in the alpha-free modes; ignored in paper mode.
  std::optional<double> initial_alpha_rad;

  /// The solver settings, described once (core/options_schema.h).
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit(field("max_iterations", &max_iterations).at_least(1).at_most(10000)
                 .described("Newton iterations per start"));
    a->Visit(field("tolerance", &tolerance).above(0).at_most(1)
                 .described("on the scaled residual norm, g"));
    a->Visit(field("max_restarts", &max_restarts).at_least(0).at_most(1000)
                 .described("extra initial guesses tried after a failed start"));
  }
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
  TrimMode mode = TrimMode::kPaper;  ///< the mode that was solved
  bool converged = false;   ///< residual below tolerance
  bool acceptable = false;  ///< converged and inside every limit
  State state;              ///< the trimmed state (alpha, q, V, theta, h)
  Input controls;           ///< the trim controls (thrust per engine)
  /// Flight-path angle gamma = theta - alpha, rad (0 in paper mode).
  double gamma_rad = 0.0;
  /// Rate of climb h' = V sin(gamma), m/s (> 0 climbing).
  double climb_rate_m_s = 0.0;
  /// Normal load factor n = cos(gamma) + q V / g, in g: the force normal to
  /// the flight path (lift plus the thrust component) over the weight.
  double load_factor = 1.0;
  /// The effector that was held fixed (alpha-free modes only).
  std::optional<FixedEffector> fixed_effector;
  /// Scaled residual [V'/g, alpha' V/g, q' Iyy/(m g cbar)] at the solution, g.
  Eigen::Vector3d residual = Eigen::Vector3d::Zero();
  double residual_norm = 0.0;  ///< norm of `residual` (g units), see docs/trim.md
  int iterations = 0;          ///< Newton iterations of the successful (or best) start
  int starts = 0;              ///< initial guesses tried
  std::vector<TrimLimitViolation> violations;
  double thrust_idle_n = 0.0;  ///< thrust range available per engine at this Mach and altitude
  double thrust_max_n = 0.0;
  /// Table lookups outside the data range at the solution (values held at the
  /// end of the table); > 0 means the trim extrapolates.
  long clamped_lookups = 0;
  /// The first of those lookups: table, variable, value, range (found()
  /// false when clamped_lookups == 0).
  OutsideLookup first_outside;
  std::string message;         ///< what happened, one line

  std::string BriefReport() const;
  std::string FullReport() const;
  /// JSON object with `mode`, `converged`, `acceptable`, `alpha_deg`,
  /// `theta_deg`, `q_deg_s`, `speed_m_s`, `altitude_m`, `gamma_deg`,
  /// `climb_rate_m_s`, `load_factor`, `elevator_deg`, `stabilizer_deg`,
  /// `thrust_n`, `residual_norm`, `iterations`, `violations` (strings), ...
  /// Non-finite numbers are written as null.
  nlohmann::json to_json() const;
};

/// The scaled trim residual of the nonlinear model at (x, u): the three
/// accelerations `[V'/g, alpha' V/g, q' Iyy/(m g cbar)]` (in g), which are zero
/// exactly when the state is a (possibly pitching) steady equilibrium.
Eigen::Vector3d scaled_trim_residual(const Aircraft& ac, const AeroOptions& aero,
                                     const StateVectord& x, const InputVectord& u);

/// The paper's trim: level flight at `(alpha, V, h)`, solving `(delta_e, sigma, T_n)`
/// with q = 0 and theta = alpha.
/// @param alpha_rad angle of attack, rad, inside the aero data range
/// @param speed_m_s true airspeed, m/s, > 0, Mach inside the data range
/// @param altitude_m altitude, m, inside the data range
/// @throws InputError if an argument is not finite or is outside the model's range.
TrimResult trim_level_flight(const Aircraft& ac, const AeroOptions& aero, double alpha_rad,
                             double speed_m_s, double altitude_m, const TrimOptions& options = {});

/// The trim at a given `(alpha, V, h)` with gamma = 0 and the stabilizer held
/// at `stabilizer_rad` (0 for an aircraft without one): solves the elevator,
/// the pitch rate q and the thrust, with V' = alpha' = q' = 0 and theta =
/// alpha. The lift alpha gives sets the load factor n = 1 + q V / g: the
/// bottom of a pull-up (n > 1), level flight (n = 1) or the top of a
/// push-over (n < 1), the instantaneous equilibrium of trim_pull_up with
/// alpha given instead of n. It exists for every alpha of the data (q enters
/// the lift balance linearly), unlike a climb at fixed alpha, whose
/// flight-path angle folds at level flight (cos gamma = L / W). A load factor
/// outside [-1, 4] g is a violation (`load_factor_min` / `load_factor_max`),
/// not thrown. Mode kAtAlpha.
/// @throws InputError for non-finite or out-of-range arguments.
TrimResult trim_at_alpha(const Aircraft& ac, const AeroOptions& aero, double alpha_rad, double speed_m_s,
                         double altitude_m, double stabilizer_rad = 0.0, const TrimOptions& options = {});

/// The trim of the quasi-LPV models' scheduling family at `z = (alpha, V,
/// h)`, for any aircraft: the paper's level trim (trim_level_flight) when the
/// aircraft has a stabilizer, and otherwise trim_at_alpha with no stabilizer,
/// whose pitch rate is free (the aircraft has two pitch controls, the
/// elevator and the thrust, for three equations; a level trim exists only on
/// the curve alpha_1g(V, h), where q = 0). See docs/lpv.md, "Aircraft without
/// a stabilizer".
TrimResult trim_scheduling_point(const Aircraft& ac, const AeroOptions& aero, double alpha_rad,
                                 double speed_m_s, double altitude_m, const TrimOptions& options = {});

/// Conventional trim: straight flight at `(V, h)` and flight-path angle
/// `gamma` with one pitch effector fixed, solving alpha, the other effector
/// and the thrust (q = 0, theta = alpha + gamma).
/// The result has mode kConventional for gamma = 0 and kClimb otherwise.
/// @param speed_m_s true airspeed, m/s, > 0, Mach inside the data range
/// @param altitude_m altitude, m, inside the data range
/// @param gamma_rad flight-path angle, rad, in [-30, 30] deg (0: level)
/// @param fixed the effector held at `fixed_value_rad` (rad, inside its limits)
/// @throws InputError for non-finite or out-of-range arguments.
TrimResult trim_conventional(const Aircraft& ac, const AeroOptions& aero, double speed_m_s,
                             double altitude_m, double gamma_rad, FixedEffector fixed,
                             double fixed_value_rad, const TrimOptions& options = {});

/// The level flight an aircraft starts from at `(V, h)`: for an aircraft
/// with a stabilizer the paper's level trim at `alpha_rad`
/// (trim_level_flight); for one without, the level trim with the elevator
/// trimming and the stabilizer at 0 (trim_conventional), whose alpha is
/// fixed by V and h (two pitch controls, the elevator and the thrust, for
/// three equations), so `alpha_rad` is not used. The one place this rule is
/// written: a simulation's start, the Function Substitution trim point of the
/// CLI and of Python.
/// @throws InputError as the trim it calls.
TrimResult trim_level_start(const Aircraft& ac, const AeroOptions& aero, double alpha_rad, double speed_m_s,
                            double altitude_m, const TrimOptions& options = {});

/// Climb (gamma > 0) or descent (gamma < 0) at constant speed: the same
/// equations as trim_conventional; the result reports h' = V sin(gamma) in
/// `climb_rate_m_s` and has mode kClimb.
TrimResult trim_climb(const Aircraft& ac, const AeroOptions& aero, double speed_m_s,
                      double altitude_m, double gamma_rad, FixedEffector fixed,
                      double fixed_value_rad, const TrimOptions& options = {});

/// Pull-up (n > cos gamma) or push-over (n < cos gamma) at load factor `n`:
/// the instantaneous equilibrium at the bottom or top of the manoeuvre, with
/// the steady pitch rate `q = g (n - cos gamma) / V`, theta = alpha + gamma,
/// and V' = 0, alpha' = 0 (so gamma' = q), q' = 0. Here n is the force normal
/// to the flight path over the weight, n = (L + N T sin(alpha + eps)) / (m g).
/// @param load_factor n, in g, in [-1, 4]
/// @throws InputError for non-finite or out-of-range arguments.
TrimResult trim_pull_up(const Aircraft& ac, const AeroOptions& aero, double speed_m_s,
                        double altitude_m, double gamma_rad, double load_factor,
                        FixedEffector fixed, double fixed_value_rad,
                        const TrimOptions& options = {});

/// Pitch rate of a pull-up at load factor `n`: q = g (n - cos gamma) / V, rad/s.
double pull_up_pitch_rate(double load_factor, double speed_m_s, double gamma_rad);
/// Load factor of a pull-up at pitch rate `q`: n = cos gamma + q V / g.
double pull_up_load_factor(double pitch_rate_rad_s, double speed_m_s, double gamma_rad);

/// Checks the controls, alpha and the load factor of a trim against the
/// aircraft limits, the thrust available and the load factors [-1, 4] g;
/// fills `violations`, `thrust_*`, `acceptable`.
void check_trim_limits(const Aircraft& ac, TrimResult& result);

/// Throws InputError unless `(alpha, V, h)` lie in the model's range (the
/// atmosphere and the aero data: alpha, altitude, Mach) and are finite.
void validate_flight_point(const Aircraft& ac, double alpha_rad, double speed_m_s,
                           double altitude_m);

/// Throws InputError unless `(V, h)` are finite, V > 0, h and the Mach
/// number V / a(h) inside the data range.
void validate_speed_altitude(const Aircraft& ac, double speed_m_s, double altitude_m);

}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
// Internal to src/trim: the Newton / Levenberg-Marquardt solver shared by
// every trim mode (trim.cc), the trim functions (trim_functions.cc) and the
// trim map (trim_map.cc). Not installed; the public API is include/aerolpv/trim.
#pragma once

#include <array>

#include <Eigen/Core>

#include "aerolpv/aero/aero_options.h"
#include "aerolpv/model/aircraft.h"
#include "aerolpv/model/state.h"
#include "aerolpv/trim/trim.h"

namespace aerolpv::trim_internal {

/// The fixed part of one trim problem and the layout of its three unknowns
/// `p` (all of order one):
///   alpha given (paper):   p = [elevator_rad, stabilizer_rad, T / thrust_scale]
///   alpha free (others):   p = [alpha_rad, free effector rad, T / thrust_scale]
///   q free (at-alpha):     p = [elevator_rad, q_rad_s, T / thrust_scale],
///                          stabilizer at fixed_value_rad
struct TrimProblem {
  double speed_m_s = 0.0;
  double altitude_m = 0.0;
  double gamma_rad = 0.0;         ///< theta = alpha + gamma
  double pitch_rate_rad_s = 0.0;  ///< q of the state
  bool alpha_free = false;
  bool q_free = false;  ///< at-alpha: the pitch rate q is the second unknown (alpha_free == false)
  double alpha_rad = 0.0;  ///< given alpha (alpha_free == false)
  FixedEffector fixed = FixedEffector::kElevator;
  double fixed_value_rad = 0.0;
  double thrust_scale_n = 1.0;  ///< weight per engine, N
  double alpha_lo_rad = 0.0;    ///< box on alpha (alpha_free): the aero data range
  double alpha_hi_rad = 0.0;
};

/// Row scale factors of [V', alpha', q'] to g units.
Eigen::Vector3d residual_scales(const Aircraft& ac, double speed_m_s);

/// Weight per engine, N: the scale of the thrust unknown.
double thrust_scale(const Aircraft& ac);

/// The state and input of unknowns `p`.
void state_and_input(const TrimProblem& prob, const Eigen::Vector3d& p, StateVectord& x,
                     InputVectord& u);

/// Unknowns `p` of a state/input pair (inverse of state_and_input).
Eigen::Vector3d unknowns_of(const TrimProblem& prob, double alpha_rad, const Input& u);

/// At most this many initial guesses per solve.
inline constexpr int kMaxGuesses = 16;

/// A fixed-capacity list of initial guesses (no allocation).
struct GuessList {
  std::array<Eigen::Vector3d, kMaxGuesses> items;
  int size = 0;
  void push(const Eigen::Vector3d& g) {
    if (size < kMaxGuesses) items[static_cast<size_t>(size++)] = g;
  }
};

/// The outcome of a solve (the best start).
struct SolveOutcome {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  double norm = 0.0;
  int iterations = 0;  ///< iterations of the returned start
  int starts = 0;      ///< starts tried
  bool converged = false;
  /// The lookups outside the data of the solver's evaluation at p (counted:
  /// the solver evaluated there).
  LookupCounter counter;
  bool counted = false;
};

/// Newton from each guess in turn (at most options.max_restarts + 1 of them)
/// until one converges; returns the converged start or the one with the
/// smallest residual.
SolveOutcome solve(const Aircraft& ac, const AeroOptions& aero, const TrimProblem& prob,
                   const GuessList& guesses, const TrimOptions& options);

/// The warm start first (if any); only if it fails are the cold guesses of
/// `make_cold()` (a GuessList) built and tried, so a warm-started solve costs
/// no table scans for the physics estimate. The warm start counts as one
/// start of the options.max_restarts + 1 allowed.
template <class MakeCold>
SolveOutcome solve_warm_then_cold(const Aircraft& ac, const AeroOptions& aero,
                                  const TrimProblem& prob, const Eigen::Vector3d* warm,
                                  MakeCold&& make_cold, const TrimOptions& options) {
  if (warm == nullptr) return solve(ac, aero, prob, make_cold(), options);
  GuessList first;
  first.push(*warm);
  SolveOutcome o = solve(ac, aero, prob, first, options);
  if (o.converged || options.max_restarts == 0) return o;
  TrimOptions rest = options;
  rest.max_restarts = options.max_restarts - 1;
  SolveOutcome cold = solve(ac, aero, prob, make_cold(), rest);
  cold.starts += o.starts;
  if (cold.converged || !(o.norm < cold.norm)) return cold;
  o.starts = cold.starts;
  return o;
}

/// A first estimate of the trim unknowns from the lift and drag tables: alpha
/// from inverting CL_basic(alpha_w, M) at the lift the load factor needs, and
/// the thrust from the drag polar and the weight component along the path.
struct PhysicsEstimate {
  double alpha_rad;
  double thrust_scaled;  ///< T / thrust_scale
};
PhysicsEstimate physics_estimate(const Aircraft& ac, double speed_m_s, double altitude_m,
                                 double gamma_rad, double load_factor);

/// The load factor the static lift at `alpha` (controls at zero) gives in
/// level flight, n = CL qS / W: a first guess of the at-alpha trim's q.
double load_factor_estimate(const Aircraft& ac, double alpha_rad, double speed_m_s, double altitude_m);

/// Fills the result fields common to every mode from a solve: state,
/// controls, residual, flight path, load factor, clamped lookups, limits,
/// message.
TrimResult finish_result(const Aircraft& ac, const AeroOptions& aero, const TrimProblem& prob,
                         const SolveOutcome& outcome, TrimMode mode, bool with_message = true);

}  // namespace aerolpv::trim_internal

// SPDX-License-Identifier: Apache-2.0
/// @file
/// The error index of Marcos & Balas (2001), eqs. (34)-(35): how far a
/// quasi-LPV run is from the nonlinear run, state by state.
///
///     J_i = (1 / t_f) * integral_0^t_f (y_i(t) - y~_i(t))^2 / S_i(t) dt,    J = sum_i J_i
///
/// for the states (alpha, V, h, theta, q) in this order (the paper's J1..J5),
/// y the nonlinear (reference) run and y~ the other. The paper's scaling is
/// S = [(pi/180)^2, V_nl(t)^2, h_nl(t)^2, theta_nl(t)^2, (pi/180)^2]: alpha and q
/// are compared in degrees (absolute), V, h and theta relative to the
/// nonlinear run. The paper's "average" column is this sum J.
///
/// Robustness: theta_nl (and in principle h_nl, V_nl) can cross zero, where
/// the relative scaling divides by zero. The denominator is therefore
/// `max(y_nl,i(t)^2, floor_i^2)` with floors 1 deg for theta, 1 m for h and
/// 1 m/s for V (options); the number of samples where a floor was active is
/// reported, so a user sees when the index is no longer the paper's.
///
/// Quadrature: the composite trapezoidal rule on the simulator's output
/// samples, which must be the same time grid for both runs (the simulator
/// samples at k / rate, so runs with the same options share it). If the
/// compared run ended early (a quasi-LPV model that left the trim map), the
/// index is computed over the common span [0, t_common] with 1/t_common, and
/// `coverage = t_common / t_f` < 1 is reported.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "aerolpv/model/state.h"

namespace aerolpv {

/// Options of the error index.
struct ErrorIndexOptions {
  double theta_floor_rad = 3.14159265358979323846 / 180.0;  ///< floor of |theta_nl| in S_4
  double altitude_floor_m = 1.0;                             ///< floor of |h_nl| in S_3
  double speed_floor_m_s = 1.0;                              ///< floor of |V_nl| in S_2
  void Validate() const;  ///< @throws InputError naming the field
};

/// The five indices in the paper's order and their sum.
struct ErrorIndex {
  /// Paper order: J1 alpha, J2 V, J3 h, J4 theta, J5 q.
  static constexpr std::array<const char*, 5> kNames = {"alpha", "speed", "altitude", "theta", "q"};
  std::array<double, 5> j{};  ///< J_1..J_5
  double sum = 0.0;           ///< J = sum of J_i (the paper's "average" column)
  double t_final_s = 0.0;     ///< the reference run's final time
  double t_common_s = 0.0;    ///< span compared
  double coverage = 0.0;      ///< t_common / t_final (1 for a complete run)
  long samples = 0;           ///< samples compared
  long floored_samples = 0;   ///< samples where a floor replaced a scale
  std::string BriefReport() const;
  nlohmann::json to_json() const;
};

/// Error index of `other` against `reference` (the nonlinear run); samples at
/// the same times (checked to 1e-9 s).
/// @throws InputError if the grids differ, a run is empty or not finite.
ErrorIndex error_index(const std::vector<double>& time_s, const std::vector<StateVectord>& reference,
                       const std::vector<double>& other_time_s,
                       const std::vector<StateVectord>& other,
                       const ErrorIndexOptions& options = {});

}  // namespace aerolpv

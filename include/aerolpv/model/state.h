// SPDX-License-Identifier: Apache-2.0
/// @file
/// Named states and inputs of the longitudinal model, with their units.
///
/// State vector `x = [alpha, q, V, theta, h]` (rad, rad/s, m/s, rad, m) and
/// input vector `u = [delta_e, sigma, T_n]` (rad, rad, N per engine), as in
/// Marcos & Balas (2001). Code indexes these vectors only through the named
/// constants below; `State` and `Input` are the named forms used at public
/// boundaries, with the unit in every field name.
#pragma once

#include <array>
#include <string_view>

#include <Eigen/Core>

namespace aerolpv {

inline constexpr int kNumStates = 5;
inline constexpr int kNumInputs = 3;

/// Indices into a state vector.
struct StateIndex {
  static constexpr int kAlpha = 0;      ///< angle of attack, rad
  static constexpr int kPitchRate = 1;  ///< pitch rate q, rad/s
  static constexpr int kSpeed = 2;      ///< true airspeed V, m/s
  static constexpr int kPitch = 3;      ///< pitch angle theta, rad
  static constexpr int kAltitude = 4;   ///< altitude h, m
};

/// Indices into the quasi-LPV scheduling vector z = [alpha, V, h] (rad, m/s, m).
struct SchedulingIndex {
  static constexpr int kAlpha = 0;     ///< angle of attack, rad
  static constexpr int kSpeed = 1;     ///< true airspeed, m/s
  static constexpr int kAltitude = 2;  ///< altitude, m
};

/// Indices into the non-scheduling vector w = [q, theta] (rad/s, rad).
struct NonSchedulingIndex {
  static constexpr int kPitchRate = 0;  ///< q, rad/s
  static constexpr int kPitch = 1;      ///< theta, rad
};

/// Indices into an input vector.
struct InputIndex {
  static constexpr int kElevator = 0;    ///< elevator delta_e (inboard = outboard), rad, + trailing edge down
  static constexpr int kStabilizer = 1;  ///< horizontal stabilizer sigma, rad, + leading edge up
  static constexpr int kThrust = 2;      ///< thrust per engine T_n, N (four engines commanded together)
};

/// Machine names of the states, in index order (CSV/JSON keys add units).
inline constexpr std::array<std::string_view, kNumStates> kStateNames = {"alpha", "q", "speed",
                                                                          "theta", "altitude"};
/// SI units of the states, in index order.
inline constexpr std::array<std::string_view, kNumStates> kStateUnits = {"rad", "rad/s", "m/s",
                                                                          "rad", "m"};
/// Machine names of the inputs, in index order.
inline constexpr std::array<std::string_view, kNumInputs> kInputNames = {"elevator", "stabilizer",
                                                                          "thrust"};
/// SI units of the inputs, in index order.
inline constexpr std::array<std::string_view, kNumInputs> kInputUnits = {"rad", "rad", "N"};

template <class T>
using StateVector = Eigen::Matrix<T, kNumStates, 1>;
template <class T>
using InputVector = Eigen::Matrix<T, kNumInputs, 1>;
using StateVectord = StateVector<double>;
using InputVectord = InputVector<double>;

/// The state with named, unit-carrying fields.
struct State {
  double alpha_rad = 0.0;
  double q_rad_s = 0.0;
  double speed_m_s = 0.0;
  double theta_rad = 0.0;
  double altitude_m = 0.0;

  StateVectord to_vector() const {
    StateVectord x;
    x << alpha_rad, q_rad_s, speed_m_s, theta_rad, altitude_m;
    return x;
  }
  static State from_vector(const StateVectord& x) {
    return {x(StateIndex::kAlpha), x(StateIndex::kPitchRate), x(StateIndex::kSpeed),
            x(StateIndex::kPitch), x(StateIndex::kAltitude)};
  }
};

/// The controls with named, unit-carrying fields.
struct Input {
  double elevator_rad = 0.0;
  double stabilizer_rad = 0.0;
  double thrust_n = 0.0;  ///< per engine

  InputVectord to_vector() const {
    InputVectord u;
    u << elevator_rad, stabilizer_rad, thrust_n;
    return u;
  }
  static Input from_vector(const InputVectord& u) {
    return {u(InputIndex::kElevator), u(InputIndex::kStabilizer), u(InputIndex::kThrust)};
  }
};

}  // namespace aerolpv

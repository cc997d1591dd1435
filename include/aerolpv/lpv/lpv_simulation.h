// SPDX-License-Identifier: Apache-2.0
/// @file
/// Time simulation of a gridded LPV system along a parameter trajectory
/// (LPVTools' `lpvlsim`): the system is interpolated multilinearly between
/// grid nodes, the trajectory gives the parameters and their rates, and the
/// project's DOPRI5 (sim/dopri5.h) integrates
///
/// \f[ \dot x = A(\rho(t)) x + B(\rho(t)) u(t), \quad y = C(\rho(t)) x + D(\rho(t)) u(t). \f]
///
/// Leaving the grid (a parameter outside its range: the system is held at
/// the nearest edge), touching a masked node, or exceeding a rate bound is
/// counted at every output sample and reported, never silent; with
/// `stop_on_violation` the run ends at the first one. Parameters named
/// `<p>_rate` (a rate-dependent controller's) take the rate of `<p>`.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "aerolpv/core/enum_names.h"
#include "aerolpv/lpv/gridded_lpv_system.h"
#include "aerolpv/sim/dopri5.h"

namespace aerolpv::lpv {

/// rho(t) and rho_dot(t) over the system's base parameters (those not named
/// `<p>_rate`), in the system's parameter order.
struct ParameterTrajectory {
  std::function<Eigen::VectorXd(double t)> value;
  std::function<Eigen::VectorXd(double t)> rate;
};

struct LpvSimulationOptions {
  double duration_s = 10.0;
  double output_step_s = 0.01;
  Dopri5Options integrator{};
  bool stop_on_violation = false;
};

enum class LpvSimulationStatus { kCompleted, kStoppedOnViolation, kIntegratorFailure };
std::string_view to_string(LpvSimulationStatus status);

struct LpvSimulationResult {
  LpvSimulationStatus status = LpvSimulationStatus::kCompleted;
  std::string message;
  std::vector<double> time_s;
  Eigen::MatrixXd states;      ///< num_states x samples
  Eigen::MatrixXd outputs;     ///< num_outputs x samples
  Eigen::MatrixXd parameters;  ///< base parameters x samples
  int samples_outside_grid = 0;   ///< some parameter outside its grid range
  int samples_on_masked_cell = 0; ///< interpolation touched a dropped node
  int samples_rate_violation = 0; ///< some rate outside its bounds
  double first_violation_time_s = -1.0;
  long rhs_evaluations = 0;
};

}  // namespace aerolpv::lpv
namespace aerolpv {
template <>
struct EnumNames<lpv::LpvSimulationStatus> {
  static constexpr std::string_view kWhat = "LPV simulation status";
  static constexpr std::array<std::pair<lpv::LpvSimulationStatus, std::string_view>, 3> kNames{{
      {lpv::LpvSimulationStatus::kCompleted, "completed"},
      {lpv::LpvSimulationStatus::kStoppedOnViolation, "stopped_on_violation"},
      {lpv::LpvSimulationStatus::kIntegratorFailure, "integrator_failure"}}};
};
}  // namespace aerolpv
namespace aerolpv::lpv {

/// The system interpolated at a parameter point (full parameter vector,
/// including `_rate` parameters). `outside`/`masked` report whether the
/// point was clamped to the grid or touched a masked node.
lti::StateSpace interpolate(const GriddedLpvSystem& system, const Eigen::VectorXd& point,
                            bool* outside = nullptr, bool* masked = nullptr);

/// Simulates from `x0` under the input `u(t)` (num_inputs).
LpvSimulationResult simulate_lpv(const GriddedLpvSystem& system, const ParameterTrajectory& trajectory,
                                 const std::function<Eigen::VectorXd(double t)>& input,
                                 const Eigen::VectorXd& x0, const LpvSimulationOptions& options = {});

/// Empirical lower estimate of the induced L2 gain: the largest
/// ||y||_2 / ||u||_2 over `trials` random admissible trajectories (random
/// smooth parameter paths inside the grid and its rate bounds) and random
/// smooth inputs, from x0 = 0 over `duration_s`. Deterministic for a seed.
struct EmpiricalGain {
  double gain = 0.0;
  int trials = 0;
  int violations = 0;  ///< samples outside the grid or rate bounds (should be 0)
};
EmpiricalGain estimate_l2_gain(const GriddedLpvSystem& system, int trials, double duration_s,
                               unsigned seed);

}  // namespace aerolpv::lpv

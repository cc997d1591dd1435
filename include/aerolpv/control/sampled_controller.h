// SPDX-License-Identifier: Apache-2.0
/// @file
/// A gridded LPV controller implemented as a flight computer would run it:
/// sampled at a fixed period, each node's realization discretized once by
/// zero-order hold (lti/realization.h), and the discrete matrices
/// interpolated multilinearly at the measured scheduling parameters at every
/// sample,
///
/// \f[ \begin{bmatrix} x_{k+1} \\ u_k \end{bmatrix} =
///     \sum_c w_c(\rho_k, \dot\rho_k)
///     \begin{bmatrix} \Phi_c & \Gamma_c \\ C_c & D_c \end{bmatrix}
///     \begin{bmatrix} x_k \\ y_k \end{bmatrix}. \f]
///
/// Interpolating the discretized nodes instead of discretizing the
/// interpolated system differs by O(dt) in the cell interior and is exact at
/// the nodes. A parameter named `<p>_rate` (a rate-dependent controller's,
/// lpv/lpv_synthesis.h) takes the measured rate of `<p>`.
///
/// Nothing is silent: every sample whose parameters are outside the grid
/// (held at the edge), whose rates are outside the rate bounds (held at the
/// bound), or whose interpolation touches a masked node (that node's weight
/// is given to the active corners) is counted, with the first time. A
/// parameter with a one-point grid (an LTI controller designed at one point)
/// is not a schedule: it is neither interpolated nor counted.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include "aerolpv/lpv/gridded_lpv_system.h"

namespace aerolpv::control {

/// Counts of the samples where the controller left its design region.
struct SchedulingViolations {
  long samples = 0;
  long outside_grid = 0;      ///< some parameter outside its grid (held at the edge)
  long rate_violation = 0;    ///< some rate outside its bounds (held at the bound for `_rate` parameters)
  long on_masked_cell = 0;    ///< the interpolation touched a masked node
  double first_violation_time_s = -1.0;  ///< -1: none
  std::string first_violation;           ///< what, where: `speed = 262.1 m/s above 260`
  /// Per base parameter: samples below / above its grid.
  std::vector<long> below, above;

  bool any() const { return outside_grid + rate_violation + on_masked_cell > 0; }
  nlohmann::json to_json(const std::vector<std::string>& parameter_names) const;
};

class SampledLpvController {
 public:
  /// `controller`: inputs = measurements, outputs = commands. Throws
  /// InputError for a non-positive sample time or an empty controller.
  SampledLpvController(const lpv::GriddedLpvSystem& controller, double sample_time_s);

  double sample_time_s() const { return dt_; }
  int num_states() const { return n_; }
  int num_inputs() const { return m_; }
  int num_outputs() const { return p_; }
  /// The base scheduling parameters (not `_rate`), in the controller's order.
  const std::vector<std::string>& parameter_names() const { return base_names_; }

  /// Zeroes the state and the counters.
  void reset();
  /// One sample at time `t_s`: `rho`, `rho_rate` over the base parameters;
  /// `y` the measurements. Returns `u_k` and advances the state.
  Eigen::VectorXd step(double t_s, const Eigen::VectorXd& rho, const Eigen::VectorXd& rho_rate,
                       const Eigen::VectorXd& y);
  const Eigen::VectorXd& state() const { return x_; }
  const SchedulingViolations& violations() const { return violations_; }

 private:
  struct Param {
    std::vector<double> grid;
    int base = -1;      ///< for a `_rate` parameter: the base parameter it follows
    int slot = -1;      ///< for a base parameter: its index among the base parameters
    bool is_rate = false;
    double rate_min = 0.0, rate_max = 0.0;  ///< of a base parameter
    bool rate_bounded = false;
  };
  double dt_ = 0.0;
  int n_ = 0, m_ = 0, p_ = 0;
  std::vector<Param> params_;
  std::vector<std::string> base_names_;
  std::vector<int> base_index_;          ///< base parameter k -> parameter index
  std::vector<Eigen::MatrixXd> nodes_;   ///< [Phi Gamma; C D] per node
  std::vector<bool> active_;
  Eigen::VectorXd x_;
  Eigen::VectorXd xy_;                   ///< [x; y] work vector
  Eigen::VectorXd acc_;
  SchedulingViolations violations_;
};

}  // namespace aerolpv::control

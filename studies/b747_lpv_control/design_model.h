// SPDX-License-Identifier: Apache-2.0
/// @file
/// The design model of the 747 flight-control study: the longitudinal
/// Jacobian LPV model along trimmed level flight, scheduled on true airspeed
/// and altitude, with the stabilizer as the trim device and the elevator at
/// zero (trim_conventional), and the actuators and sensors around it.
///
/// At every node `(V, h)` of the grid the aircraft is trimmed in level flight
/// with `delta_e = 0` (solving alpha, stabilizer and thrust) and linearised
/// there by AD (linear/linearize.h). A node is active when that trim is
/// acceptable (converged inside every control, alpha and thrust limit).
///
/// Two LPV systems come from the nodes:
/// * `open_loop`: the full five-state model (alpha, q, V, theta, h) with all
///   three inputs, used to compare with the nonlinear model (error index);
/// * `aircraft`: the four-state design plant (alpha, q, V, theta; the height
///   mode is left to the outer altitude loop and to scheduling), inputs the
///   elevator (rad) and the thrust deviation in kN per engine, outputs the
///   measured `q`, `gamma = theta - alpha` (inertial), `V`, `theta`, `alpha`.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "aerolpv/aero/aero_options.h"
#include "aerolpv/model/aircraft.h"
#include "aerolpv/control/actuator.h"
#include "aerolpv/linear/linearize.h"
#include "aerolpv/lpv/gridded_lpv_system.h"
#include "aerolpv/model/dynamic_model.h"
#include "aerolpv/trim/trim.h"

namespace aerolpv::studies::b747_control {

/// The aerodynamic configuration of the study: the complete model in the
/// CR-2144 configuration of docs/validation.md ("After"): cruise-drag,
/// Cm(alpha, M) and Cm_M corrections on, load-factor terms off.
AeroOptions study_aero_options();

/// Thrust is scaled to kN per engine in the design plant.
inline constexpr double kThrustScaleN = 1000.0;

struct EnvelopeOptions {
  std::vector<double> speed_m_s = {170.0, 192.5, 215.0, 237.5, 260.0};
  std::vector<double> altitude_m = {5000.0, 8000.0, 11000.0};
  /// Rate bounds of the scheduling parameters (docs/control.md, "Rate
  /// bounds"): |V'| <= 1 m/s^2, |h'| <= 15 m/s.
  double speed_rate_bound_m_s2 = 1.0;
  double climb_rate_bound_m_s = 15.0;
  /// InputError naming the field unless each grid has >= 2 strictly
  /// increasing finite values, every (V, h) is in the model's range and the
  /// rate bounds are > 0.
  void validate(const Aircraft& ac) const;
};

/// One grid node: its trim and linearisation.
struct DesignNode {
  double speed_m_s = 0.0;
  double altitude_m = 0.0;
  TrimResult trim;
  LinearModel linear;
  bool active = false;
};

struct Actuators {
  control::FirstOrderActuator elevator;  ///< rad
  control::FirstOrderActuator engine;    ///< N per engine; limits set per flight condition
};
/// Elevator servo 1/(0.067 s + 1) (15 rad/s), -23/+15 deg, 37 deg/s; engine
/// lag 1/(2 s + 1). Sources in docs/control.md.
Actuators study_actuators(const Aircraft& ac);

/// One-sigma sensor noise (docs/control.md).
struct SensorNoise {
  double q_rad_s = 0.1 * 3.14159265358979323846 / 180.0;
  double gamma_rad = 0.1 * 3.14159265358979323846 / 180.0;
  double theta_rad = 0.1 * 3.14159265358979323846 / 180.0;
  double speed_m_s = 0.5;
  double altitude_m = 3.0;
};

struct DesignModel {
  EnvelopeOptions envelope;
  std::vector<DesignNode> nodes;  ///< first parameter (speed) fastest
  std::vector<bool> mask;
  lpv::GriddedLpvSystem open_loop;  ///< 5 states, inputs elevator/stabilizer/thrust (SI), outputs = states
  lpv::GriddedLpvSystem aircraft;   ///< 4-state design plant (see file comment)
  int num_active() const;
  /// Index of the node at (speed, altitude) grid indices.
  int node_index(int i_speed, int i_altitude) const {
    return i_speed + static_cast<int>(envelope.speed_m_s.size()) * i_altitude;
  }
  nlohmann::json to_json() const;
};

DesignModel build_design_model(const Aircraft& ac, const AeroOptions& aero, const EnvelopeOptions& envelope);

/// The four-state design plant of one linearisation (see the file comment).
lti::StateSpace design_plant_node(const LinearModel& linear);

/// Acceptability of the level trim on a finer (V, h) map, for the figure of
/// the manoeuvre path over the acceptable-trim region.
struct TrimRegion {
  std::vector<double> speed_m_s, altitude_m;
  std::vector<int> acceptable;  ///< speed fastest; 1 acceptable, 0 not
};
TrimRegion level_trim_region(const Aircraft& ac, const AeroOptions& aero, std::vector<double> speed_m_s,
                             std::vector<double> altitude_m);

/// The cell of a strictly increasing grid (>= 2 points) that holds `x`:
/// the lower index, the weight `t` in [0, 1] within it, and whether `x` was
/// outside the grid (then held at the edge). Shared by the design model's
/// interpolation and the trim-thrust feed-forward (closed_loop.h).
struct GridCell {
  int lo = 0;
  double t = 0.0;
  bool outside = false;
};
GridCell grid_cell(const std::vector<double>& grid, double x);

/// The gridded Jacobian model as a simulatable model (the LPVTools way):
/// `x' = A(rho)(x - x_eq(rho)) + B(rho)(u - u_eq(rho))`, `rho = (V, h)` from
/// the state, multilinear interpolation over the active nodes (held at the
/// grid edge outside it, counted as clamped lookups).
class DesignJacobianModel final : public DynamicModel {
 public:
  explicit DesignJacobianModel(const DesignModel& model);
  std::string name() const override { return "design-jacobian"; }
  void derivatives(double t_s, const StateVectord& x, const InputVectord& u, StateVectord& xdot,
                   EvalDiagnostics& diag) const override;

 private:
  struct Node {
    StateMatrix a;
    InputMatrix b;
    StateVectord x0;
    InputVectord u0;
    bool active;
  };
  std::vector<double> v_, h_;
  std::vector<Node> nodes_;
};

}  // namespace aerolpv::studies::b747_control

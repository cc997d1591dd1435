// SPDX-License-Identifier: Apache-2.0
/// @file
/// The four controllers of the 747 study, designed on the same weighted
/// interconnection (interconnection.h), and their checks at every node:
///
/// 1. `lti`: one LTI H-infinity design at the paper's point (2.29 deg,
///    203 m/s, 7000 m; here trimmed with the stabilizer, elevator 0);
/// 2. `pointwise`: an LTI H-infinity design at every active node, put into
///    balanced realizations and interpolated (classical gain scheduling,
///    control/pointwise_scheduling.h);
/// 3. `lpv_unbounded`: the LPV design with constant X, Y (any parameter rate);
/// 4. `lpv_bounded`: the LPV design with X(V), Y(V) on the basis
///    `[1, (V - 215)/45]`, for |V'| <= the envelope's bound (altitude enters
///    rate-unbounded: X, Y do not depend on it).
///
/// Each design is checked at every active node of the grid, independently of
/// its synthesis: the frozen closed loop's stability, least damping and
/// H-infinity norm, and the loop-at-a-time gain and phase margins at the two
/// plant inputs (control/loop_margins.h); and at the centre of every cell
/// (controller and plant interpolated), where no design point lies.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "aerolpv/trim/paper_point.h"
#include "aerolpv/control/loop_margins.h"
#include "aerolpv/lpv/lpv_synthesis.h"
#include "b747_lpv_control/design_model.h"
#include "b747_lpv_control/interconnection.h"

namespace aerolpv::studies::b747_control {

enum class DesignKind { kLti, kPointwise, kLpvUnbounded, kLpvBounded };
inline constexpr DesignKind kAllDesigns[] = {DesignKind::kLti, DesignKind::kPointwise, DesignKind::kLpvUnbounded,
                                             DesignKind::kLpvBounded};
std::string_view to_string(DesignKind kind);
/// A one-line description for tables.
std::string_view describe(DesignKind kind);

/// The closed loop at one point of the grid.
struct PointCheck {
  double speed_m_s = 0.0;
  double altitude_m = 0.0;
  bool stable = false;
  double min_damping = 0.0;
  double hinf_norm = 0.0;  ///< +inf when unstable
  std::vector<control::LoopMargin> margins;  ///< elevator_cmd, thrust_cmd (nodes only)
  /// Closed-loop tracking bandwidths (nodes only): the lowest frequency where
  /// the command-to-response |T| = |1 - e/r| falls to 1/sqrt(2), for the
  /// flight-path angle and for the speed (the other command held).
  double gamma_bandwidth_rad_s = 0.0;
  double speed_bandwidth_rad_s = 0.0;
};

struct ControllerDesign {
  DesignKind kind = DesignKind::kLti;
  bool ok = false;              ///< designed and verified
  std::string message;
  /// The controller (inputs: measurements, outputs: controls). `lti` has a
  /// one-point grid (not scheduled); `lpv_bounded` also depends on the
  /// speed rate.
  lpv::GriddedLpvSystem controller;
  int order = 0;                ///< controller states plus the flight computer's two integrators
  /// The synthesis bound: the LPV induced-L2 bound (LPV designs), the H-infinity
  /// bound at the design point (lti), the largest nodal bound (pointwise).
  double gamma_bound = 0.0;
  double gamma_optimal = 0.0;   ///< before back-off
  double worst_nodal_norm = 0.0;  ///< over the active nodes, frozen closed loop
  double worst_midpoint_norm = 0.0;
  int unstable_nodes = 0, unstable_midpoints = 0;
  double worst_damping = 0.0;   ///< least damping over the nodes
  /// Over the nodes and both inputs: the smallest upward gain margin, the
  /// downward gain margin closest to 0 dB, the smallest phase margin.
  double min_gain_margin_db = 0.0, worst_lower_gain_margin_db = 0.0, min_phase_margin_deg = 0.0;
  /// Range of the tracking bandwidths over the nodes, rad/s.
  double min_gamma_bandwidth_rad_s = 0.0, max_gamma_bandwidth_rad_s = 0.0;
  double min_speed_bandwidth_rad_s = 0.0, max_speed_bandwidth_rad_s = 0.0;
  std::vector<PointCheck> nodes, midpoints;
  int syntheses = 0;
  double synthesis_time_s = 0.0;  ///< wall time (timing.json only)
  std::string note;
  nlohmann::json to_json() const;  ///< deterministic: no times
};

struct DesignOptions {
  WeightOptions weights;
  lpv::SynthesisOptions synthesis;  ///< back-off, SDP settings (the basis is set per design)
};

/// The generalized plant and the four designs.
struct DesignSet {
  lpv::GriddedLpvSystem plant;
  lti::StateSpace paper_point_plant;  ///< the generalized plant at the paper's point
  std::vector<ControllerDesign> designs;  ///< in kAllDesigns order
  const ControllerDesign& get(DesignKind kind) const;
};

/// The paper's point, the LTI design's trim: V = 203 m/s, h = 7000 m.
inline constexpr double kPaperSpeed_m_s = PaperPoint::kSpeed_m_s;
inline constexpr double kPaperAltitude_m = PaperPoint::kAltitude_m;

/// One synthesis of the study as design_controllers solves it: the plant
/// (one node for `lti` and for each `pointwise` design), the channels
/// (study_channels()) and the options. The SDP benchmark set (bench/sdp)
/// solves the same list.
struct StudySynthesis {
  DesignKind kind = DesignKind::kLti;
  std::string name;  ///< e.g. "lti", "pointwise node 3 (speed = 237.5, altitude = 5000)", "lpv_bounded"
  int node = -1;     ///< pointwise: the node of the design grid
  lpv::GriddedLpvSystem plant;
  lpv::SynthesisOptions options;
};

/// The generalized plant and every synthesis of the four designs, in
/// kAllDesigns order (pointwise: one per active node, in node order).
struct StudySyntheses {
  lpv::GriddedLpvSystem plant;
  lti::StateSpace paper_point_plant;
  std::vector<StudySynthesis> syntheses;
  std::string lti_note;  ///< the paper-point trim of the `lti` design
};
StudySyntheses study_syntheses(const Aircraft& ac, const AeroOptions& aero, const DesignModel& design,
                               const Actuators& actuators, const DesignOptions& options);

DesignSet design_controllers(const Aircraft& ac, const AeroOptions& aero, const DesignModel& design,
                             const Actuators& actuators, const DesignOptions& options);

}  // namespace aerolpv::studies::b747_control

// SPDX-License-Identifier: Apache-2.0
/// @file
/// The one path from a flight point to a simulated, summarised run: trim
/// there (paper mode), check the trim, build the model by name at that trim,
/// simulate under input increments, summarise in display units. The CLI's
/// `simulate`, Python's `aerolpv.simulate` and `compare`
/// (analysis/model_comparison.h) all go through it. Each step is also a free
/// function, so a caller that needs only the first ones (`compare` trims once
/// and builds several models) uses the same code.
///
///   trim_start (trim/trim.h, paper mode)
///     -> factory_options_at (the model's trim point defaults to the start)
///     -> make_model (qlpv/model_factory.h)
///     -> simulate (sim/simulator.h)
///     -> TrimmedSimulation::summary_json (model/display_units.h)
#pragma once

#include <array>
#include <atomic>
#include <memory>
#include <string>
#include <string_view>
#include <utility>

#include <nlohmann/json.hpp>

#include "aerolpv/aero/aero_options.h"
#include "aerolpv/model/aircraft.h"
#include "aerolpv/core/enum_names.h"
#include "aerolpv/qlpv/model_factory.h"
#include "aerolpv/sim/signals.h"
#include "aerolpv/sim/simulator.h"
#include "aerolpv/trim/paper_point.h"
#include "aerolpv/trim/trim.h"

namespace aerolpv {

/// Where a run starts: a paper-mode trim point (level flight at a given
/// angle of attack, q = 0, theta = alpha). Checked by the trim
/// (trim/trim.h), with the allowed ranges in its messages.
struct FlightPoint {
  double alpha_rad = PaperPoint::kAlphaRad;  ///< shown as alpha_deg
  double speed_m_s = PaperPoint::kSpeed_m_s;
  double altitude_m = PaperPoint::kAltitude_m;
};

/// What to do with a start trim that converged outside the limits.
enum class UnacceptableStart {
  kReject,  ///< an InputError (Python's default)
  kAccept,  ///< start from it; the trim says why it is not acceptable (the CLI warns)
};

template <>
struct EnumNames<UnacceptableStart> {
  static constexpr std::string_view kWhat = "unacceptable start trim policy";
  static constexpr std::array<std::pair<UnacceptableStart, std::string_view>, 2> kNames{{
      {UnacceptableStart::kReject, "reject"}, {UnacceptableStart::kAccept, "accept"}}};
};

/// The trim's message and each violated limit, `; `-separated.
std::string trim_problems(const TrimResult& trim);

/// Trims in paper mode at `start`; an aircraft without a stabilizer (an
/// imported one) trims level at (V, h) with the elevator, and `start`'s alpha
/// is not used.
/// @throws InputError "cannot start: the trim at alpha ... is not converged:
///   ..." when it does not converge, and "... is not acceptable: ..." when it
///   violates a limit and `policy` is kReject; or for invalid input.
TrimResult trim_start(const Aircraft& aircraft, const AeroOptions& aero, const FlightPoint& start,
                      UnacceptableStart policy);

/// `options` with the trim point (of `function`, `qlpv-form`, a
/// `jacobian-grid` node) set to the start point: the model is then at rest at
/// the start.
ModelFactoryOptions factory_options_at(ModelFactoryOptions options, const FlightPoint& start);

/// Everything one run needs besides the aircraft and the input signals.
struct TrimmedSimulationOptions {
  std::string model = "nonlinear";  ///< a make_model() name (kModelNames)
  FlightPoint start;
  UnacceptableStart unacceptable_start = UnacceptableStart::kReject;
  /// The model's options, trim point included (factory_options_at(start) for
  /// the usual "at the start point").
  ModelFactoryOptions factory = factory_options_at({}, FlightPoint{});
  SimulationOptions sim;

  /// @throws InputError naming the field.
  void Validate() const;
};

/// One run: the start trim, the model's name and the simulation.
struct TrimmedSimulation {
  TrimResult trim;
  std::string model_name;   ///< DynamicModel::name()
  SimulationResult result;  ///< a run that ended early is reported in result.summary
  double build_time_s = 0.0;

  /// The one-line summary of `aerolpv simulate --json` (status, counters,
  /// final state in display units, the trim), without the caller's keys
  /// (`aero`, `out`).
  nlohmann::json summary_json() const;
};

/// trim_start -> make_model -> simulate (see the file comment).
/// @throws InputError for invalid options, a start trim that cannot be used,
///   or a model that cannot be built; a simulation that ends early is a result.
TrimmedSimulation run_trimmed_simulation(std::shared_ptr<const Aircraft> aircraft, const AeroOptions& aero,
                                         const TrimmedSimulationOptions& options, const InputSignals& signals,
                                         const std::atomic<bool>* cancel = nullptr);

}  // namespace aerolpv

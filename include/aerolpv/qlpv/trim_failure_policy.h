// SPDX-License-Identifier: Apache-2.0
/// @file
/// What the re-trimming quasi-LPV models (Jacobian, gridded Jacobian, State
/// Transformation) do when the trim at the current scheduling point fails:
/// stop the simulation with a message naming the time and the state, or go on
/// with the unconverged / unacceptable trim values and count the failures.
///
/// The paper's own runs did both: its Jacobian model stopped with an error
/// outside the trim map (t = 20 s for the strong stabilizer doublet), and its
/// State Transformation model was fed the unacceptable trim values "to keep
/// plotting" (Marcos & Balas 2001, Sections 5-6).
///
/// What counts as a failure is a separate choice (`TrimFailureCriterion`):
/// by default a trim that converges but needs a control beyond its limit
/// (stabilizer above +3 deg, ...) is a failure -- it is outside the paper's
/// acceptable trim map (Fig. 2) -- and so is a point outside the model's data
/// range (then the trim is made at the nearest point of the range).
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <utility>

#include <Eigen/Core>

#include "aerolpv/core/enum_names.h"
#include "aerolpv/model/dynamic_model.h"
#include "aerolpv/trim/trim.h"

namespace aerolpv {

/// What to do when the trim at the current point fails.
enum class TrimFailurePolicy {
  kStop,      ///< set EvalDiagnostics::stop_requested with a message (time, state, reason)
  kContinue,  ///< use the unconverged / unacceptable trim values; count the failures
};

template <>
struct EnumNames<TrimFailurePolicy> {
  static constexpr std::string_view kWhat = "trim failure policy";
  static constexpr std::array<std::pair<TrimFailurePolicy, std::string_view>, 2> kNames{{
      {TrimFailurePolicy::kStop, "stop"}, {TrimFailurePolicy::kContinue, "continue"}}};
};

/// Which trims count as failures.
enum class TrimFailureCriterion {
  kNotAcceptable,  ///< not converged, outside the data range, or a control outside its limits
  kNotConverged,   ///< only not converged or outside the data range (limits ignored)
};

template <>
struct EnumNames<TrimFailureCriterion> {
  static constexpr std::string_view kWhat = "trim failure criterion";
  static constexpr std::array<std::pair<TrimFailureCriterion, std::string_view>, 2> kNames{{
      {TrimFailureCriterion::kNotAcceptable, "unacceptable"}, {TrimFailureCriterion::kNotConverged, "unconverged"}}};
};

/// `stop`, `continue`.
std::string_view to_string(TrimFailurePolicy policy);
/// Parses `stop` / `continue`. @throws InputError quoting the text and the allowed names.
TrimFailurePolicy parse_trim_failure_policy(std::string_view text);
/// `unacceptable`, `unconverged`.
std::string_view to_string(TrimFailureCriterion criterion);
/// Parses `unacceptable` / `unconverged`. @throws InputError quoting the text.
TrimFailureCriterion parse_trim_failure_criterion(std::string_view text);

/// Options shared by the models that trim at the current scheduling point.
struct RetrimOptions {
  TrimFailurePolicy policy = TrimFailurePolicy::kContinue;
  TrimFailureCriterion criterion = TrimFailureCriterion::kNotAcceptable;
  /// Trim solver settings. `initial_guess` is managed by the model (warm start
  /// from the previous trim) when `warm_start` is set.
  TrimOptions trim;
  /// Start each trim from the previous one (typically one Newton step).
  bool warm_start = true;

  /// @throws InputError naming the offending field (via TrimOptions::Validate).
  void Validate() const;
};

/// True if `trim` is a failure under `criterion`.
bool is_trim_failure(const TrimResult& trim, TrimFailureCriterion criterion);

/// Why a trim failed, in words: the first violated limit ("stabilizer 3.34 deg
/// above its maximum 3.00 deg by 0.34 deg") or the solver message.
std::string trim_failure_reason(const TrimResult& trim);

/// Records one trim failure at time `t_s` and scheduling point `z = [alpha, V, h]`
/// in `diag`: counts it (and its first time); with kStop also requests the stop
/// with the message "trim failed at t = 20.13 s, alpha 9.2 deg, V 180 m/s,
/// h 7400 m: <reason>" (the first stop message is kept).
void record_trim_failure(TrimFailurePolicy policy, double t_s, const Eigen::Vector3d& z,
                         std::string_view reason, EvalDiagnostics& diag);

/// `z` moved to the nearest point of the model's data range (alpha, altitude,
/// and the speed for the Mach range at that altitude); `clamped` says whether
/// it moved.
Eigen::Vector3d clamp_to_data_range(const Aircraft& ac, const Eigen::Vector3d& z, bool& clamped);

}  // namespace aerolpv

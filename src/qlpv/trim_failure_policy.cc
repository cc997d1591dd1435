// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/qlpv/trim_failure_policy.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "aerolpv/atmosphere/isa.h"
#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"

namespace aerolpv {

std::string_view to_string(TrimFailurePolicy policy) { return enum_name(policy); }

TrimFailurePolicy parse_trim_failure_policy(std::string_view text) { return parse_enum<TrimFailurePolicy>(text); }

std::string_view to_string(TrimFailureCriterion criterion) { return enum_name(criterion); }

TrimFailureCriterion parse_trim_failure_criterion(std::string_view text) { return parse_enum<TrimFailureCriterion>(text); }

void RetrimOptions::Validate() const { trim.Validate(); }

bool is_trim_failure(const TrimResult& trim, TrimFailureCriterion criterion) {
  return criterion == TrimFailureCriterion::kNotAcceptable ? !trim.acceptable : !trim.converged;
}

std::string trim_failure_reason(const TrimResult& trim) {
  if (!trim.converged) return trim.message.empty() ? std::string("trim did not converge") : trim.message;
  if (!trim.violations.empty()) return trim.violations.front().describe();
  return trim.message;
}

void record_trim_failure(TrimFailurePolicy policy, double t_s, const Eigen::Vector3d& z,
                         std::string_view reason, EvalDiagnostics& diag) {
  if (diag.trim_failures == 0) diag.first_trim_failure_time_s = t_s;
  ++diag.trim_failures;
  if (policy == TrimFailurePolicy::kStop && !diag.stop_requested) {
    diag.stop_requested = true;
    diag.stop_message = fmt::format("trim failed at t = {:.2f} s, alpha {:.2f} deg, V {:.1f} m/s, h {:.0f} m: {}",
                                    t_s, z(SchedulingIndex::kAlpha) * units::kRadToDeg, z(SchedulingIndex::kSpeed), z(SchedulingIndex::kAltitude), reason);
  }
}

Eigen::Vector3d clamp_to_data_range(const Aircraft& ac, const Eigen::Vector3d& z, bool& clamped) {
  const AircraftLimits& l = ac.limits;
  Eigen::Vector3d out = z;
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(out(i))) out(i) = 0.0;
  }
  out(0) = std::clamp(out(0), l.alpha_min_rad, l.alpha_max_rad);
  out(2) = std::clamp(out(2), l.altitude_min_m, l.altitude_max_m);
  const double a = isa(out(2)).speed_of_sound_m_s;
  // A small positive floor keeps the dynamic pressure and 1/V terms finite.
  const double mach_lo = std::max(l.mach_min, 0.05);
  out(1) = std::clamp(out(1), mach_lo * a * (1.0 + 1e-9), l.mach_max * a * (1.0 - 1e-9));
  clamped = (out - z).cwiseAbs().maxCoeff() > 0.0 || !z.allFinite();
  return out;
}

}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/analysis/error_index.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/core/validate.h"

namespace aerolpv {

void ErrorIndexOptions::Validate() const {
  require_positive("ErrorIndexOptions.theta_floor_rad", theta_floor_rad, "rad");
  require_positive("ErrorIndexOptions.altitude_floor_m", altitude_floor_m, "m");
  require_positive("ErrorIndexOptions.speed_floor_m_s", speed_floor_m_s, "m/s");
}

ErrorIndex error_index(const std::vector<double>& t, const std::vector<StateVectord>& ref,
                       const std::vector<double>& t_other, const std::vector<StateVectord>& other,
                       const ErrorIndexOptions& opt) {
  opt.Validate();
  if (t.size() != ref.size() || t_other.size() != other.size()) {
    throw InputError("error_index: times and states of a run have different lengths");
  }
  if (t.size() < 2 || t_other.size() < 2) {
    throw InputError(fmt::format("error_index: need at least 2 samples per run (reference {}, other {})",
                                 t.size(), t_other.size()));
  }
  const size_t n = std::min(t.size(), t_other.size());
  for (size_t k = 0; k < n; ++k) {
    if (std::abs(t[k] - t_other[k]) > 1e-9) {
      throw InputError(fmt::format(
          "error_index: the runs are not on the same time grid (sample {}: {} s vs {} s); "
          "simulate both with the same --rate", k, t[k], t_other[k]));
    }
    if (!ref[k].allFinite() || !other[k].allFinite()) {
      throw InputError(fmt::format("error_index: non-finite state at t = {} s", t[k]));
    }
  }
  using S = StateIndex;
  const double deg2 = units::kDegToRad * units::kDegToRad;
  // Paper order (alpha, V, h, theta, q) -> state indices.
  constexpr std::array<int, 5> kIndex = {S::kAlpha, S::kSpeed, S::kAltitude, S::kPitch, S::kPitchRate};
  ErrorIndex out;
  std::array<double, 5> prev{};
  for (size_t k = 0; k < n; ++k) {
    std::array<double, 5> integrand{};
    bool floored = false;
    for (int i = 0; i < 5; ++i) {
      const int s = kIndex[static_cast<size_t>(i)];
      const double e = ref[k](s) - other[k](s);
      double scale = deg2;
      if (s == S::kSpeed || s == S::kAltitude || s == S::kPitch) {
        const double floor = s == S::kSpeed ? opt.speed_floor_m_s
                             : s == S::kAltitude ? opt.altitude_floor_m : opt.theta_floor_rad;
        const double y = ref[k](s);
        if (std::abs(y) < floor) floored = true;
        scale = std::max(y * y, floor * floor);
      }
      integrand[static_cast<size_t>(i)] = e * e / scale;
    }
    if (floored) ++out.floored_samples;
    if (k > 0) {
      const double dt = t[k] - t[k - 1];
      for (size_t i = 0; i < 5; ++i) out.j[i] += 0.5 * dt * (integrand[i] + prev[i]);
    }
    prev = integrand;
  }
  out.t_final_s = t.back() - t.front();
  out.t_common_s = t[n - 1] - t.front();
  if (!(out.t_common_s > 0)) throw InputError("error_index: the runs span no time");
  out.coverage = out.t_common_s / out.t_final_s;
  for (double& j : out.j) j /= out.t_common_s;
  out.sum = out.j[0] + out.j[1] + out.j[2] + out.j[3] + out.j[4];
  out.samples = static_cast<long>(n);
  return out;
}

std::string ErrorIndex::BriefReport() const {
  return fmt::format("J1 {:.4e}  J2 {:.4e}  J3 {:.4e}  J4 {:.4e}  J5 {:.4e}  sum {:.4e}{}", j[0], j[1],
                     j[2], j[3], j[4], sum,
                     coverage < 1.0 ? fmt::format("  (over {:.2f} of {:.2f} s)", t_common_s, t_final_s) : "");
}

nlohmann::json ErrorIndex::to_json() const {
  nlohmann::json o;
  for (size_t i = 0; i < 5; ++i) o[fmt::format("J{}", i + 1)] = j[i];
  o["sum"] = sum;
  o["t_final_s"] = t_final_s;
  o["t_common_s"] = t_common_s;
  o["coverage"] = coverage;
  o["samples"] = samples;
  o["floored_samples"] = floored_samples;
  return o;
}

}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
/// @file
/// Checking the reproduction's settings (marcos_balas_2001/options.h) and
/// the named model slots (marcos_balas_2001/experiments.h).

#include "marcos_balas_2001/options.h"

#include <algorithm>

#include <fmt/format.h>

#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/core/validate.h"
#include "aerolpv/qlpv/scheduling_grid.h"

namespace aerolpv {

ReproductionModels ReproductionModels::from_slot_order(const std::vector<std::string>& names) {
  if (names.size() != kModelSlots.size()) {
    throw InputError(fmt::format("the reproduction needs {} models (State Transformation, Jacobian, Function "
                                 "Substitution), got {}",
                                 kModelSlots.size(), names.size()));
  }
  ReproductionModels m;
  for (size_t i = 0; i < kModelSlots.size(); ++i) m.name(kModelSlots[i]) = names[i];
  return m;
}

std::vector<double> ReproductionOptions::default_map_alpha_rad() {
  std::vector<double> a = linspace_step(-2.0, 12.0, 0.1);
  for (double& v : a) v *= units::kDegToRad;
  return a;
}

std::vector<double> ReproductionOptions::default_map_speed_m_s() { return linspace_step(120.0, 300.0, 1.0); }

void ReproductionOptions::Validate() const {
  if (duration_s != 0.0) require_in_range("ReproductionOptions.duration_s", duration_s, 1e-3, 1e6, "s");
  require_in_range("ReproductionOptions.output_rate_hz", output_rate_hz, 1e-3, 1e4, "Hz");
  factory.Validate();
  error_index.Validate();
  for (const ModelSlot slot : kModelSlots) {
    if (models.name(slot).empty()) {
      throw InputError(fmt::format("ReproductionOptions.models.{} is empty", enum_name(slot)));
    }
  }
  if (map_alpha_rad.empty() || map_speed_m_s.empty()) {
    throw InputError("ReproductionOptions: the trim map axes must not be empty");
  }
  require_finite("ReproductionOptions.map_altitude_m", map_altitude_m);
  for (const std::string& id : experiments) {
    if (std::find(kExperimentIds.begin(), kExperimentIds.end(), id) == kExperimentIds.end()) {
      throw InputError(fmt::format("unknown experiment '{}' (allowed: {})", id, fmt::join(kExperimentIds, ", ")));
    }
  }
  if (threads < 0 || threads > 1024) {
    throw InputError(fmt::format("ReproductionOptions.threads = {} is outside [0, 1024]", threads));
  }
  SimulationOptions s = sim;
  s.output_rate_hz = output_rate_hz;
  if (duration_s != 0.0) s.duration_s = duration_s;
  s.Validate();
}

bool ReproductionOptions::selected(std::string_view id) const {
  return experiments.empty() || std::find(experiments.begin(), experiments.end(), id) != experiments.end();
}

SimulationOptions ReproductionOptions::simulation(double paper_duration_s) const {
  SimulationOptions s = sim;
  s.duration_s = duration_s != 0.0 ? duration_s : paper_duration_s;
  s.output_rate_hz = output_rate_hz;
  s.Validate();
  return s;
}

}  // namespace aerolpv

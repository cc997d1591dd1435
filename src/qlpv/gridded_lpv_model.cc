// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/qlpv/gridded_lpv_model.h"

#include <chrono>
#include <optional>

#include <fmt/format.h>

#include "aerolpv/core/error.h"
#include "qlpv_internal.h"

namespace aerolpv {

void LpvGridOptions::Validate() const {
  SchedulingGrid{alpha_rad, speed_m_s, altitude_m}.Validate("LpvGridOptions");
  validate_options(*this, "LpvGridOptions");
  if (insert_point && !insert_point->allFinite()) {
    throw InputError(fmt::format("LpvGridOptions.insert_point = ({}, {}, {}) is not finite", (*insert_point)(0),
                                 (*insert_point)(1), (*insert_point)(2)));
  }
  trim.Validate();
}

int GriddedLpvModel::num_acceptable() const {
  int n = 0;
  for (uint8_t v : acceptable) n += v != 0;
  return n;
}

int GriddedLpvModel::num_converged() const {
  int n = 0;
  for (uint8_t v : converged) n += v != 0;
  return n;
}

nlohmann::json GriddedLpvModel::to_json() const {
  using qlpv_internal::json_number;
  nlohmann::json j;
  j["alpha_rad"] = alpha_rad;
  j["speed_m_s"] = speed_m_s;
  j["altitude_m"] = altitude_m;
  j["index_order"] = "alpha fastest: p = i + n_alpha (j + n_speed k)";
  nlohmann::json ja = nlohmann::json::array(), jb = nlohmann::json::array(), jx = nlohmann::json::array(),
                 ju = nlohmann::json::array(), jr = nlohmann::json::array();
  for (size_t p = 0; p < size(); ++p) {
    ja.push_back(json_matrix(a[p]));
    jb.push_back(json_matrix(b[p]));
    jx.push_back(json_vector(x_eq[p]));
    ju.push_back(json_vector(u_eq[p]));
    jr.push_back(json_vector(xdot_eq[p]));
  }
  j["A"] = ja;
  j["B"] = jb;
  j["x_eq"] = jx;
  j["u_eq"] = ju;
  j["xdot_eq"] = jr;
  j["acceptable"] = acceptable;
  j["converged"] = converged;
  j["trim_message"] = trim_message;
  return j;
}

std::string LpvGridSummary::BriefReport() const {
  std::string out = fmt::format("gridded Jacobian LPV model: {} points, {} acceptable, {} converged, built in {:.3f} s",
                                points, acceptable, converged, build_time_s);
  if (outside_data > 0) {
    out += fmt::format("; {} points outside the data (first: {}, {})", outside_data, first_outside_point,
                       first_outside.describe());
  }
  return out;
}

nlohmann::json LpvGridSummary::to_json() const {
  return {{"points", points},
          {"acceptable", acceptable},
          {"converged", converged},
          {"outside_data", outside_data},
          {"first_outside_point", first_outside_point.empty() ? nlohmann::json(nullptr) : nlohmann::json(first_outside_point)},
          {"first_outside", first_outside.found() ? first_outside.to_json() : nlohmann::json(nullptr)},
          {"build_time_s", qlpv_internal::json_number(build_time_s)},
          {"message", message}};
}

GriddedLpvModel build_gridded_lpv_model(const Aircraft& ac, const AeroOptions& aero,
                                        const LpvGridOptions& options, LpvGridSummary* summary) {
  options.Validate();
  const auto t0 = std::chrono::steady_clock::now();
  GriddedLpvModel g;
  g.alpha_rad = options.alpha_rad;
  g.speed_m_s = options.speed_m_s;
  g.altitude_m = options.altitude_m;
  if (options.insert_point) {
    g.alpha_rad = with_value_inserted(g.alpha_rad, (*options.insert_point)(0));
    g.speed_m_s = with_value_inserted(g.speed_m_s, (*options.insert_point)(1));
    g.altitude_m = with_value_inserted(g.altitude_m, (*options.insert_point)(2));
  }
  const size_t n = g.size();
  // Check the whole grid first: fail before any work.
  for (size_t k = 0; k < g.altitude_m.size(); ++k) {
    for (size_t j = 0; j < g.speed_m_s.size(); ++j) {
      for (size_t i = 0; i < g.alpha_rad.size(); ++i) {
        try {
          validate_flight_point(ac, g.alpha_rad[i], g.speed_m_s[j], g.altitude_m[k]);
        } catch (const InputError& e) {
          throw InputError(fmt::format("LpvGridOptions: grid point (alpha {:.3f} deg, V {} m/s, h {} m) is outside "
                                       "the model's range: {}",
                                       g.alpha_rad[i] * units::kRadToDeg, g.speed_m_s[j], g.altitude_m[k], e.what()));
        }
      }
    }
  }
  g.a.resize(n);
  g.b.resize(n);
  g.x_eq.resize(n);
  g.u_eq.resize(n);
  g.xdot_eq.resize(n);
  g.acceptable.assign(n, 0);
  g.converged.assign(n, 0);
  g.trim_message.assign(n, std::string());
  int outside_data = 0;
  std::string first_outside_point;
  OutsideLookup first_outside;
  for (size_t k = 0; k < g.altitude_m.size(); ++k) {
    for (size_t j = 0; j < g.speed_m_s.size(); ++j) {
      std::optional<Input> warm;
      for (size_t i = 0; i < g.alpha_rad.size(); ++i) {
        TrimOptions to = options.trim;
        if (warm) to.initial_guess = warm;
        const TrimResult tr = trim_scheduling_point(ac, aero, g.alpha_rad[i], g.speed_m_s[j], g.altitude_m[k], to);
        if (tr.converged) warm = tr.controls;
        const size_t p = g.index(i, j, k);
        g.x_eq[p] = tr.state.to_vector();
        g.u_eq[p] = tr.controls.to_vector();
        const ModelJacobians jac = model_jacobians(ac, aero, g.x_eq[p], g.u_eq[p]);
        g.a[p] = jac.a;
        g.b[p] = jac.b;
        g.xdot_eq[p] = jac.xdot;
        g.acceptable[p] = tr.acceptable ? 1 : 0;
        g.converged[p] = tr.converged ? 1 : 0;
        if (tr.clamped_lookups > 0 && outside_data++ == 0) {
          first_outside_point = fmt::format("alpha {:.4g} deg, V {:.6g} m/s, h {:.6g} m", g.alpha_rad[i] * units::kRadToDeg,
                                            g.speed_m_s[j], g.altitude_m[k]);
          first_outside = tr.first_outside;
        }
        if (!tr.acceptable) {
          g.trim_message[p] = tr.converged && !tr.violations.empty() ? tr.violations.front().describe() : tr.message;
        }
      }
    }
  }
  if (summary) {
    summary->points = static_cast<int>(n);
    summary->acceptable = g.num_acceptable();
    summary->converged = g.num_converged();
    summary->outside_data = outside_data;
    summary->first_outside_point = first_outside_point;
    summary->first_outside = first_outside;
    summary->build_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    summary->message = fmt::format("{} of {} grid points trim acceptably", summary->acceptable, n);
  }
  return g;
}

}  // namespace aerolpv

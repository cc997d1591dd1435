// SPDX-License-Identifier: Apache-2.0
// The validation runs of the 747 study (scenarios.h).

#include "b747_lpv_control/scenarios.h"

#include <algorithm>

#include <fmt/format.h>

#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"

namespace aerolpv::studies::b747_control {

namespace {

std::function<double(double)> ramp(double from, double to, double start_s, double rate) {
  return [=](double t) {
    if (t <= start_s) return from;
    const double v = from + (to > from ? rate : -rate) * (t - start_s);
    return to > from ? std::min(v, to) : std::max(v, to);
  };
}

std::function<double(double)> step(double from, double to, double at_s) {
  return [=](double t) { return t < at_s ? from : to; };
}

Scenario manoeuvre(std::string name, std::string description, double v0, double h0, double v1, double h1) {
  Scenario s;
  s.name = std::move(name);
  s.description = std::move(description);
  s.duration_s = 700.0;
  s.initial_speed_m_s = v0;
  s.initial_altitude_m = h0;
  s.speed_command_m_s = ramp(v0, v1, 10.0, 0.1);
  s.altitude_target_m = step(h0, h1, 10.0);
  return s;
}

}  // namespace

std::vector<Scenario> study_scenarios(const PaperData& paper) {
  std::vector<Scenario> out;
  for (const char* id : {"1", "2", "3"}) {
    const PaperDeflection& d = paper.deflection(id);
    Scenario s;
    s.name = std::string("regulation_") + id;
    s.description = "paper's point, deflection " + std::string(id) + ": " + d.label;
    s.duration_s = 60.0;
    s.initial_speed_m_s = 203.0;
    s.initial_altitude_m = 7000.0;
    s.speed_command_m_s = [](double) { return 203.0; };
    s.altitude_target_m = [](double) { return 7000.0; };
    s.disturbances = parse_input_specs(d.inputs, {});
    s.noise_seed = 10u + static_cast<unsigned>(id[0] - '0');
    out.push_back(std::move(s));
  }
  out.push_back(manoeuvre("climb", "climb and accelerate, 7,000 m / 185 m/s to 10,000 m / 240 m/s", 185, 7000, 240, 10000));
  out.push_back(manoeuvre("descent", "descend and decelerate, 10,000 m / 240 m/s to 7,000 m / 185 m/s", 240, 10000, 185, 7000));
  struct V {
    const char* name;
    AircraftVariant variant;
    const char* text;
  };
  const V variants[] = {
      {"climb_light", {"light 255.8 t", 255844.0, 0.0, 0.0}, "the climb at 255.8 t (CR-2144's lighter weight)"},
      {"climb_heavy", {"heavy 320 t", 320000.0, 0.0, 0.0}, "the climb at 320 t"},
      {"climb_cg_forward", {"cg 0.15 MAC", 0.0, 0.0, 0.15}, "the climb with the cg at 0.15 MAC"},
      {"climb_cg_aft", {"cg 0.32 MAC", 0.0, 0.0, 0.32}, "the climb with the cg at 0.32 MAC"},
  };
  for (const V& v : variants) {
    Scenario s = manoeuvre(v.name, v.text, 185, 7000, 240, 10000);
    s.variant = v.variant;
    out.push_back(std::move(s));
  }
  Scenario g;
  g.name = "leave_grid";
  g.description = "at 8,000 m accelerate from 230 to 275 m/s, past the grid's 260 m/s";
  g.duration_s = 300.0;
  g.initial_speed_m_s = 230.0;
  g.initial_altitude_m = 8000.0;
  g.speed_command_m_s = ramp(230.0, 275.0, 10.0, 0.3);
  g.altitude_target_m = [](double) { return 8000.0; };
  out.push_back(std::move(g));
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (out[i].noise_seed == 1u) out[i].noise_seed = 100u + static_cast<unsigned>(i);
  }
  return out;
}

void check_scenario_names(const PaperData& paper, const std::vector<std::string>& names) {
  const std::vector<Scenario> all = study_scenarios(paper);
  for (const auto& want : names) {
    if (std::none_of(all.begin(), all.end(), [&](const Scenario& s) { return s.name == want; })) {
      std::vector<std::string> known;
      for (const auto& s : all) known.push_back(s.name);
      throw InputError(fmt::format("control study: unknown scenario '{}' (known: {})", want, fmt::join(known, ", ")));
    }
  }
}

}  // namespace aerolpv::studies::b747_control

// SPDX-License-Identifier: Apache-2.0
/// @file
/// results.json (ReproductionResult::results_json(), marcos_balas_2001/result.h):
/// every number of the report, deterministic; non-finite numbers are null and
/// no wall time is written.

#include <cmath>

#include <fmt/format.h>

#include "aerolpv/core/units.h"
#include "aerolpv/version.h"
#include "marcos_balas_2001/helpers.h"
#include "marcos_balas_2001/result.h"

namespace aerolpv::marcos_balas_2001 {

namespace {

using units::kRadToDeg;

nlohmann::json comparison_row_json(const ErrorTableRow& r) {
  nlohmann::json j;
  j["model"] = r.model_label;
  j["paper_model"] = r.paper_model;
  j["deflection"] = r.deflection;
  j["run"] = r.run_key.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.run_key);
  j["status"] = std::string(to_string(r.status));
  j["message"] = r.message;
  j["ours"] = r.comparison.to_json();
  if (r.paper) {
    nlohmann::json p;
    for (size_t i = 0; i < 5; ++i) p[fmt::format("J{}", i + 1)] = r.paper->j[i] ? nlohmann::json(*r.paper->j[i]) : nlohmann::json(nullptr);
    p["sum"] = r.paper->sum ? nlohmann::json(*r.paper->sum) : nlohmann::json(nullptr);
    j["paper"] = p;
    const auto ours = complete_sum(r.comparison);
    j["sum_decades_vs_paper"] =
        ours && r.paper->sum && *ours > 0 ? json_number_or_null(std::log10(*ours / *r.paper->sum)) : nlohmann::json(nullptr);
  } else {
    j["paper"] = nullptr;
    j["sum_decades_vs_paper"] = nullptr;
  }
  return j;
}

nlohmann::json strip_times(nlohmann::json j) {
  j.erase("setup_time_s");
  j.erase("solve_time_s");
  j.erase("wall_time_s");
  return j;
}

nlohmann::json peaks_json(const std::array<double, 5>& p) {
  return {{"alpha_deg", json_number_or_null(p[0])}, {"q_deg_s", json_number_or_null(p[1])},
          {"speed_m_s", json_number_or_null(p[2])}, {"theta_deg", json_number_or_null(p[3])},
          {"altitude_m", json_number_or_null(p[4])}};
}
nlohmann::json paper_json(const PaperData& paper) {
  nlohmann::json j = {{"source", paper.source},
                      {"files", {paper.table3_file, paper.experiments_file}},
                      {"trim_point", {{"alpha_deg", paper.trim_point.alpha_deg}, {"speed_m_s", paper.trim_point.speed_m_s},
                                      {"altitude_m", paper.trim_point.altitude_m}}},
                      {"duration_s", paper.duration_s}};
  nlohmann::json defl = nlohmann::json::array();
  for (const PaperDeflection& d : paper.deflections) defl.push_back({{"id", d.id}, {"label", d.label}, {"inputs", d.inputs}});
  defl.push_back({{"id", paper.figure1.id}, {"label", paper.figure1.label}, {"inputs", paper.figure1.inputs}});
  j["deflections"] = defl;
  return j;
}

nlohmann::json simulation_json(const SimulationOptions& sim) {
  return {{"integrator", std::string(to_string(sim.integrator))},
          {"duration_s", sim.duration_s},
          {"output_rate_hz", sim.output_rate_hz},
          {"samples", static_cast<long>(std::llround(sim.duration_s * sim.output_rate_hz)) + 1},
          {"rtol", sim.rtol},
          {"atol", sim.atol},
          {"max_step_s", sim.max_step_s},
          {"fixed_step_s", sim.fixed_step_s}};
}

nlohmann::json function_substitution_json(const ModelFactoryOptions& factory) {
  const FunctionDecompositionOptions& g = factory.function_grid;
  return {{"gamma", factory.gamma},
          {"decomposition", std::string(to_string(factory.decomposition_method))},
          {"lambda", factory.lambda},
          {"grid_alpha_deg", {g.alpha_rad.front() * kRadToDeg, g.alpha_rad.back() * kRadToDeg, g.alpha_rad.size()}},
          {"grid_speed_m_s", {g.speed_m_s.front(), g.speed_m_s.back(), g.speed_m_s.size()}},
          {"grid_altitude_m", {g.altitude_m.front(), g.altitude_m.back(), g.altitude_m.size()}},
          {"insert_trim_point", g.insert_trim_point}};
}

nlohmann::json configuration_json(const ReproductionResult& R) {
  const ReproductionOptions& options = R.options;
  nlohmann::json cfg;
  cfg["aircraft"] = {{"name", R.aircraft_name}, {"mass_kg", R.mass_kg}, {"iyy_kg_m2", R.iyy_kg_m2}, {"xcg_mac", R.xcg_mac}};
  cfg["aero"] = {{"model", std::string(to_string(R.aero.model))},
                 {"drag_correction", R.aero.cruise_drag_correction},
                 {"cm_correction", R.aero.cm_mach_correction}};
  cfg["simulation"] = simulation_json(R.sim);
  cfg["error_index"] = {{"quadrature", "composite trapezoidal rule on the output samples"},
                        {"theta_floor_deg", options.error_index.theta_floor_rad * kRadToDeg},
                        {"altitude_floor_m", options.error_index.altitude_floor_m},
                        {"speed_floor_m_s", options.error_index.speed_floor_m_s},
                        {"order", {"J1 alpha", "J2 V", "J3 h", "J4 theta", "J5 q"}}};
  cfg["models"] = options.models.in_slot_order();
  cfg["trim_failure_policy"] = std::string(to_string(options.trim_failure_policy));
  cfg["trim_failure_criterion"] = std::string(to_string(options.factory.trim_failure_criterion));
  cfg["function_substitution"] = function_substitution_json(options.factory);
  cfg["trim_map"] = {{"alpha_deg", {options.map_alpha_rad.front() * kRadToDeg, options.map_alpha_rad.back() * kRadToDeg,
                                    options.map_alpha_rad.size()}},
                     {"speed_m_s", {options.map_speed_m_s.front(), options.map_speed_m_s.back(), options.map_speed_m_s.size()}},
                     {"altitude_m", options.map_altitude_m}};
  nlohmann::json sel = nlohmann::json::array();
  for (std::string_view id : kExperimentIds) {
    if (options.selected(id)) sel.push_back(std::string(id));
  }
  cfg["experiments"] = sel;
  return cfg;
}

nlohmann::json experiments_json(const ReproductionResult& R) {
  nlohmann::json ex = nlohmann::json::array();
  for (const ExperimentRecord& e : R.experiments) {
    ex.push_back({{"id", e.id}, {"title", e.title}, {"status", std::string(to_string(e.status))}, {"message", e.message}});
  }
  return ex;
}

nlohmann::json runs_json(const ReproductionResult& R) {
  nlohmann::json runs_j = nlohmann::json::object();
  for (const auto& [key, r] : R.runs) {
    nlohmann::json rj = r.run.to_json();
    // results.json keeps its schema: where a run left the data is not (yet)
    // one of the reproduction's records (four strong-doublet runs leave it;
    // docs/validation.md, "Validity").
    rj.erase("left_data");
    rj["deflection"] = r.deflection;
    rj["csv"] = r.run.simulated ? nlohmann::json("data/" + r.file_tag + ".csv") : nlohmann::json(nullptr);
    runs_j[key] = rj;
  }
  return runs_j;
}

nlohmann::json function_models_json(const ReproductionResult& R) {
  nlohmann::json fm = nlohmann::json::array();
  for (const FunctionModelRecord& m : R.function_models) {
    nlohmann::json mj = {{"label", m.label},
                         {"trim_point", {{"alpha_deg", m.point.alpha_deg}, {"speed_m_s", m.point.speed_m_s},
                                         {"altitude_m", m.point.altitude_m}}},
                         {"built", m.built},
                         {"message", m.message}};
    mj["trim"] = m.built ? m.trim.to_json() : nlohmann::json(nullptr);
    mj["decomposition"] = m.built ? strip_times(m.summary.to_json()) : nlohmann::json(nullptr);
    fm.push_back(mj);
  }
  return fm;
}

nlohmann::json figure1_json(const Figure1Record& fig1) {
  nlohmann::json f;
  f["trim_mode"] = "conventional: 203 m/s, 7000 m, level, elevator fixed at 0 deg (alpha free)";
  f["reduced_trim"] = fig1.reduced_trim.to_json();
  f["complete_trim"] = fig1.complete_trim.to_json();
  f["reduced_run"] = fig1.reduced_key;
  f["complete_run"] = fig1.complete_key;
  f["shifted_error_index"] = fig1.shifted.to_json();
  f["reduced_peak_deviation"] = peaks_json(fig1.reduced_peak);
  f["complete_peak_deviation"] = peaks_json(fig1.complete_peak);
  return f;
}

nlohmann::json figure2_json(const ReproductionResult& R) {
  const Figure2Record& fig2 = R.fig2;
  nlohmann::json f;
  f["computed"] = fig2.computed;
  f["message"] = fig2.map.message;
  if (!fig2.computed) return f;
  const TrimMapResult& m = fig2.map;
  f["points"] = m.points.size();
  f["acceptable"] = m.acceptable;
  f["converged"] = m.converged;
  f["acceptable_fraction"] = m.acceptable_fraction();
  nlohmann::json counts = nlohmann::json::object();
  for (int r = 0; r < kNumTrimMapReasons; ++r) {
    counts[std::string(to_string(static_cast<TrimMapReason>(r)))] = m.reason_counts[static_cast<size_t>(r)];
  }
  f["reason_counts"] = counts;
  f["paper_point_reason"] = fig2.paper_point_reason;
  f["band_speed_m_s"] = fig2.band_speed_m_s;
  f["band_alpha_min_deg"] = json_number_or_null(fig2.band_alpha_min_deg);
  f["band_alpha_max_deg"] = json_number_or_null(fig2.band_alpha_max_deg);
  f["acceptable_alpha_min_deg"] = json_number_or_null(fig2.alpha_min_deg);
  f["acceptable_alpha_max_deg"] = json_number_or_null(fig2.alpha_max_deg);
  f["acceptable_speed_min_m_s"] = json_number_or_null(fig2.speed_min_m_s);
  f["acceptable_speed_max_m_s"] = json_number_or_null(fig2.speed_max_m_s);
  f["csv"] = fmt::format("data/trim_map_{:g}m.csv", R.options.map_altitude_m);
  return f;
}

nlohmann::json figure_json(const ReproductionResult& R, const FigureRecord& f) {
  nlohmann::json fj = {{"id", f.id}, {"title", f.title}, {"file", f.file}, {"model", f.model_label},
                       {"deflection", f.deflection}};
  nlohmann::json series = nlohmann::json::array();
  for (const auto& [label, key] : f.series) {
    const ReproductionRun* r = R.run(key);
    series.push_back({{"label", label},
                      {"run", key},
                      {"csv", r && r->run.simulated ? nlohmann::json("data/" + r->file_tag + ".csv")
                                                    : nlohmann::json(nullptr)},
                      {"status", std::string(to_string(r ? run_outcome(r->run) : RunOutcome::kNotRun))},
                      {"message", r ? r->run.message : std::string()}});
  }
  fj["series"] = series;
  nlohmann::json ev = nlohmann::json::array();
  for (const FigureEvent& e : f.events) {
    ev.push_back({{"time_s", e.time_s}, {"kind", std::string(to_string(e.kind))}, {"text", e.text}});
  }
  fj["events"] = ev;
  if (f.id == "fig2") {
    fj["csv"] = fmt::format("data/trim_map_{:g}m.csv", R.options.map_altitude_m);
    fj["altitude_m"] = R.options.map_altitude_m;
    fj["error_index"] = nullptr;
  } else {
    fj["error_index"] = f.comparison.to_json();
  }
  return fj;
}

nlohmann::json responses_json(const ReproductionResult& R) {
  nlohmann::json resp = nlohmann::json::object();
  for (const auto& [id, r] : R.responses) {
    nlohmann::json rj = {{"run", r.run_key}, {"still_error_index", r.still.to_json()}};
    rj["alpha_deg"] = {json_number_or_null(r.alpha_min_deg), json_number_or_null(r.alpha_max_deg)};
    rj["theta_deg"] = {json_number_or_null(r.theta_min_deg), json_number_or_null(r.theta_max_deg)};
    rj["speed_m_s"] = {json_number_or_null(r.speed_min_m_s), json_number_or_null(r.speed_max_m_s)};
    rj["altitude_m"] = {json_number_or_null(r.altitude_min_m), json_number_or_null(r.altitude_max_m)};
    resp[id] = rj;
  }
  return resp;
}

nlohmann::json claims_json(const ReproductionResult& R) {
  nlohmann::json cl = nlohmann::json::array();
  for (const ClaimVerdict& c : R.claims) {
    cl.push_back({{"id", c.id},
                  {"text", c.text},
                  {"verdict", std::string(to_string(c.verdict))},
                  {"reason", c.reason},
                  {"evidence", c.evidence}});
  }
  return cl;
}

}  // namespace

}  // namespace aerolpv::marcos_balas_2001

namespace aerolpv {

nlohmann::json ReproductionResult::results_json() const {
  using namespace marcos_balas_2001;
  nlohmann::json j;
  j["schema"] = "aerolpv-reproduction-1";
  j["aerolpv_version"] = std::string(kVersion);
  j["paper"] = paper_json(paper);
  j["configuration"] = configuration_json(*this);
  j["trim"] = trim_error.empty() ? trim.to_json() : nlohmann::json({{"error", trim_error}});
  j["experiments"] = experiments_json(*this);
  j["runs"] = runs_json(*this);
  j["function_models"] = function_models_json(*this);
  nlohmann::json t2 = nlohmann::json::array();
  for (const TrimResult& t : table2_trims) t2.push_back(t.to_json());
  j["table2_trims"] = t2;
  if (options.selected("fig1")) j["fig1"] = figure1_json(fig1);
  if (options.selected("fig2")) j["fig2"] = figure2_json(*this);
  nlohmann::json figs = nlohmann::json::array();
  for (const FigureRecord& f : figures) figs.push_back(figure_json(*this, f));
  j["figures"] = figs;
  nlohmann::json t3 = nlohmann::json::array(), t4 = nlohmann::json::array();
  for (const ErrorTableRow& r : table3) t3.push_back(comparison_row_json(r));
  for (const ErrorTableRow& r : table4) t4.push_back(comparison_row_json(r));
  j["table3"] = t3;
  j["table4"] = t4;
  j["responses"] = responses_json(*this);
  j["claims"] = claims_json(*this);
  return j;
}

}  // namespace aerolpv

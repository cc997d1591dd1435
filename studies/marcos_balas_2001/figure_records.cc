// SPDX-License-Identifier: Apache-2.0
/// @file
/// The figures' records: series, error index and events of Figs. 1-8, Fig.
/// 1's shifted comparison and peaks, Fig. 2's acceptable band
/// (marcos_balas_2001/analyse.h, build_figure_records).

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "aerolpv/core/units.h"
#include "marcos_balas_2001/analyse.h"
#include "marcos_balas_2001/helpers.h"

namespace aerolpv::marcos_balas_2001 {

namespace {

using units::kDegToRad;
using units::kRadToDeg;

std::vector<FigureEvent> input_events(const ReproductionPlan& plan, const ReproductionResult& R, const std::string& defl) {
  std::vector<FigureEvent> ev;
  if (const auto s = plan.signals.find(defl); s != plan.signals.end()) {
    for (double t : s->second.discontinuities(0.0, R.sim.duration_s)) {
      ev.push_back({t, FigureEventKind::kInput, "input change"});
    }
  }
  return ev;
}

void add_run_events(const ReproductionResult& R, const std::string& key, std::vector<FigureEvent>& ev) {
  const ReproductionRun* r = R.run(key);
  if (r == nullptr || !r->run.simulated) return;
  const SimulationSummary& s = r->run.result.summary;
  if (s.trim_failures > 0 && std::isfinite(s.first_trim_failure_time_s)) {
    ev.push_back({s.first_trim_failure_time_s, FigureEventKind::kTrimFailure,
                  fmt::format("{}: first failed trim ({} in all)", r->run.label, s.trim_failures)});
  }
  if (!s.completed()) ev.push_back({s.final_time_s, FigureEventKind::kStopped, fmt::format("{} stopped", r->run.label)});
}

/// max_t |x(t) - x(0)| per state in user units.
std::array<double, 5> peak_deviations(const ModelRun& r) {
  std::array<double, 5> p{};
  const StateVectord& x0 = r.result.states.front();
  for (const StateVectord& x : r.result.states) {
    const StateVectord d = (x - x0).cwiseAbs();
    p[0] = std::max(p[0], d(StateIndex::kAlpha) * kRadToDeg);
    p[1] = std::max(p[1], d(StateIndex::kPitchRate) * kRadToDeg);
    p[2] = std::max(p[2], d(StateIndex::kSpeed));
    p[3] = std::max(p[3], d(StateIndex::kPitch) * kRadToDeg);
    p[4] = std::max(p[4], d(StateIndex::kAltitude));
  }
  return p;
}

/// Fig. 1's shifted comparison and peaks.
void analyse_figure1(ReproductionResult& R) {
  const ReproductionRun* rr = R.run(R.fig1.reduced_key);
  const ReproductionRun* rc = R.run(R.fig1.complete_key);
  if (rr && rc && rr->run.simulated && rc->run.simulated && !rr->run.result.states.empty() &&
      !rc->run.result.states.empty()) {
    ModelRun shifted = rc->run;
    const StateVectord offset = rr->run.result.states.front() - rc->run.result.states.front();
    for (StateVectord& x : shifted.result.states) x += offset;
    R.fig1.shifted = compare_runs(rr->run, shifted, R.options.error_index);
    R.fig1.reduced_peak = peak_deviations(rr->run);
    R.fig1.complete_peak = peak_deviations(rc->run);
  } else {
    R.fig1.shifted.message = "a run of Fig. 1 is missing";
  }
}

FigureRecord figure1_record(const ReproductionPlan& plan, ReproductionResult& R) {
  const PaperTrimPoint& tp = R.paper.trim_point;
  FigureRecord f;
  f.id = "fig1";
  f.title = fmt::format("Fig. 1: {} (each model from its conventional trim at {:g} m/s, {:g} m, elevator 0)",
                        R.paper.figure1.label, tp.speed_m_s, tp.altitude_m);
  f.file = "figures/fig1_aero_models.png";
  f.model_label = "complete";
  f.deflection = "figure1";
  f.series = {{"reduced (paper eqs. 23-26)", R.fig1.reduced_key}, {"complete (Hanke build-up)", R.fig1.complete_key}};
  f.events = input_events(plan, R, "figure1");
  analyse_figure1(R);
  f.comparison = R.fig1.shifted;
  add_run_events(R, R.fig1.reduced_key, f.events);
  add_run_events(R, R.fig1.complete_key, f.events);
  return f;
}

/// Fig. 2's acceptable band at the paper's speed and the acceptable region's extent.
void analyse_trim_map(ReproductionResult& R) {
  const PaperTrimPoint& tp = R.paper.trim_point;
  const TrimMapResult& m = R.fig2.map;
  R.fig2.paper_point_reason =
      std::string(to_string(m.nearest(tp.alpha_deg * kDegToRad, tp.speed_m_s, m.altitude_m.front()).reason));
  size_t iv = 0;
  for (size_t i = 0; i < m.speed_m_s.size(); ++i) {
    if (std::abs(m.speed_m_s[i] - tp.speed_m_s) < std::abs(m.speed_m_s[iv] - tp.speed_m_s)) iv = i;
  }
  R.fig2.band_speed_m_s = m.speed_m_s[iv];
  R.fig2.band_alpha_min_deg = R.fig2.band_alpha_max_deg = kNaN;
  R.fig2.alpha_min_deg = R.fig2.alpha_max_deg = R.fig2.speed_min_m_s = R.fig2.speed_max_m_s = kNaN;
  auto lo = [](double& x, double y) { x = std::isfinite(x) ? std::min(x, y) : y; };
  auto hi = [](double& x, double y) { x = std::isfinite(x) ? std::max(x, y) : y; };
  for (size_t v = 0; v < m.speed_m_s.size(); ++v) {
    for (size_t a = 0; a < m.alpha_rad.size(); ++a) {
      if (!m.at(a, v, 0).acceptable) continue;
      const double ad = m.alpha_rad[a] * kRadToDeg;
      lo(R.fig2.alpha_min_deg, ad);
      hi(R.fig2.alpha_max_deg, ad);
      lo(R.fig2.speed_min_m_s, m.speed_m_s[v]);
      hi(R.fig2.speed_max_m_s, m.speed_m_s[v]);
      if (v == iv) {
        lo(R.fig2.band_alpha_min_deg, ad);
        hi(R.fig2.band_alpha_max_deg, ad);
      }
    }
  }
}

FigureRecord figure2_record(const ReproductionResult& R) {
  FigureRecord f;
  f.id = "fig2";
  f.title = fmt::format("Fig. 2: acceptable trim map at {:g} m (paper trim mode, alpha x V)", R.options.map_altitude_m);
  f.file = "figures/fig2_trim_map.png";
  f.deflection = "";
  return f;
}

/// Figs. 3-8: the nonlinear run against one slot's model for one deflection.
FigureRecord slot_figure_record(const ReproductionPlan& plan, const ReproductionResult& R, ModelSlot slot,
                                const std::string& d) {
  const int number = slot_figure_number(slot, d == "strong");
  const std::string& model = R.options.models.name(slot);
  const auto slot_keys = plan.slot_key.find(slot);
  const std::string key = slot_keys == plan.slot_key.end() || !slot_keys->second.count(d) ? std::string()
                                                                                          : slot_keys->second.at(d);
  FigureRecord f;
  f.id = fmt::format("fig{}", number);
  f.model_label = model;
  f.deflection = d;
  const std::string defl_label = plan.signals.count(d) ? R.paper.deflection(d).label : d;
  f.title = fmt::format("Fig. {}: nonlinear vs {} ({}), {}: {}", number, slot_info(slot).title, model,
                        deflection_name(d), defl_label);
  f.file = fmt::format("figures/{}_{}_{}.png", f.id, model, deflection_tag(d));
  f.series = {{"nonlinear", plan.nonlinear_run(d)}, {model, key}};
  f.comparison = compare_with_nonlinear(plan, R, d, key);
  f.events = input_events(plan, R, d);
  add_run_events(R, key, f.events);
  return f;
}

}  // namespace

void build_figure_records(const ReproductionPlan& plan, ReproductionResult& R) {
  if (R.options.selected("fig1")) R.figures.push_back(figure1_record(plan, R));
  if (R.options.selected("fig2")) {
    R.figures.push_back(figure2_record(R));
    if (R.fig2.computed) analyse_trim_map(R);
  }
  for (const ModelSlot slot : kModelSlots) {
    for (const char* d : {"1", "strong"}) {
      if (R.options.selected(fmt::format("fig{}", slot_figure_number(slot, std::string(d) == "strong")))) {
        R.figures.push_back(slot_figure_record(plan, R, slot, d));
      }
    }
  }
}

}  // namespace aerolpv::marcos_balas_2001

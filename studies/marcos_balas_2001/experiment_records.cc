// SPDX-License-Identifier: Apache-2.0
/// @file
/// The status and message of each experiment (marcos_balas_2001/analyse.h,
/// record_experiments).

#include <set>

#include <fmt/format.h>

#include "aerolpv/core/units.h"
#include "marcos_balas_2001/analyse.h"
#include "marcos_balas_2001/helpers.h"

namespace aerolpv::marcos_balas_2001 {

namespace {

using units::kRadToDeg;

void record_figure1(const ReproductionResult& R, ExperimentRecord& e) {
  e.title = "Fig. 1: complete vs reduced aerodynamic model";
  const ReproductionRun* rr = R.run(R.fig1.reduced_key);
  const ReproductionRun* rc = R.run(R.fig1.complete_key);
  const bool ok_runs = rr && rc && rr->run.completed() && rc->run.completed();
  const bool ok_trims = R.fig1.reduced_trim.acceptable && R.fig1.complete_trim.acceptable;
  e.status = ok_runs ? (ok_trims ? ExperimentStatus::kOk : ExperimentStatus::kPartial)
                     : (rr && rc && rr->run.simulated && rc->run.simulated ? ExperimentStatus::kPartial
                                                                            : ExperimentStatus::kFailed);
  std::vector<std::string> parts;
  for (const ReproductionRun* r : {rr, rc}) {
    if (r && !r->run.completed()) parts.push_back(r->run.label + ": " + r->run.message);
  }
  e.message = parts.empty()
                  ? fmt::format("conventional trims: reduced alpha {} deg, complete alpha {} deg; both runs completed; "
                                "J (complete, shifted to the reduced trim, vs reduced) = {}",
                                format_or_na(R.fig1.reduced_trim.state.alpha_rad * kRadToDeg, "{:.3f}"),
                                format_or_na(R.fig1.complete_trim.state.alpha_rad * kRadToDeg, "{:.3f}"),
                                R.fig1.shifted.index ? sci(R.fig1.shifted.index->sum) : "n/a")
                  : join(parts, "; ");
  if (rr) e.wall_time_s += rr->run.build_time_s + rr->run.simulate_time_s;
  if (rc) e.wall_time_s += rc->run.build_time_s + rc->run.simulate_time_s;
}

void record_figure2(const ReproductionResult& R, ExperimentRecord& e) {
  e.title = "Fig. 2: trim map";
  e.wall_time_s = R.trim_map_time_s;
  if (R.fig2.computed) {
    e.status = ExperimentStatus::kOk;
    e.message = fmt::format("{} of {} points acceptable ({:.2f} %); the paper's trim point is '{}'",
                            R.fig2.map.acceptable, R.fig2.map.points.size(), 100.0 * R.fig2.map.acceptable_fraction(),
                            R.fig2.paper_point_reason);
  } else {
    e.status = ExperimentStatus::kFailed;
    e.message = "the trim map could not be computed: " + R.fig2.map.message;
  }
}

/// Figs. 3-8: the slot's run against the nonlinear one.
void record_slot_figure(const ReproductionResult& R, ExperimentRecord& e) {
  const FigureRecord* f = find_figure(R.figures, e.id);
  e.title = f ? f->title : e.id;
  const ReproductionRun* ref = f ? R.run(f->series[0].second) : nullptr;
  const ReproductionRun* q = f ? R.run(f->series[1].second) : nullptr;
  if (ref) e.wall_time_s += ref->run.simulate_time_s;
  if (q) e.wall_time_s += q->run.build_time_s + q->run.simulate_time_s;
  if (!ref || !q || !ref->run.completed() || !q->run.simulated) {
    e.status = ExperimentStatus::kFailed;
    e.message = !ref ? "not run" : !ref->run.completed() ? "nonlinear: " + ref->run.message
                                                         : (q ? q->run.model + ": " + q->run.message : "not run");
  } else if (!q->run.completed()) {
    e.status = ExperimentStatus::kPartial;
    e.message = fmt::format("{} ended early: {}; J over the {:.1f} % it covered = {}", q->run.label, q->run.message,
                            f->comparison.index ? 100.0 * f->comparison.index->coverage : 0.0,
                            f->comparison.index ? sci(f->comparison.index->sum) : "n/a");
  } else {
    const SimulationSummary& s = q->run.result.summary;
    e.status = ExperimentStatus::kOk;
    e.message = fmt::format("J = {}{}", f->comparison.index ? sci(f->comparison.index->sum) : "n/a",
                            s.trim_failures > 0
                                ? fmt::format("; {} failed trims from t = {} s (continued with the unacceptable trims)",
                                              s.trim_failures, format_or_na(s.first_trim_failure_time_s, "{:.2f}"))
                                : "");
  }
}

/// Tables 3 and 4: how many rows are complete, and the distinct problems.
void record_table(const ReproductionResult& R, ExperimentRecord& e) {
  const std::vector<ErrorTableRow>& rows = e.id == "table3" ? R.table3 : R.table4;
  e.title = e.id == "table3" ? "Table 3: error index of the three quasi-LPV models"
                             : "Table 4: Function Substitution at the three Table 2 trim points";
  int full = 0, some = 0;
  std::vector<std::string> problems;
  std::set<std::string> seen;
  for (const ErrorTableRow& r : rows) {
    if (complete_sum(r.comparison)) {
      ++full;
    } else {
      if (r.comparison.index) ++some;
      const std::string p = fmt::format("{} defl. {}: {}", r.model_label, r.deflection, r.message);
      if (seen.insert(r.model_label + r.message).second) problems.push_back(p);
    }
    if (const ReproductionRun* run = R.run(r.run_key)) e.wall_time_s += run->run.simulate_time_s;
  }
  e.status = full == static_cast<int>(rows.size()) ? ExperimentStatus::kOk
             : full + some > 0                     ? ExperimentStatus::kPartial
                                                   : ExperimentStatus::kFailed;
  e.message =
      fmt::format("{} of {} rows complete{}{}", full, rows.size(), problems.empty() ? "" : "; ", join(problems, "; "));
}

}  // namespace

void record_experiments(ReproductionResult& R) {
  for (std::string_view id_view : kExperimentIds) {
    ExperimentRecord e;
    e.id = std::string(id_view);
    if (!R.options.selected(e.id)) {
      e.status = ExperimentStatus::kSkipped;
      e.message = "not selected";
      e.title = e.id;
    } else if (e.id == "fig1") {
      record_figure1(R, e);
    } else if (e.id == "fig2") {
      record_figure2(R, e);
    } else if (e.id.rfind("fig", 0) == 0) {
      record_slot_figure(R, e);
    } else {
      record_table(R, e);
    }
    R.experiments.push_back(e);
  }
}

}  // namespace aerolpv::marcos_balas_2001

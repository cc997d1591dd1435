// SPDX-License-Identifier: Apache-2.0
/// @file
/// Running the reproduction's plan (marcos_balas_2001/run.h).

#include "marcos_balas_2001/run.h"

#include <chrono>
#include <exception>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "aerolpv/core/stopwatch.h"
#include "aerolpv/core/units.h"
#include "aerolpv/qlpv/model_factory.h"
#include "aerolpv/trim/trim.h"
#include "aerolpv/trim/trim_map.h"
#include "marcos_balas_2001/helpers.h"

namespace aerolpv::marcos_balas_2001 {

namespace {

using units::kDegToRad;

bool is_cancelled(const std::atomic<bool>* cancel) { return cancel != nullptr && cancel->load(); }

ModelRun failed_run(const PlannedRun& job, const std::string& message) {
  ModelRun r;
  r.label = job.label;
  r.model = job.model;
  r.status = ModelRunStatus::kFailed;
  r.message = message;
  return r;
}

/// Paper-mode trim at a Table 2 point; a trim that throws is recorded with its message.
TrimResult table2_trim(const Aircraft& aircraft, const AeroOptions& aero, const PaperTrimPoint& p) {
  try {
    return trim_level_flight(aircraft, aero, p.alpha_deg * kDegToRad, p.speed_m_s, p.altitude_m);
  } catch (const std::exception& e) {
    TrimResult t;
    t.message = e.what();
    t.state.alpha_rad = p.alpha_deg * kDegToRad;
    t.state.speed_m_s = p.speed_m_s;
    t.state.altitude_m = p.altitude_m;
    t.controls = Input{kNaN, kNaN, kNaN};
    return t;
  }
}

/// Fig. 1: the run's aero model trimmed conventionally at the paper's speed
/// and altitude, elevator fixed at 0 (alpha free); the trim goes into `trim`.
void start_from_conventional_trim(const Aircraft& aircraft, const PaperTrimPoint& tp, PlannedRun& j, TrimResult& trim) {
  std::string problem;
  try {
    trim = trim_conventional(aircraft, j.aero, tp.speed_m_s, tp.altitude_m, 0.0, FixedEffector::kElevator, 0.0);
    if (!trim.converged) {
      problem = fmt::format("the conventional trim of the {} model did not converge: {}", j.label, trim.message);
    }
    j.x0 = trim.state.to_vector();
    j.u0 = trim.controls.to_vector();
  } catch (const std::exception& e) {
    problem = fmt::format("the conventional trim of the {} model failed: {}", j.label, e.what());
  }
  if (j.precondition_error.empty()) j.precondition_error = problem;  // an input problem is reported first
}

void start_from_paper_trim(const ReproductionResult& R, PlannedRun& j) {
  if (!R.trim_error.empty()) {
    if (j.precondition_error.empty()) j.precondition_error = "no start state: " + R.trim_error;
  } else {
    j.x0 = R.trim.state.to_vector();
    j.u0 = R.trim.controls.to_vector();
  }
}

void run_build(const std::shared_ptr<const Aircraft>& aircraft, PlannedBuild& b) {
  const auto tb = std::chrono::steady_clock::now();
  try {
    b.built = make_model(b.model, aircraft, b.aero, b.factory);
  } catch (const std::exception& e) {
    b.error = fmt::format("building model '{}' at {} failed: {}", b.model, point_text(b.point), e.what());
  }
  b.time_s = seconds_since(tb);
}

void run_independent(const std::shared_ptr<const Aircraft>& aircraft, const ReproductionPlan& plan,
                     const SimulationOptions& sim, const std::atomic<bool>* cancel, PlannedRun& j) {
  if (!j.precondition_error.empty()) {
    j.result = failed_run(j, j.precondition_error);
  } else {
    j.result = run_model(j.label, j.model, aircraft, j.aero, j.factory, j.x0, j.u0, plan.signals.at(j.deflection),
                         sim, cancel);
  }
}

void run_shared(const ReproductionPlan& plan, const SimulationOptions& sim, const std::atomic<bool>* cancel,
                PlannedRun& j) {
  const PlannedBuild& b = plan.builds[static_cast<size_t>(j.build)];
  if (!j.precondition_error.empty()) {
    j.result = failed_run(j, j.precondition_error);
  } else if (!b.built) {
    j.result = failed_run(j, b.error);
    j.result.status = ModelRunStatus::kBuildFailed;
  } else {
    j.result = run_built_model(j.label, j.model, *b.built, j.x0, j.u0, plan.signals.at(j.deflection), sim, cancel);
    j.result.build_time_s = 0.0;
  }
}

}  // namespace

void run_trims(const Aircraft& aircraft, ReproductionPlan& plan, ReproductionResult& R) {
  const PaperTrimPoint& tp = R.paper.trim_point;
  try {
    R.trim = trim_level_flight(aircraft, R.aero, tp.alpha_deg * kDegToRad, tp.speed_m_s, tp.altitude_m);
    if (!R.trim.converged) R.trim_error = "the trim at the paper's point did not converge: " + R.trim.message;
  } catch (const std::exception& e) {
    R.trim_error = fmt::format("the trim at the paper's point ({}) failed: {}", point_text(tp), e.what());
  }
  if (R.options.selected("table4")) {
    for (const PaperTrimPoint& p : R.paper.function_trim_points) R.table2_trims.push_back(table2_trim(aircraft, R.aero, p));
  }
  for (PlannedRun& j : plan.runs) {
    if (!j.conventional_trim) {
      start_from_paper_trim(R, j);
    } else {
      const bool complete = j.aero.model == AeroModelKind::kComplete;
      start_from_conventional_trim(aircraft, tp, j, complete ? R.fig1.complete_trim : R.fig1.reduced_trim);
    }
  }
}

void run_trim_map(const Aircraft& aircraft, int threads, const std::atomic<bool>* cancel, ReproductionResult& R) {
  const auto t0 = std::chrono::steady_clock::now();
  try {
    TrimMapOptions mo;
    mo.alpha_rad = R.options.map_alpha_rad;
    mo.speed_m_s = R.options.map_speed_m_s;
    mo.altitude_m = {R.options.map_altitude_m};
    mo.threads = threads;
    mo.cancel = cancel;
    R.fig2.map = compute_trim_map(aircraft, R.aero, mo);
    R.fig2.computed = !R.fig2.map.cancelled;
  } catch (const std::exception& e) {
    R.fig2.computed = false;
    R.fig2.map.message = e.what();
  }
  R.trim_map_time_s = seconds_since(t0);
}

void run_builds_and_independent_runs(const std::shared_ptr<const Aircraft>& aircraft, ReproductionPlan& plan,
                                     int threads, const std::atomic<bool>* cancel, ReproductionResult& R) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<int> tasks;  // >= 0: build index; < 0: -(run index) - 1
  for (size_t i = 0; i < plan.builds.size(); ++i) tasks.push_back(static_cast<int>(i));
  for (size_t i = 0; i < plan.runs.size(); ++i) {
    if (plan.runs[i].build < 0) tasks.push_back(-static_cast<int>(i) - 1);
  }
  const int n = static_cast<int>(tasks.size());
  const SimulationOptions& sim = R.sim;
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (int k = 0; k < n; ++k) {
    if (is_cancelled(cancel)) continue;
    const int t = tasks[static_cast<size_t>(k)];
    if (t >= 0) {
      run_build(aircraft, plan.builds[static_cast<size_t>(t)]);
    } else {
      run_independent(aircraft, plan, sim, cancel, plan.runs[static_cast<size_t>(-t - 1)]);
    }
  }
  R.builds_time_s = seconds_since(t0);
}

void run_shared_model_runs(ReproductionPlan& plan, int threads, const std::atomic<bool>* cancel,
                           ReproductionResult& R) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<size_t> shared;
  for (size_t i = 0; i < plan.runs.size(); ++i) {
    if (plan.runs[i].build >= 0) shared.push_back(i);
  }
  const int n = static_cast<int>(shared.size());
  const SimulationOptions& sim = R.sim;
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (int k = 0; k < n; ++k) {
    if (is_cancelled(cancel)) continue;
    run_shared(plan, sim, cancel, plan.runs[shared[static_cast<size_t>(k)]]);
  }
  R.shared_runs_time_s = seconds_since(t0);
}

}  // namespace aerolpv::marcos_balas_2001

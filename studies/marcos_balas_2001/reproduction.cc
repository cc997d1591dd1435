// SPDX-License-Identifier: Apache-2.0
/// @file
/// The reproduction end to end (marcos_balas_2001/reproduction.h): plan,
/// run, analyse, claims.

#include "marcos_balas_2001/reproduction.h"

#include <omp.h>

#include <algorithm>
#include <chrono>

#include "aerolpv/core/error.h"
#include "aerolpv/core/stopwatch.h"
#include "marcos_balas_2001/analyse.h"
#include "marcos_balas_2001/claims.h"
#include "marcos_balas_2001/plan.h"
#include "marcos_balas_2001/run.h"

namespace aerolpv {

namespace {

/// The result before anything ran: the paper, the options as used, the grid, the aircraft.
ReproductionResult start_result(const Aircraft& aircraft, const AeroOptions& aero, const PaperData& paper,
                                const ReproductionOptions& options) {
  ReproductionResult R;
  R.paper = paper;
  R.options = options;
  R.options.cancel = nullptr;
  R.sim = options.simulation(paper.duration_s);
  R.aircraft_name = aircraft.params.name;
  R.mass_kg = aircraft.params.mass_kg;
  R.iyy_kg_m2 = aircraft.params.iyy_kg_m2;
  R.xcg_mac = aircraft.params.xcg_mac;
  R.aero = aero;  // the paper's reduced model by default; Fig. 1 runs both
  R.threads = options.threads > 0 ? options.threads : std::max(1, omp_get_max_threads());
  return R;
}

}  // namespace

ReproductionResult run_reproduction(std::shared_ptr<const Aircraft> aircraft, const AeroOptions& aero,
                                    const PaperData& paper, const ReproductionOptions& options) {
  namespace mb = marcos_balas_2001;
  if (!aircraft) throw InputError("run_reproduction: the aircraft is null");
  options.Validate();
  const auto t_start = std::chrono::steady_clock::now();
  const std::atomic<bool>* cancel = options.cancel;

  ReproductionResult R = start_result(*aircraft, aero, paper, options);
  mb::ReproductionPlan plan = mb::plan_reproduction(paper, options, R.aero);
  R.fig1.reduced_key = plan.fig1_reduced_key;
  R.fig1.complete_key = plan.fig1_complete_key;

  mb::run_trims(*aircraft, plan, R);
  if (options.selected("fig2")) mb::run_trim_map(*aircraft, R.threads, cancel, R);
  mb::run_builds_and_independent_runs(aircraft, plan, R.threads, cancel, R);
  mb::run_shared_model_runs(plan, R.threads, cancel, R);
  if (cancel != nullptr && cancel->load()) {
    R.cancelled = true;
    R.wall_time_s = seconds_since(t_start);
    return R;
  }

  const auto t_analysis = std::chrono::steady_clock::now();
  mb::collect_runs(plan, R);
  mb::analyse_responses(plan, R);
  mb::build_error_tables(plan, R);
  mb::build_figure_records(plan, R);
  mb::record_experiments(R);
  R.claims = mb::check_claims(R);
  R.analysis_time_s = seconds_since(t_analysis);
  R.wall_time_s = seconds_since(t_start);
  return R;
}

}  // namespace aerolpv

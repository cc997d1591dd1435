// SPDX-License-Identifier: Apache-2.0
/// @file
/// Step 2 of the reproduction: running the plan (marcos_balas_2001/plan.h).
/// The trims (the paper's point, Fig. 1's conventional trims, the Table 2
/// points) give every planned run its start state; then the Fig. 2 trim map,
/// the model builds with the runs that need no shared model (in parallel),
/// and the runs of the shared Function Substitution models (in parallel).
/// Simulations go through analysis/model_comparison.h (run_model,
/// run_built_model). Each job writes only its own slot, so the results do not
/// depend on the thread count. Failures are recorded, never thrown.
#pragma once

#include <atomic>
#include <memory>

#include "aerolpv/model/aircraft.h"
#include "marcos_balas_2001/plan.h"
#include "marcos_balas_2001/result.h"

namespace aerolpv::marcos_balas_2001 {

/// The paper-mode trim at the paper's point (R.trim or R.trim_error), the
/// Table 2 trims when Table 4 is selected, Fig. 1's conventional trims, and
/// from them the start state (or the reason there is none) of every run.
void run_trims(const Aircraft& aircraft, ReproductionPlan& plan, ReproductionResult& R);

/// Fig. 2's trim map into R.fig2 (R.trim_map_time_s).
void run_trim_map(const Aircraft& aircraft, int threads, const std::atomic<bool>* cancel, ReproductionResult& R);

/// The shared model builds and the runs that need none, in parallel (R.builds_time_s).
void run_builds_and_independent_runs(const std::shared_ptr<const Aircraft>& aircraft, ReproductionPlan& plan,
                                     int threads, const std::atomic<bool>* cancel, ReproductionResult& R);

/// The runs of the shared models, in parallel (R.shared_runs_time_s).
void run_shared_model_runs(ReproductionPlan& plan, int threads, const std::atomic<bool>* cancel,
                           ReproductionResult& R);

}  // namespace aerolpv::marcos_balas_2001

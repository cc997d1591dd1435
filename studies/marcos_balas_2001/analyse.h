// SPDX-License-Identifier: Apache-2.0
/// @file
/// Step 3 of the reproduction: the analysis of the runs. The planned runs
/// and builds become the result's records; each nonlinear response gets its
/// yardstick (the error index of holding the trim state) and ranges; Tables
/// 3 and 4 compare each model with the nonlinear run of the same deflection
/// (analysis/model_comparison.h compare_runs) beside the paper's row; the
/// figures get their series, error index and marked events; each experiment
/// gets its status. The claims are checked afterwards
/// (marcos_balas_2001/claims.h).
#pragma once

#include "marcos_balas_2001/plan.h"
#include "marcos_balas_2001/result.h"

namespace aerolpv::marcos_balas_2001 {

/// Moves the runs and builds of `plan` into R.runs and R.function_models.
void collect_runs(ReproductionPlan& plan, ReproductionResult& R);

/// R.responses: one per planned nonlinear reference.
void analyse_responses(const ReproductionPlan& plan, ReproductionResult& R);

/// R.table3 and R.table4 (the selected ones).
void build_error_tables(const ReproductionPlan& plan, ReproductionResult& R);

/// R.figures (the selected ones), with Fig. 1's shifted comparison and peaks
/// and Fig. 2's acceptable band (marcos_balas_2001/figure_records.cc).
void build_figure_records(const ReproductionPlan& plan, ReproductionResult& R);

/// R.experiments in kExperimentIds order (marcos_balas_2001/experiment_records.cc).
void record_experiments(ReproductionResult& R);

/// The error index of run `key` against the nonlinear run of `defl`.
RunComparison compare_with_nonlinear(const ReproductionPlan& plan, const ReproductionResult& R,
                                     const std::string& defl, const std::string& key);

}  // namespace aerolpv::marcos_balas_2001

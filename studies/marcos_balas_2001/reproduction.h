// SPDX-License-Identifier: Apache-2.0
/// @file
/// The whole of Marcos & Balas (2001), Section 6, run end to end: every
/// figure's simulations, the trim map, Tables 3 and 4 and a verdict on each
/// of the paper's claims, compared with the published numbers read from
/// `<data_dir>/paper/` (marcos_balas_2001/paper_data.h). `aerolpv reproduce`
/// calls run_reproduction(), writes the files (marcos_balas_2001/report.h)
/// and has the figures drawn (marcos_balas_2001/figures.h).
///
/// ## Steps
///
/// run_reproduction() is a sequence of named steps, one file each:
///
/// | step     | file            | what                                                                        |
/// |----------|-----------------|-----------------------------------------------------------------------------|
/// | plan     | plan.h          | which runs, builds and input signals the selected experiments need (the model slots: experiments.h) |
/// | run      | run.h           | trims, the trim map, model builds, simulations (analysis/model_comparison.h) |
/// | analyse  | analyse.h       | the runs' records, responses, Tables 3 and 4, figure and experiment records |
/// | claims   | claims.h        | a verdict per claim of the paper                                            |
/// | report   | report.h        | results.json, timing.json, data/, tables/, report.md and report.html        |
/// | figures  | figures.h       | the plotting program: started early, told to draw, its figures.json read     |
///
/// The public types (options.h, result.h) are in namespace aerolpv; the steps
/// are in aerolpv::marcos_balas_2001.
///
/// ## Experiments (ids)
///
/// | id       | what                                                                                        |
/// |----------|---------------------------------------------------------------------------------------------|
/// | `fig1`   | complete vs reduced aerodynamic model, Fig. 1's step (1.2 deg elevator at 15 s)              |
/// | `fig2`   | the paper-mode trim map at 7000 m (alpha -2:12:0.1 deg x V 120:300:1 m/s)                    |
/// | `fig3-8` | nonlinear vs State Transformation (3, 4), Jacobian (5, 6), Function Substitution (7, 8) for deflection 1 (odd) and the strong doublet (even) |
/// | `table3` | J_1..J_5 and sum of the three quasi-LPV models for deflections 1-3                          |
/// | `table4` | Function Substitution models built at the three Table 2 trim points, deflections 1-3        |
///
/// Every simulation starts from the paper-mode trim at the paper's trim point
/// (2.29 deg, 203 m/s, 7000 m) with the inputs added to the trim controls,
/// except Fig. 1: the complete aerodynamic model has no acceptable trim at
/// alpha = 2.29 deg (the paper's mode fixes alpha), so, like the paper's
/// "the difference in AoA is due to software constraints", each aero model is
/// trimmed in the conventional mode at 203 m/s, 7000 m with the elevator
/// fixed at 0 (alpha free) and the step is applied from its own trim.
/// Table 4's models are built at their Table 2 points and simulated from the
/// paper's trim point, as the paper did.
///
/// ## Failures are results
///
/// Each experiment, model build and simulation is caught on its own: a model
/// that cannot be built, throws, or stops early (leaving the trim map with
/// TrimFailurePolicy::kStop) is recorded with its status and message, its
/// error index is computed over the span it covered (coverage < 1), and the
/// rest still runs.
///
/// ## Determinism
///
/// Jobs run in parallel (OpenMP) but each writes only its own slot, every
/// re-trimming model is built fresh for its run (no shared warm start), and
/// the trim map is thread-count independent; so results_json() is
/// byte-identical between runs. Wall times live only in timing_json().
#pragma once

#include <memory>

#include "aerolpv/aero/aero_options.h"
#include "aerolpv/model/aircraft.h"
#include "marcos_balas_2001/experiments.h"
#include "marcos_balas_2001/options.h"
#include "marcos_balas_2001/paper_data.h"
#include "marcos_balas_2001/result.h"

namespace aerolpv {

/// Runs the reproduction (see the file comment) with `aircraft` (the paper's
/// reduced aerodynamic model via `aero`; Fig. 1 also uses the complete one).
/// @throws InputError for invalid options or a null aircraft. Everything
///   else is recorded in the result.
ReproductionResult run_reproduction(std::shared_ptr<const Aircraft> aircraft, const AeroOptions& aero,
                                    const PaperData& paper, const ReproductionOptions& options = {});

}  // namespace aerolpv

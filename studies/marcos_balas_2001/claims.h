// SPDX-License-Identifier: Apache-2.0
/// @file
/// Step 4 of the reproduction: a verdict on each claim of the paper (the
/// list in the paper data), from the run's numbers only. The checks:
///
/// | claim id                  | holds when                                                                  |
/// |---------------------------|-----------------------------------------------------------------------------|
/// | `inside_map_all_track`    | every slot completes deflections 1-3 with J <= 0.1 x J_still                 |
/// | `state_jacobian_close`    | state/Jacobian within a factor 2; Function Substitution 1-3 decades above; each J within a decade of the paper's |
/// | `strong_only_function`    | on the strong doublet only Function Substitution follows; state and Jacobian leave the trim map and fail |
/// | `function_points_similar` | the Table 4 models' spread is at most max(1, the paper's) decades            |
/// | `retrim_slow`             | structural (trims per run against one trim and the LPs); never more than `partly holds` |
///
/// A claim id without a check is `not evaluated`, with the reason.
#pragma once

#include <vector>

#include "marcos_balas_2001/result.h"

namespace aerolpv::marcos_balas_2001 {

/// One verdict per claim of R.paper.claims, in their order.
std::vector<ClaimVerdict> check_claims(const ReproductionResult& R);

}  // namespace aerolpv::marcos_balas_2001

// SPDX-License-Identifier: Apache-2.0
/// @file
/// The names of the reproduction's statuses and verdicts, and run lookup
/// (marcos_balas_2001/result.h).

#include "marcos_balas_2001/result.h"

namespace aerolpv {

std::string_view to_string(ExperimentStatus status) { return enum_name(status); }
std::string_view to_string(RunOutcome outcome) { return enum_name(outcome); }
std::string_view to_string(ClaimOutcome outcome) { return enum_name(outcome); }
std::string_view to_string(FigureEventKind kind) { return enum_name(kind); }

// RunOutcome extends ModelRunStatus with the outcomes of runs that were not planned; the names are the same.
RunOutcome run_outcome(const ModelRun& run) {
  return find_enum<RunOutcome>(enum_name(run.status)).value_or(RunOutcome::kFailed);
}

const ReproductionRun* ReproductionResult::run(const std::string& key) const {
  const auto it = runs.find(key);
  return it == runs.end() ? nullptr : &it->second;
}

}  // namespace aerolpv

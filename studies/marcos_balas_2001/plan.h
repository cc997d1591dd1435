// SPDX-License-Identifier: Apache-2.0
/// @file
/// Step 1 of the reproduction: the plan. Which runs the selected experiments
/// need (each nonlinear reference, each quasi-LPV slot and deflection, Table
/// 4's models at their Table 2 points, Fig. 1's two aerodynamic models), the
/// input signals of each deflection (parsed once), the Function Substitution
/// builds shared by several runs, and the keys by which the later steps find
/// the runs. Identical runs are planned once. Nothing is computed here: the
/// start states and results are filled in by the run step
/// (marcos_balas_2001/run.h).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "aerolpv/aero/aero_options.h"
#include "aerolpv/analysis/model_comparison.h"
#include "aerolpv/model/dynamic_model.h"
#include "aerolpv/qlpv/model_factory.h"
#include "aerolpv/sim/signals.h"
#include "marcos_balas_2001/experiments.h"
#include "marcos_balas_2001/options.h"
#include "marcos_balas_2001/paper_data.h"

namespace aerolpv::marcos_balas_2001 {

/// A model build shared by several runs (Function Substitution: the LP
/// decomposition is the expensive part; its derivatives are thread-safe).
struct PlannedBuild {
  std::string key;  ///< `<model>@<alpha>/<V>/<h>`
  std::string label;
  std::string model;
  PaperTrimPoint point;
  ModelFactoryOptions factory;
  AeroOptions aero;
  std::unique_ptr<DynamicModel> built;  ///< set by the run step
  std::string error;                    ///< why it could not be built
  double time_s = 0.0;
};

/// One simulation.
struct PlannedRun {
  std::string key;  ///< run key `<label>/<deflection>`
  std::string label, model, deflection, file_tag;
  ModelFactoryOptions factory;
  AeroOptions aero;
  /// Fig. 1's runs start from their own conventional trim, the others from
  /// the paper-mode trim at the paper's point.
  bool conventional_trim = false;
  StateVectord x0 = StateVectord::Zero();  ///< set by the run step
  InputVectord u0 = InputVectord::Zero();
  std::string precondition_error;  ///< set: the run fails with this message
  int build = -1;                  ///< index into ReproductionPlan::builds (shared model), or -1
  ModelRun result;                 ///< set by the run step
};

struct ReproductionPlan {
  std::map<std::string, InputSignals> signals;        ///< per deflection id (`1`, ..., `strong`, `figure1`)
  std::map<std::string, std::string> signal_errors;  ///< per deflection whose inputs do not parse
  ModelFactoryOptions base_factory;  ///< options.factory at the paper's trim point, with the failure policy
  std::vector<PlannedBuild> builds;
  std::vector<PlannedRun> runs;
  std::map<std::string, std::string> nonlinear_key;  ///< deflection -> the nonlinear reference run
  std::map<ModelSlot, std::map<std::string, std::string>> slot_key;  ///< slot -> deflection -> run
  std::map<std::string, std::map<std::string, std::string>> table4_key;  ///< model label -> deflection -> run
  std::string fig1_reduced_key, fig1_complete_key;

  /// The nonlinear reference run of `defl` ("" if none).
  std::string nonlinear_run(const std::string& defl) const;
};

/// The plan of the selected experiments (see the file comment).
ReproductionPlan plan_reproduction(const PaperData& paper, const ReproductionOptions& options, const AeroOptions& aero);

}  // namespace aerolpv::marcos_balas_2001

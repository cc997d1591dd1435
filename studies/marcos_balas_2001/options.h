// SPDX-License-Identifier: Apache-2.0
/// @file
/// The settings of run_reproduction() (marcos_balas_2001/reproduction.h);
/// the defaults are the paper's.
#pragma once

#include <atomic>
#include <string>
#include <string_view>
#include <vector>

#include "aerolpv/analysis/error_index.h"
#include "aerolpv/qlpv/model_factory.h"
#include "aerolpv/qlpv/trim_failure_policy.h"
#include "aerolpv/sim/simulator.h"
#include "marcos_balas_2001/experiments.h"

namespace aerolpv {

/// Settings of run_reproduction(). The defaults are the paper's.
struct ReproductionOptions {
  /// Simulated time, s; 0 = the paper's (`duration_s` of the experiments file, 60 s).
  double duration_s = 0.0;
  /// Output samples per second: the time grid of every run and of the error
  /// index quadrature (trapezoidal rule on the samples).
  double output_rate_hz = 10.0;
  /// Integrator and tolerances (duration_s and output_rate_hz are overridden by the fields above).
  SimulationOptions sim;
  /// What the re-trimming models (State Transformation, Jacobian) do where the
  /// trim fails: continue with the unacceptable trim (default; the paper's
  /// State Transformation runs) or stop (the paper's Jacobian run).
  TrimFailurePolicy trim_failure_policy = TrimFailurePolicy::kContinue;
  /// The three quasi-LPV models of Figs. 3-8 and Table 3, one per slot.
  ReproductionModels models;
  /// Function Substitution settings (Gamma, LP method, lambda, grid); its trim
  /// point and the trim failure policy are set per experiment.
  ModelFactoryOptions factory;
  ErrorIndexOptions error_index;
  /// The trim map of Fig. 2 (rad, m/s, m): alpha -2:12:0.1 deg, V 120:300:1 m/s, 7000 m.
  std::vector<double> map_alpha_rad = default_map_alpha_rad();
  std::vector<double> map_speed_m_s = default_map_speed_m_s();
  double map_altitude_m = 7000.0;
  /// Experiments to run (ids of kExperimentIds); empty = all. The others are `skipped`.
  std::vector<std::string> experiments;
  /// Threads for the jobs and the trim map; 0 = all cores, in [0, 1024].
  int threads = 0;
  /// When set and it becomes true, the run stops early and the result is `cancelled`.
  const std::atomic<bool>* cancel = nullptr;

  /// @throws InputError naming the field (bad rate, unknown experiment id, ...).
  void Validate() const;
  /// True when experiment `id` is selected.
  bool selected(std::string_view id) const;
  /// The simulation grid of every run: `sim` with duration_s (or the paper's
  /// `paper_duration_s` when it is 0) and output_rate_hz.
  SimulationOptions simulation(double paper_duration_s) const;

  static std::vector<double> default_map_alpha_rad();
  static std::vector<double> default_map_speed_m_s();
};

}  // namespace aerolpv

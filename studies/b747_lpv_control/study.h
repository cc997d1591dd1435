// SPDX-License-Identifier: Apache-2.0
/// @file
/// The 747 LPV flight-control study end to end (`aerolpv control-study`,
/// `aerolpv.control_study` in Python): the design model, its open-loop match
/// to the nonlinear model (the paper's error index), the four controllers and
/// their nodal checks, the nonlinear runs, the claims with their verdicts,
/// and the report directory.
///
/// Path: design_model (trims, linearisations, mask) -> interconnection
/// (weights) -> designs (four syntheses over lpv/lpv_synthesis.h, checks at
/// nodes and cell centres) -> closed_loop (each design through each scenario
/// on the nonlinear model) -> claims -> report (report.md, report.html,
/// results.json, timing.json, data/*.csv; figures by
/// `python3 -m aerolpv.plot control-study DIR`).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "aerolpv/analysis/error_index.h"
#include "b747_lpv_control/closed_loop.h"
#include "b747_lpv_control/designs.h"
#include "b747_lpv_control/scenarios.h"
#include "marcos_balas_2001/paper_data.h"

namespace aerolpv::studies::b747_control {

struct ControlStudyOptions {
  EnvelopeOptions envelope;
  DesignOptions design;
  ClosedLoopOptions closed_loop;
  /// Restrict the nonlinear runs to these scenario names (empty: all).
  std::vector<std::string> scenarios;
  ControlStudyOptions() { design.synthesis.sdp.gap_tolerance = 1e-6; }
};

/// The open-loop match of the design model for one Table 1 deflection.
struct OpenLoopMatch {
  std::string point;       ///< `paper` (203 m/s, 7000 m, between nodes) or `node` (215 m/s, 8000 m)
  double speed_m_s = 0.0, altitude_m = 0.0;
  std::string deflection;
  ErrorIndex index;
  std::optional<double> paper_jacobian_sum;  ///< the paper's Table 3 Jacobian J for this deflection
  std::string status;                        ///< "compared" or why not
};

enum class Verdict { kHolds, kPartly, kFails };
std::string_view to_string(Verdict v);

struct Claim {
  std::string id;
  std::string text;
  Verdict verdict = Verdict::kFails;
  std::string evidence;
};

struct ControlStudyResult {
  DesignModel model;
  TrimRegion region;
  std::vector<OpenLoopMatch> open_loop;
  DesignSet designs;
  std::vector<ClosedLoopRun> runs;
  std::vector<Claim> claims;
  nlohmann::json configuration;  ///< weights, actuators, sensors, loops, aerodynamics
  nlohmann::json timing;  ///< wall times per stage (timing.json)

  const ClosedLoopRun* run(std::string_view scenario, DesignKind design) const;
  /// Every number of the study, deterministic (no times).
  nlohmann::json to_json() const;
};

ControlStudyResult run_control_study(const Aircraft& aircraft, const PaperData& paper,
                                     const ControlStudyOptions& options = {});

/// Writes results.json, timing.json, data/*.csv, report.md and report.html
/// into `dir` (created), each atomically. Figures are listed in the report
/// as `figures/<name>.png`; `figures_drawn` says whether they exist.
void write_control_study(const ControlStudyResult& result, const std::filesystem::path& dir, bool figures_drawn);
/// The data files only (what the figure script reads).
void write_control_study_data(const ControlStudyResult& result, const std::filesystem::path& dir);
std::string control_study_markdown(const ControlStudyResult& result, bool figures_drawn);

}  // namespace aerolpv::studies::b747_control

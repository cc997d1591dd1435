// SPDX-License-Identifier: Apache-2.0
/// @file
/// Step 5 of the reproduction (marcos_balas_2001/reproduction.h): its files,
/// all written atomically (io/atomic_file.h) under one output directory:
///
/// | file                         | content                                                            |
/// |------------------------------|--------------------------------------------------------------------|
/// | `results.json`               | every number of the report, deterministic (byte-identical between runs) |
/// | `timing.json`                | wall times (the only part that changes between runs)               |
/// | `data/<run>.csv`             | each simulation (io/simulation_csv.h columns)                      |
/// | `data/trim_map_<h>m.csv`     | the Fig. 2 trim map (trim/trim_map.h columns)                      |
/// | `tables/table3.{md,csv}`, `tables/table4.{md,csv}` | the error tables, ours beside the paper's    |
/// | `tables/claims.md`           | the claim-by-claim verdicts                                        |
/// | `figures/*.png`              | drawn by `python3 -m aerolpv.plot report` (started by marcos_balas_2001/figures.h) |
/// | `report.md`, `report.html`   | the report; the HTML counts its loaded images on load (for the headless check) |
///
/// Tables: numbers as `%.4e` like the paper, `n/a` for a missing value
/// (Markdown, HTML); in the CSV files a missing value is an empty field, as in
/// every aerolpv CSV. Non-finite numbers are never printed.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "aerolpv/model/aircraft.h"
#include "marcos_balas_2001/result.h"

namespace aerolpv {

/// Whether a figure was drawn (read from `figures/figures.json`, written by
/// python3 -m aerolpv.plot report; marcos_balas_2001/figures.h).
struct ReportFigure {
  std::string id;
  bool drawn = false;
  std::string message;  ///< why not, or the plotting back-end used
};

/// What the report says beyond the result: the figures' state and extra timing.
struct ReportOptions {
  std::vector<ReportFigure> figures;  ///< empty: no figures were drawn
  std::string figures_note;           ///< e.g. "plotting skipped (--no-figures)"
  std::string plot_backend;           ///< e.g. "python3 -m aerolpv.plot report (matplotlib 3.6.3)"
  double plot_time_s = 0.0;           ///< wall time of the plotting, s (0: not run)
  double write_time_s = 0.0;          ///< wall time of writing the data files, s
  std::string command;                ///< the command line that produced the report
};

/// Writes results.json, data/*.csv, tables/* (see the file comment) under
/// `dir` (created if missing). timing.json is written separately.
/// @throws OutputError naming the path that cannot be written.
void write_reproduction_data(const ReproductionResult& result, const Aircraft& aircraft,
                             const std::filesystem::path& dir);

/// Writes `dir/timing.json`: result.timing_json() plus `extra` (merged at the top level).
void write_reproduction_timing(const ReproductionResult& result, const nlohmann::json& extra,
                               const std::filesystem::path& dir);

/// The report as Markdown / HTML (same content).
std::string reproduction_markdown(const ReproductionResult& result, const ReportOptions& options);
std::string reproduction_html(const ReproductionResult& result, const ReportOptions& options);

/// Table 3 or 4 as Markdown (ours beside the paper's) and as CSV.
std::string error_table_markdown(const ReproductionResult& result, const std::vector<ErrorTableRow>& rows);
std::string error_table_csv(const std::vector<ErrorTableRow>& rows);

/// Writes report.md and report.html under `dir`.
/// @throws OutputError naming the path that cannot be written.
void write_reproduction_report(const ReproductionResult& result, const ReportOptions& options,
                               const std::filesystem::path& dir);

}  // namespace aerolpv

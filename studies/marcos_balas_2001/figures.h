// SPDX-License-Identifier: Apache-2.0
/// @file
/// Step 6 of the reproduction: its figures, drawn by a plotting program
/// outside the library (python3 -m aerolpv.plot report, matplotlib). The program is
/// started before the reproduction, so that it imports its libraries while
/// the experiments run, and waits on its standard input; once the data files
/// are written (marcos_balas_2001/report.h), draw() deletes the figures of an
/// earlier run (so a figure that fails now is not shown stale), tells it
/// "go", waits for it and reads `figures/figures.json` (which figures it drew,
/// its back-end) into the report's options. If the reproduction is
/// interrupted, destroying the object closes the pipe and the program exits
/// without drawing. The caller builds the command line (the CLI,
/// apps/aerolpv/cmd_reproduce.cc).
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "aerolpv/io/started_program.h"
#include "marcos_balas_2001/report.h"
#include "marcos_balas_2001/result.h"

namespace aerolpv {

class ReproductionFigures {
 public:
  /// No figures; the report says `note` (e.g. "plotting skipped (--no-figures)").
  static ReproductionFigures skipped(std::string note);
  /// Starts `command` (argv, no shell) now; it must wait for "go" on its
  /// standard input and then draw into DIR/figures and write figures.json.
  static ReproductionFigures start(std::vector<std::string> command);

  /// After the data files are written under `dir`: has the figures drawn (or
  /// not) and records their state, the back-end and the plotting time in
  /// `report`. Returns a warning for the user ("" when none): the program
  /// failed, with its exit status and command line.
  std::string draw(const ReproductionResult& result, const std::filesystem::path& dir, ReportOptions& report);

  /// True when a plotting program was started.
  bool started() const { return program_ != nullptr; }

 private:
  ReproductionFigures() = default;
  std::vector<std::string> command_;
  std::unique_ptr<StartedProgram> program_;
  std::string note_;
};

/// Reads `dir/figures/figures.json` (written by python3 -m aerolpv.plot report):
/// one ReportFigure per figure of `result`; a figure missing from the file, or
/// a missing or malformed file, gives drawn = false with the reason.
std::vector<ReportFigure> read_figure_status(const ReproductionResult& result, const std::filesystem::path& dir);

/// The `backend` field of `dir/figures/figures.json` ("" when missing or malformed).
std::string read_plot_backend(const std::filesystem::path& dir);

}  // namespace aerolpv

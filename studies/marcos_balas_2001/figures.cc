// SPDX-License-Identifier: Apache-2.0
/// @file
/// Having the reproduction's figures drawn (marcos_balas_2001/figures.h).

#include "marcos_balas_2001/figures.h"

#include <chrono>
#include <fstream>
#include <system_error>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "aerolpv/core/stopwatch.h"

namespace aerolpv {

ReproductionFigures ReproductionFigures::skipped(std::string note) {
  ReproductionFigures f;
  f.note_ = std::move(note);
  return f;
}

ReproductionFigures ReproductionFigures::start(std::vector<std::string> command) {
  ReproductionFigures f;
  f.command_ = std::move(command);
  f.program_ = std::make_unique<StartedProgram>(f.command_);
  return f;
}

std::string ReproductionFigures::draw(const ReproductionResult& result, const std::filesystem::path& dir,
                                      ReportOptions& report) {
  if (!program_) {
    report.figures_note = note_;
    return "";
  }
  std::error_code ec;
  for (const FigureRecord& f : result.figures) std::filesystem::remove(dir / f.file, ec);
  std::filesystem::remove(dir / "figures" / "figures.json", ec);
  const auto t_plot = std::chrono::steady_clock::now();
  program_->send_and_close("go");
  const int rc = program_->wait();
  report.plot_time_s = seconds_since(t_plot);
  report.figures = read_figure_status(result, dir);
  std::string warning;
  if (rc != 0) {
    report.figures_note =
        fmt::format("the plotting command failed (exit status {}): {}", rc, shell_quoted(command_));
    warning = report.figures_note;
  }
  report.plot_backend = read_plot_backend(dir);
  return warning;
}

std::string read_plot_backend(const std::filesystem::path& dir) {
  std::ifstream in(dir / "figures" / "figures.json");
  if (!in) return "";
  try {
    nlohmann::json j;
    in >> j;
    return j.value("backend", std::string());
  } catch (const std::exception&) {
    return "";
  }
}

std::vector<ReportFigure> read_figure_status(const ReproductionResult& result, const std::filesystem::path& dir) {
  std::vector<ReportFigure> out;
  nlohmann::json j;
  std::string problem;
  const std::filesystem::path file = dir / "figures" / "figures.json";
  std::ifstream in(file);
  if (!in) {
    problem = "the plotting program wrote no figures/figures.json";
  } else {
    try {
      in >> j;
    } catch (const std::exception& e) {
      problem = fmt::format("figures/figures.json is malformed: {}", e.what());
    }
  }
  for (const FigureRecord& f : result.figures) {
    ReportFigure r;
    r.id = f.id;
    if (!problem.empty()) {
      r.message = problem;
    } else if (j.contains("figures") && j["figures"].contains(f.id) && j["figures"][f.id].is_object()) {
      const nlohmann::json& s = j["figures"][f.id];
      r.drawn = s.value("drawn", false) && std::filesystem::exists(dir / f.file);
      r.message = s.value("message", std::string(r.drawn ? "" : "not drawn"));
    } else {
      r.message = "the plotting program did not report this figure";
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace aerolpv

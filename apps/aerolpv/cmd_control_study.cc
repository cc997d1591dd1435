// SPDX-License-Identifier: Apache-2.0
/// @file
/// aerolpv control-study: the 747 LPV flight-path and airspeed control study
/// (studies/b747_lpv_control/study.h) into one directory: report.md,
/// report.html, results.json (deterministic), timing.json, data/*.csv and
/// figures/*.png (`python3 -m aerolpv.plot control-study DIR`, matplotlib).
///
/// Path: load aircraft and <data_dir>/paper/* -> run_control_study (design
/// model, four syntheses, nodal checks, nonlinear runs, claims) ->
/// write_control_study_data -> /usr/bin/python3 -m aerolpv.plot control-study DIR ->
/// write_control_study (report with the figures that were drawn).
///
/// Exit code 0 when the report was written, whatever the claims' verdicts;
/// 2 for bad input or an unwritable directory (nothing written).

#include <chrono>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "aerolpv/core/error.h"
#include "aerolpv/io/atomic_file.h"
#include "b747_lpv_control/study.h"
#include "marcos_balas_2001/paper_data.h"
#include "cli_common.h"

namespace aerolpv::cli {

Command register_control_study(CLI::App& app) {
  struct Args {
    std::string data_dir;
    std::string out;
    std::vector<std::string> scenarios;
    std::vector<double> speed_grid, altitude_grid;
    bool no_figures = false;
    bool no_noise = false;
    std::string python = "/usr/bin/python3";
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "control-study",
      "The 747 LPV flight-control study: design model, four H-infinity/LPV controllers, nonlinear validation, report");
  sub->add_option("--out", args->out, "Output directory (created)")->required();
  sub->add_option("--data-dir", args->data_dir, "Data directory holding b747/ and paper/ (default: built-in)");
  sub->add_option("--scenario", args->scenarios,
                  "Fly only these scenarios (repeatable; default: all, see docs/control.md)");
  sub->add_option("--speed-grid", args->speed_grid,
                  "Design grid speeds, m/s, increasing (default 170 192.5 215 237.5 260)")->delimiter(',');
  sub->add_option("--altitude-grid", args->altitude_grid,
                  "Design grid altitudes, m, increasing (default 5000 8000 11000)")->delimiter(',');
  sub->add_flag("--no-figures", args->no_figures, "Do not draw the figures");
  sub->add_flag("--no-noise", args->no_noise, "Fly without sensor noise");
  sub->add_option("--python", args->python, "Python interpreter for the figures (default /usr/bin/python3)");
  sub->add_flag("--json", args->json, "Print a one-line JSON summary (verdicts, timing) at the end");

  auto run = [args]() {
    const auto t_all = std::chrono::steady_clock::now();
    const Aircraft ac = load_b747(args->data_dir);
    const std::filesystem::path data = args->data_dir.empty() ? default_data_dir() : std::filesystem::path(args->data_dir);
    const PaperData paper = load_paper_data(data / "paper");
    studies::b747_control::check_scenario_names(paper, args->scenarios);
    studies::b747_control::ControlStudyOptions o;
    o.scenarios = args->scenarios;
    if (!args->speed_grid.empty()) o.envelope.speed_m_s = args->speed_grid;
    if (!args->altitude_grid.empty()) o.envelope.altitude_m = args->altitude_grid;
    o.closed_loop.sensor_noise = !args->no_noise;
    o.envelope.validate(ac);
    const std::filesystem::path dir = prepare_report_dir(args->out, "results.json");
    std::cerr << "aerolpv: 747 control study into " << dir.string() << " ..." << std::endl;
    studies::b747_control::ControlStudyResult r = studies::b747_control::run_control_study(ac, paper, o);
    const double study_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_all).count();
    studies::b747_control::write_control_study_data(r, dir);
    bool drawn = false;
    double plot_s = 0.0;
    if (!args->no_figures) {
      try {
        const std::vector<std::string> cmd = plot_command(args->python, "control-study", {dir.string()});
        require_plot_package(args->python);
        const auto t0 = std::chrono::steady_clock::now();
        const int rc = run_program(cmd);
        plot_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        drawn = rc == 0;
        if (rc != 0) std::cerr << "aerolpv: warning: the figure command failed (exit status " << rc << ")" << std::endl;
      } catch (const OutputError& e) {
        std::cerr << "aerolpv: warning: figures skipped: " << e.what() << std::endl;
      }
    }
    r.timing["study_s"] = study_s;
    r.timing["plotting_s"] = plot_s;
    studies::b747_control::write_control_study(r, dir, drawn);
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_all).count();
    for (const auto& c : r.claims) {
      std::cout << fmt::format("  {:26s} {:7s} {}\n", c.id, to_string(c.verdict), c.evidence);
    }
    std::cout << fmt::format("study {:.2f} s (syntheses {:.2f} s, {} nonlinear runs {:.2f} s), figures {:.2f} s\n", study_s,
                             r.timing.value("designs_s", 0.0), r.runs.size(), r.timing.value("nonlinear_runs_s", 0.0), plot_s);
    std::cout << fmt::format("wrote {}/report.md, report.html, results.json, timing.json ({:.2f} s in all)\n", dir.string(),
                             total);
    if (args->json) {
      nlohmann::json j;
      nlohmann::json cl = nlohmann::json::object();
      for (const auto& c : r.claims) cl[c.id] = std::string(to_string(c.verdict));
      j["claims"] = cl;
      j["study_s"] = study_s;
      j["figures_drawn"] = drawn;
      j["out"] = dir.string();
      std::cout << j.dump() << std::endl;
    }
    return 0;
  };
  return {sub, run};
}

}  // namespace aerolpv::cli

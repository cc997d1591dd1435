/// @file
/// aerolpv reproduce: the whole of Marcos & Balas (2001), Section 6, into one
/// directory: results.json (every number), timing.json, data/*.csv,
/// tables/*.{md,csv}, figures/*.png (python3 -m aerolpv.plot report, matplotlib) and
/// report.md / report.html with our values beside the paper's and a verdict
/// per claim. Every file is written atomically.
///
/// Path: load aircraft and <data_dir>/paper/* -> analysis/reproduction
/// (run_reproduction: trims, trim map, model builds, simulations, error
/// indices, claims) -> analysis/reproduction_report (data, tables, JSON) ->
/// /usr/bin/python3 -m aerolpv.plot report DIR (figures; started before the
/// reproduction, it imports matplotlib meanwhile and draws when the data files
/// are written) -> report.
///
/// Exit code 0 when the report was written, whatever the experiments' status
/// (a failed experiment is a result, reported in the report); 2 for bad
/// input or an unwritable directory; 130 when interrupted (nothing written).

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "aerolpv/core/stopwatch.h"
#include "aerolpv/analysis/paper_data.h"
#include "aerolpv/analysis/reproduction.h"
#include "aerolpv/analysis/reproduction_report.h"
#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/io/atomic_file.h"
#include "aerolpv/trim/grid_range.h"
#include "cli_common.h"
#include "started_program.h"

namespace aerolpv::cli {

namespace {

}  // namespace

Command register_reproduce(CLI::App& app) {
  struct Args {
    AircraftOptions aircraft;
    std::string out;
    ReproductionOptions repro;
    std::vector<std::string> models = {"state", "jacobian", "function"};
    std::string on_trim_failure = "continue";
    std::string decomposition = "per-point";
    std::string map_alpha = "-2:12:0.1";
    std::string map_speed = "120:300:1";
    std::string paper_dir;
    bool no_figures = false;
    std::string python = "/usr/bin/python3";
    std::string plot_script;  ///< empty: python -m aerolpv.plot report
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "reproduce",
      "Reproduce Marcos & Balas (2001) end to end: Figs. 1-8, Tables 3-4 and the claims, into --out DIR "
      "(report.md, report.html, results.json, figures, tables)");
  args->aircraft.add_to(sub);
  sub->add_option("--out", args->out, "Output directory (created; files in it are replaced atomically)")->required();
  sub->add_option("--duration", args->repro.duration_s, "Simulated time, s (default: the paper's, 60 s)");
  sub->add_option("--rate", args->repro.output_rate_hz, "Output samples per second (the error index grid)")
      ->capture_default_str();
  sub->add_option("--on-trim-failure", args->on_trim_failure,
                  "Re-trimming models (State Transformation, Jacobian) where the trim fails: continue (the paper's "
                  "State Transformation runs) or stop (its Jacobian run)")
      ->check(CLI::IsMember(enum_name_list<TrimFailurePolicy>()))
      ->capture_default_str();
  sub->add_option("--models", args->models,
                  "The three quasi-LPV models of Figs. 3-8 and Table 3, comma-separated (State Transformation, "
                  "Jacobian, Function Substitution)")
      ->delimiter(',')
      ->expected(3)
      ->capture_default_str();
  sub->add_option("--experiments", args->repro.experiments,
                  "Run only these experiments, comma-separated: fig1,fig2,...,fig8,table3,table4 (default: all)")
      ->delimiter(',');
  add_fs_gamma_flag(sub, &args->repro.factory.gamma);
  sub->add_option("--decomposition", args->decomposition, "Function Substitution LP: per-point or global")
      ->capture_default_str();
  sub->add_option("--lambda", args->repro.factory.lambda, "Global LP smoothness weight (>= 0)")->capture_default_str();
  sub->add_option("--map-alpha", args->map_alpha, "Fig. 2 alpha range, deg, START:STOP:STEP")->capture_default_str();
  sub->add_option("--map-speed", args->map_speed, "Fig. 2 speed range, m/s, START:STOP:STEP")->capture_default_str();
  sub->add_option("--map-altitude", args->repro.map_altitude_m, "Fig. 2 altitude, m")->capture_default_str();
  sub->add_option("--paper-dir", args->paper_dir,
                  "Directory with the paper's numbers (default: <data dir>/paper, the built-in data)");
  sub->add_option("--threads", args->repro.threads, "Threads (0 = all cores)")->capture_default_str();
  sub->add_flag("--no-figures", args->no_figures, "Do not draw the figures (no Python); the report says so");
  sub->add_option("--python", args->python, "Python interpreter for the figures")->capture_default_str();
  sub->add_option("--plot-script", args->plot_script,
                  "A figure script, run as PYTHON SCRIPT DIR --wait-for-go (default: -m aerolpv.plot report)");
  sub->add_flag("--json", args->json, "Print a one-line JSON summary (statuses, verdicts, timing) at the end");

  auto run = [args]() {
    const auto t_all = std::chrono::steady_clock::now();
    ReproductionOptions o = args->repro;
    for (size_t i = 0; i < 3; ++i) o.models[i] = args->models.at(i);
    o.trim_failure_policy = parse_trim_failure_policy(args->on_trim_failure);
    o.factory.decomposition_method = parse_decomposition_method(args->decomposition);
    o.map_alpha_rad.clear();
    for (double a : parse_range(args->map_alpha)) o.map_alpha_rad.push_back(a * units::kDegToRad);
    o.map_speed_m_s = parse_range(args->map_speed);
    o.cancel = &interrupt_flag();
    o.Validate();

    const std::filesystem::path dir = prepare_report_dir(args->out, "results.json");
    std::error_code ec;

    const auto ac = args->aircraft.load();
    const AeroOptions aero = args->aircraft.aero_options();
    const std::filesystem::path paper_dir =
        args->paper_dir.empty() ? default_paper_dir(args->aircraft.data_dir) : std::filesystem::path(args->paper_dir);
    const PaperData paper = load_paper_data(paper_dir);

    // The figure script is started now and imports matplotlib while the
    // experiments run; it draws when told to, after the data files are written
    // (it exits without drawing if the pipe closes first: interrupted, failed).
    ReportOptions ro;
    ro.command = "aerolpv reproduce --out " + args->out;
    // `python3 -m aerolpv.plot report DIR --wait-for-go` (or the --plot-script); no shell.
    std::vector<std::string> cmd = plot_command(args->python, "report", {dir.string(), "--wait-for-go"});
    if (!args->plot_script.empty()) {
      cmd = {args->python, args->plot_script, dir.string(), "--wait-for-go"};
    } else if (!args->no_figures) {
      try {
        require_plot_package(args->python);
      } catch (const OutputError& e) {
        cmd.clear();
        ro.figures_note = std::string("plotting skipped: ") + e.what();
        std::cerr << "aerolpv: warning: " << ro.figures_note << std::endl;
      }
    }
    std::optional<StartedProgram> plotter;
    if (!args->no_figures && !cmd.empty()) plotter.emplace(cmd);

    std::cerr << "aerolpv: reproducing Marcos & Balas (2001) into " << dir.string() << " ..." << std::endl;
    const ReproductionResult result = run_reproduction(ac, aero, paper, o);
    if (result.cancelled || interrupt_flag().load()) {
      std::cerr << "aerolpv: interrupted; no output written" << std::endl;
      return 130;  // ~StartedProgram closes the pipe: the script exits without drawing
    }

    const auto t_write = std::chrono::steady_clock::now();
    write_reproduction_data(result, *ac, dir);
    const double write_time = seconds_since(t_write);
    ro.write_time_s = write_time;

    double plot_time = 0.0;
    if (args->no_figures) {
      ro.figures_note = "plotting skipped (--no-figures)";
    } else if (plotter) {
      // Remove figures of an earlier run, so that a figure that fails now is not shown stale.
      for (const FigureRecord& f : result.figures) std::filesystem::remove(dir / f.file, ec);
      std::filesystem::remove(dir / "figures" / "figures.json", ec);
      const auto t_plot = std::chrono::steady_clock::now();
      plotter->send_and_close("go");
      const int rc = plotter->wait();
      plot_time = seconds_since(t_plot);
      ro.plot_time_s = plot_time;
      ro.figures = read_figure_status(result, dir);
      if (rc != 0) {
        ro.figures_note = fmt::format("the plotting command failed (exit status {}): {}", rc, display_command(cmd));
        std::cerr << "aerolpv: warning: " << ro.figures_note << std::endl;
      }
      std::ifstream in(dir / "figures" / "figures.json");
      if (in) {
        try {
          nlohmann::json j;
          in >> j;
          ro.plot_backend = j.value("backend", std::string());
        } catch (const std::exception&) {
        }
      }
    }
    write_reproduction_report(result, ro, dir);
    const double total = seconds_since(t_all);
    write_reproduction_timing(result,
                              {{"command_total_s", total}, {"writing_s", write_time}, {"plotting_s", plot_time}}, dir);

    std::cout << result.BriefReport();
    std::cout << result.TimingReport();
    std::cout << fmt::format("  writing the data files                  {:7.2f} s\n", write_time);
    if (!args->no_figures) {
      std::cout << fmt::format("  plotting (not part of the reproduction) {:7.2f} s\n", plot_time);
    }
    std::cout << fmt::format("wrote {}/report.md, report.html, results.json, timing.json ({:.2f} s in all)\n",
                             dir.string(), total);
    if (args->json) {
      nlohmann::json j;
      nlohmann::json ex = nlohmann::json::object();
      for (const ExperimentRecord& e : result.experiments) ex[e.id] = std::string(to_string(e.status));
      j["experiments"] = ex;
      nlohmann::json cl = nlohmann::json::object();
      for (const ClaimVerdict& c : result.claims) cl[c.id] = c.verdict;
      j["claims"] = cl;
      nlohmann::json figs = nlohmann::json::object();
      for (const ReportFigure& f : ro.figures) figs[f.id] = f.drawn;
      j["figures_drawn"] = figs;
      j["reproduction_s"] = result.wall_time_s;
      j["total_s"] = total;
      j["out"] = dir.string();
      print_json_line(j);
    }
    return 0;
  };
  return {sub, run};
}

}  // namespace aerolpv::cli

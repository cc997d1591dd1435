// SPDX-License-Identifier: Apache-2.0
/// @file
/// aerolpv reproduce: the whole of Marcos & Balas (2001), Section 6, into one
/// directory: results.json (every number), timing.json, data/*.csv,
/// tables/*.{md,csv}, figures/*.png (python3 -m aerolpv.plot report, matplotlib) and
/// report.md / report.html with our values beside the paper's and a verdict
/// per claim. Every file is written atomically.
///
/// Thin: flags -> ReproductionOptions -> the study
/// (studies/marcos_balas_2001: run_reproduction, then the data files, the
/// figures and the report) -> what is printed. The one thing decided here is
/// the plotting command line (plot_command below), which the study's figures
/// step starts before the reproduction and tells to draw once the data files
/// are written.
///
/// Exit code 0 when the report was written, whatever the experiments' status
/// (a failed experiment is a result, reported in the report); 2 for bad
/// input or an unwritable directory; 130 when interrupted (nothing written).

#include <chrono>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "aerolpv/core/error.h"
#include "aerolpv/core/stopwatch.h"
#include "aerolpv/core/units.h"
#include "aerolpv/trim/grid_range.h"
#include "cli_common.h"
#include "marcos_balas_2001/figures.h"
#include "marcos_balas_2001/paper_data.h"
#include "marcos_balas_2001/report.h"
#include "marcos_balas_2001/reproduction.h"

namespace aerolpv::cli {

namespace {

// ---------------------------------------------------------------- plotting command
/// The figures step: skipped (--no-figures, or no aerolpv.plot for `python`)
/// or the plotting program started now: `python -m aerolpv.plot report DIR
/// --wait-for-go` (cli_common's plot_command), or `python SCRIPT DIR
/// --wait-for-go` with --plot-script. No shell: the paths are passed as they are.
ReproductionFigures start_figures(bool no_figures, const std::string& python, const std::string& plot_script,
                                  const std::filesystem::path& dir) {
  if (no_figures) return ReproductionFigures::skipped("plotting skipped (--no-figures)");
  if (!plot_script.empty()) return ReproductionFigures::start({python, plot_script, dir.string(), "--wait-for-go"});
  std::vector<std::string> cmd = plot_command(python, "report", {dir.string(), "--wait-for-go"});
  try {
    require_plot_package(python);
  } catch (const OutputError& e) {
    const std::string note = std::string("plotting skipped: ") + e.what();
    std::cerr << "aerolpv: warning: " << note << std::endl;
    return ReproductionFigures::skipped(note);
  }
  return ReproductionFigures::start(cmd);
}
// ---------------------------------------------------------------- end of the plotting command

/// `--json`: statuses, verdicts, which figures were drawn, timing.
nlohmann::json summary_json(const ReproductionResult& result, const ReportOptions& ro, double total_s,
                            const std::filesystem::path& dir) {
  nlohmann::json j;
  nlohmann::json ex = nlohmann::json::object();
  for (const ExperimentRecord& e : result.experiments) ex[e.id] = std::string(to_string(e.status));
  j["experiments"] = ex;
  nlohmann::json cl = nlohmann::json::object();
  for (const ClaimVerdict& c : result.claims) cl[c.id] = std::string(to_string(c.verdict));
  j["claims"] = cl;
  nlohmann::json figs = nlohmann::json::object();
  for (const ReportFigure& f : ro.figures) figs[f.id] = f.drawn;
  j["figures_drawn"] = figs;
  j["reproduction_s"] = result.wall_time_s;
  j["total_s"] = total_s;
  j["out"] = dir.string();
  return j;
}

/// The flags of `aerolpv reproduce`.
struct ReproduceArgs {
  AircraftOptions aircraft;
  std::string out;
  ReproductionOptions repro;
  std::vector<std::string> models = ReproductionModels{}.in_slot_order();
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

/// `aerolpv reproduce` and its flags, bound to `args`.
CLI::App* add_reproduce_command(CLI::App& app, ReproduceArgs& args) {
  CLI::App* sub = app.add_subcommand(
      "reproduce",
      "Reproduce Marcos & Balas (2001) end to end: Figs. 1-8, Tables 3-4 and the claims, into --out DIR "
      "(report.md, report.html, results.json, figures, tables)");
  args.aircraft.add_to(sub);
  sub->add_option("--out", args.out, "Output directory (created; files in it are replaced atomically)")->required();
  sub->add_option("--duration", args.repro.duration_s, "Simulated time, s (default: the paper's, 60 s)");
  sub->add_option("--rate", args.repro.output_rate_hz, "Output samples per second (the error index grid)")
      ->capture_default_str();
  sub->add_option("--on-trim-failure", args.on_trim_failure,
                  "Re-trimming models (State Transformation, Jacobian) where the trim fails: continue (the paper's "
                  "State Transformation runs) or stop (its Jacobian run)")
      ->check(CLI::IsMember(enum_name_list<TrimFailurePolicy>()))
      ->capture_default_str();
  sub->add_option("--models", args.models,
                  "The three quasi-LPV models of Figs. 3-8 and Table 3, comma-separated (State Transformation, "
                  "Jacobian, Function Substitution)")
      ->delimiter(',')
      ->expected(3)
      ->capture_default_str();
  sub->add_option("--experiments", args.repro.experiments,
                  "Run only these experiments, comma-separated: fig1,fig2,...,fig8,table3,table4 (default: all)")
      ->delimiter(',');
  add_fs_gamma_flag(sub, &args.repro.factory.gamma);
  sub->add_option("--decomposition", args.decomposition, "Function Substitution LP: per-point or global")
      ->capture_default_str();
  sub->add_option("--lambda", args.repro.factory.lambda, "Global LP smoothness weight (>= 0)")->capture_default_str();
  sub->add_option("--map-alpha", args.map_alpha, "Fig. 2 alpha range, deg, START:STOP:STEP")->capture_default_str();
  sub->add_option("--map-speed", args.map_speed, "Fig. 2 speed range, m/s, START:STOP:STEP")->capture_default_str();
  sub->add_option("--map-altitude", args.repro.map_altitude_m, "Fig. 2 altitude, m")->capture_default_str();
  sub->add_option("--paper-dir", args.paper_dir,
                  "Directory with the paper's numbers (default: <data dir>/paper, the built-in data)");
  sub->add_option("--threads", args.repro.threads, "Threads (0 = all cores)")->capture_default_str();
  sub->add_flag("--no-figures", args.no_figures, "Do not draw the figures (no Python); the report says so");
  sub->add_option("--python", args.python, "Python interpreter for the figures")->capture_default_str();
  sub->add_option("--plot-script", args.plot_script,
                  "A figure script, run as PYTHON SCRIPT DIR --wait-for-go (default: -m aerolpv.plot report)");
  sub->add_flag("--json", args.json, "Print a one-line JSON summary (statuses, verdicts, timing) at the end");
  return sub;
}

/// Runs the study with the flags' options and prints the brief report; the exit code.
int reproduce(const ReproduceArgs& args) {
  const auto t_all = std::chrono::steady_clock::now();
  ReproductionOptions o = args.repro;
  o.models = ReproductionModels::from_slot_order(args.models);
  o.trim_failure_policy = parse_trim_failure_policy(args.on_trim_failure);
  o.factory.decomposition_method = parse_decomposition_method(args.decomposition);
  o.map_alpha_rad.clear();
  for (double a : parse_range(args.map_alpha)) o.map_alpha_rad.push_back(a * units::kDegToRad);
  o.map_speed_m_s = parse_range(args.map_speed);
  o.cancel = &interrupt_flag();
  o.Validate();

  const std::filesystem::path dir = prepare_report_dir(args.out, "results.json");
  const auto ac = args.aircraft.load();
  const AeroOptions aero = args.aircraft.aero_options();
  const std::filesystem::path paper_dir =
      args.paper_dir.empty() ? default_paper_dir(args.aircraft.data_dir) : std::filesystem::path(args.paper_dir);
  const PaperData paper = load_paper_data(paper_dir);

  ReproductionFigures figures = start_figures(args.no_figures, args.python, args.plot_script, dir);
  std::cerr << "aerolpv: reproducing Marcos & Balas (2001) into " << dir.string() << " ..." << std::endl;
  const ReproductionResult result = run_reproduction(ac, aero, paper, o);
  if (result.cancelled || interrupt_flag().load()) {
    std::cerr << "aerolpv: interrupted; no output written" << std::endl;
    return 130;  // ~ReproductionFigures closes the pipe: the plotting program exits without drawing
  }

  ReportOptions ro;
  ro.command = "aerolpv reproduce --out " + args.out;
  const auto t_write = std::chrono::steady_clock::now();
  write_reproduction_data(result, *ac, dir);
  ro.write_time_s = seconds_since(t_write);
  if (const std::string warning = figures.draw(result, dir, ro); !warning.empty()) {
    std::cerr << "aerolpv: warning: " << warning << std::endl;
  }
  write_reproduction_report(result, ro, dir);
  const double total = seconds_since(t_all);
  write_reproduction_timing(
      result, {{"command_total_s", total}, {"writing_s", ro.write_time_s}, {"plotting_s", ro.plot_time_s}}, dir);

  std::cout << result.BriefReport();
  std::cout << result.TimingReport();
  std::cout << fmt::format("  writing the data files                  {:7.2f} s\n", ro.write_time_s);
  if (!args.no_figures) {
    std::cout << fmt::format("  plotting (not part of the reproduction) {:7.2f} s\n", ro.plot_time_s);
  }
  std::cout << fmt::format("wrote {}/report.md, report.html, results.json, timing.json ({:.2f} s in all)\n",
                           dir.string(), total);
  if (args.json) print_json_line(summary_json(result, ro, total, dir));
  return 0;
}

}  // namespace

Command register_reproduce(CLI::App& app) {
  auto args = std::make_shared<ReproduceArgs>();
  CLI::App* sub = add_reproduce_command(app, *args);
  return {sub, [args]() { return reproduce(*args); }};
}

}  // namespace aerolpv::cli

// SPDX-License-Identifier: Apache-2.0
/// @file
/// aerolpv compare: simulate several models from the same trim on the same
/// time grid and print the paper's error index J_1..J_5 and their sum of each
/// against the first model (the reference, normally `nonlinear`), with each
/// run's status (a model that stopped early: its coverage and message).
///
/// Path: flags (SimulationOptions and ModelFactoryOptions from their schemas)
/// -> load aircraft -> analysis/model_comparison (pipeline/ trim_start, then
/// make_model and simulate per name in parallel, error_index) -> table or
/// one-line JSON; with --out-dir also one CSV per run (atomically).

#include <filesystem>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "aerolpv/analysis/model_comparison.h"
#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/io/atomic_file.h"
#include "aerolpv/io/simulation_csv.h"
#include "aerolpv/sim/signals.h"
#include "cli_common.h"

namespace aerolpv::cli {

Command register_compare(CLI::App& app) {
  struct Args {
    AircraftOptions aircraft;
    FlightPointOptions point;
    std::vector<std::string> models = {"nonlinear", "jacobian", "state", "function"};
    std::vector<std::string> inputs;
    std::unique_ptr<SimulationFlags> sim;
    std::unique_ptr<ModelFlags> model_flags;
    int threads = 0;
    std::string out_dir;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "compare",
      "Simulate several models from the same trim on the same grid; print the error index J1..J5 of each "
      "against the first");
  args->aircraft.add_to(sub);
  args->point.add_to(sub, false);
  std::string names;
  for (std::string_view n : kModelNames) names += (names.empty() ? "" : ",") + std::string(n);
  sub->add_option("--models", args->models, "Comma-separated models, the first is the reference (from: " + names + ")")
      ->delimiter(',')
      ->capture_default_str();
  sub->add_option("--input", args->inputs,
                  "Input increment, repeatable (grammar of `simulate --help`), e.g. elevator=step:2:-0.5");
  args->sim = std::make_unique<SimulationFlags>(sub);  // --rate: the error index grid too
  args->model_flags = std::make_unique<ModelFlags>(sub);
  sub->add_option("--threads", args->threads, "Models simulated in parallel (0 = all cores)")->capture_default_str();
  sub->add_option("--out-dir", args->out_dir, "Also write one CSV per run, <dir>/<model>.csv (atomically)");
  sub->add_flag("--json", args->json, "Print one JSON object instead of the table");

  auto run = [args]() {
    ComparisonOptions o;
    o.models = args->models;
    o.start = args->point.point();
    o.input_specs = args->inputs;
    o.sim = args->sim->options();
    o.factory = args->model_flags->options_at(o.start);
    o.threads = args->threads;
    o.Validate();
    const std::filesystem::path out_dir(args->out_dir);
    if (!args->out_dir.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(out_dir, ec);
      check_writable(out_dir / (o.models.front() + ".csv"));
    }
    o.signals = parse_input_specs(args->inputs, std::filesystem::current_path());
    const auto ac = args->aircraft.load();
    args->point.require_alpha_for(*ac);
    const AeroOptions aero = args->aircraft.aero_options();
    const ComparisonResult result = compare_models(ac, aero, o, &interrupt_flag());
    if (interrupt_flag().load()) {
      std::cerr << "aerolpv: interrupted; no output written" << std::endl;
      return 130;
    }
    if (!result.trim.acceptable) {
      std::cerr << "aerolpv: warning: starting from an unacceptable trim: " << trim_problems(result.trim) << std::endl;
    }
    if (!args->out_dir.empty()) {
      for (const ComparisonRow& r : result.rows) {
        if (!r.run.simulated) continue;
        AtomicFile f(out_dir / (r.run.label + ".csv"));
        write_simulation_csv(*ac, aero, r.run.result, f.stream());
        f.commit();
      }
    }
    if (args->json) {
      print_json_line(result.to_json(true));
    } else {
      std::cout << result.Table();
      std::cout << fmt::format("wall time {:.2f} s", result.wall_time_s);
      for (const ComparisonRow& r : result.rows) {
        std::cout << fmt::format("; {} {:.2f} s", r.run.label, r.run.build_time_s + r.run.simulate_time_s);
      }
      std::cout << std::endl;
    }
    return result.all_completed() ? 0 : 1;
  };
  return {sub, run};
}

}  // namespace aerolpv::cli

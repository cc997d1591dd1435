// SPDX-License-Identifier: Apache-2.0
// aerolpv simulate: trim at a flight point, apply input increments, integrate,
// write the CSV (atomically) and optionally a one-line JSON summary.
//
// Path of one run: flags (SimulationOptions and ModelFactoryOptions from
// their schemas) -> load aircraft (aircraft/) -> parse --input specs
// (sim/signals) -> run_trimmed_simulation (pipeline/: trim, make_model,
// simulate) -> write_simulation_csv (io/) through an AtomicFile.

#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "aerolpv/io/atomic_file.h"
#include "aerolpv/io/simulation_csv.h"
#include "aerolpv/pipeline/trimmed_simulation.h"
#include "aerolpv/sim/signals.h"
#include "cli_common.h"

namespace aerolpv::cli {


Command register_simulate(CLI::App& app) {
  struct Args {
    AircraftOptions aircraft;
    FlightPointOptions point;
    std::vector<std::string> inputs;
    std::string out;
    std::unique_ptr<SimulationFlags> sim;
    std::unique_ptr<ModelFlags> model_flags;
    bool json = false;
    std::string model = "nonlinear";
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "simulate",
      "Simulate from the trim at (alpha, V, h) with input increments added to the trim controls");
  args->aircraft.add_to(sub);
  args->point.add_to(sub, true);
  sub->add_option("--input", args->inputs,
                  "Input increment, repeatable: elevator=step:T:DEG, stabilizer=pulses:2-5:+0.5,12-15:-0.5, "
                  "stabilizer=doublet:T0:HALF_WIDTH:DEG, thrust=step:T:N, elevator=csv:FILE");
  sub->add_option("--out", args->out, "CSV file to write (written atomically)")->required();
  args->sim = std::make_unique<SimulationFlags>(sub);
  sub->add_flag("--json", args->json, "Print a one-line JSON summary");
  std::string names;
  for (std::string_view n : kModelNames) names += (names.empty() ? "" : "|") + std::string(n);
  sub->add_option("--model", args->model, "Model to simulate: " + names)->capture_default_str();
  args->model_flags = std::make_unique<ModelFlags>(sub);

  auto run = [args]() {
    TrimmedSimulationOptions o;
    o.model = args->model;
    o.start = args->point.point();
    o.unacceptable_start = UnacceptableStart::kAccept;  // warned about below
    o.sim = args->sim->options();
    o.factory = args->model_flags->options_at(o.start);
    check_writable(args->out);
    const auto ac = args->aircraft.load();
    args->point.require_alpha_for(*ac);
    const AeroOptions aero = args->aircraft.aero_options();
    const InputSignals signals = parse_input_specs(args->inputs, std::filesystem::current_path());
    const TrimmedSimulation sim_run = run_trimmed_simulation(ac, aero, o, signals, &interrupt_flag());
    if (!sim_run.trim.acceptable) {
      std::cerr << "aerolpv: warning: starting from an unacceptable trim: " << trim_problems(sim_run.trim) << std::endl;
    }
    const SimulationResult& result = sim_run.result;
    if (result.summary.status == SimulationStatus::kInterrupted) {
      std::cerr << "aerolpv: interrupted at t = " << result.summary.final_time_s
                << " s; no output written" << std::endl;
      return 130;
    }
    AtomicFile file(args->out);
    write_simulation_csv(*ac, aero, result, file.stream());
    file.commit();
    if (args->json) {
      nlohmann::json j = sim_run.summary_json();
      // An imported aircraft's aerodynamics is its file's, not a Hanke build-up.
      j["aero"] = ac->aero->defined_by_file() ? std::string("file") : args->aircraft.aero;
      j["aircraft"] = ac->params.name;
      j["out"] = args->out;
      print_json_line(j);
    } else {
      std::cerr << result.summary.BriefReport() << std::endl;
    }
    return result.summary.completed() ? 0 : 1;
  };
  return {sub, run};
}

}  // namespace aerolpv::cli

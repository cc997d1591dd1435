// aerolpv simulate: trim at a flight point, apply input increments, integrate,
// write the CSV (atomically) and optionally a one-line JSON summary.
//
// Path of one run: parse options -> load aircraft (aircraft/) -> trim
// (trim/) -> parse --input specs (sim/signals) -> build the model (model/,
// qlpv/) -> simulate() (sim/simulator -> sim/dopri5 or sim/rk4 -> the model's
// derivatives) -> write_simulation_csv (io/) through an AtomicFile.

#include <filesystem>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/io/atomic_file.h"
#include "aerolpv/io/simulation_csv.h"
#include "aerolpv/model/nonlinear_model.h"
#include "aerolpv/qlpv/model_factory.h"
#include "aerolpv/sim/signals.h"
#include "aerolpv/sim/simulator.h"
#include "aerolpv/trim/trim.h"
#include "cli_common.h"

namespace aerolpv::cli {

namespace {

nlohmann::json state_json(const StateVectord& x) {
  using units::kRadToDeg;
  return {{"alpha_deg", x(StateIndex::kAlpha) * kRadToDeg},
          {"q_deg_s", x(StateIndex::kPitchRate) * kRadToDeg},
          {"speed_m_s", x(StateIndex::kSpeed)},
          {"theta_deg", x(StateIndex::kPitch) * kRadToDeg},
          {"altitude_m", x(StateIndex::kAltitude)}};
}

}  // namespace

Command register_simulate(CLI::App& app) {
  struct Args {
    AircraftOptions aircraft;
    FlightPointOptions point;
    std::vector<std::string> inputs;
    std::string out;
    IntegratorFlags integrator;
    SimulationOptions sim;
    bool json = false;
    std::string model = "nonlinear";
    ModelFlags model_flags;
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
  sub->add_option("--duration", args->sim.duration_s, "Simulated time, s")->capture_default_str();
  sub->add_option("--rate", args->sim.output_rate_hz, "Output samples per second")->capture_default_str();
  sub->add_option("--out", args->out, "CSV file to write (written atomically)")->required();
  args->integrator.add_to(sub, &args->sim);
  sub->add_flag("--json", args->json, "Print a one-line JSON summary");
  std::string names;
  for (std::string_view n : kModelNames) names += (names.empty() ? "" : "|") + std::string(n);
  sub->add_option("--model", args->model, "Model to simulate: " + names)->capture_default_str();
  args->model_flags.add_to(sub);

  auto run = [args]() {
    args->integrator.apply(&args->sim);
    args->sim.Validate();
    check_writable(args->out);
    const auto ac = args->aircraft.load();
    const AeroOptions aero = args->aircraft.aero_options();
    const TrimResult trim = trim_level_flight(*ac, aero, args->point.alpha_deg * units::kDegToRad,
                                              args->point.speed_m_s, args->point.altitude_m);
    if (!trim.converged) {
      throw InputError(fmt::format("cannot start: the trim at alpha {} deg, {} m/s, {} m {}",
                                   args->point.alpha_deg, args->point.speed_m_s,
                                   args->point.altitude_m, trim.message));
    }
    if (!trim.acceptable) {
      std::cerr << "aerolpv: warning: starting from an unacceptable trim: " << trim.message;
      for (const auto& v : trim.violations) std::cerr << "; " << v.describe();
      std::cerr << std::endl;
    }
    const std::filesystem::path base = std::filesystem::current_path();
    const InputSignals signals = parse_input_specs(args->inputs, base);
    const ModelFactoryOptions mf =
        args->model_flags.factory_options(args->point.alpha_deg, args->point.speed_m_s, args->point.altitude_m);
    const std::unique_ptr<DynamicModel> model_ptr = make_model(args->model, ac, aero, mf);
    const DynamicModel& model = *model_ptr;
    const SimulationResult result = simulate(model, trim.state.to_vector(), trim.controls.to_vector(),
                                             signals, args->sim, &interrupt_flag());
    if (result.summary.status == SimulationStatus::kInterrupted) {
      std::cerr << "aerolpv: interrupted at t = " << result.summary.final_time_s
                << " s; no output written" << std::endl;
      return 130;
    }
    AtomicFile file(args->out);
    write_simulation_csv(*ac, aero, result, file.stream());
    file.commit();
    if (args->json) {
      nlohmann::json j;
      j["model"] = model.name();
      j["aero"] = args->aircraft.aero;
      j["status"] = std::string(to_string(result.summary.status));
      j["message"] = result.summary.message;
      j["completed"] = result.summary.completed();
      j["final_time_s"] = result.summary.final_time_s;
      j["final_state"] = result.states.empty() ? nlohmann::json(nullptr) : state_json(result.states.back());
      j["steps"] = result.summary.accepted_steps;
      j["rejected_steps"] = result.summary.rejected_steps;
      j["rhs_evaluations"] = result.summary.rhs_evaluations;
      j["clamped_lookups"] = result.summary.clamped_lookups;
      j["first_clamped_table"] = result.summary.first_clamped_table.empty()
                                     ? nlohmann::json(nullptr)
                                     : nlohmann::json(result.summary.first_clamped_table);
      j["trim_failures"] = result.summary.trim_failures;
      j["first_trim_failure_time_s"] = result.summary.to_json()["first_trim_failure_time_s"];
      j["trim"] = trim.to_json();
      j["samples"] = result.summary.output_samples;
      j["wall_time_s"] = result.summary.wall_time_s;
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

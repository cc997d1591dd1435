// SPDX-License-Identifier: Apache-2.0
/// @file
/// Pieces every aerolpv subcommand shares: the aircraft and aero options, the
/// flight point, the interrupt flag, and the command registry used by main.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json_fwd.hpp>

#include "aerolpv/trim/paper_point.h"
#include "aerolpv/aero/aero_options.h"
#include "aerolpv/model/aircraft.h"
#include "aerolpv/pipeline/trimmed_simulation.h"
#include "aerolpv/qlpv/model_factory.h"
#include "aerolpv/sim/simulator.h"
#include "cli_options.h"

namespace aerolpv::cli {

/// A registered subcommand: its CLI11 app and the function that runs it
/// (returns the process exit code).
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

/// Options that select and modify the aircraft and its aerodynamics.
struct AircraftOptions {
  std::string data_dir;              ///< empty: built-in data (default_data_dir())
  std::string aero = "reduced";      ///< reduced | complete
  bool drag_correction = false;
  bool cm_correction = false;
  bool cm_mach_slope_correction = false;
  bool no_aeroelastic = false, no_load_factor = false, no_alpha_dot = false;  ///< build-up switches
  bool no_stabilizer_drag = false, no_stabilizer_lift = false;
  bool cr2144 = false;               ///< AeroOptions::cr2144_configuration()
  CLI::Option* aero_flag = nullptr;  ///< --aero, to tell a given "reduced" from the default
  std::string interpolation = "linear";  ///< linear | monotone-cubic (EnumNames<Interpolation>)
  double mass_kg = 0.0;              ///< 0: from the data
  double iyy_kg_m2 = 0.0;            ///< 0: from the data
  double xcg_mac = -1.0;             ///< < 0: from the data
  /// --aircraft: a JSBSim aircraft (NAME.xml, or a directory NAME/ holding
  /// it) or an aerolpv data directory (aircraft.json); empty: the paper's 747.
  std::string aircraft_path;
  std::vector<std::string> set_properties;  ///< --set NAME=VALUE (JSBSim properties)
  double flaps_norm = 0.0, gear_norm = 0.0;
  double fuel_fraction = -1.0;       ///< < 0: the file's tank contents

  void add_to(CLI::App* app);
  /// Loads the aircraft with the overrides applied. @throws DataError, InputError.
  std::shared_ptr<const Aircraft> load() const;
  AeroOptions aero_options() const;

 private:
  /// A JSBSim aircraft at --aircraft, or null when the path is an aerolpv
  /// data directory.
  std::shared_ptr<const Aircraft> load_imported() const;
};

/// The simulation flags of `simulate` and `compare`, from SimulationOptions'
/// schema: `--duration --rate --integrator --rtol --atol --max-step
/// --min-step --step`.
class SimulationFlags {
 public:
  explicit SimulationFlags(CLI::App* app) : flags_(app, "", "Simulation") {}
  /// The defaults with the given flags applied, validated.
  SimulationOptions options() const;

 private:
  OptionFlags<SimulationOptions> flags_;
};

/// The model flags of `simulate` and `compare`, from ModelFactoryOptions'
/// schema: `--trim-alpha --trim-speed --trim-altitude` (default: the flight
/// point), `--fs-gamma --decomposition --lambda --on-trim-failure`, the
/// failure criteria and the grids (`--jacobian-grid-speed-m-s 150,200,...`).
/// The old `--gamma` fails pointing to `--fs-gamma`.
class ModelFlags {
 public:
  explicit ModelFlags(CLI::App* app);
  /// The factory options: the trim point at `start` unless given, then the
  /// given flags, validated.
  ModelFactoryOptions options_at(const FlightPoint& start) const;

 private:
  OptionFlags<ModelFactoryOptions> flags_;
};

/// `--fs-gamma`, the Function Substitution tolerance Gamma, bound to `gamma`,
/// and the old name `--gamma` (add_retired_gamma_flag).
void add_fs_gamma_flag(CLI::App* app, double* gamma);
/// The old name `--gamma` of `--fs-gamma`, which now fails with a line
/// pointing to `--fs-gamma` (`--gamma` is the flight-path angle of trim,
/// linearize and derivatives). Hidden from --help.
void add_retired_gamma_flag(CLI::App* app);

/// The flight point `(alpha, V, h)` in user units.
struct FlightPointOptions {
  double alpha_deg = PaperPoint::kAlphaDeg;
  double speed_m_s = PaperPoint::kSpeed_m_s;
  double altitude_m = PaperPoint::kAltitude_m;
  void add_to(CLI::App* app, bool required);
  /// The point in SI.
  FlightPoint point() const;
  /// With `required`, --alpha is needed for an aircraft with a stabilizer
  /// (its start is the trim at that alpha); one without starts from the
  /// level trim at (V, h). @throws InputError when it is missing.
  void require_alpha_for(const Aircraft& aircraft) const;

 private:
  CLI::Option* alpha_ = nullptr;
  bool required_ = false;
};

/// Set by SIGINT/SIGTERM; long commands poll it and stop cleanly.
std::atomic<bool>& interrupt_flag();
/// Installs the SIGINT/SIGTERM handlers that set interrupt_flag().
void install_interrupt_handler();

/// Runs the program argv[0] (a path, or a name looked up in PATH) with the
/// arguments argv[1..] as they are, without a shell (a quote or `;` in a
/// file name is just a character), and waits for it. Returns its exit status: 128 + N if signal
/// N ended it, 127 if it could not be started.
int run_program(const std::vector<std::string>& argv);

/// The command that runs a subcommand of the Python plotting package
/// (python/aerolpv/plot, `python3 -m aerolpv.plot SUBCOMMAND ARGS...`):
/// {python, "-m", "aerolpv.plot", subcommand, args...}, run without a shell.
/// It also prepares this process's environment, which the programs it starts
/// inherit: when <directory of this binary>/python/aerolpv exists (the build
/// tree), that python/ directory is put first in PYTHONPATH, so the child
/// imports this build's package; OPENBLAS_NUM_THREADS is set to 1 unless set
/// (the report's forked drawing workers). An installed aerolpv relies on the
/// installed package (`cmake --install --component python`, or the .deb).
std::vector<std::string> plot_command(const std::string& python, std::string_view subcommand,
                                      std::vector<std::string> args);

/// Checks, without importing it, that `python` finds the package aerolpv.plot
/// in the environment plot_command() prepared (a quick importlib.util.find_spec
/// in a child process). @throws OutputError naming the interpreter and PYTHONPATH.
void require_plot_package(const std::string& python);

/// The output directory of a report command (`--out`): created if needed and
/// checked writable (a probe of `dir/probe_file`), before any work is done.
/// @throws OutputError naming the directory and the reason.
std::filesystem::path prepare_report_dir(const std::string& out, const std::string& probe_file);

/// Prints one JSON object on one line to stdout. Strings that are not valid
/// UTF-8 (a file name is any byte string on Linux) are printed with U+FFFD
/// in place of the bad bytes instead of failing the command.
void print_json_line(const nlohmann::json& j);

Command register_trim(CLI::App& app);
Command register_simulate(CLI::App& app);
Command register_trim_map(CLI::App& app);
Command register_linearize(CLI::App& app);
Command register_compare(CLI::App& app);
Command register_reproduce(CLI::App& app);
Command register_export(CLI::App& app);
Command register_lpv_norm(CLI::App& app);
Command register_lpv_synthesize(CLI::App& app);
Command register_derivatives(CLI::App& app);
Command register_control_study(CLI::App& app);

}  // namespace aerolpv::cli

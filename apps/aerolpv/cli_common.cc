// SPDX-License-Identifier: Apache-2.0
#include "cli_common.h"

#include <spawn.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <string_view>
#include <filesystem>
#include <iostream>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "aerolpv/aircraft/aircraft_loader.h"
#include "aerolpv/aircraft/jsbsim_loader.h"
#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/io/atomic_file.h"
#include "aerolpv/io/started_program.h"
#include "aerolpv/core/validate.h"
#include "started_program.h"

namespace aerolpv::cli {

void AircraftOptions::add_to(CLI::App* app) {
  app->add_option("--data-dir", data_dir,
                  "Data directory holding b747/aircraft.json (default: built-in; or env AEROLPV_DATA_DIR)");
  aero_flag = app->add_option("--aero", aero, "Aerodynamic model: reduced (paper eqs. 23-26) or complete (Hanke build-up)")
      ->check(CLI::IsMember(enum_name_list<AeroModelKind>()));
  app->add_flag("--drag-correction", drag_correction,
                "Apply the CR-2144 Fig. IX-6 cruise drag correction (docs/data.md)");
  app->add_flag("--cm-correction", cm_correction,
                "Apply the CR-2144 Cm_alpha(Mach) correction to Cm_basic (docs/data.md)");
  app->add_flag("--cm-mach-slope-correction", cm_mach_slope_correction,
                "Apply the CR-2144 Cm_M (Mach tuck) correction dCm(M, h) (docs/validation.md, Dynamics)");
  app->add_flag("--no-aeroelastic", no_aeroelastic, "Complete model: leave out the aeroelastic increments");
  app->add_flag("--no-load-factor", no_load_factor, "Complete model: leave out the inertia-relief (n_z) terms");
  app->add_flag("--no-alpha-dot", no_alpha_dot, "Leave out Cm_alphadot (and CL_alphadot, complete model)");
  app->add_flag("--no-stabilizer-drag", no_stabilizer_drag, "Complete model: leave out dCD/dsigma");
  app->add_flag("--no-stabilizer-lift", no_stabilizer_lift, "Complete model: leave out CL_sigma");
  app->add_flag("--cr2144", cr2144,
                "The CR-2144 configuration: the same as --aero complete --drag-correction --cm-correction "
                "--cm-mach-slope-correction --no-load-factor (docs/validation.md, Dynamics)");
  app->add_option("--interpolation", interpolation,
                  "How the aerodynamic tables interpolate: linear (the data's and the paper's, default) or "
                  "monotone-cubic (C1, no breakpoint kinks in Jacobians; docs/validation.md)")
      ->check(CLI::IsMember(enum_name_list<Interpolation>()));
  app->add_option("--aircraft", aircraft_path,
                  "The aircraft: a JSBSim file (aircraft/NAME/NAME.xml, or the directory NAME) or an aerolpv "
                  "data directory (default: the paper's Boeing 747, Hanke data; docs/aircraft.md)");
  app->add_option("--set", set_properties,
                  "JSBSim aircraft: give a property its value, NAME=VALUE (JSBSim name and units; repeatable)");
  app->add_option("--flaps", flaps_norm, "JSBSim aircraft: flap position, normalised 0..1 (fcs/flap-pos-norm)");
  app->add_option("--gear", gear_norm, "JSBSim aircraft: gear position, 0 = up, 1 = down (gear/gear-pos-norm)");
  app->add_option("--fuel-fraction", fuel_fraction,
                  "JSBSim aircraft: fuel in every tank as a fraction of its capacity (default: the file's contents)");
  app->add_option("--mass-kg", mass_kg, "Aircraft mass, kg (default: data set)");
  app->add_option("--iyy-kg-m2", iyy_kg_m2, "Pitch moment of inertia, kg m^2 (default: data set)");
  app->add_option("--xcg", xcg_mac, "Centre of gravity, fraction of MAC (default: data set)");
}

std::shared_ptr<const Aircraft> AircraftOptions::load_imported() const {
  const std::filesystem::path path(aircraft_path);
  if (!is_jsbsim_aircraft_path(path)) {
    if (!set_properties.empty() || flaps_norm != 0.0 || gear_norm != 0.0 || fuel_fraction >= 0.0) {
      throw InputError("--set, --flaps, --gear and --fuel-fraction are for JSBSim aircraft");
    }
    return nullptr;
  }
  const bool hanke_flags = drag_correction || cm_correction || cm_mach_slope_correction || cr2144 ||
                           no_aeroelastic || no_load_factor || no_stabilizer_drag || no_stabilizer_lift ||
                           (aero_flag != nullptr && aero_flag->count() > 0) || !data_dir.empty();
  if (hanke_flags) {
    throw InputError("--aero, --data-dir, the corrections, --cr2144 and the build-up switches are the Hanke 747's; "
                     "a JSBSim aircraft's aerodynamics is its file");
  }
  if (mass_kg != 0.0 || iyy_kg_m2 != 0.0 || xcg_mac != -1.0) {
    throw InputError("--mass-kg, --iyy-kg-m2 and --xcg are the Hanke 747's; a JSBSim aircraft's mass comes from its "
                     "file and --fuel-fraction");
  }
  JsbsimConfiguration config;
  require_in_range("--flaps", flaps_norm, 0.0, 1.0);
  require_in_range("--gear", gear_norm, 0.0, 1.0);
  config.flap_norm = flaps_norm;
  config.gear_norm = gear_norm;
  if (fuel_fraction >= 0.0) {
    require_in_range("--fuel-fraction", fuel_fraction, 0.0, 1.0);
    config.fuel_fraction = fuel_fraction;
  }
  for (const std::string& s : set_properties) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError(fmt::format("--set '{}': expected NAME=VALUE", s));
    const std::string value = s.substr(eq + 1);
    double v = 0.0;
    size_t used = 0;
    try {
      v = std::stod(value, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != value.size() || value.empty() || !std::isfinite(v)) {
      throw InputError(fmt::format("--set '{}': the value '{}' is not a finite number", s, value));
    }
    config.properties[s.substr(0, eq)] = v;
  }
  return std::make_shared<const Aircraft>(load_jsbsim_aircraft(path, config));
}

std::shared_ptr<const Aircraft> AircraftOptions::load() const {
  if (!aircraft_path.empty()) {
    if (auto imported = load_imported()) return imported;
  }
  Aircraft ac = aircraft_path.empty() ? load_b747(data_dir) : load_aircraft(aircraft_path);
  if (mass_kg != 0.0) {
    require_in_range("--mass-kg", mass_kg, 1e5, 5e5, "kg");
    ac.params.mass_kg = mass_kg;
  }
  if (iyy_kg_m2 != 0.0) {
    require_in_range("--iyy-kg-m2", iyy_kg_m2, 1e6, 1e9, "kg m^2");
    ac.params.iyy_kg_m2 = iyy_kg_m2;
  }
  if (xcg_mac != -1.0) {
    require_in_range("--xcg", xcg_mac, 0.05, 0.45);
    ac.params.xcg_mac = xcg_mac;
  }
  if (drag_correction && !ac.aero->has_cruise_drag_correction()) {
    throw InputError("--drag-correction: this data set has no corrections.cd_cruise table");
  }
  if (cm_mach_slope_correction && !ac.aero->has_cm_mach_slope_correction()) {
    throw InputError("--cm-mach-slope-correction: this data set has no corrections.cm_mach_slope table");
  }
  if (cm_correction && !ac.aero->has_cm_mach_correction()) {
    throw InputError("--cm-correction: this data set has no corrections.cm_mach table");
  }
  return std::make_shared<const Aircraft>(std::move(ac));
}

AeroOptions AircraftOptions::aero_options() const {
  // --cr2144 starts from that configuration; the other flags add to it.
  if (cr2144 && aero == "reduced" && aero_flag != nullptr && aero_flag->count() > 0) {
    throw InputError("--cr2144 is the complete model's configuration; it cannot be combined with --aero reduced");
  }
  AeroOptions o = cr2144 ? AeroOptions::cr2144_configuration() : AeroOptions{};
  if (!cr2144) o.model = parse_aero_model_kind(aero);
  o.cruise_drag_correction = o.cruise_drag_correction || drag_correction;
  o.cm_mach_correction = o.cm_mach_correction || cm_correction;
  o.cm_mach_slope_correction = o.cm_mach_slope_correction || cm_mach_slope_correction;
  o.aeroelastic_increments = o.aeroelastic_increments && !no_aeroelastic;
  o.load_factor_terms = o.load_factor_terms && !no_load_factor;
  o.alpha_dot_terms = o.alpha_dot_terms && !no_alpha_dot;
  o.stabilizer_drag = o.stabilizer_drag && !no_stabilizer_drag;
  o.stabilizer_lift = o.stabilizer_lift && !no_stabilizer_lift;
  o.interpolation = parse_enum<Interpolation>(interpolation);
  if (cm_correction && o.model == AeroModelKind::kReduced) {
    static bool warned = false;
    if (!warned) {
      std::cerr << "aerolpv: warning: --cm-correction was fitted to the flexible airplane (--aero complete); "
                   "with the reduced model it makes Cm_alpha worse (docs/data.md)" << std::endl;
      warned = true;
    }
  }
  return o;
}

SimulationOptions SimulationFlags::options() const {
  SimulationOptions o;
  flags_.apply(&o, "SimulationOptions");
  o.Validate();  // the limits between fields (samples, steps)
  return o;
}

void add_retired_gamma_flag(CLI::App* app) {
  app->add_option_function<std::string>(
         "--gamma",
         [](const std::string&) {
           throw CLI::ValidationError(
               "--gamma", "the Function Substitution tolerance is now --fs-gamma (--gamma is the flight-path angle "
                          "of trim, linearize and derivatives)");
         },
         "Renamed: use --fs-gamma")
      ->group("");  // hidden
}

void add_fs_gamma_flag(CLI::App* app, double* gamma) {
  app->add_option("--fs-gamma", *gamma, "Function Substitution tolerance Gamma (>= 0)")->capture_default_str();
  add_retired_gamma_flag(app);
}

namespace {
/// function_grid's gamma, method and lambda are the factory's own fields.
const std::set<std::string> kFactoryFlagsNotOffered = {"function-grid-gamma", "function-grid-method",
                                                       "function-grid-lambda"};
}  // namespace

ModelFlags::ModelFlags(CLI::App* app) : flags_(app, "", "Model (quasi-LPV) options", kFactoryFlagsNotOffered) {
  add_retired_gamma_flag(app);
}

ModelFactoryOptions ModelFlags::options_at(const FlightPoint& start) const {
  ModelFactoryOptions o = factory_options_at({}, start);
  flags_.apply(&o, "ModelFactoryOptions");
  o.Validate();
  return o;
}

FlightPoint FlightPointOptions::point() const {
  return {alpha_deg * units::kDegToRad, speed_m_s, altitude_m};
}

void FlightPointOptions::add_to(CLI::App* app, bool required) {
  alpha_ = app->add_option("--alpha", alpha_deg,
                           "Angle of attack, deg (paper: 2.29; required, except for an aircraft without a "
                           "stabilizer, which starts from the level trim at --speed and --altitude)");
  auto* v = app->add_option("--speed", speed_m_s, "True airspeed, m/s (paper: 203)");
  auto* h = app->add_option("--altitude", altitude_m, "Altitude, m (paper: 7000)");
  required_ = required;
  if (required) {
    v->required();
    h->required();
  }
}

void FlightPointOptions::require_alpha_for(const Aircraft& aircraft) const {
  if (required_ && aircraft.effectors.stabilizer && alpha_ != nullptr && alpha_->count() == 0) {
    throw InputError("--alpha is required (the start is the trim at that angle of attack, deg)");
  }
}

std::atomic<bool>& interrupt_flag() {
  static std::atomic<bool> flag{false};
  return flag;
}

namespace {
// The first SIGINT/SIGTERM sets the flag the long loops poll (they stop
// cleanly and write nothing); a second one, for a process blocked where
// nothing polls, ends it with the default action.
extern "C" void on_interrupt(int sig) {
  if (interrupt_flag().exchange(true)) {
    std::signal(sig, SIG_DFL);
    std::raise(sig);
  }
}
}  // namespace

void install_interrupt_handler() {
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
}

int run_program(const std::vector<std::string>& argv) {
  if (argv.empty()) return 127;
  std::vector<char*> args = spawn_argv(argv);
  pid_t pid = 0;
  if (::posix_spawnp(&pid, args[0], nullptr, nullptr, args.data(), environ) != 0) return 127;
  return wait_for_exit(pid);
}

namespace {
// plot_command's environment, set up once: the build tree's package first in
// PYTHONPATH, one BLAS thread per drawing process.
void prepare_plot_environment() {
  static const bool done = [] {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec && fs::is_directory(exe.parent_path() / "python" / "aerolpv", ec)) {
      const std::string dir = (exe.parent_path() / "python").string();
      const char* old = std::getenv("PYTHONPATH");
      const std::string current = old == nullptr ? std::string() : std::string(old);
      if (current != dir && current.rfind(dir + ":", 0) != 0) {
        ::setenv("PYTHONPATH", (current.empty() ? dir : dir + ":" + current).c_str(), 1);
      }
    }
    ::setenv("OPENBLAS_NUM_THREADS", "1", 0);
    return true;
  }();
  (void)done;
}
}  // namespace

std::vector<std::string> plot_command(const std::string& python, std::string_view subcommand,
                                      std::vector<std::string> args) {
  prepare_plot_environment();
  std::vector<std::string> cmd = {python, "-m", "aerolpv.plot", std::string(subcommand)};
  cmd.insert(cmd.end(), std::make_move_iterator(args.begin()), std::make_move_iterator(args.end()));
  return cmd;
}

void require_plot_package(const std::string& python) {
  prepare_plot_environment();
  // find_spec("aerolpv") locates the package without running its __init__
  // (which loads the compiled module and numpy); plot/__main__.py must be in it.
  static const char* const kProbe =
      "import importlib.util, os, sys\n"
      "s = importlib.util.find_spec('aerolpv')\n"
      "sys.exit(0 if s and any(os.path.isfile(os.path.join(d, 'plot', '__main__.py'))\n"
      "                        for d in (s.submodule_search_locations or ())) else 1)\n";
  if (run_program({python, "-c", kProbe}) == 0) return;
  const char* path = std::getenv("PYTHONPATH");
  throw OutputError(fmt::format("the Python package aerolpv.plot was not found by {} (PYTHONPATH={}; install it with "
                                "`cmake --install BUILD --component python`, or the .deb)",
                                python, path == nullptr ? "" : path));
}

std::filesystem::path prepare_report_dir(const std::string& out, const std::string& probe_file) {
  const std::filesystem::path dir(out);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!std::filesystem::is_directory(dir)) {
    throw OutputError(fmt::format("--out '{}': cannot create the directory{}", out,
                                  ec ? ": " + ec.message() : std::string()));
  }
  check_writable(dir / probe_file);
  return dir;
}

void print_json_line(const nlohmann::json& j) {
  std::cout << j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << std::endl;
}

}  // namespace aerolpv::cli

// SPDX-License-Identifier: Apache-2.0
// aerolpv export: build a gridded LPV model (Jacobian grid, State
// Transformation on a grid, Function Substitution decomposition) and write it
// for MATLAB/LPVTools (.mat) or Python (JSON/CSV), atomically. Layout:
// docs/export.md.

#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "aerolpv/pipeline/trimmed_simulation.h"
#include "aerolpv/trim/paper_point.h"
#include "aerolpv/trim/trim.h"
#include "aerolpv/core/units.h"
#include "aerolpv/io/atomic_file.h"
#include "aerolpv/io/lpv_export.h"
#include "aerolpv/qlpv/model_export.h"
#include "cli_common.h"

namespace aerolpv::cli {
Command register_export(CLI::App& app) {
  struct Args {
    AircraftOptions aircraft;
    std::string model = "jacobian-grid";
    std::string format;
    std::string out;
    bool json = false;
    std::unique_ptr<ModelFlags> model_flags;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "export", "Write a gridded LPV model (jacobian-grid, state, function) as .mat (LPVTools), JSON or CSV");
  args->aircraft.add_to(sub);
  sub->add_option("--model", args->model, "jacobian-grid, state or function")
      ->check(CLI::IsMember({"jacobian-grid", "state", "function"}))->capture_default_str();
  sub->add_option("--format", args->format, "mat, mat73, json or csv (default: from the file extension)");
  sub->add_option("--out", args->out, "File to write (atomically)")->required();
  sub->add_flag("--json", args->json, "Print a one-line JSON summary");
  // The model's options (trim point, Function Substitution Gamma and LP,
  // both grids) from the factory's schema, as in simulate and compare. The
  // grid of `state` is the jacobian-grid axes.
  args->model_flags = std::make_unique<ModelFlags>(sub);
  CLI::Option* trim_alpha = sub->get_option("--trim-alpha");
  auto run = [args, trim_alpha]() {
    const LpvExportFormat format = args->format.empty() ? lpv_export_format_for_path(args->out)
                                                        : parse_lpv_export_format(args->format);
    check_writable(args->out);
    const auto ac = args->aircraft.load();
    const AeroOptions aero = args->aircraft.aero_options();
    ModelFactoryOptions mf = args->model_flags->options_at(FlightPoint{});
    if (!ac->effectors.stabilizer && trim_alpha->count() == 0) {
      // The level trim's alpha at (V, h) is the Function Substitution trim
      // point; when there is none, the model says why it cannot build.
      const TrimResult level = trim_level_start(*ac, aero, mf.trim_alpha_rad, mf.trim_speed_m_s, mf.trim_altitude_m);
      if (level.converged) mf.trim_alpha_rad = level.state.alpha_rad;
    }
    const LpvExportSummary s = export_model(args->model, ac, aero, mf, format, args->out);
    if (args->json) {
      print_json_line(s.to_json());
    } else {
      std::cerr << s.BriefReport() << std::endl;
    }
    return 0;
  };
  return {sub, run};
}

}  // namespace aerolpv::cli

// SPDX-License-Identifier: Apache-2.0
// aerolpv export: build a gridded LPV model (Jacobian grid, State
// Transformation on a grid, Function Substitution decomposition) and write it
// for MATLAB/LPVTools (.mat) or Python (JSON/CSV), atomically. Layout:
// docs/export.md.

#include <iostream>

#include <nlohmann/json.hpp>

#include "aerolpv/trim/paper_point.h"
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
    double trim_alpha_deg = PaperPoint::kAlphaDeg, trim_speed_m_s = PaperPoint::kSpeed_m_s,
           trim_altitude_m = PaperPoint::kAltitude_m;
    double gamma = 0.1;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "export", "Write a gridded LPV model (jacobian-grid, state, function) as .mat (LPVTools), JSON or CSV");
  args->aircraft.add_to(sub);
  sub->add_option("--model", args->model, "jacobian-grid, state or function")
      ->check(CLI::IsMember({"jacobian-grid", "state", "function"}))->capture_default_str();
  sub->add_option("--format", args->format, "mat, mat73, json or csv (default: from the file extension)");
  sub->add_option("--out", args->out, "File to write (atomically)")->required();
  sub->add_option("--trim-alpha", args->trim_alpha_deg, "Function Substitution trim point alpha, deg")
      ->capture_default_str();
  sub->add_option("--trim-speed", args->trim_speed_m_s, "... speed, m/s")->capture_default_str();
  sub->add_option("--trim-altitude", args->trim_altitude_m, "... altitude, m")->capture_default_str();
  add_fs_gamma_flag(sub, &args->gamma);
  sub->add_flag("--json", args->json, "Print a one-line JSON summary");
  auto run = [args]() {
    const LpvExportFormat format = args->format.empty() ? lpv_export_format_for_path(args->out)
                                                        : parse_lpv_export_format(args->format);
    check_writable(args->out);
    const auto ac = args->aircraft.load();
    ModelFactoryOptions mf;
    mf.trim_alpha_rad = args->trim_alpha_deg * units::kDegToRad;
    mf.trim_speed_m_s = args->trim_speed_m_s;
    mf.trim_altitude_m = args->trim_altitude_m;
    mf.gamma = args->gamma;
    const LpvExportSummary s =
        export_model(args->model, ac, args->aircraft.aero_options(), mf, format, args->out);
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

// SPDX-License-Identifier: Apache-2.0
// aerolpv trim-map: sweep a grid of (alpha, V, h) with the paper's trim, in
// parallel, write the CSV (atomically) and optionally plot it.

#include <unistd.h>

#include <cstdio>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "aerolpv/core/units.h"
#include "aerolpv/io/atomic_file.h"
#include "aerolpv/trim/grid_range.h"
#include "aerolpv/trim/trim_map.h"
#include "aerolpv/io/started_program.h"
#include "cli_common.h"

namespace aerolpv::cli {

Command register_trim_map(CLI::App& app) {
  struct Args {
    AircraftOptions aircraft;
    std::vector<std::string> altitudes = {"7000"};
    std::string alpha = "-2:12:0.1";
    std::string speed = "120:300:1";
    std::string out;
    std::string plot;
    int threads = 0;
    bool json = false;
    bool progress = true;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
      "trim-map", "Map where an acceptable trim (paper mode) exists over an alpha x V (x h) grid");
  args->aircraft.add_to(sub);
  sub->add_option("--altitude", args->altitudes,
                  "Altitude(s), m: a value, a list A,B,... or a range START:STOP:STEP; repeatable")->capture_default_str();
  sub->add_option("--alpha", args->alpha, "Alpha range, deg, START:STOP:STEP")->capture_default_str();
  sub->add_option("--speed", args->speed, "Speed range, m/s, START:STOP:STEP")->capture_default_str();
  sub->add_option("--out", args->out, "CSV file to write (written atomically)")->required();
  sub->add_option("--plot", args->plot, "Also draw the map to this PNG (python3 -m aerolpv.plot trim-map, matplotlib)");
  sub->add_option("--threads", args->threads, "OpenMP threads (0 = all cores)");
  sub->add_flag("--json", args->json, "Print a one-line JSON summary");
  sub->add_flag("!--no-progress", args->progress, "No progress bar");
  auto run = [args]() {
    TrimMapOptions opt;
    for (double a : parse_range(args->alpha)) opt.alpha_rad.push_back(a * units::kDegToRad);
    opt.speed_m_s = parse_range(args->speed);
    // Each --altitude is a value, a list A,B,... or a range START:STOP:STEP
    // (grid_range.h); repeated options are merged.
    for (const std::string& h : args->altitudes) {
      for (double v : parse_range(h)) opt.altitude_m.push_back(v);
    }
    std::sort(opt.altitude_m.begin(), opt.altitude_m.end());
    opt.altitude_m.erase(std::unique(opt.altitude_m.begin(), opt.altitude_m.end()), opt.altitude_m.end());
    opt.threads = args->threads;
    opt.cancel = &interrupt_flag();
    const bool tty = args->progress && ::isatty(STDERR_FILENO);
    if (tty) {
      opt.progress = [](size_t done, size_t total) {
        const int width = 40;
        const int filled = static_cast<int>(width * done / std::max<size_t>(total, 1));
        std::fprintf(stderr, "\r[%s%s] %zu/%zu", std::string(static_cast<size_t>(filled), '#').c_str(),
                     std::string(static_cast<size_t>(width - filled), ' ').c_str(), done, total);
        std::fflush(stderr);
      };
    }
    check_writable(args->out);
    std::vector<std::string> plot_cmd;  // python3 -m aerolpv.plot trim-map CSV --out PNG
    if (!args->plot.empty()) {
      check_writable(args->plot);
      plot_cmd = plot_command("/usr/bin/python3", "trim-map", {args->out, "--out", args->plot});
      require_plot_package(plot_cmd[0]);  // before the work, not after
    }
    const auto ac = args->aircraft.load();
    const TrimMapResult map = compute_trim_map(*ac, args->aircraft.aero_options(), opt);
    if (tty) std::fprintf(stderr, "\n");
    if (map.cancelled) {
      std::cerr << "aerolpv: interrupted; no output written" << std::endl;
      return 130;
    }
    AtomicFile file(args->out);
    write_trim_map_csv(map, file.stream());
    file.commit();
    if (!args->plot.empty()) {
      // No shell: the file names are passed as they are.
      if (const int rc = run_program(plot_cmd); rc != 0) {
        throw OutputError(fmt::format("plotting '{}' failed (exit status {}; command: {})", args->plot, rc,
                                      shell_quoted(plot_cmd)));
      }
    }
    if (args->json) {
      print_json_line(map.to_json());
    } else {
      std::cerr << map.BriefReport() << std::endl;
    }
    return 0;
  };
  return {sub, run};
}

}  // namespace aerolpv::cli

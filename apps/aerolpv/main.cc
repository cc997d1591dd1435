// SPDX-License-Identifier: Apache-2.0
// aerolpv: command-line front end. Each subcommand lives in its own
// cmd_<name>.cc; this file parses, dispatches and maps errors to exit codes:
// 0 success, 1 the computation could not finish (e.g. interrupted), 2 bad
// input, data or output path (one line on stderr, no partial output file).

#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "aerolpv/core/error.h"
#include "aerolpv/version.h"
#include "cli_common.h"

int main(int argc, char** argv) {
  using namespace aerolpv;
  CLI::App app{
      "aerolpv: nonlinear B747-100/200 longitudinal flight dynamics and quasi-LPV models\n"
      "(Marcos & Balas 2001). SI units, angles in degrees at this interface."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "aerolpv " + std::string(kVersion));
  std::vector<cli::Command> commands = {cli::register_trim(app), cli::register_trim_map(app),
                                        cli::register_linearize(app), cli::register_simulate(app)};
  commands.push_back(cli::register_compare(app));
  commands.push_back(cli::register_reproduce(app));
  commands.push_back(cli::register_export(app));
  commands.push_back(cli::register_lpv_norm(app));
  commands.push_back(cli::register_lpv_synthesize(app));
  commands.push_back(cli::register_derivatives(app));
  commands.push_back(cli::register_control_study(app));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::cerr << "aerolpv: error: " << e.what() << " (see aerolpv --help)" << std::endl;
    return 2;
  }
  cli::install_interrupt_handler();
  try {
    for (const cli::Command& c : commands) {
      if (c.app->parsed()) return c.run();
    }
  } catch (const InputError& e) {
    std::cerr << "aerolpv: error: " << e.what() << std::endl;
    return 2;
  } catch (const DataError& e) {
    std::cerr << "aerolpv: data error: " << e.what() << std::endl;
    return 2;
  } catch (const OutputError& e) {
    std::cerr << "aerolpv: output error: " << e.what() << std::endl;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "aerolpv: internal error: " << e.what() << std::endl;
    return 3;
  }
  return 2;
}

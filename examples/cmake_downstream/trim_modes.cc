// SPDX-License-Identifier: Apache-2.0
// Trims the B747 at the paper's point (alpha 2.29 deg, 203 m/s, 7000 m),
// linearises there and prints the longitudinal modes -- with the installed
// aerolpv library, found by find_package(aerolpv) (CMakeLists.txt beside).
//
//   trim_modes [--json] [DATA_DIR]
//
// DATA_DIR defaults to the installed data. --json prints one JSON object
// (version, data directory, trim, eigenvalues, modes) instead of the report.

#include <cstring>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "aerolpv/aircraft/aircraft_loader.h"
#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/linear/linearize.h"
#include "aerolpv/version.h"

int main(int argc, char** argv) {
  bool json = false;
  std::string data_dir = TRIM_MODES_DATA_DIR;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--json") == 0) {
      json = true;
    } else {
      data_dir = argv[i];
    }
  }
  try {
    const aerolpv::Aircraft ac = aerolpv::load_b747(data_dir);
    const aerolpv::AeroOptions aero;  // the paper's reduced aerodynamic model
    const aerolpv::LinearModel lin =
        aerolpv::linearize_at_trim(ac, aero, 2.29 * aerolpv::units::kDegToRad, 203.0, 7000.0);
    const aerolpv::ModalAnalysis modes = lin.modes();
    if (json) {
      nlohmann::json out;
      out["aerolpv_version"] = std::string(aerolpv::kVersion);
      out["data_dir"] = ac.data_dir;
      out["trim"] = lin.trim->to_json();
      out["modes"] = modes.to_json();
      std::cout << out.dump(2) << "\n";
    } else {
      std::cout << "aerolpv " << aerolpv::kVersion << ", data from " << ac.data_dir << "\n"
                << lin.trim->BriefReport() << "\n"
                << modes.BriefReport() << "\n";
    }
    return lin.trim->acceptable ? 0 : 1;
  } catch (const aerolpv::Error& e) {
    std::cerr << "trim_modes: " << e.what() << "\n";
    return 2;
  }
}

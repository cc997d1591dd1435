// SPDX-License-Identifier: Apache-2.0
/// @file
/// Readers of the CR-2144 validation data in data/b747/cr2144 (tests only):
/// the Table IX-3 clean flight conditions and the digitised derivative-vs-Mach
/// sheets (pp. 220-222), interpolated linearly in Mach.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace aerolpv::test {

/// One clean condition of Table IX-3 (units as in the CSV: ft, lb, slug ft^2).
struct Cr2144Condition {
  int fc = 0;
  double h_ft = 0.0, mach = 0.0, alpha_deg = 0.0, weight_lb = 0.0, cg_mac = 0.0, iy_slug_ft2 = 0.0;
};

/// FC3-FC10 in file order.
std::vector<Cr2144Condition> cr2144_clean_conditions();

/// The digitised sheets: `value(quantity, altitude_label, mach)` with the
/// labels of the CSV ("SL", "20K", "40K"); linear in Mach between the
/// digitised points, held at the end points (`extrapolated` tells).
class Cr2144MachSheets {
 public:
  Cr2144MachSheets();
  double value(const std::string& quantity, const std::string& altitude, double mach,
               bool* extrapolated = nullptr) const;
  bool has(const std::string& quantity, const std::string& altitude) const;

 private:
  std::map<std::pair<std::string, std::string>, std::vector<std::pair<double, double>>> curves_;
};

/// "SL", "20K" or "40K" for 0, 20000 and 40000 ft.
std::string cr2144_altitude_label(double h_ft);

}  // namespace aerolpv::test

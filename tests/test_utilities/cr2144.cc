// SPDX-License-Identifier: Apache-2.0
#include "test_utilities/cr2144.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace aerolpv::test {
namespace {

const std::filesystem::path kRepo = std::filesystem::path(AEROLPV_TEST_DATA_DIR).parent_path();

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(item);
  return out;
}

/// Rows of a CSV with `#` comments, as name -> column maps.
std::vector<std::map<std::string, std::string>> read_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> f = split(line);
    if (header.empty()) {
      header = f;
      continue;
    }
    std::map<std::string, std::string> row;
    for (size_t i = 0; i < f.size() && i < header.size(); ++i) row[header[i]] = f[i];
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

std::vector<Cr2144Condition> cr2144_clean_conditions() {
  std::vector<Cr2144Condition> out;
  for (const auto& r : read_csv(kRepo / "data/b747/cr2144/table_IX3_flight_conditions.csv")) {
    if (r.at("config") != "clean") continue;
    out.push_back({std::stoi(r.at("FC")), std::stod(r.at("h_ft")), std::stod(r.at("mach")),
                   std::stod(r.at("alpha_deg")), std::stod(r.at("W_lb")), std::stod(r.at("cg_mac")),
                   std::stod(r.at("Iy"))});
  }
  return out;
}

Cr2144MachSheets::Cr2144MachSheets() {
  for (const auto& r : read_csv(kRepo / "data/b747/cr2144/cr2144_p220_222_mach_derivatives_digitised.csv")) {
    curves_[{r.at("quantity"), r.at("altitude")}].emplace_back(std::stod(r.at("mach")), std::stod(r.at("value")));
  }
  for (auto& [key, pts] : curves_) std::stable_sort(pts.begin(), pts.end());
}

bool Cr2144MachSheets::has(const std::string& quantity, const std::string& altitude) const {
  return curves_.count({quantity, altitude}) > 0;
}

double Cr2144MachSheets::value(const std::string& quantity, const std::string& altitude, double mach,
                               bool* extrapolated) const {
  const auto& pts = curves_.at({quantity, altitude});
  if (extrapolated) *extrapolated = mach < pts.front().first || mach > pts.back().first;
  if (mach <= pts.front().first) return pts.front().second;
  if (mach >= pts.back().first) return pts.back().second;
  for (size_t i = 1; i < pts.size(); ++i) {
    if (mach <= pts[i].first) {
      const double m0 = pts[i - 1].first, m1 = pts[i].first;
      if (m1 == m0) return pts[i].second;
      const double t = (mach - m0) / (m1 - m0);
      return pts[i - 1].second + t * (pts[i].second - pts[i - 1].second);
    }
  }
  return pts.back().second;
}

std::string cr2144_altitude_label(double h_ft) {
  if (h_ft < 1.0) return "SL";
  if (std::abs(h_ft - 20000.0) < 1.0) return "20K";
  if (std::abs(h_ft - 40000.0) < 1.0) return "40K";
  throw std::runtime_error("no CR-2144 sheet at " + std::to_string(h_ft) + " ft");
}

}  // namespace aerolpv::test

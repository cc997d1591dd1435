// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/io/simulation_csv.h"

#include <iterator>

#include <fmt/format.h>

#include "aerolpv/core/units.h"
#include "aerolpv/model/display_units.h"
#include "aerolpv/model/longitudinal_dynamics.h"

namespace aerolpv {

const std::vector<std::string>& simulation_csv_columns() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> c = {"time_s"};
    for (const DisplayQuantity& d : kStateDisplay) c.emplace_back(d.name);
    for (const DisplayQuantity& d : kInputDisplay) c.emplace_back(d.name);
    for (const char* extra : {"mach", "dynamic_pressure_pa", "cl", "cd", "cm", "load_factor", "gamma_deg"}) {
      c.emplace_back(extra);
    }
    return c;
  }();
  return columns;
}

void write_simulation_csv(const Aircraft& ac, const AeroOptions& aero,
                          const SimulationResult& result, std::ostream& out) {
  const auto& cols = simulation_csv_columns();
  for (size_t i = 0; i < cols.size(); ++i) out << (i ? "," : "") << cols[i];
  out << "\n";
  fmt::memory_buffer line;
  for (size_t k = 0; k < result.time_s.size(); ++k) {
    const StateVectord& x = result.states[k];
    const InputVectord& u = result.inputs[k];
    FlightQuantities<double> fq{};
    longitudinal_derivatives<double>(ac, aero, x, u, nullptr, &fq);
    line.clear();
    fmt::format_to(std::back_inserter(line), "{:.17g}", result.time_s[k]);
    for (int i = 0; i < kNumStates; ++i) {
      fmt::format_to(std::back_inserter(line), ",{:.17g}", x(i) * kStateDisplay[static_cast<size_t>(i)].from_si);
    }
    for (int i = 0; i < kNumInputs; ++i) {
      fmt::format_to(std::back_inserter(line), ",{:.17g}", u(i) * kInputDisplay[static_cast<size_t>(i)].from_si);
    }
    fmt::format_to(std::back_inserter(line), ",{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n", fq.mach,
                   fq.dynamic_pressure_pa, fq.cl, fq.cd, fq.cm, fq.load_factor, fq.flight_path_rad * units::kRadToDeg);
    out.write(line.data(), static_cast<std::streamsize>(line.size()));
  }
}

}  // namespace aerolpv

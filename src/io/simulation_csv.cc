#include "aerolpv/io/simulation_csv.h"

#include <fmt/format.h>

#include "aerolpv/core/units.h"
#include "aerolpv/model/longitudinal_dynamics.h"

namespace aerolpv {

const std::vector<std::string>& simulation_csv_columns() {
  static const std::vector<std::string> columns = {
      "time_s",         "alpha_deg", "q_deg_s",  "speed_m_s", "theta_deg",           "altitude_m",
      "elevator_deg",   "stabilizer_deg", "thrust_n", "mach", "dynamic_pressure_pa", "cl",
      "cd",             "cm",        "load_factor", "gamma_deg"};
  return columns;
}

void write_simulation_csv(const Aircraft& ac, const AeroOptions& aero,
                          const SimulationResult& result, std::ostream& out) {
  using units::kRadToDeg;
  using S = StateIndex;
  using I = InputIndex;
  const auto& cols = simulation_csv_columns();
  for (size_t i = 0; i < cols.size(); ++i) out << (i ? "," : "") << cols[i];
  out << "\n";
  for (size_t k = 0; k < result.time_s.size(); ++k) {
    const StateVectord& x = result.states[k];
    const InputVectord& u = result.inputs[k];
    FlightQuantities<double> fq{};
    longitudinal_derivatives<double>(ac, aero, x, u, nullptr, &fq);
    out << fmt::format("{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},"
                       "{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n",
                       result.time_s[k], x(S::kAlpha) * kRadToDeg, x(S::kPitchRate) * kRadToDeg,
                       x(S::kSpeed), x(S::kPitch) * kRadToDeg, x(S::kAltitude),
                       u(I::kElevator) * kRadToDeg, u(I::kStabilizer) * kRadToDeg, u(I::kThrust),
                       fq.mach, fq.dynamic_pressure_pa, fq.cl, fq.cd, fq.cm, fq.load_factor,
                       fq.flight_path_rad * kRadToDeg);
  }
}

}  // namespace aerolpv

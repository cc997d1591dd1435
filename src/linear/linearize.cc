// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/linear/linearize.h"

#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/core/validate.h"
#include "aerolpv/core/json_number.h"
#include "aerolpv/linear/breakpoint_report.h"

namespace aerolpv {
namespace {

template <size_t N>
nlohmann::json names_json(const std::array<std::string_view, N>& names) {
  nlohmann::json out = nlohmann::json::array();
  for (std::string_view n : names) out.push_back(std::string(n));
  return out;
}

}  // namespace

bool LinearModel::is_equilibrium(const Aircraft& ac, double tolerance_g) const {
  const double g = units::kStandardGravity;
  const double speed = x0(StateIndex::kSpeed);
  const double accel_scale = ac.params.iyy_kg_m2 / (ac.params.mass_kg * g * ac.params.mean_chord_m);
  return std::abs(xdot0(StateIndex::kSpeed) / g) <= tolerance_g &&
         std::abs(xdot0(StateIndex::kAlpha) * speed / g) <= tolerance_g &&
         std::abs(xdot0(StateIndex::kPitchRate) * accel_scale) <= tolerance_g &&
         std::abs(xdot0(StateIndex::kPitch)) <= tolerance_g * g &&
         std::abs(xdot0(StateIndex::kAltitude)) <= tolerance_g * g;
}

std::string LinearModel::FullReport() const {
  std::ostringstream os;
  os << "Linear model dx' = A dx + B du + xdot0\n";
  if (trim) os << "  trim: " << trim->BriefReport() << "\n";
  os << "  point:";
  for (int i = 0; i < kNumStates; ++i) {
    os << fmt::format(" {} {:.6g} {}", kStateNames[static_cast<size_t>(i)], x0(i), kStateUnits[static_cast<size_t>(i)]);
  }
  os << "\n  input:";
  for (int j = 0; j < kNumInputs; ++j) {
    os << fmt::format(" {} {:.6g} {}", kInputNames[static_cast<size_t>(j)], u0(j), kInputUnits[static_cast<size_t>(j)]);
  }
  os << "\n  A (rows/cols: alpha q speed theta altitude)\n";
  for (int i = 0; i < kNumStates; ++i) {
    os << "   ";
    for (int j = 0; j < kNumStates; ++j) os << fmt::format(" {:13.6e}", a(i, j));
    os << "\n";
  }
  os << "  B (cols: elevator stabilizer thrust)\n";
  for (int i = 0; i < kNumStates; ++i) {
    os << "   ";
    for (int j = 0; j < kNumInputs; ++j) os << fmt::format(" {:13.6e}", b(i, j));
    os << "\n";
  }
  os << "  xdot0";
  for (int i = 0; i < kNumStates; ++i) os << fmt::format(" {:.3e}", xdot0(i));
  os << "\n";
  if (clamped_lookups > 0) os << fmt::format("  clamped lookups {} (extrapolated tables)\n", clamped_lookups);
  os << breakpoint_report(on_breakpoints);
  os << modes().FullReport();
  return os.str();
}

nlohmann::json LinearModel::to_json() const {
  nlohmann::json j;
  j["A"] = json_matrix(a);
  j["B"] = json_matrix(b);
  j["states"] = names_json(kStateNames);
  j["inputs"] = names_json(kInputNames);
  j["units"] = {{"states", names_json(kStateUnits)}, {"inputs", names_json(kInputUnits)}};
  j["x0"] = json_vector(x0);
  j["u0"] = json_vector(u0);
  j["xdot0"] = json_vector(xdot0);
  const ModalAnalysis m = modes();
  j["eigenvalues"] = m.to_json()["eigenvalues"];
  nlohmann::json modes_json = m.to_json();
  modes_json.erase("eigenvalues");
  j["modes"] = modes_json;
  j["clamped_lookups"] = clamped_lookups;
  j["on_breakpoints"] = breakpoints_json(on_breakpoints);
  j["trim"] = trim ? trim->to_json() : nlohmann::json(nullptr);
  return j;
}

LinearModel linearize(const Aircraft& ac, const AeroOptions& aero, const StateVectord& x,
                      const InputVectord& u) {
  for (int i = 0; i < kNumStates; ++i) {
    require_finite(fmt::format("linearize: state {}", kStateNames[static_cast<size_t>(i)]), x(i));
  }
  for (int j = 0; j < kNumInputs; ++j) {
    require_finite(fmt::format("linearize: input {}", kInputNames[static_cast<size_t>(j)]), u(j));
  }
  require_positive("linearize: speed", x(StateIndex::kSpeed), "m/s");
  LookupCounter counter;
  counter.record_breakpoints = true;
  const ModelJacobians jac = model_jacobians(ac, aero, x, u, &counter);
  LinearModel out;
  out.a = jac.a;
  out.b = jac.b;
  out.x0 = x;
  out.u0 = u;
  out.xdot0 = jac.xdot;
  out.clamped_lookups = counter.clamped;
  out.on_breakpoints = counter.on_breakpoints;
  return out;
}

LinearModel linearize_at_trim(const Aircraft& ac, const AeroOptions& aero, double alpha_rad,
                              double speed_m_s, double altitude_m, const TrimOptions& options) {
  const TrimResult trim = trim_level_flight(ac, aero, alpha_rad, speed_m_s, altitude_m, options);
  LinearModel out = linearize(ac, aero, trim.state.to_vector(), trim.controls.to_vector());
  out.trim = trim;
  return out;
}

LinearModel linearize_at_trim(const Aircraft& ac, const AeroOptions& aero, const TrimRequest& request,
                              const TrimOptions& options) {
  const TrimResult t = trim(ac, aero, request, options);
  LinearModel out = linearize(ac, aero, t.state.to_vector(), t.controls.to_vector());
  out.trim = t;
  return out;
}

}  // namespace aerolpv

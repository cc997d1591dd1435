// SPDX-License-Identifier: Apache-2.0
// The per-model export builders (qlpv/model_export.h): each quasi-LPV model
// into the model-independent LpvExport schema of io/lpv_export.h.

#include "aerolpv/qlpv/model_export.h"

#include <array>
#include <chrono>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/io/atomic_file.h"
#include "aerolpv/trim/trim_map.h"

namespace aerolpv {
namespace {

namespace fs = std::filesystem;

size_t add_field(LpvExport& e, std::string name, std::vector<int> shape, bool per_point, std::string unit,
                 std::string description, bool logical = false) {
  return e.add_field(std::move(name), std::move(shape), per_point, std::move(unit), std::move(description), logical);
}

template <class M>
void set_element(LpvExportField& f, size_t p, const M& m) {
  const size_t ne = f.element_count();
  for (size_t e = 0; e < ne; ++e) f.data[ne * p + e] = m.data()[e];
}

void set_scalar(LpvExportField& f, size_t p, double v) { f.data[p] = v; }

std::string aero_name(const AeroOptions& aero) { return std::string(to_string(aero.model)); }

/// The index of each state / input in its vector, for placing the
/// partitioned blocks of the State Transformation model.
constexpr std::array<int, 3> kZRows = {StateIndex::kAlpha, StateIndex::kSpeed, StateIndex::kAltitude};
constexpr std::array<int, 2> kWRows = {StateIndex::kPitchRate, StateIndex::kPitch};

}  // namespace

LpvExport make_lpv_export(const GriddedLpvModel& model, std::string aircraft_name, const AeroOptions& aero) {
  LpvExport e;
  e.model = "jacobian-grid";
  e.description =
      "Gridded Jacobian LPV model: at every grid point the paper-mode trim (x_eq, u_eq) and "
      "the exact linearisation A = df/dx, B = df/du there; xdot ~ xdot_eq + A (x - x_eq) + "
      "B (u - u_eq). mask: the trim is acceptable (converged inside every limit).";
  e.aircraft = std::move(aircraft_name);
  e.aero = aero_name(aero);
  e.alpha_rad = model.alpha_rad;
  e.speed_m_s = model.speed_m_s;
  e.altitude_m = model.altitude_m;
  e.a = model.a;
  e.b = model.b;
  e.x_eq = model.x_eq;
  e.u_eq = model.u_eq;
  e.mask = model.acceptable;
  const size_t n = e.size();
  const size_t ixdot = add_field(e, "xdot_eq", {kNumStates}, true, "SI (state derivative units)",
                                 "trim residual f(x_eq, u_eq), zero when the trim converged");
  const size_t iconv = add_field(e, "converged", {}, true, "", "the trim converged (maybe outside limits)", true);
  LpvExportField& xdot = e.fields[ixdot];
  LpvExportField& conv = e.fields[iconv];
  for (size_t p = 0; p < n && p < model.xdot_eq.size(); ++p) set_element(xdot, p, model.xdot_eq[p]);
  for (size_t p = 0; p < n && p < model.converged.size(); ++p) set_scalar(conv, p, model.converged[p] ? 1.0 : 0.0);
  e.Validate();
  return e;
}

LpvExport make_lpv_export(const StateTransformationModel& model, const SchedulingGrid& grid,
                          std::string aircraft_name, const AeroOptions& aero) {
  grid.Validate("state transformation export grid");
  LpvExport e;
  e.model = "state";
  e.description =
      "State Transformation quasi-LPV model (eq. 7) evaluated on the grid: with z = [alpha, V, h], "
      "w = [q, theta], trim functions w_eq(z), u_eq(z): z' = A12 (w - w_eq) + B1 (u - u_eq), "
      "w' = A22 (w - w_eq) + B2 (u - u_eq). A, B are these blocks in full-state form "
      "(z-columns of A zero): xdot = A (x - x_eq) + B (u - u_eq). a22_transformed, "
      "b2_transformed are the eq. (7) matrices of eta_w = w - w_eq(z). mask: the trim at the "
      "point is acceptable.";
  e.aircraft = std::move(aircraft_name);
  e.aero = aero_name(aero);
  e.alpha_rad = grid.alpha_rad;
  e.speed_m_s = grid.speed_m_s;
  e.altitude_m = grid.altitude_m;
  const size_t n = e.size();
  e.a.assign(n, StateMatrix::Zero());
  e.b.assign(n, InputMatrix::Zero());
  e.x_eq.assign(n, StateVectord::Zero());
  e.u_eq.assign(n, InputVectord::Zero());
  e.mask.assign(n, 0);
  const char* si = "SI";
  const size_t ia12 = add_field(e, "a12", {3, 2}, true, si, "dz'/dw, rows [alpha, V, h], columns [q, theta]");
  const size_t ia22 = add_field(e, "a22", {2, 2}, true, si, "dw'/dw, rows and columns [q, theta]");
  const size_t ib1 = add_field(e, "b1", {3, 3}, true, si, "dz'/du, rows [alpha, V, h]");
  const size_t ib2 = add_field(e, "b2", {2, 3}, true, si, "dw'/du, rows [q, theta]");
  const size_t ia22t = add_field(e, "a22_transformed", {2, 2}, true, si, "A22 - dw_eq/dz A12 (eq. 7)");
  const size_t ib2t = add_field(e, "b2_transformed", {2, 3}, true, si, "B2 - dw_eq/dz B1 (eq. 7)");
  const size_t idwdz = add_field(e, "dw_dz", {2, 3}, true, si, "d w_eq / d z (eq. 32: [[0 0 0], [1 0 0]])");
  const size_t idudz = add_field(e, "du_dz", {3, 3}, true, si, "d u_eq / d z (implicit-function theorem)");
  const size_t iconv = add_field(e, "converged", {}, true, "", "the trim converged", true);
  const size_t idvalid = add_field(e, "derivatives_valid", {}, true, "", "du_dz is valid", true);
  const size_t ioutside = add_field(e, "outside_data_range", {}, true, "",
                                       "the point was trimmed at the nearest point of the data range", true);
  LpvExportField* a12 = &e.fields[ia12];
  LpvExportField* a22 = &e.fields[ia22];
  LpvExportField* b1 = &e.fields[ib1];
  LpvExportField* b2 = &e.fields[ib2];
  LpvExportField* a22t = &e.fields[ia22t];
  LpvExportField* b2t = &e.fields[ib2t];
  LpvExportField* dwdz = &e.fields[idwdz];
  LpvExportField* dudz = &e.fields[idudz];
  LpvExportField* conv = &e.fields[iconv];
  LpvExportField* dvalid = &e.fields[idvalid];
  LpvExportField* outside = &e.fields[ioutside];
  for (size_t p = 0; p < n; ++p) {
    const Eigen::Vector3d z = grid.point(p);
    const StateTransformationMatrices m = model.matrices_at(z);
    StateMatrix& a = e.a[p];
    InputMatrix& b = e.b[p];
    for (size_t i = 0; i < 3; ++i) {
      for (size_t jw = 0; jw < 2; ++jw) a(kZRows[i], kWRows[jw]) = m.a12(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(jw));
      b.row(kZRows[i]) = m.b1.row(static_cast<Eigen::Index>(i));
    }
    for (size_t i = 0; i < 2; ++i) {
      for (size_t jw = 0; jw < 2; ++jw) a(kWRows[i], kWRows[jw]) = m.a22(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(jw));
      b.row(kWRows[i]) = m.b2.row(static_cast<Eigen::Index>(i));
    }
    StateVectord x = StateVectord::Zero();
    x(StateIndex::kAlpha) = z(SchedulingIndex::kAlpha);
    x(StateIndex::kSpeed) = z(SchedulingIndex::kSpeed);
    x(StateIndex::kAltitude) = z(SchedulingIndex::kAltitude);
    x(StateIndex::kPitchRate) = m.trim.w_eq(0);
    x(StateIndex::kPitch) = m.trim.w_eq(1);
    e.x_eq[p] = x;
    e.u_eq[p] = m.trim.u_eq;
    e.mask[p] = (m.trim.trim.acceptable && !m.outside_data_range) ? 1 : 0;
    set_element(*a12, p, m.a12);
    set_element(*a22, p, m.a22);
    set_element(*b1, p, m.b1);
    set_element(*b2, p, m.b2);
    set_element(*a22t, p, Eigen::Matrix2d(m.a22_transformed()));
    set_element(*b2t, p, Eigen::Matrix<double, 2, 3>(m.b2_transformed()));
    set_element(*dwdz, p, m.trim.dw_dz);
    set_element(*dudz, p, m.trim.du_dz);
    set_scalar(*conv, p, m.trim.trim.converged ? 1.0 : 0.0);
    set_scalar(*dvalid, p, m.trim.derivatives_valid ? 1.0 : 0.0);
    set_scalar(*outside, p, m.outside_data_range ? 1.0 : 0.0);
  }
  e.Validate();
  return e;
}

LpvExport make_lpv_export(const FunctionSubstitutionModel& model, const Aircraft* ac, const AeroOptions& aero) {
  const FunctionDecomposition& d = model.decomposition();
  LpvExport e;
  e.model = "function";
  e.description =
      "Function Substitution quasi-LPV model about one trim point (x_eq, u_eq, the same at "
      "every grid point): eta = x - x_eq, eta_u = u - u_eq, eta' = A(z) eta + B(z) eta_u with "
      "A = [f_1, a_q, f_2, a_theta, f_3](z) (columns in state order) from the decomposition "
      "F(eta_z) = f_1 eta_alpha + f_2 eta_V + f_3 eta_h (eq. 13/33, per grid point by LP). "
      "mask: every LP of the point was solved. trim_acceptable (when present): the paper-mode "
      "trim map on the same grid (where the model goes beyond acceptable trim).";
  e.aircraft = ac ? ac->params.name : std::string();
  e.aero = aero_name(aero);
  e.alpha_rad = d.alpha_rad;
  e.speed_m_s = d.speed_m_s;
  e.altitude_m = d.altitude_m;
  const size_t n = e.size();
  const SchedulingGrid grid = d.grid();
  e.a.resize(n);
  e.b.resize(n);
  e.x_eq.assign(n, model.x_eq());
  e.u_eq.assign(n, model.u_eq());
  e.mask.assign(n, 0);
  const char* si_f = "SI (per rad, per m/s, per m of eta_z; rows in state-derivative units)";
  const size_t i_f = add_field(e, "f", {kNumStates, 3}, true, si_f,
                                 "decomposition coefficients f_ri, rows [alpha', q', V', theta', h'], "
                                 "columns [alpha, V, h]");
  const size_t iF = add_field(e, "F", {kNumStates}, true, "SI (state derivative units)",
                                 "the decomposed function F(eta_z) at the point (eq. 12)");
  const size_t ieps = add_field(e, "eps", {kNumStates}, true, "units of the LP (of F when normalized, else of f)",
                                "LP slack per row");
  const size_t ires = add_field(e, "equality_residual", {kNumStates}, true, "SI",
                                   "|sum_i f_i eta_i - F| per row");
  const size_t istatus = add_field(e, "lp_status", {kNumStates}, true, "",
                                      "LpStatus per row: 0 Optimal, 1 Degenerate, 2 Infeasible, "
                                      "3 Unbounded, 4 IterationLimit, 5 SolverError");
  const size_t idegenerate = add_field(e, "degenerate", {}, true, "", "eta_z numerically zero (the trim point)", true);
  const size_t iheld = add_field(e, "held_components", {}, true, "",
                                    "bit i set: component i of eta_z numerically zero (f_i held at f_eq)");
  const size_t iclamped = add_field(e, "clamped", {}, true, "", "z outside the decomposition grid", true);
  LpvExportField* f = &e.fields[i_f];
  LpvExportField* F = &e.fields[iF];
  LpvExportField* eps = &e.fields[ieps];  // in the units of the LP (see `normalized`)
  LpvExportField* res = &e.fields[ires];
  LpvExportField* status = &e.fields[istatus];
  LpvExportField* degenerate = &e.fields[idegenerate];
  LpvExportField* held = &e.fields[iheld];
  LpvExportField* clamped = &e.fields[iclamped];
  for (size_t p = 0; p < n; ++p) {
    const FunctionSubstitutionModel::Matrices m = model.matrices(grid.point(p));
    e.a[p] = m.a;
    e.b[p] = m.b;
    bool all_solved = true;
    StateVectord codes;
    for (int r = 0; r < kNumStates; ++r) {
      const LpStatus s = d.status[p][static_cast<size_t>(r)];
      all_solved = all_solved && is_solution(s);
      codes(r) = static_cast<double>(static_cast<int>(s));
    }
    e.mask[p] = all_solved ? 1 : 0;
    set_element(*f, p, d.f[p]);
    set_element(*F, p, d.value[p]);
    set_element(*eps, p, d.eps[p]);
    set_element(*res, p, d.equality_residual[p]);
    set_element(*status, p, codes);
    set_scalar(*degenerate, p, d.degenerate[p] ? 1.0 : 0.0);
    set_scalar(*held, p, static_cast<double>(d.held_components[p]));
    set_scalar(*clamped, p, m.clamped ? 1.0 : 0.0);
  }
  set_element(e.fields[add_field(e, "z_eq", {3}, false, "rad, m/s, m", "the trim point [alpha, V, h]")], 0, d.z_eq);
  set_element(e.fields[add_field(e, "f_eq", {kNumStates, 3}, false, si_f, "reference coefficients dF_r/dz_i at z_eq")],
              0, d.f_eq);
  e.fields[add_field(e, "gamma", {}, false, "", "relative band Gamma of the LP")].data[0] = d.gamma;
  set_element(e.fields[add_field(e, "scales", {3}, false, "rad, m/s, m",
                                 "scales s of eta_z used by the LP (ones when not normalized)")],
              0, d.scales);
  e.fields[add_field(e, "normalized", {}, false, "",
                     "the LPs were solved in eta_i / s_i (eps in the units of F); else raw units", true)]
      .data[0] = d.normalized ? 1.0 : 0.0;
  if (ac) {
    TrimMapOptions o;
    o.alpha_rad = d.alpha_rad;
    o.speed_m_s = d.speed_m_s;
    o.altitude_m = d.altitude_m;
    try {
      const TrimMapResult map = compute_trim_map(*ac, aero, o);
      LpvExportField& ta = e.fields[add_field(e, "trim_acceptable", {}, true, "",
                                              "the paper-mode trim at the point is acceptable (trim map)", true)];
      // Both use the flat index alpha fastest, then speed, then altitude.
      for (size_t p = 0; p < n; ++p) set_scalar(ta, p, map.points[p].acceptable ? 1.0 : 0.0);
    } catch (const InputError& err) {
      e.description += fmt::format(" (trim_acceptable not computed: {})", err.what());
    }
  }
  e.Validate();
  return e;
}

// ------------------------------------------------------------------ writing

LpvExportSummary export_lpv_model(const GriddedLpvModel& model, LpvExportFormat format, const fs::path& path) {
  return write_lpv_export(make_lpv_export(model), format, path);
}

LpvExportSummary export_lpv_model(const StateTransformationModel& model, const SchedulingGrid& grid,
                                  LpvExportFormat format, const fs::path& path) {
  return write_lpv_export(make_lpv_export(model, grid), format, path);
}

LpvExportSummary export_lpv_model(const FunctionSubstitutionModel& model, LpvExportFormat format,
                                  const fs::path& path) {
  return write_lpv_export(make_lpv_export(model), format, path);
}

LpvExport build_lpv_export(std::string_view model_name, std::shared_ptr<const Aircraft> aircraft,
                           const AeroOptions& aero, const ModelFactoryOptions& options) {
  bool known = false;
  for (auto n : kExportModelNames) known = known || n == model_name;
  if (!known) {
    throw InputError(fmt::format("cannot export model '{}': allowed models are jacobian-grid, state, function",
                                 model_name));
  }
  if (!aircraft) throw InputError("build_lpv_export: the aircraft is null");
  options.Validate();
  const std::string name = aircraft->params.name;
  if (model_name == "jacobian-grid") {
    return make_lpv_export(build_gridded_lpv_model(*aircraft, aero, options.jacobian_grid), name, aero);
  }
  if (model_name == "state") {
    StateTransformationOptions o;
    o.retrim = retrim_options(options);
    o.retrim.policy = TrimFailurePolicy::kContinue;  // evaluate every point; the mask says which trimmed
    o.retrim.trim = options.jacobian_grid.trim;
    const StateTransformationModel model(aircraft, aero, o);
    const SchedulingGrid grid{options.jacobian_grid.alpha_rad, options.jacobian_grid.speed_m_s,
                              options.jacobian_grid.altitude_m};
    return make_lpv_export(model, grid, name, aero);
  }
  const FunctionSubstitutionModel model(aircraft, aero, function_substitution_options(options));
  return make_lpv_export(model, aircraft.get(), aero);
}

LpvExportSummary export_model(std::string_view model_name, std::shared_ptr<const Aircraft> aircraft,
                              const AeroOptions& aero, const ModelFactoryOptions& options,
                              LpvExportFormat format, const fs::path& path) {
  check_writable(path);
  const auto t0 = std::chrono::steady_clock::now();
  const LpvExport data = build_lpv_export(model_name, std::move(aircraft), aero, options);
  const double build = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  LpvExportSummary s = write_lpv_export(data, format, path);
  s.build_time_s = build;
  return s;
}

}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/core/stopwatch.h"
#include "aerolpv/qlpv/function_decomposition.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <exception>
#include <sstream>

#include <fmt/format.h>

#include "aerolpv/core/error.h"
#include "aerolpv/core/validate.h"
#include "aerolpv/io/atomic_file.h"
#include "qlpv_internal.h"

namespace aerolpv {
namespace {

using qlpv_internal::json_number;
using Clock = std::chrono::steady_clock;

constexpr const char* kSchedulingNames[3] = {"alpha", "speed", "altitude"};

std::string describe_point(const Eigen::Vector3d& z, size_t p, const std::array<size_t, 3>& s) {
  return fmt::format("grid point {} (i {}, j {}, k {}: alpha {:.3f} deg, V {:.1f} m/s, h {:.0f} m)", p, s[0], s[1],
                     s[2], z(SchedulingIndex::kAlpha) * units::kRadToDeg, z(SchedulingIndex::kSpeed), z(SchedulingIndex::kAltitude));
}

}  // namespace

std::string_view to_string(DecompositionMethod method) { return enum_name(method); }

DecompositionMethod parse_decomposition_method(std::string_view text) { return parse_enum<DecompositionMethod>(text); }

void FunctionDecompositionOptions::Validate() const {
  validate_options(*this, "FunctionDecompositionOptions");
  SchedulingGrid{alpha_rad, speed_m_s, altitude_m}.Validate("FunctionDecompositionOptions");
}

DecompositionCoefficients FunctionDecomposition::interpolate(const Eigen::Vector3d& z, bool* clamped) const {
  const GridCell cell = locate_cell(alpha_rad, speed_m_s, altitude_m, z);
  if (clamped) *clamped = cell.clamped;
  DecompositionCoefficients out = DecompositionCoefficients::Zero();
  for (int c = 0; c < cell.count; ++c) {
    out += cell.weight[static_cast<size_t>(c)] * f[cell.index[static_cast<size_t>(c)]];
  }
  return out;
}

nlohmann::json FunctionDecomposition::to_json() const {
  nlohmann::json j;
  j["alpha_rad"] = alpha_rad;
  j["speed_m_s"] = speed_m_s;
  j["altitude_m"] = altitude_m;
  j["index_order"] = "alpha fastest: p = i + n_alpha (j + n_speed k)";
  j["rows"] = {"alpha", "q", "speed", "theta", "altitude"};
  j["columns"] = {"alpha", "speed", "altitude"};
  j["z_eq"] = json_vector(z_eq);
  j["f_eq"] = json_matrix(f_eq);
  j["gamma"] = json_number(gamma);
  j["normalized"] = normalized;
  j["scales"] = json_vector(scales);
  nlohmann::json jf = nlohmann::json::array(), jv = nlohmann::json::array(), je = nlohmann::json::array(),
                 jr = nlohmann::json::array(), js = nlohmann::json::array();
  for (size_t p = 0; p < size(); ++p) {
    jf.push_back(json_matrix(f[p]));
    jv.push_back(json_vector(value[p]));
    je.push_back(json_vector(eps[p]));
    jr.push_back(json_vector(equality_residual[p]));
    nlohmann::json st = nlohmann::json::array();
    for (LpStatus s : status[p]) st.push_back(std::string(to_string(s)));
    js.push_back(st);
  }
  j["f"] = jf;
  j["F"] = jv;
  j["eps"] = je;
  j["equality_residual"] = jr;
  j["status"] = js;
  j["degenerate"] = degenerate;
  j["held_components"] = held_components;
  return j;
}

std::string FunctionDecompositionSummary::BriefReport() const {
  return fmt::format("function-substitution decomposition ({}, Gamma {}): {} on {} points, {} LPs, max eps {:.3e}, "
                     "max relative equality residual {:.2e}, {} degenerate points, LPs {:.3f} s",
                     to_string(method), gamma, ok() ? "success" : "FAILED", points, lps, max_eps.maxCoeff(),
                     max_relative_equality_residual, degenerate_points, solve_time_s);
}

std::string FunctionDecompositionSummary::FullReport() const {
  std::ostringstream os;
  os << "Function-substitution decomposition\n";
  os << fmt::format("  status                 {}\n", ok() ? "success" : "failed");
  os << fmt::format("  message                {}\n", message);
  os << fmt::format("  method                 {}\n", to_string(method));
  os << fmt::format("  Gamma                  {}\n", gamma);
  os << fmt::format("  LP variables           {}\n", normalized ? "normalised (eta / scales; eps in units of F)"
                                                                   : "raw (eps in the units of each f_i)");
  os << fmt::format("  grid points            {}\n", points);
  os << fmt::format("  LPs                    {}\n", lps);
  os << fmt::format("  degenerate points      {}  (eta_z = 0: f = f_eq)\n", degenerate_points);
  os << fmt::format("  points with held comps {}  (some eta_z components = 0)\n", held_component_points);
  for (int r = 0; r < kNumStates; ++r) {
    os << fmt::format("  row {:<9} max eps {:12.5e}  max |equality residual| {:10.3e}\n",
                      kStateNames[static_cast<size_t>(r)], max_eps(r), max_equality_residual(r));
  }
  os << fmt::format("  max relative residual  {:.3e}  (bound {:.0e})\n", max_relative_equality_residual,
                    kDecompositionEqualityTol);
  os << "  LP statuses           ";
  for (int s = 0; s < 6; ++s) {
    os << fmt::format(" {} {}", to_string(static_cast<LpStatus>(s)), status_counts[static_cast<size_t>(s)]);
  }
  os << "\n";
  os << fmt::format("  setup time             {:.4f} s\n  solve time             {:.4f} s\n", setup_time_s,
                    solve_time_s);
  return os.str();
}

nlohmann::json FunctionDecompositionSummary::to_json() const {
  nlohmann::json j;
  j["status"] = ok() ? "success" : "failed";
  j["message"] = message;
  j["method"] = std::string(to_string(method));
  j["gamma"] = json_number(gamma);
  j["normalized"] = normalized;
  j["points"] = points;
  j["lps"] = lps;
  j["degenerate_points"] = degenerate_points;
  j["held_component_points"] = held_component_points;
  nlohmann::json me = nlohmann::json::object(), mr = nlohmann::json::object();
  for (int r = 0; r < kNumStates; ++r) {
    me[std::string(kStateNames[static_cast<size_t>(r)])] = json_number(max_eps(r));
    mr[std::string(kStateNames[static_cast<size_t>(r)])] = json_number(max_equality_residual(r));
  }
  j["max_eps"] = me;
  j["max_equality_residual"] = mr;
  j["max_relative_equality_residual"] = json_number(max_relative_equality_residual);
  nlohmann::json sc = nlohmann::json::object();
  for (int s = 0; s < 6; ++s) sc[std::string(to_string(static_cast<LpStatus>(s)))] = status_counts[static_cast<size_t>(s)];
  j["status_counts"] = sc;
  j["setup_time_s"] = json_number(setup_time_s);
  j["solve_time_s"] = json_number(solve_time_s);
  return j;
}

FunctionDecomposition decompose_function(const DecompositionFunction& F, const Eigen::Vector3d& z_eq,
                                         const DecompositionCoefficients& f_eq,
                                         const FunctionDecompositionOptions& options,
                                         FunctionDecompositionSummary& summary) {
  options.Validate();
  for (int i = 0; i < 3; ++i) require_finite(fmt::format("decompose_function: z_eq[{}]", i), z_eq(i));
  if (!f_eq.allFinite()) throw InputError("decompose_function: f_eq has a non-finite entry");
  SchedulingGrid grid{options.alpha_rad, options.speed_m_s, options.altitude_m};
  if (!grid.contains(z_eq)) {
    throw InputError(fmt::format(
        "the decomposition grid (alpha [{:.2f}, {:.2f}] deg, V [{}, {}] m/s, h [{}, {}] m) does not contain the trim "
        "point (alpha {:.3f} deg, V {} m/s, h {} m)",
        grid.alpha_rad.front() * units::kRadToDeg, grid.alpha_rad.back() * units::kRadToDeg, grid.speed_m_s.front(),
        grid.speed_m_s.back(), grid.altitude_m.front(), grid.altitude_m.back(), z_eq(0) * units::kRadToDeg, z_eq(1),
        z_eq(2)));
  }
  if (options.insert_trim_point) {
    grid.alpha_rad = with_value_inserted(grid.alpha_rad, z_eq(0));
    grid.speed_m_s = with_value_inserted(grid.speed_m_s, z_eq(1));
    grid.altitude_m = with_value_inserted(grid.altitude_m, z_eq(2));
  }

  FunctionDecomposition d;
  d.alpha_rad = grid.alpha_rad;
  d.speed_m_s = grid.speed_m_s;
  d.altitude_m = grid.altitude_m;
  d.z_eq = z_eq;
  d.f_eq = f_eq;
  d.gamma = options.gamma;
  d.normalized = options.normalize;
  d.scales = options.scales;
  const size_t n = grid.size();
  d.f.assign(n, DecompositionCoefficients::Zero());
  d.value.assign(n, StateVectord::Zero());
  d.eps.assign(n, StateVectord::Zero());
  d.equality_residual.assign(n, StateVectord::Zero());
  d.status.assign(n, {});
  d.degenerate.assign(n, 0);
  d.held_components.assign(n, 0);

  summary = FunctionDecompositionSummary{};
  summary.method = options.method;
  summary.gamma = options.gamma;
  summary.normalized = options.normalize;
  summary.points = static_cast<int>(n);

  // F and eta at every point.
  const auto t_setup = Clock::now();
  Eigen::MatrixXd eta(static_cast<Eigen::Index>(n), 3);
  for (size_t p = 0; p < n; ++p) {
    const Eigen::Vector3d z = grid.point(p);
    const Eigen::Vector3d e = z - z_eq;
    eta.row(static_cast<Eigen::Index>(p)) = e.transpose();
    d.value[p] = F(z);
    if (!d.value[p].allFinite()) {
      throw InputError(fmt::format("F is not finite at {}", describe_point(z, p, grid.subscripts(p))));
    }
    int held = 0;
    for (int i = 0; i < 3; ++i) {
      if (std::abs(e(i) / options.scales(i)) <= options.degenerate_tol) {
        d.held_components[p] = static_cast<uint8_t>(d.held_components[p] | (1u << i));
        ++held;
      }
    }
    d.degenerate[p] = held == 3 ? 1 : 0;
    if (held == 3) ++summary.degenerate_points;
    if (held > 0 && held < 3) ++summary.held_component_points;
  }
  summary.setup_time_s = seconds_since(t_setup);

  // The LP variables: normalised (eta~ = eta / s, f~ = f s) or raw.
  const Eigen::Vector3d s_lp = options.normalize ? options.scales : Eigen::Vector3d::Ones();
  const Eigen::Vector3d lp_scales = options.normalize ? Eigen::Vector3d::Ones() : options.scales;
  Eigen::MatrixXd eta_lp = eta;
  for (int i = 0; i < 3; ++i) eta_lp.col(i) /= s_lp(i);
  DecompositionCoefficients f_eq_lp = f_eq;
  for (int i = 0; i < 3; ++i) f_eq_lp.col(i) *= s_lp(i);

  const auto t_solve = Clock::now();
  std::string first_failure;
  if (options.method == DecompositionMethod::kPerPoint) {
    DecompositionPointOptions po;
    po.gamma = options.gamma;
    po.degenerate_tol = options.degenerate_tol;
    po.scales = lp_scales;
    for (size_t p = 0; p < n; ++p) {
      const Eigen::VectorXd e = eta_lp.row(static_cast<Eigen::Index>(p)).transpose();
      for (int r = 0; r < kNumStates; ++r) {
        const DecompositionPointResult res = decompose_point(e, d.value[p](r), f_eq_lp.row(r).transpose(), po);
        ++summary.lps;
        d.status[p][static_cast<size_t>(r)] = res.status;
        if (res.f.size() == 3) d.f[p].row(r) = res.f.transpose();
        d.eps[p](r) = res.eps;
        if (!is_solution(res.status) && first_failure.empty()) {
          first_failure = fmt::format("the LP for row '{}' at {} is {}: {}", kStateNames[static_cast<size_t>(r)],
                                      describe_point(grid.point(p), p, grid.subscripts(p)), to_string(res.status),
                                      res.message);
        }
      }
    }
  } else {
    GridDecompositionOptions go;
    go.gamma = options.gamma;
    go.lambda = options.lambda;
    go.degenerate_tol = options.degenerate_tol;
    go.scales = lp_scales;
    const std::vector<std::pair<int, int>> neighbours = grid_neighbours(grid.dims());
    // The rows' LPs are independent: solved in parallel (each CLP model is its
    // own), merged in row order below. Inside another parallel region (e.g.
    // the reproduction's model builds) this loop runs on the calling thread.
    std::array<GridDecompositionSummary, kNumStates> row_results;
    std::exception_ptr error;
#pragma omp parallel for schedule(dynamic, 1)
    for (int r = 0; r < kNumStates; ++r) {
      try {
        GridDecompositionProblem prob;
        prob.eta = eta_lp;
        prob.neighbours = neighbours;
        prob.F.resize(static_cast<Eigen::Index>(n));
        for (size_t p = 0; p < n; ++p) prob.F(static_cast<Eigen::Index>(p)) = d.value[p](r);
        prob.f_eq = f_eq_lp.row(r);
        row_results[static_cast<size_t>(r)] = decompose_grid_global(prob, go);
      } catch (...) {
#pragma omp critical(aerolpv_decompose_function_error)
        if (!error) error = std::current_exception();
      }
    }
    if (error) std::rethrow_exception(error);
    for (int r = 0; r < kNumStates; ++r) {
      const GridDecompositionSummary& gs = row_results[static_cast<size_t>(r)];
      ++summary.lps;
      for (size_t p = 0; p < n; ++p) {
        const Eigen::Index ip = static_cast<Eigen::Index>(p);
        const bool deg = ip < static_cast<Eigen::Index>(gs.degenerate.size()) && gs.degenerate[p];
        d.status[p][static_cast<size_t>(r)] = deg && is_solution(gs.status) ? LpStatus::Degenerate : gs.status;
        if (gs.f.rows() == static_cast<Eigen::Index>(n)) d.f[p].row(r) = gs.f.row(ip);
        d.eps[p](r) = gs.eps.size() == static_cast<Eigen::Index>(n) ? gs.eps(ip) : std::numeric_limits<double>::quiet_NaN();
      }
      if (!is_solution(gs.status) && first_failure.empty()) {
        first_failure = fmt::format("the global LP for row '{}' is {}: {}", kStateNames[static_cast<size_t>(r)],
                                    to_string(gs.status), gs.message);
      }
    }
  }
  summary.solve_time_s = seconds_since(t_solve);
  // Back to the coefficients of the physical deviations. Held components
  // (eta_i numerically zero) are f_eq,i by definition: restore them exactly.
  for (size_t p = 0; p < n; ++p) {
    for (int i = 0; i < 3; ++i) {
      d.f[p].col(i) /= s_lp(i);
      if ((d.held_components[p] >> i) & 1u) d.f[p].col(i) = f_eq.col(i);
    }
  }

  // Check every equality ourselves and collect the statistics.
  for (size_t p = 0; p < n; ++p) {
    const Eigen::Vector3d e = eta.row(static_cast<Eigen::Index>(p)).transpose();
    for (int r = 0; r < kNumStates; ++r) {
      const LpStatus s = d.status[p][static_cast<size_t>(r)];
      ++summary.status_counts[static_cast<size_t>(s)];
      if (!is_solution(s)) {
        d.equality_residual[p](r) = std::numeric_limits<double>::quiet_NaN();
        continue;
      }
      const double Fr = d.value[p](r);
      const double res = std::abs(d.f[p].row(r).dot(e) - Fr);
      d.equality_residual[p](r) = res;
      summary.max_equality_residual(r) = std::max(summary.max_equality_residual(r), res);
      const double rel = res / (1.0 + std::abs(Fr));
      summary.max_relative_equality_residual = std::max(summary.max_relative_equality_residual, rel);
      if (std::isfinite(d.eps[p](r))) summary.max_eps(r) = std::max(summary.max_eps(r), d.eps[p](r));
      if (rel > kDecompositionEqualityTol && first_failure.empty()) {
        first_failure = fmt::format("the decomposition of row '{}' at {} misses the equality by {:.3e} (relative)",
                                    kStateNames[static_cast<size_t>(r)],
                                    describe_point(grid.point(p), p, grid.subscripts(p)), rel);
      }
    }
  }
  if (first_failure.empty()) {
    summary.status = FunctionDecompositionSummary::Status::kSuccess;
    summary.message = fmt::format("{} LPs solved on {} points ({} degenerate)", summary.lps, n,
                                  summary.degenerate_points);
  } else {
    summary.status = FunctionDecompositionSummary::Status::kFailed;
    summary.message = first_failure;
  }
  return d;
}

void write_decomposition_csv(const FunctionDecomposition& d, const std::filesystem::path& file) {
  AtomicFile out(file);
  std::ostream& os = out.stream();
  os << "point,i,j,k,alpha_deg,speed_m_s,altitude_m,row,F,f_alpha,f_speed,f_altitude,f_eq_alpha,f_eq_speed,"
        "f_eq_altitude,eps,equality_residual,status,degenerate,held\n";
  const SchedulingGrid grid = d.grid();
  auto g = [](double v) { return std::isfinite(v) ? fmt::format("{:.17g}", v) : std::string(); };
  for (size_t p = 0; p < d.size(); ++p) {
    const std::array<size_t, 3> s = grid.subscripts(p);
    const Eigen::Vector3d z = grid.point(p);
    for (int r = 0; r < kNumStates; ++r) {
      os << fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", p, s[0], s[1], s[2],
                        g(z(SchedulingIndex::kAlpha) * units::kRadToDeg), g(z(SchedulingIndex::kSpeed)), g(z(SchedulingIndex::kAltitude)), kStateNames[static_cast<size_t>(r)],
                        g(d.value[p](r)), g(d.f[p](r, 0)), g(d.f[p](r, 1)), g(d.f[p](r, 2)), g(d.f_eq(r, 0)),
                        g(d.f_eq(r, 1)), g(d.f_eq(r, 2)), g(d.eps[p](r)), g(d.equality_residual[p](r)),
                        to_string(d.status[p][static_cast<size_t>(r)]), static_cast<int>(d.degenerate[p]),
                        static_cast<int>(d.held_components[p]));
    }
  }
  out.commit();
}

}  // namespace aerolpv

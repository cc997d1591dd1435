// SPDX-License-Identifier: Apache-2.0
// The quasi-LPV area (qlpv/): the Function Substitution linear programs
// (lp_decomposition.h), the eq. (31) form and the models by name.

#include <optional>

#include <fmt/format.h>

#include "aerolpv/trim/paper_point.h"
#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/model/nonlinear_model.h"
#include "aerolpv/qlpv/lp_decomposition.h"
#include "aerolpv/qlpv/function_decomposition.h"
#include "aerolpv/qlpv/function_substitution_model.h"
#include "aerolpv/qlpv/gridded_lpv_model.h"
#include "aerolpv/qlpv/jacobian_grid_model.h"
#include "aerolpv/qlpv/jacobian_model.h"
#include "aerolpv/qlpv/model_factory.h"
#include "aerolpv/qlpv/qlpv_form_model.h"
#include "aerolpv/qlpv/state_transformation_model.h"
#include "aerolpv/qlpv/trim_failure_policy.h"
#include "aerolpv/trim/trim.h"
#include "bind_grid.h"
#include "bind_options.h"
#include "bind_sim.h"

namespace aerolpv::python {

namespace {

using units::kDegToRad;

DecompositionPointOptions point_options(double gamma, double degenerate_tol, py::handle scales,
                                        int max_iterations) {
  DecompositionPointOptions o;
  o.gamma = gamma;
  o.degenerate_tol = degenerate_tol;
  if (!scales.is_none()) o.scales = to_vector(scales, "scales");
  o.max_iterations = max_iterations;
  o.Validate();
  return o;
}

}  // namespace

std::vector<std::string> model_names() {
  std::vector<std::string> out;
  for (auto n : kModelNames) out.emplace_back(n);
  return out;
}

namespace {

/// Degrees axis (number or 1-D array) to radians.
std::vector<double> alpha_axis_rad(py::handle obj, const char* name) {
  std::vector<double> a = to_axis(obj, name);
  for (double& v : a) v *= kDegToRad;
  return a;
}

}  // namespace

ModelFactoryOptions model_options_from(py::handle options, const py::dict& overrides,
                                       const ModelFactoryOptions& defaults) {
  ModelFactoryOptions o = options_from(options, overrides, defaults, "model_options");
  o.Validate();
  return o;
}

namespace {

void bind_model_options(py::module_& m) {
  bind_options<LpvGridOptions>(
      m, "LpvGridOptions",
      "The (alpha, V, h) grid of a gridded Jacobian model and the trim settings at its\n"
      "nodes (qlpv/gridded_lpv_model.h). Axes strictly increasing; alpha in degrees.");
  bind_options<FunctionDecompositionOptions>(
      m, "FunctionDecompositionOptions",
      "The Function Substitution decomposition (qlpv/function_decomposition.h): its grid\n"
      "(alpha in degrees), the band gamma, per-point or global LPs, the LP scaling.");
  bind_options<ModelFactoryOptions>(
      m, "ModelFactoryOptions",
      "Options of make_model() and simulate(model_options=...) (qlpv/model_factory.h): the\n"
      "trim point of 'function' / 'qlpv-form' (a 'jacobian-grid' node), the Function\n"
      "Substitution settings, the re-trimming models' failure policy and criteria, and the\n"
      "two grids. The same fields as the CLI's model flags and the JSON form.\n"
      "Example: ModelFactoryOptions(gamma=0.2, function_grid=dict(speed_m_s=[180, 200, 220]))");
}

}  // namespace

void bind_qlpv(py::module_& m) {
  bind_model_options(m);
  // ------------------------------------------------------------ LP decomposition
  py::class_<DecompositionPointResult>(
      m, "DecompositionPointResult",
      "Result of one per-point Function Substitution LP (qlpv/lp_decomposition.h):\n"
      "coefficients f (n,), slack eps, status. str() brief, repr() full report.")
      .def_property_readonly("f", [](const DecompositionPointResult& r) { return r.f; })
      .def_readonly("eps", &DecompositionPointResult::eps)
      .def_property_readonly("status", [](const DecompositionPointResult& r) { return std::string(to_string(r.status)); },
                             "'Optimal', 'Degenerate', 'Infeasible', 'Unbounded', 'IterationLimit' or "
                             "'SolverError'.")
      .def_property_readonly("is_solution", [](const DecompositionPointResult& r) { return is_solution(r.status); })
      .def_readonly("message", &DecompositionPointResult::message)
      .def_readonly("equality_residual", &DecompositionPointResult::equality_residual)
      .def_readonly("polished", &DecompositionPointResult::polished)
      .def_readonly("iterations", &DecompositionPointResult::iterations)
      .def("brief_report", &DecompositionPointResult::BriefReport)
      .def("full_report", &DecompositionPointResult::FullReport)
      .def("to_dict", [](const DecompositionPointResult& r) { return json_to_dict(r.to_json()); })
      .def("__str__", &DecompositionPointResult::BriefReport)
      .def("__repr__", &DecompositionPointResult::FullReport);

  const char* point_doc =
      "The per-point LP of the Function Substitution decomposition (paper eq. 13/33):\n\n"
      "    min eps  s.t.  sum_i f_i eta_i = F,  |f_i - f_eq_i| <= gamma |f_eq_i| + eps,  eps >= 0\n\n"
      "eta: (n,) = z - z_eq; F: the value F_r(eta); f_eq: (n,) reference coefficients;\n"
      "gamma: relative band width (>= 0); degenerate_tol: |eta_i / s_i| below it is treated\n"
      "as zero; scales: (n,) typical sizes s_i (default ones); max_iterations: CLP limit.\n"
      "Infeasibility and solver trouble are reported in the status, never raised; bad\n"
      "shapes or non-finite values raise InputError.";
  m.def(
      "decompose_point",
      [](py::handle eta, double F, py::handle f_eq, double gamma, double degenerate_tol,
         py::handle scales, int max_iterations) {
        const Eigen::VectorXd e = to_vector(eta, "eta");
        const Eigen::VectorXd fe = to_vector(f_eq, "f_eq", static_cast<int>(e.size()));
        return decompose_point(e, finite("F", F), fe,
                               point_options(gamma, degenerate_tol, scales, max_iterations));
      },
      py::arg("eta"), py::arg("F"), py::arg("f_eq"), py::arg("gamma") = 0.1,
      py::arg("degenerate_tol") = 1e-12, py::arg("scales") = py::none(), py::arg("max_iterations") = 1000,
      point_doc);
  m.def(
      "decompose_point_closed_form",
      [](py::handle eta, double F, py::handle f_eq, double gamma, double degenerate_tol,
         py::handle scales, int max_iterations) {
        const Eigen::VectorXd e = to_vector(eta, "eta");
        const Eigen::VectorXd fe = to_vector(f_eq, "f_eq", static_cast<int>(e.size()));
        return decompose_point_closed_form(e, finite("F", F), fe,
                                           point_options(gamma, degenerate_tol, scales, max_iterations));
      },
      py::arg("eta"), py::arg("F"), py::arg("f_eq"), py::arg("gamma") = 0.1,
      py::arg("degenerate_tol") = 1e-12, py::arg("scales") = py::none(), py::arg("max_iterations") = 1000,
      "The closed-form solution of decompose_point's problem (same arguments): eps is the\n"
      "exact optimum max(0, (|r| - W) / E).");

  py::class_<GridDecompositionSummary>(
      m, "GridDecompositionSummary",
      "Result of decompose_grid_global: f (P, n), eps (P,), residuals, degenerate flags and\n"
      "the LP statistics.")
      .def_property_readonly("status", [](const GridDecompositionSummary& s) { return std::string(to_string(s.status)); })
      .def_readonly("message", &GridDecompositionSummary::message)
      .def_readonly("f", &GridDecompositionSummary::f)
      .def_readonly("eps", &GridDecompositionSummary::eps)
      .def_readonly("equality_residual", &GridDecompositionSummary::equality_residual)
      .def_readonly("degenerate", &GridDecompositionSummary::degenerate)
      .def_readonly("objective", &GridDecompositionSummary::objective)
      .def_readonly("sum_eps", &GridDecompositionSummary::sum_eps)
      .def_readonly("max_eps", &GridDecompositionSummary::max_eps)
      .def_readonly("total_variation", &GridDecompositionSummary::total_variation)
      .def_readonly("max_equality_residual", &GridDecompositionSummary::max_equality_residual)
      .def_readonly("iterations", &GridDecompositionSummary::iterations)
      .def_readonly("solve_time_s", &GridDecompositionSummary::solve_time_s)
      .def("brief_report", &GridDecompositionSummary::BriefReport)
      .def("full_report", &GridDecompositionSummary::FullReport)
      .def("to_dict", [](const GridDecompositionSummary& s) { return json_to_dict(s.to_json()); })
      .def("__str__", &GridDecompositionSummary::BriefReport)
      .def("__repr__", &GridDecompositionSummary::FullReport);

  m.def(
      "decompose_grid_global",
      [](py::handle eta, py::handle F, py::handle f_eq, std::vector<std::pair<int, int>> neighbours,
         double gamma, double lambda_, double degenerate_tol, py::handle scales, int max_iterations,
         double max_seconds, bool presolve) {
        GridDecompositionProblem p;
        const auto ea = to_array(eta, "eta");
        if (ea.ndim() != 2) throw InputError("eta must have shape (P, n)");
        const int rows = static_cast<int>(ea.shape(0)), cols = static_cast<int>(ea.shape(1));
        p.eta = to_matrix(eta, "eta", rows, cols);
        p.F = to_vector(F, "F", rows);
        const auto fa = to_array(f_eq, "f_eq");
        p.f_eq = fa.ndim() == 1 ? Eigen::MatrixXd(to_vector(f_eq, "f_eq", cols).transpose())
                                : to_matrix(f_eq, "f_eq", static_cast<int>(fa.shape(0)), cols);
        p.neighbours = std::move(neighbours);
        GridDecompositionOptions o;
        o.gamma = gamma;
        o.lambda = lambda_;
        o.degenerate_tol = degenerate_tol;
        if (!scales.is_none()) o.scales = to_vector(scales, "scales", cols);
        o.max_iterations = max_iterations;
        o.max_seconds = max_seconds;
        o.presolve = presolve;
        o.Validate();
        py::gil_scoped_release release;
        return decompose_grid_global(p, o);
      },
      py::arg("eta"), py::arg("F"), py::arg("f_eq"), py::arg("neighbours"), py::arg("gamma") = 0.1,
      py::arg("lambda_") = 1e-3, py::arg("degenerate_tol") = 1e-12, py::arg("scales") = py::none(),
      py::arg("max_iterations") = 0, py::arg("max_seconds") = 0.0, py::arg("presolve") = true,
      "One row of F over a grid of P points as one LP trading the per-point slack against\n"
      "smoothness: min sum_p eps_p + lambda_ sum_(p,q) sum_i |f_i(p) - f_i(q)|. eta (P, n),\n"
      "F (P,), f_eq (n,) or (P, n), neighbours: list of (p, q) pairs (grid_neighbours).");

  m.def("grid_neighbours", &grid_neighbours, py::arg("dims"),
        "Axis neighbour pairs (p, q), p < q, of a tensor grid with dims[k] points along axis\n"
        "k, points numbered with the first axis fastest.");

  // ------------------------------------------------------------ eq. (31) form
  m.def(
      "qlpv_form_matrices",
      [](const AircraftHandle& a, double alpha_deg, double speed_m_s, double altitude_m,
         double theta_eq_deg, double q_eq_deg_s, py::handle aero) {
        const Eigen::Vector3d z(finite("alpha_deg", alpha_deg) * kDegToRad, finite("speed_m_s", speed_m_s),
                                finite("altitude_m", altitude_m));
        const QlpvFormMatrices f =
            qlpv_form_matrices(a.get(), to_aero(aero), z, finite("theta_eq_deg", theta_eq_deg) * kDegToRad,
                               finite("q_eq_deg_s", q_eq_deg_s) * kDegToRad);
        return py::make_tuple(Eigen::MatrixXd(f.a), Eigen::MatrixXd(f.b), Eigen::VectorXd(f.f));
      },
      py::arg("aircraft"), py::arg("alpha_deg"), py::arg("speed_m_s"), py::arg("altitude_m"),
      py::arg("theta_eq_deg"), py::arg("q_eq_deg_s") = 0.0, py::arg("aero") = "reduced",
      "The matrix form of the paper's eq. (31) at z = (alpha, V, h): returns (A, B, f) with\n"
      "xdot = A [alpha, q, V, theta - theta_eq, h] + B u + f (SI; z-columns of A zero).");

  m.def(
      "qlpv_form_model",
      [](const AircraftHandle& a, double theta_eq_deg, double q_eq_deg_s, py::handle aero) -> ModelPtr {
        return std::make_shared<QlpvFormModel>(a.ptr, to_aero(aero), finite("theta_eq_deg", theta_eq_deg) * kDegToRad,
                                               finite("q_eq_deg_s", q_eq_deg_s) * kDegToRad);
      },
      py::arg("aircraft"), py::arg("theta_eq_deg"), py::arg("q_eq_deg_s") = 0.0, py::arg("aero") = "reduced",
      "The eq. (31) quasi-LPV form as a DynamicModel ('qlpv-form'), expanded about\n"
      "theta_eq (deg) and q_eq (deg/s).");

  // ------------------------------------------------------------ model classes
  py::class_<NonlinearModel, DynamicModel, std::shared_ptr<NonlinearModel>>(
      m, "NonlinearModel", "The nonlinear B747 model as a DynamicModel ('nonlinear').");
  py::class_<QlpvFormModel, DynamicModel, std::shared_ptr<QlpvFormModel>>(
      m, "QlpvFormModel", "The eq. (31) quasi-LPV form ('qlpv-form'), qlpv/qlpv_form_model.h.")
      .def_property_readonly("theta_eq_deg", [](const QlpvFormModel& q) { return q.theta_eq_rad() * units::kRadToDeg; })
      .def_property_readonly("q_eq_deg_s", [](const QlpvFormModel& q) { return q.q_eq_rad_s() * units::kRadToDeg; });

  py::class_<JacobianModel::Linearization>(m, "JacobianLinearization",
                                           "The trim and linearisation the Jacobian model uses at one z.")
      .def_readonly("trim", &JacobianModel::Linearization::trim)
      .def_readonly("outside_data_range", &JacobianModel::Linearization::outside_data_range)
      .def_property_readonly("x_eq", [](const JacobianModel::Linearization& l) { return Eigen::VectorXd(l.x_eq); })
      .def_property_readonly("u_eq", [](const JacobianModel::Linearization& l) { return Eigen::VectorXd(l.u_eq); })
      .def_property_readonly("xdot_eq", [](const JacobianModel::Linearization& l) { return Eigen::VectorXd(l.jacobians.xdot); })
      .def_property_readonly("A", [](const JacobianModel::Linearization& l) { return Eigen::MatrixXd(l.jacobians.a); })
      .def_property_readonly("B", [](const JacobianModel::Linearization& l) { return Eigen::MatrixXd(l.jacobians.b); });

  py::class_<JacobianModel, DynamicModel, std::shared_ptr<JacobianModel>>(
      m, "JacobianModel",
      "The paper's Jacobian quasi-LPV model ('jacobian'): re-trims and re-linearises at the\n"
      "current (alpha, V, h) at every right-hand side (qlpv/jacobian_model.h).")
      .def(
          "linearization_at",
          [](const JacobianModel& j, double alpha_deg, double speed_m_s, double altitude_m) {
            return j.linearization_at(Eigen::Vector3d(finite("alpha_deg", alpha_deg) * kDegToRad,
                                                      finite("speed_m_s", speed_m_s), finite("altitude_m", altitude_m)));
          },
          py::arg("alpha_deg"), py::arg("speed_m_s"), py::arg("altitude_m"),
          "Trims (warm-started) and linearises at z: a JacobianLinearization.")
      .def("reset_warm_start", &JacobianModel::reset_warm_start, "Forgets the warm start.");

  // ------------------------------------------------------------ gridded Jacobian
  py::class_<LpvGridSummary>(m, "LpvGridSummary", "What building the Jacobian grid did.")
      .def_readonly("points", &LpvGridSummary::points)
      .def_readonly("acceptable", &LpvGridSummary::acceptable)
      .def_readonly("converged", &LpvGridSummary::converged)
      .def_readonly("outside_data", &LpvGridSummary::outside_data,
                    "Grid points whose trim looks a table up outside its data.")
      .def_readonly("first_outside_point", &LpvGridSummary::first_outside_point)
      .def_readonly("build_time_s", &LpvGridSummary::build_time_s)
      .def_readonly("message", &LpvGridSummary::message)
      .def("brief_report", &LpvGridSummary::BriefReport)
      .def("to_dict", [](const LpvGridSummary& s) { return json_to_dict(s.to_json()); })
      .def("__str__", &LpvGridSummary::BriefReport)
      .def("__repr__", &LpvGridSummary::BriefReport);

  py::class_<GriddedLpvModel>(
      m, "GriddedLpvModel",
      "Paper-mode trims and exact linearisations precomputed on an (alpha, V, h) grid\n"
      "(qlpv/gridded_lpv_model.h). Arrays have shape (n_alpha, n_speed, n_altitude, ...),\n"
      "SI: A (.., 5, 5), B (.., 5, 3), x_eq (.., 5), u_eq (.., 3), xdot_eq (.., 5);\n"
      "acceptable / converged are boolean masks.")
      .def_property_readonly("alpha_deg", [](const GriddedLpvModel& g) { return degrees(g.alpha_rad); })
      .def_property_readonly("speed_m_s", [](const GriddedLpvModel& g) { return as_vector(g.speed_m_s); })
      .def_property_readonly("altitude_m", [](const GriddedLpvModel& g) { return as_vector(g.altitude_m); })
      .def_property_readonly("shape", [](const GriddedLpvModel& g) {
        return py::make_tuple(g.alpha_rad.size(), g.speed_m_s.size(), g.altitude_m.size());
      })
      .def_property_readonly("A", [](const GriddedLpvModel& g) { return grid_array(g.alpha_rad.size(), g.speed_m_s.size(), g.altitude_m.size(), g.a); })
      .def_property_readonly("B", [](const GriddedLpvModel& g) { return grid_array(g.alpha_rad.size(), g.speed_m_s.size(), g.altitude_m.size(), g.b); })
      .def_property_readonly("x_eq", [](const GriddedLpvModel& g) { return grid_array(g.alpha_rad.size(), g.speed_m_s.size(), g.altitude_m.size(), g.x_eq); })
      .def_property_readonly("u_eq", [](const GriddedLpvModel& g) { return grid_array(g.alpha_rad.size(), g.speed_m_s.size(), g.altitude_m.size(), g.u_eq); })
      .def_property_readonly("xdot_eq", [](const GriddedLpvModel& g) { return grid_array(g.alpha_rad.size(), g.speed_m_s.size(), g.altitude_m.size(), g.xdot_eq); })
      .def_property_readonly("acceptable", [](const GriddedLpvModel& g) { return grid_scalars<bool>(g.alpha_rad.size(), g.speed_m_s.size(), g.altitude_m.size(), g.acceptable); })
      .def_property_readonly("converged", [](const GriddedLpvModel& g) { return grid_scalars<bool>(g.alpha_rad.size(), g.speed_m_s.size(), g.altitude_m.size(), g.converged); })
      .def_readonly("trim_message", &GriddedLpvModel::trim_message, "Per point (flat, alpha fastest): why not acceptable.")
      .def("num_acceptable", &GriddedLpvModel::num_acceptable)
      .def("num_converged", &GriddedLpvModel::num_converged)
      .def("to_dict", [](const GriddedLpvModel& g) { return json_to_dict(g.to_json()); })
      .def("__repr__", [](const GriddedLpvModel& g) {
        return fmt::format("<aerolpv.GriddedLpvModel {} x {} x {} points, {} acceptable>", g.alpha_rad.size(),
                           g.speed_m_s.size(), g.altitude_m.size(), g.num_acceptable());
      });

  m.def(
      "build_gridded_lpv_model",
      [](const AircraftHandle& a, py::handle alpha_deg, py::handle speed_m_s, py::handle altitude_m,
         py::handle aero, std::optional<TrimOptions> options) {
        LpvGridOptions o;
        if (!alpha_deg.is_none()) o.alpha_rad = alpha_axis_rad(alpha_deg, "alpha_deg");
        if (!speed_m_s.is_none()) o.speed_m_s = to_axis(speed_m_s, "speed_m_s");
        if (!altitude_m.is_none()) o.altitude_m = to_axis(altitude_m, "altitude_m");
        if (options) o.trim = *options;
        o.Validate();
        const AeroOptions opt = to_aero(aero);
        LpvGridSummary summary;
        GriddedLpvModel g;
        {
          py::gil_scoped_release release;
          g = build_gridded_lpv_model(a.get(), opt, o, &summary);
        }
        return py::make_tuple(std::move(g), summary);
      },
      py::arg("aircraft"), py::arg("alpha_deg") = py::none(), py::arg("speed_m_s") = py::none(),
      py::arg("altitude_m") = py::none(), py::arg("aero") = "reduced", py::arg("options") = py::none(),
      "Trims and linearises at every point of the grid alpha_deg x speed_m_s x altitude_m\n"
      "(defaults: alpha -2:1:12 deg, V 150:10:260 m/s, h 5000:1000:11000 m). Returns\n"
      "(GriddedLpvModel, LpvGridSummary). Raises InputError for a bad axis or a grid point\n"
      "outside the data range.");

  py::class_<JacobianGridModel, DynamicModel, std::shared_ptr<JacobianGridModel>>(
      m, "JacobianGridModel",
      "The gridded Jacobian model ('jacobian-grid'): the GriddedLpvModel interpolated\n"
      "trilinearly in simulation (qlpv/jacobian_grid_model.h).")
      .def_property_readonly("grid", &JacobianGridModel::grid, "The GriddedLpvModel.")
      .def_property_readonly("build_summary", &JacobianGridModel::build_summary);

  m.def(
      "jacobian_grid_model",
      [](const GriddedLpvModel& grid, const std::string& policy, const std::string& criterion) -> ModelPtr {
        return std::make_shared<JacobianGridModel>(grid, parse_trim_failure_policy(policy),
                                                   parse_trim_failure_criterion(criterion));
      },
      py::arg("grid"), py::arg("trim_failure_policy") = "continue",
      py::arg("trim_failure_criterion") = "unconverged",
      "A JacobianGridModel from precomputed grid data (build_gridded_lpv_model). A grid point\n"
      "counts as failed when its trim did not converge (default, 'unconverged') or, with\n"
      "'unacceptable', also when it is outside a limit.");

  // ------------------------------------------------------------ State Transformation
  py::class_<StateTransformationMatrices>(
      m, "StateTransformationMatrices",
      "The partitioned eq. (7) matrices at one z (SI): a12 (3, 2), a22 (2, 2), b1 (3, 3),\n"
      "b2 (2, 3), the transformed a22_transformed, b2_transformed, and the trim functions\n"
      "`trim` (a TrimFunctionValue).")
      .def_readonly("trim", &StateTransformationMatrices::trim)
      .def_readonly("outside_data_range", &StateTransformationMatrices::outside_data_range)
      .def_property_readonly("a12", [](const StateTransformationMatrices& s) { return Eigen::MatrixXd(s.a12); })
      .def_property_readonly("a22", [](const StateTransformationMatrices& s) { return Eigen::MatrixXd(s.a22); })
      .def_property_readonly("b1", [](const StateTransformationMatrices& s) { return Eigen::MatrixXd(s.b1); })
      .def_property_readonly("b2", [](const StateTransformationMatrices& s) { return Eigen::MatrixXd(s.b2); })
      .def_property_readonly("a22_transformed", [](const StateTransformationMatrices& s) { return Eigen::MatrixXd(s.a22_transformed()); })
      .def_property_readonly("b2_transformed", [](const StateTransformationMatrices& s) { return Eigen::MatrixXd(s.b2_transformed()); });

  py::class_<StateTransformationModel, DynamicModel, std::shared_ptr<StateTransformationModel>>(
      m, "StateTransformationModel",
      "The State Transformation quasi-LPV model ('state', eq. 7), qlpv/state_transformation_model.h.")
      .def(
          "matrices_at",
          [](const StateTransformationModel& s, double alpha_deg, double speed_m_s, double altitude_m) {
            return s.matrices_at(Eigen::Vector3d(finite("alpha_deg", alpha_deg) * kDegToRad,
                                                 finite("speed_m_s", speed_m_s), finite("altitude_m", altitude_m)));
          },
          py::arg("alpha_deg"), py::arg("speed_m_s"), py::arg("altitude_m"),
          "The trim functions and eq. (7) matrices at z.")
      .def("reset_warm_start", &StateTransformationModel::reset_warm_start);

  // ------------------------------------------------------------ Function Substitution
  py::class_<FunctionDecomposition>(
      m, "FunctionDecomposition",
      "The Function Substitution decomposition F(eta_z) = f_1 eta_alpha + f_2 eta_V + f_3 eta_h\n"
      "on its grid (qlpv/function_decomposition.h). Arrays (n_alpha, n_speed, n_altitude, ...):\n"
      "f (.., 5, 3) SI (per rad, per m/s, per m), F (.., 5), eps (.., 5), equality_residual\n"
      "(.., 5), status (.., 5) LpStatus codes (LP_STATUS_NAMES), degenerate, held_components.")
      .def_property_readonly("alpha_deg", [](const FunctionDecomposition& d) { return degrees(d.alpha_rad); })
      .def_property_readonly("speed_m_s", [](const FunctionDecomposition& d) { return as_vector(d.speed_m_s); })
      .def_property_readonly("altitude_m", [](const FunctionDecomposition& d) { return as_vector(d.altitude_m); })
      .def_property_readonly("shape", [](const FunctionDecomposition& d) {
        return py::make_tuple(d.alpha_rad.size(), d.speed_m_s.size(), d.altitude_m.size());
      })
      .def_property_readonly("z_eq", [](const FunctionDecomposition& d) { return Eigen::VectorXd(d.z_eq); },
                             "Trim point [alpha rad, V m/s, h m].")
      .def_property_readonly("f_eq", [](const FunctionDecomposition& d) { return Eigen::MatrixXd(d.f_eq); },
                             "Reference coefficients dF_r/dz_i at z_eq, shape (5, 3).")
      .def_readonly("gamma", &FunctionDecomposition::gamma)
      .def_readonly("normalized", &FunctionDecomposition::normalized,
                    "The LPs were solved in eta_i / scales_i (eps in the units of F).")
      .def_property_readonly("scales", [](const FunctionDecomposition& d) { return Eigen::VectorXd(d.scales); },
                             "The scales s of eta_z used by the LP [rad, m/s, m] (ones when not normalized).")
      .def_property_readonly("f", [](const FunctionDecomposition& d) { return grid_array(d.alpha_rad.size(), d.speed_m_s.size(), d.altitude_m.size(), d.f); })
      .def_property_readonly("F", [](const FunctionDecomposition& d) { return grid_array(d.alpha_rad.size(), d.speed_m_s.size(), d.altitude_m.size(), d.value); })
      .def_property_readonly("eps", [](const FunctionDecomposition& d) { return grid_array(d.alpha_rad.size(), d.speed_m_s.size(), d.altitude_m.size(), d.eps); })
      .def_property_readonly("equality_residual", [](const FunctionDecomposition& d) {
        return grid_array(d.alpha_rad.size(), d.speed_m_s.size(), d.altitude_m.size(), d.equality_residual);
      })
      .def_property_readonly("status", [](const FunctionDecomposition& d) {
        std::vector<StateVectord> codes(d.status.size());
        for (size_t p = 0; p < d.status.size(); ++p) {
          for (int r = 0; r < kNumStates; ++r) codes[p](r) = static_cast<int>(d.status[p][static_cast<size_t>(r)]);
        }
        return grid_array(d.alpha_rad.size(), d.speed_m_s.size(), d.altitude_m.size(), codes).attr("astype")("int32");
      })
      .def_property_readonly("degenerate", [](const FunctionDecomposition& d) {
        return grid_scalars<bool>(d.alpha_rad.size(), d.speed_m_s.size(), d.altitude_m.size(), d.degenerate);
      })
      .def_property_readonly("held_components", [](const FunctionDecomposition& d) {
        return grid_scalars<int>(d.alpha_rad.size(), d.speed_m_s.size(), d.altitude_m.size(), d.held_components);
      })
      .def(
          "interpolate",
          [](const FunctionDecomposition& d, double alpha_deg, double speed_m_s, double altitude_m) {
            bool clamped = false;
            const DecompositionCoefficients f = d.interpolate(
                Eigen::Vector3d(finite("alpha_deg", alpha_deg) * kDegToRad, finite("speed_m_s", speed_m_s),
                                finite("altitude_m", altitude_m)),
                &clamped);
            return py::make_tuple(Eigen::MatrixXd(f), clamped);
          },
          py::arg("alpha_deg"), py::arg("speed_m_s"), py::arg("altitude_m"),
          "Trilinear interpolation of f at z: (f (5, 3), clamped).")
      .def(
          "write_csv", [](const FunctionDecomposition& d, const std::string& path) { write_decomposition_csv(d, path); },
          py::arg("path"), "One CSV line per grid point and row (atomic).")
      .def("to_dict", [](const FunctionDecomposition& d) { return json_to_dict(d.to_json()); })
      .def("__repr__", [](const FunctionDecomposition& d) {
        return fmt::format("<aerolpv.FunctionDecomposition {} x {} x {} points, gamma {}>", d.alpha_rad.size(),
                           d.speed_m_s.size(), d.altitude_m.size(), d.gamma);
      });
  {
    py::tuple names(6);
    for (int i = 0; i < 6; ++i) names[static_cast<size_t>(i)] = py::str(std::string(to_string(static_cast<LpStatus>(i))));
    m.attr("LP_STATUS_NAMES") = names;
  }

  py::class_<FunctionDecompositionSummary>(m, "FunctionDecompositionSummary",
                                           "What the decomposition did. str() brief, repr() full report.")
      .def_property_readonly("ok", &FunctionDecompositionSummary::ok)
      .def_readonly("message", &FunctionDecompositionSummary::message)
      .def_property_readonly("method", [](const FunctionDecompositionSummary& s) { return std::string(to_string(s.method)); })
      .def_readonly("gamma", &FunctionDecompositionSummary::gamma)
      .def_readonly("points", &FunctionDecompositionSummary::points)
      .def_readonly("lps", &FunctionDecompositionSummary::lps)
      .def_readonly("degenerate_points", &FunctionDecompositionSummary::degenerate_points)
      .def_readonly("held_component_points", &FunctionDecompositionSummary::held_component_points)
      .def_property_readonly("max_eps", [](const FunctionDecompositionSummary& s) { return Eigen::VectorXd(s.max_eps); })
      .def_property_readonly("max_equality_residual", [](const FunctionDecompositionSummary& s) { return Eigen::VectorXd(s.max_equality_residual); })
      .def_readonly("max_relative_equality_residual", &FunctionDecompositionSummary::max_relative_equality_residual)
      .def_readonly("setup_time_s", &FunctionDecompositionSummary::setup_time_s)
      .def_readonly("solve_time_s", &FunctionDecompositionSummary::solve_time_s)
      .def("brief_report", &FunctionDecompositionSummary::BriefReport)
      .def("full_report", &FunctionDecompositionSummary::FullReport)
      .def("to_dict", [](const FunctionDecompositionSummary& s) { return json_to_dict(s.to_json()); })
      .def("__str__", &FunctionDecompositionSummary::BriefReport)
      .def("__repr__", &FunctionDecompositionSummary::FullReport);

  auto z_of = [](double alpha_deg, double speed_m_s, double altitude_m) {
    return Eigen::Vector3d(finite("alpha_deg", alpha_deg) * kDegToRad, finite("speed_m_s", speed_m_s),
                           finite("altitude_m", altitude_m));
  };
  py::class_<FunctionSubstitutionModel, DynamicModel, std::shared_ptr<FunctionSubstitutionModel>>(
      m, "FunctionSubstitutionModel",
      "The Function Substitution quasi-LPV model ('function', eqs. 8-13, 33) about one trim\n"
      "point, qlpv/function_substitution_model.h.")
      .def(
          "matrices",
          [z_of](const FunctionSubstitutionModel& f, double alpha_deg, double speed_m_s, double altitude_m) {
            const auto mm = f.matrices(z_of(alpha_deg, speed_m_s, altitude_m));
            return py::make_tuple(Eigen::MatrixXd(mm.a), Eigen::MatrixXd(mm.b), mm.clamped);
          },
          py::arg("alpha_deg"), py::arg("speed_m_s"), py::arg("altitude_m"),
          "(A (5, 5), B (5, 3), clamped) of eta' = A eta + B eta_u at z, SI.")
      .def(
          "nonlinear_part",
          [z_of](const FunctionSubstitutionModel& f, double alpha_deg, double speed_m_s, double altitude_m) {
            return Eigen::VectorXd(f.nonlinear_part(z_of(alpha_deg, speed_m_s, altitude_m)));
          },
          py::arg("alpha_deg"), py::arg("speed_m_s"), py::arg("altitude_m"), "The exact F(eta_z) at z (eq. 12), (5,).")
      .def(
          "nonlinear_part_jacobian",
          [z_of](const FunctionSubstitutionModel& f, double alpha_deg, double speed_m_s, double altitude_m) {
            return Eigen::MatrixXd(f.nonlinear_part_jacobian(z_of(alpha_deg, speed_m_s, altitude_m)));
          },
          py::arg("alpha_deg"), py::arg("speed_m_s"), py::arg("altitude_m"), "dF/dz at z by AD, (5, 3), SI.")
      .def_property_readonly("trim", &FunctionSubstitutionModel::trim)
      .def_property_readonly("x_eq", [](const FunctionSubstitutionModel& f) { return Eigen::VectorXd(f.x_eq()); })
      .def_property_readonly("u_eq", [](const FunctionSubstitutionModel& f) { return Eigen::VectorXd(f.u_eq()); })
      .def_property_readonly("z_eq", [](const FunctionSubstitutionModel& f) { return Eigen::VectorXd(f.z_eq()); })
      .def_property_readonly("decomposition", &FunctionSubstitutionModel::decomposition,
                             py::return_value_policy::reference_internal)
      .def_property_readonly("summary", &FunctionSubstitutionModel::summary);

  // ------------------------------------------------------------ builders
  m.def(
      "jacobian_model",
      [](const AircraftHandle& a, py::handle aero, const std::string& policy, const std::string& criterion) -> ModelPtr {
        JacobianModelOptions o;
        o.retrim.policy = parse_trim_failure_policy(policy);
        o.retrim.criterion = parse_trim_failure_criterion(criterion);
        return std::make_shared<JacobianModel>(a.ptr, to_aero(aero), o);
      },
      py::arg("aircraft"), py::arg("aero") = "reduced", py::arg("trim_failure_policy") = "continue",
      py::arg("trim_failure_criterion") = "unacceptable",
      "The re-trimming Jacobian quasi-LPV model (builder 1). trim_failure_policy: 'continue'\n"
      "(use unacceptable trims and count them) or 'stop'; trim_failure_criterion:\n"
      "'unacceptable' or 'unconverged'.");
  m.def(
      "state_transformation_model",
      [](const AircraftHandle& a, py::handle aero, const std::string& policy, const std::string& criterion) -> ModelPtr {
        StateTransformationOptions o;
        o.retrim.policy = parse_trim_failure_policy(policy);
        o.retrim.criterion = parse_trim_failure_criterion(criterion);
        return std::make_shared<StateTransformationModel>(a.ptr, to_aero(aero), o);
      },
      py::arg("aircraft"), py::arg("aero") = "reduced", py::arg("trim_failure_policy") = "continue",
      py::arg("trim_failure_criterion") = "unacceptable",
      "The State Transformation quasi-LPV model (builder 2); options as jacobian_model.");
  m.def(
      "function_substitution_model",
      [](const AircraftHandle& a, py::handle aero, std::optional<double> trim_alpha_deg, double trim_speed_m_s,
         double trim_altitude_m, double gamma, const std::string& method, double lambda_, py::handle alpha_deg,
         py::handle speed_m_s, py::handle altitude_m, bool insert_trim_point, py::handle scales,
         double degenerate_tol, bool normalize) -> ModelPtr {
        FunctionSubstitutionOptions o;
        o.trim_speed_m_s = trim_speed_m_s;
        o.trim_altitude_m = trim_altitude_m;
        if (trim_alpha_deg) {
          o.trim_alpha_rad = finite("trim_alpha_deg", *trim_alpha_deg) * kDegToRad;
        } else if (!a.get().effectors.stabilizer) {
          // No stabilizer: the level trim at (V, h) is the equilibrium.
          const TrimResult level =
              trim_level_start(a.get(), to_aero(aero), o.trim_alpha_rad, trim_speed_m_s, trim_altitude_m);
          if (level.converged) o.trim_alpha_rad = level.state.alpha_rad;
        }
        FunctionDecompositionOptions& d = o.decomposition;
        d.gamma = gamma;
        d.method = parse_decomposition_method(method);
        d.lambda = lambda_;
        if (!alpha_deg.is_none()) d.alpha_rad = alpha_axis_rad(alpha_deg, "alpha_deg");
        if (!speed_m_s.is_none()) d.speed_m_s = to_axis(speed_m_s, "speed_m_s");
        if (!altitude_m.is_none()) d.altitude_m = to_axis(altitude_m, "altitude_m");
        d.insert_trim_point = insert_trim_point;
        if (!scales.is_none()) d.scales = to_vector(scales, "scales", 3);
        d.degenerate_tol = degenerate_tol;
        d.normalize = normalize;
        o.Validate();
        const AeroOptions opt = to_aero(aero);
        py::gil_scoped_release release;
        return std::make_shared<FunctionSubstitutionModel>(a.ptr, opt, o);
      },
      py::arg("aircraft"), py::arg("aero") = "reduced", py::arg("trim_alpha_deg") = py::none(),
      py::arg("trim_speed_m_s") = PaperPoint::kSpeed_m_s, py::arg("trim_altitude_m") = PaperPoint::kAltitude_m, py::arg("gamma") = 0.1,
      py::arg("method") = "per-point", py::arg("lambda_") = 1e-3, py::arg("alpha_deg") = py::none(),
      py::arg("speed_m_s") = py::none(), py::arg("altitude_m") = py::none(),
      py::arg("insert_trim_point") = true, py::arg("scales") = py::none(), py::arg("degenerate_tol") = 1e-12,
      py::arg("normalize") = true,
      "The Function Substitution quasi-LPV model (builder 3): trims at the trim point (deg,\n"
      "trim_alpha_deg None: 2.29, or for an aircraft without a stabilizer the level trim's\n"
      "alpha at trim_speed_m_s and trim_altitude_m;\n"
      "m/s, m), decomposes F over the grid alpha_deg x speed_m_s x altitude_m (defaults:\n"
      "alpha -5:2.5:20 deg, V 120:20:300 m/s, h 3000:1000:12000 m, with the trim point\n"
      "inserted) by LPs with band gamma; method 'per-point' (the paper) or 'global' (one\n"
      "LP per row with smoothness weight lambda_); scales: typical sizes of eta_z [rad, m/s,\n"
      "m]; normalize: solve the LPs in eta_i / scales_i (every column in the units of F;\n"
      "False: the paper's raw statement). Raises InputError if the trim point does not trim acceptably or an LP fails.");

  m.def(
      "make_model",
      [](const std::string& name, std::optional<AircraftHandle> aircraft, py::handle aero, py::handle options,
         py::kwargs overrides) -> ModelPtr {
        const AircraftHandle ac = aircraft ? *aircraft
                                           : py::module_::import("aerolpv").attr("default_aircraft")().cast<AircraftHandle>();
        const ModelFactoryOptions o = model_options_from(options, overrides, {});
        const AeroOptions opt = to_aero(aero);
        std::unique_ptr<DynamicModel> model;
        {
          py::gil_scoped_release release;
          model = make_model(name, ac.ptr, opt, o);
        }
        return ModelPtr(std::move(model));
      },
      py::arg("name"), py::arg("aircraft") = py::none(), py::arg("aero") = "reduced", py::arg("options") = py::none(),
      "Any simulatable model by name (qlpv/model_factory.h): 'nonlinear', 'qlpv-form',\n"
      "'jacobian', 'jacobian-grid', 'state', 'function'. options: a ModelFactoryOptions (or a\n"
      "dict of its fields; default ModelFactoryOptions(), the paper's trim point); keyword\n"
      "arguments set single fields on top: make_model('function', ac, gamma=0.2,\n"
      "function_grid=dict(speed_m_s=[190, 210])). An unknown field raises TypeError listing\n"
      "the fields; a bad value InputError naming it.");
}

}  // namespace aerolpv::python

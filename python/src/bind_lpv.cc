// SPDX-License-Identifier: Apache-2.0
// LTI systems (lti/), the SDP layer's summary (sdp/), and gridded LPV
// analysis, synthesis and simulation (lpv/). Matrices are numpy arrays;
// signals, states and parameters are named as in the C++.

#include <fmt/format.h>
#include <pybind11/functional.h>

#include "aerolpv/lpv/basis.h"
#include "aerolpv/lpv/gridded_lpv_system.h"
#include "aerolpv/lpv/lpv_from_export.h"
#include "aerolpv/lpv/lpv_norm.h"
#include "aerolpv/lpv/lpv_simulation.h"
#include "aerolpv/lpv/lpv_synthesis.h"
#include "aerolpv/lpv/lpv_system_file.h"
#include "aerolpv/lpv/synthesis_problem.h"
#include "aerolpv/lti/hinf_norm.h"
#include "aerolpv/lti/state_space.h"
#include "aerolpv/sdp/sdp_solver.h"
#include "bind_common.h"
#include "bind_options.h"

namespace aerolpv::python {

namespace {

void bind_lti(py::module_& m) {
  using lti::StateSpace;
  py::class_<StateSpace>(m, "StateSpace",
                         "Continuous-time LTI system x' = A x + B u, y = C x + D u with named states, "
                         "inputs and outputs (lti/state_space.h).")
      .def(py::init([](const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C,
                       const Eigen::MatrixXd& D, std::vector<std::string> states,
                       std::vector<std::string> inputs, std::vector<std::string> outputs) {
             return lti::make_state_space(A, B, C, D, std::move(states), std::move(inputs), std::move(outputs));
           }),
           py::arg("A"), py::arg("B"), py::arg("C"), py::arg("D"), py::arg("state_names") = std::vector<std::string>{},
           py::arg("input_names") = std::vector<std::string>{}, py::arg("output_names") = std::vector<std::string>{})
      .def_readonly("A", &StateSpace::A)
      .def_readonly("B", &StateSpace::B)
      .def_readonly("C", &StateSpace::C)
      .def_readonly("D", &StateSpace::D)
      .def_readonly("state_names", &StateSpace::state_names)
      .def_readonly("input_names", &StateSpace::input_names)
      .def_readonly("output_names", &StateSpace::output_names)
      .def("__repr__", [](const StateSpace& s) {
        return fmt::format("<StateSpace {} states, inputs {}, outputs {}>", s.num_states(),
                           fmt::join(s.input_names, ","), fmt::join(s.output_names, ","));
      });
  m.def("static_gain", &lti::static_gain, py::arg("D"), py::arg("input_names") = std::vector<std::string>{},
        py::arg("output_names") = std::vector<std::string>{});
  m.def("transfer_function", &lti::transfer_function, py::arg("num"), py::arg("den"), py::arg("input_name"),
        py::arg("output_name"), py::arg("state_prefix") = "",
        "Proper SISO num(s)/den(s), descending powers (MATLAB's tf order).");
  m.def("first_order", &lti::first_order, py::arg("b1"), py::arg("b0"), py::arg("a0"), py::arg("input_name"),
        py::arg("output_name"), "(b1 s + b0)/(s + a0).");
  m.def("second_order", &lti::second_order, py::arg("b2"), py::arg("b1"), py::arg("b0"), py::arg("a1"),
        py::arg("a0"), py::arg("input_name"), py::arg("output_name"),
        "(b2 s^2 + b1 s + b0)/(s^2 + a1 s + a0).");
  m.def("connect", [](const std::vector<StateSpace>& blocks,
                      const std::vector<std::tuple<std::string, std::vector<std::pair<std::string, double>>>>& sums,
                      const std::vector<std::string>& inputs, const std::vector<std::string>& outputs) {
    std::vector<lti::Summation> s;
    for (const auto& [out, terms] : sums) s.push_back({out, terms});
    return lti::connect(blocks, s, inputs, outputs);
  }, py::arg("blocks"), py::arg("sums"), py::arg("inputs"), py::arg("outputs"),
     "MATLAB-connect-style interconnection of LTI blocks by signal name.");
  m.def("series", py::overload_cast<const StateSpace&, const StateSpace&>(&lti::series), py::arg("first"),
        py::arg("second"));
  m.def("parallel", py::overload_cast<const StateSpace&, const StateSpace&>(&lti::parallel));
  m.def("append", py::overload_cast<const StateSpace&, const StateSpace&>(&lti::append));
  m.def("feedback", py::overload_cast<const StateSpace&, const StateSpace&, double>(&lti::feedback),
        py::arg("plant"), py::arg("controller"), py::arg("sign") = -1.0);
  py::class_<lti::HinfNormResult>(m, "HinfNormResult", "H-infinity norm, its peak frequency and whether the system is stable.")
      .def_readonly("norm", &lti::HinfNormResult::norm)
      .def_readonly("peak_frequency_rad_s", &lti::HinfNormResult::peak_frequency_rad_s)
      .def_readonly("stable", &lti::HinfNormResult::stable)
      .def_readonly("iterations", &lti::HinfNormResult::iterations);
  m.def("hinf_norm", [](const StateSpace& s) { return lti::hinf_norm(s); }, py::arg("sys"),
        "H-infinity norm by the Bruinsma-Steinbuch iteration (+inf when unstable).");
  m.def("poles", [](const StateSpace& s) {
    py::list out;
    for (const auto& p : lti::poles(s)) {
      out.append(py::make_tuple(p.value, p.damping, p.natural_frequency_rad_s));
    }
    return out;
  }, "List of (pole, damping, natural frequency rad/s).");
}

void bind_sdp_summary(py::module_& m) {
  py::class_<sdp::SdpSummary>(m, "SdpSummary", "What the SDP solver returned, checked by eigenvalues.")
      .def_property_readonly("status", [](const sdp::SdpSummary& s) { return std::string(to_string(s.status)); })
      .def_readonly("message", &sdp::SdpSummary::message)
      .def_readonly("primal_objective", &sdp::SdpSummary::primal_objective)
      .def_readonly("iterations", &sdp::SdpSummary::iterations)
      .def_readonly("solve_time_s", &sdp::SdpSummary::solve_time_s)
      .def_readonly("verified", &sdp::SdpSummary::verified)
      .def_readonly("worst_max_eigenvalue", &sdp::SdpSummary::worst_max_eigenvalue)
      .def("brief_report", &sdp::SdpSummary::BriefReport)
      .def("full_report", &sdp::SdpSummary::FullReport);
}

void bind_lpv_system(py::module_& m) {
  using lpv::GriddedLpvSystem;
  using lpv::SchedulingParameter;
  py::class_<SchedulingParameter>(m, "SchedulingParameter", "A scheduling parameter: grid, unit and rate bounds.")
      .def(py::init([](std::string name, std::vector<double> grid, std::string unit, double rmin, double rmax) {
             return SchedulingParameter{std::move(name), std::move(unit), std::move(grid), rmin, rmax};
           }),
           py::arg("name"), py::arg("grid"), py::arg("unit") = "",
           py::arg("rate_min") = -std::numeric_limits<double>::infinity(),
           py::arg("rate_max") = std::numeric_limits<double>::infinity())
      .def_readonly("name", &SchedulingParameter::name)
      .def_readonly("unit", &SchedulingParameter::unit)
      .def_readonly("grid", &SchedulingParameter::grid)
      .def_readonly("rate_min", &SchedulingParameter::rate_min)
      .def_readonly("rate_max", &SchedulingParameter::rate_max);
  py::class_<GriddedLpvSystem>(m, "GriddedLpvSystem",
                               "Gridded LPV system: named parameters with rate bounds, an optional mask, "
                               "and a StateSpace at every node (first parameter fastest).")
      .def(py::init<std::vector<SchedulingParameter>, std::vector<lti::StateSpace>, std::vector<bool>>(),
           py::arg("parameters"), py::arg("nodes"), py::arg("mask") = std::vector<bool>{})
      .def_static("from_function", &GriddedLpvSystem::from_function, py::arg("parameters"), py::arg("at"),
                  py::arg("mask") = std::vector<bool>{},
                  "Evaluates at(point) -> StateSpace at every node.")
      .def_property_readonly("parameters", &GriddedLpvSystem::parameters)
      .def_property_readonly("num_nodes", &GriddedLpvSystem::num_nodes)
      .def_property_readonly("num_states", &GriddedLpvSystem::num_states)
      .def_property_readonly("input_names", &GriddedLpvSystem::input_names)
      .def_property_readonly("output_names", &GriddedLpvSystem::output_names)
      .def("node", &GriddedLpvSystem::node, py::arg("k"))
      .def("node_point", &GriddedLpvSystem::node_point, py::arg("k"))
      .def("active", &GriddedLpvSystem::active, py::arg("k"))
      .def("with_rate_bounds", &GriddedLpvSystem::with_rate_bounds, py::arg("parameter"), py::arg("rate_min"),
           py::arg("rate_max"));
  m.def("lpv_system_from_export", &lpv::lpv_system_from_export, py::arg("export"),
        py::arg("rate_bounds") = lpv::kUnboundedRates,
        "An LpvExport as a GriddedLpvSystem in deviation variables (outputs = the five states), "
        "parameters alpha (rad), speed (m/s), altitude (m), mask honoured; rate_bounds = "
        "[(min, max)] for alpha rad/s, speed m/s^2, altitude m/s.");
  m.def("read_lpv_system", [](const std::string& path, const lpv::ExportRateBounds& rates) {
    return lpv::read_lpv_system(path, rates);
  }, py::arg("path"), py::arg("rate_bounds") = lpv::kUnboundedRates,
        "Reads an aerolpv export (.mat or .json) as a GriddedLpvSystem.");
  m.def("lpv_connect", [](const std::vector<py::object>& blocks, const std::vector<std::tuple<std::string,
                              std::vector<std::pair<std::string, double>>>>& sums,
                          const std::vector<std::string>& inputs, const std::vector<std::string>& outputs) {
    std::vector<lpv::LpvBlock> bl;
    for (const auto& b : blocks) {
      if (py::isinstance<GriddedLpvSystem>(b)) {
        bl.emplace_back(b.cast<const GriddedLpvSystem&>());
      } else {
        bl.emplace_back(b.cast<const lti::StateSpace&>());
      }
    }
    std::vector<lti::Summation> s;
    for (const auto& [out, terms] : sums) s.push_back({out, terms});
    return lpv::connect(bl, s, inputs, outputs);
  }, py::arg("blocks"), py::arg("sums"), py::arg("inputs"), py::arg("outputs"),
     "Connect LTI and LPV blocks by signal name; sums are (output, [(signal, gain), ...]).");
}

void bind_basis(py::module_& m) {
  py::class_<lpv::BasisFunction>(m, "BasisFunction", "One basis function f(rho) of a parameter-dependent matrix, with its gradient.").def_readonly("name", &lpv::BasisFunction::name);
  m.def("constant_basis", &lpv::constant_basis, py::arg("num_parameters"));
  m.def("parameter_basis", &lpv::parameter_basis, py::arg("parameter"), py::arg("num_parameters"), py::arg("name"));
  m.def("polynomial_basis", &lpv::polynomial_basis, py::arg("system"), py::arg("parameter"), py::arg("degree"));
  m.def("custom_basis", &lpv::custom_basis, py::arg("name"), py::arg("value"), py::arg("gradient"),
        "A basis function from callables value(rho) -> float and gradient(rho) -> array.");
}

void bind_analysis_synthesis(py::module_& m) {
  bind_options<sdp::SdpOptions>(m, "SdpOptions", "Options of the SDP solver (interior_point, the default, or dsdp) and of its independent LMI check.");
  bind_options<lpv::LpvNormOptions>(m, "LpvNormOptions", "Options of lpv_norm: the basis of P(rho), the strictness, the SDP.")
      .def_readwrite("basis", &lpv::LpvNormOptions::basis, "basis functions of P(rho); empty: constant P");
  py::class_<lpv::LpvNormResult>(m, "LpvNormResult", "LPV induced-L2 bounds: certified upper bound, nodal lower bound, SDP summary.")
      .def_property_readonly("status", [](const lpv::LpvNormResult& r) { return std::string(to_string(r.status)); })
      .def_readonly("upper_bound", &lpv::LpvNormResult::upper_bound)
      .def_readonly("lower_bound", &lpv::LpvNormResult::lower_bound)
      .def_readonly("rate_bounded", &lpv::LpvNormResult::rate_bounded)
      .def_readonly("message", &lpv::LpvNormResult::message)
      .def_readonly("sdp", &lpv::LpvNormResult::sdp)
      .def("ok", &lpv::LpvNormResult::ok)
      .def("full_report", &lpv::LpvNormResult::FullReport)
      .def("to_dict", [](const lpv::LpvNormResult& r) { return json_to_py(r.to_json()); },
           "The report as a dict (what `aerolpv lpv-norm --json` prints; null for an infinite bound).");
  m.def("lpv_norm", &lpv::lpv_norm, py::arg("system"), py::arg("options") = lpv::LpvNormOptions{},
        "Induced-L2 bounds of a gridded LPV system (LPVTools' lpvnorm), certified by eigenvalues.");

  py::class_<lpv::SynthesisChannels>(m, "SynthesisChannels", "Names of the plant's disturbances, controls, errors and measurements.")
      .def(py::init([](std::vector<std::string> d, std::vector<std::string> u, std::vector<std::string> e,
                       std::vector<std::string> y) { return lpv::SynthesisChannels{d, u, e, y}; }),
           py::arg("disturbances"), py::arg("controls"), py::arg("errors"),
           py::arg("measurements") = std::vector<std::string>{});
  bind_options<lpv::SynthesisOptions>(m, "SynthesisOptions",
                                      "Options of the LPV syntheses: bases, back-off, Lyapunov bound, strictness, SDP.")
      .def_readwrite("x_basis", &lpv::SynthesisOptions::x_basis, "basis functions of X(rho); empty: constant")
      .def_readwrite("y_basis", &lpv::SynthesisOptions::y_basis, "basis functions of Y(rho) (output feedback)");
  py::class_<lpv::SynthesisResult>(m, "SynthesisResult", "An LPV synthesis: status, gamma, the controller and its verification.")
      .def_property_readonly("status", [](const lpv::SynthesisResult& r) { return std::string(to_string(r.status)); })
      .def_readonly("gamma", &lpv::SynthesisResult::gamma)
      .def_readonly("gamma_optimal", &lpv::SynthesisResult::gamma_optimal)
      .def_readonly("worst_nodal_norm", &lpv::SynthesisResult::worst_nodal_norm)
      .def_readonly("controller", &lpv::SynthesisResult::controller)
      .def_readonly("controller_depends_on_rate", &lpv::SynthesisResult::controller_depends_on_rate)
      .def_readonly("message", &lpv::SynthesisResult::message)
      .def("ok", &lpv::SynthesisResult::ok)
      .def("full_report", &lpv::SynthesisResult::FullReport)
      .def("to_dict", [](const lpv::SynthesisResult& r) { return json_to_py(r.to_json()); },
           "The report as a dict (what `aerolpv lpv-synthesize --json` prints).");
  py::class_<lpv::SynthesisProblem>(m, "SynthesisProblem",
                                    "A synthesis problem read from JSON (docs/lpv.md): the weighted plant, channels, bases, options.")
      .def_readonly("name", &lpv::SynthesisProblem::name)
      .def_readonly("plant", &lpv::SynthesisProblem::plant)
      .def_readonly("channels", &lpv::SynthesisProblem::channels)
      .def_property_readonly("controller", [](const lpv::SynthesisProblem& p) { return std::string(to_string(p.controller)); })
      .def_readonly("x_basis", &lpv::SynthesisProblem::x_basis)
      .def_readonly("y_basis", &lpv::SynthesisProblem::y_basis)
      .def_readwrite("options", &lpv::SynthesisProblem::options);
  m.def("read_synthesis_problem", [](const std::string& path) { return lpv::read_synthesis_problem(path); },
        py::arg("path"), "Reads a JSON synthesis problem (the file `aerolpv lpv-synthesize` takes).");
  m.def("solve_synthesis_problem", &lpv::solve_synthesis_problem, py::arg("problem"),
        "Runs the synthesis the problem asks for (output or state feedback).");
  m.def("write_lpv_system", [](const lpv::GriddedLpvSystem& s, const std::string& path) { lpv::write_lpv_system(s, path); },
        py::arg("system"), py::arg("path"), "Writes an LPV system file (.json or .mat), atomically.");
  m.def("load_lpv_system", [](const std::string& path) { return lpv::load_lpv_system(path); }, py::arg("path"),
        "Reads an LPV system file or a model export as a GriddedLpvSystem.");
  m.def("parse_basis", &lpv::parse_basis, py::arg("texts"), py::arg("system"),
        "Basis functions from text: '1', 'rho', 'rho^2', 'cos(rho)', 'alpha*speed'.");
  m.def("synthesize_output_feedback", &lpv::synthesize_output_feedback, py::arg("plant"), py::arg("channels"),
        py::arg("options") = lpv::SynthesisOptions{}, "LPVTools' lpvsyn: full-order output feedback.");
  m.def("synthesize_state_feedback", &lpv::synthesize_state_feedback, py::arg("plant"), py::arg("channels"),
        py::arg("options") = lpv::SynthesisOptions{}, "LPVTools' lpvsfsyn: u = K(rho) x.");
  m.def("close_loop", &lpv::close_loop, py::arg("plant"), py::arg("controller"), py::arg("channels"),
        py::arg("rate") = Eigen::VectorXd());

  py::class_<lpv::LpvSimulationResult>(m, "LpvSimulationResult", "Time histories of an LPV simulation and the counted grid and rate violations.")
      .def_property_readonly("status", [](const lpv::LpvSimulationResult& r) { return std::string(to_string(r.status)); })
      .def_readonly("message", &lpv::LpvSimulationResult::message)
      .def_readonly("time_s", &lpv::LpvSimulationResult::time_s)
      .def_readonly("states", &lpv::LpvSimulationResult::states)
      .def_readonly("outputs", &lpv::LpvSimulationResult::outputs)
      .def_readonly("parameters", &lpv::LpvSimulationResult::parameters)
      .def_readonly("samples_outside_grid", &lpv::LpvSimulationResult::samples_outside_grid)
      .def_readonly("samples_rate_violation", &lpv::LpvSimulationResult::samples_rate_violation);
  m.def("simulate_lpv", [](const lpv::GriddedLpvSystem& sys, std::function<Eigen::VectorXd(double)> rho,
                           std::function<Eigen::VectorXd(double)> rho_dot,
                           std::function<Eigen::VectorXd(double)> u, const Eigen::VectorXd& x0, double duration_s,
                           double output_step_s) {
    lpv::LpvSimulationOptions o;
    o.duration_s = duration_s;
    o.output_step_s = output_step_s;
    return lpv::simulate_lpv(sys, {std::move(rho), std::move(rho_dot)}, u, x0, o);
  }, py::arg("system"), py::arg("rho"), py::arg("rho_dot"), py::arg("u"), py::arg("x0"),
     py::arg("duration_s") = 10.0, py::arg("output_step_s") = 0.01,
     "LPVTools' lpvlsim: rho(t), rho_dot(t), u(t) are callables returning arrays.");
}

}  // namespace

void bind_lpv(py::module_& m) {
  bind_lti(m);
  bind_sdp_summary(m);
  bind_lpv_system(m);
  bind_basis(m);
  bind_analysis_synthesis(m);
}

}  // namespace aerolpv::python

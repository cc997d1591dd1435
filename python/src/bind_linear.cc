// SPDX-License-Identifier: Apache-2.0
// Linearisation (linear/linearize.h) and modes (linear/modes.h).

#include <complex>
#include <optional>

#include <fmt/format.h>
#include <pybind11/complex.h>

#include "aerolpv/core/units.h"
#include "aerolpv/linear/linearize.h"
#include "aerolpv/atmosphere/isa.h"
#include "aerolpv/linear/modes.h"
#include "aerolpv/linear/stability_derivatives.h"
#include "aerolpv/trim/trim_request.h"
#include "bind_aircraft.h"

namespace aerolpv::python {

namespace {

using units::kDegToRad;

py::tuple name_tuple(const auto& arr) {
  py::tuple t(arr.size());
  for (std::size_t i = 0; i < arr.size(); ++i) t[i] = py::str(std::string(arr[i]));
  return t;
}

/// A TrimRequest from the keyword arguments shared by linearize_at_trim and
/// stability_derivatives (degrees at this boundary; speed_m_s or mach).
TrimRequest make_request(const std::string& mode, std::optional<double> alpha_deg, std::optional<double> speed_m_s,
                         std::optional<double> mach, double altitude_m, double gamma_deg,
                         const std::string& fixed, double fixed_value_deg) {
  TrimRequest req;
  req.mode = parse_trim_mode(mode);
  if (req.mode == TrimMode::kPullUp) {
    throw InputError(fmt::format("mode '{}' is not allowed here (allowed: paper, conventional, climb, at-alpha)", mode));
  }
  if (req.mode == TrimMode::kPaper || req.mode == TrimMode::kAtAlpha) {
    if (!alpha_deg) throw InputError(fmt::format("trim mode '{}' needs alpha_deg", mode));
    req.alpha_rad = finite("alpha_deg", *alpha_deg) * kDegToRad;
  }
  if (speed_m_s.has_value() == mach.has_value()) {
    throw InputError("give exactly one of speed_m_s and mach");
  }
  req.altitude_m = finite("altitude_m", altitude_m);
  req.speed_m_s = speed_m_s ? *speed_m_s : finite("mach", *mach) * isa(req.altitude_m).speed_of_sound_m_s;
  req.gamma_rad = finite("gamma_deg", gamma_deg) * kDegToRad;
  req.fixed = parse_fixed_effector(fixed);
  req.fixed_value_rad = finite("fixed_value_deg", fixed_value_deg) * kDegToRad;
  return req;
}

}  // namespace

void bind_linear(py::module_& m) {
  py::class_<ModeInfo>(m, "ModeInfo",
                       "One identified longitudinal mode (linear/modes.h). Quantities that do "
                       "not apply are NaN.")
      .def_property_readonly("kind", [](const ModeInfo& i) { return std::string(to_string(i.kind)); },
                             "'short_period', 'phugoid' or 'height'.")
      .def_readonly("found", &ModeInfo::found)
      .def_readonly("oscillatory", &ModeInfo::oscillatory, "A complex pair (False: real root(s)).")
      .def_property_readonly("eigenvalues",
                             [](const ModeInfo& i) {
                               py::array_t<std::complex<double>> out(static_cast<py::ssize_t>(i.eigenvalues.size()));
                               for (std::size_t k = 0; k < i.eigenvalues.size(); ++k) {
                                 out.mutable_at(static_cast<py::ssize_t>(k)) = i.eigenvalues[k];
                               }
                               return out;
                             },
                             "Eigenvalue(s), 1/s (complex array).")
      .def_readonly("indices", &ModeInfo::indices, "Positions in ModalAnalysis.eigenvalues.")
      .def_readonly("natural_frequency_rad_s", &ModeInfo::natural_frequency_rad_s)
      .def_readonly("damping_ratio", &ModeInfo::damping_ratio)
      .def_readonly("period_s", &ModeInfo::period_s)
      .def_readonly("time_constant_s", &ModeInfo::time_constant_s)
      .def_readonly("time_to_half_s", &ModeInfo::time_to_half_s)
      .def_readonly("time_to_double_s", &ModeInfo::time_to_double_s)
      .def_property_readonly("participation", [](const ModeInfo& i) { return Eigen::VectorXd(i.participation); },
                             "Participation of each state (StateIndex order), sums to one.")
      .def_readonly("note", &ModeInfo::note)
      .def("describe", &ModeInfo::describe)
      .def("to_dict", [](const ModeInfo& i) { return json_to_dict(i.to_json()); })
      .def("__str__", &ModeInfo::describe)
      .def("__repr__", [](const ModeInfo& i) { return "<ModeInfo " + i.describe() + ">"; });

  py::class_<ModalAnalysis>(m, "ModalAnalysis",
                            "Eigenvalues, participation factors and the three identified modes "
                            "of A (linear/modes.h). str() brief, repr() full report.")
      .def_property_readonly("eigenvalues", [](const ModalAnalysis& a) {
        return Eigen::VectorXcd(a.eigenvalues);
      }, "Sorted by decreasing |lambda|, 1/s (complex, shape (5,)).")
      .def_property_readonly("eigenvectors", [](const ModalAnalysis& a) {
        return Eigen::MatrixXcd(a.eigenvectors);
      }, "Right eigenvectors as columns (unit norm), shape (5, 5).")
      .def_property_readonly("participation", [](const ModalAnalysis& a) {
        return Eigen::MatrixXd(a.participation);
      }, "participation[i, k]: state i in eigenvalue k; columns sum to 1.")
      .def_readonly("participation_from_left_eigenvectors",
                    &ModalAnalysis::participation_from_left_eigenvectors)
      .def_readonly("short_period", &ModalAnalysis::short_period)
      .def_readonly("phugoid", &ModalAnalysis::phugoid)
      .def_readonly("height", &ModalAnalysis::height)
      .def_readonly("message", &ModalAnalysis::message)
      .def("brief_report", &ModalAnalysis::BriefReport)
      .def("full_report", &ModalAnalysis::FullReport)
      .def("to_dict", [](const ModalAnalysis& a) { return json_to_dict(a.to_json()); })
      .def("__str__", &ModalAnalysis::BriefReport)
      .def("__repr__", &ModalAnalysis::FullReport);

  m.def(
      "analyze_modes",
      [](py::handle a) { return analyze_modes(StateMatrix(to_matrix(a, "A", kNumStates, kNumStates))); },
      py::arg("A"),
      "Eigenvalues, participation factors and the short-period, phugoid and height modes of\n"
      "a 5x5 state matrix A (SI, StateIndex order). Raises InputError for a wrong shape or a\n"
      "non-finite entry.");

  py::class_<LinearModel>(
      m, "LinearModel",
      "A linear(ised) model dx' = A dx + B du + xdot0 about (x0, u0), SI, StateIndex /\n"
      "InputIndex order (linear/linearize.h). xdot0 is zero at an equilibrium.\n"
      "str() is a one-line summary, repr() the full report.")
      .def_property_readonly("A", [](const LinearModel& l) { return Eigen::MatrixXd(l.a); }, "df/dx, shape (5, 5).")
      .def_property_readonly("B", [](const LinearModel& l) { return Eigen::MatrixXd(l.b); }, "df/du, shape (5, 3).")
      .def_property_readonly("x0", [](const LinearModel& l) { return Eigen::VectorXd(l.x0); }, "Operating state, SI.")
      .def_property_readonly("u0", [](const LinearModel& l) { return Eigen::VectorXd(l.u0); }, "Operating input, SI.")
      .def_property_readonly("xdot0", [](const LinearModel& l) { return Eigen::VectorXd(l.xdot0); },
                             "f(x0, u0): the affine term (zero at an equilibrium).")
      .def_readonly("trim", &LinearModel::trim, "The TrimResult (linearize_at_trim only), else None.")
      .def_readonly("clamped_lookups", &LinearModel::clamped_lookups)
      .def_property_readonly(
          "on_breakpoints",
          [](const LinearModel& l) {
            py::list out;
            for (const BreakpointHit& h : l.on_breakpoints) out.append(py::make_tuple(h.table, h.axis, h.value));
            return out;
          },
          "(table, axis, value) of every table argument on a breakpoint where the derivative has a\n"
          "kink: A and B there hold the one-sided slope (empty with no such lookup).")
      .def_property_readonly_static("state_names", [](py::object) { return name_tuple(kStateNames); })
      .def_property_readonly_static("state_units", [](py::object) { return name_tuple(kStateUnits); })
      .def_property_readonly_static("input_names", [](py::object) { return name_tuple(kInputNames); })
      .def_property_readonly_static("input_units", [](py::object) { return name_tuple(kInputUnits); })
      .def(
          "is_equilibrium",
          [](const LinearModel& l, const AircraftHandle& a, double tolerance_g) {
            return l.is_equilibrium(a.get(), tolerance_g);
          },
          py::arg("aircraft"), py::arg("tolerance_g") = 1e-8,
          "True when the scaled trim residual at (x0, u0) is below tolerance_g (g).")
      .def("modes", &LinearModel::modes, "ModalAnalysis of A.")
      .def("full_report", &LinearModel::FullReport)
      .def("to_dict", [](const LinearModel& l) { return json_to_dict(l.to_json()); },
           "The JSON form (A, B, names, units, x0, u0, xdot0, eigenvalues, modes, trim).")
      .def("__str__", [](const LinearModel& l) {
        return fmt::format("LinearModel at alpha {:.4g} deg, V {:.6g} m/s, h {:.6g} m, |xdot0| = {:.3g}",
                           l.x0(StateIndex::kAlpha) * units::kRadToDeg, l.x0(StateIndex::kSpeed),
                           l.x0(StateIndex::kAltitude), l.xdot0.norm());
      })
      .def("__repr__", &LinearModel::FullReport);

  m.def(
      "linearize",
      [](const AircraftHandle& a, py::handle x, py::handle u, py::handle aero) {
        return linearize(a.get(), to_aero(aero), to_state(x, "x"), to_input(u, "u"));
      },
      py::arg("aircraft"), py::arg("x"), py::arg("u"), py::arg("aero") = "reduced",
      "First-order Taylor expansion of the nonlinear model at any (x, u) (SI vectors, trim\n"
      "or not; the affine term is xdot0). Exact A, B by automatic differentiation.");

  m.def(
      "linearize_at_trim",
      [](const AircraftHandle& a, std::optional<double> alpha_deg, std::optional<double> speed_m_s,
         double altitude_m, py::handle aero, std::optional<TrimOptions> options, const std::string& mode,
         std::optional<double> mach, double gamma_deg, const std::string& fixed, double fixed_value_deg) {
        TrimOptions o = options.value_or(TrimOptions{});
        o.Validate();
        const TrimRequest req =
            make_request(mode, alpha_deg, speed_m_s, mach, altitude_m, gamma_deg, fixed, fixed_value_deg);
        return linearize_at_trim(a.get(), to_aero(aero), req, o);
      },
      py::arg("aircraft"), py::arg("alpha_deg") = py::none(), py::arg("speed_m_s") = py::none(),
      py::arg("altitude_m") = 7000.0, py::arg("aero") = "reduced", py::arg("options") = py::none(),
      py::arg("mode") = "paper", py::arg("mach") = py::none(), py::arg("gamma_deg") = 0.0,
      py::arg("fixed") = "elevator", py::arg("fixed_value_deg") = 0.0,
      "Trims and linearises there. mode 'paper' (default; alpha_deg given), 'conventional' or\n"
      "'climb' (gamma_deg; fixed / fixed_value_deg the effector held). Give speed_m_s or mach.\n"
      "A failed trim is not raised: `.trim` says what happened and xdot0 is the residual.");

  m.def(
      "stability_derivatives",
      [](const AircraftHandle& a, const std::string& mode, std::optional<double> alpha_deg,
         std::optional<double> speed_m_s, std::optional<double> mach, double altitude_m, double gamma_deg,
         const std::string& fixed, double fixed_value_deg, py::handle aero, std::optional<TrimOptions> options) {
        TrimOptions o = options.value_or(TrimOptions{});
        o.Validate();
        const TrimRequest req =
            make_request(mode, alpha_deg, speed_m_s, mach, altitude_m, gamma_deg, fixed, fixed_value_deg);
        return json_to_dict(stability_derivatives_at_trim(a.get(), to_aero(aero), req, o).to_json());
      },
      py::arg("aircraft"), py::arg("mode") = "paper", py::arg("alpha_deg") = py::none(),
      py::arg("speed_m_s") = py::none(), py::arg("mach") = py::none(), py::arg("altitude_m") = 7000.0,
      py::arg("gamma_deg") = 0.0, py::arg("fixed") = "elevator", py::arg("fixed_value_deg") = 0.0,
      py::arg("aero") = "reduced", py::arg("options") = py::none(),
      "Trims (mode 'paper', 'conventional' or 'climb'; speed_m_s or mach) and returns the\n"
      "stability and control derivatives as a dict (linear/stability_derivatives.h; the same\n"
      "JSON as `aerolpv derivatives --json`): 'nondimensional' CL, CD, Cm (stability axes, per\n"
      "rad), 'dimensional' body and stability Xu ... Mq (SI), 'four_state' A, B and modes,\n"
      "'point', 'trim'. Build-up terms are switched off through an AeroOptions.");

  m.def(
      "stability_derivatives_at",
      [](const AircraftHandle& a, py::handle x, py::handle u, py::handle aero) {
        return json_to_dict(stability_derivatives(a.get(), to_aero(aero), to_state(x, "x"), to_input(u, "u")).to_json());
      },
      py::arg("aircraft"), py::arg("x"), py::arg("u"), py::arg("aero") = "reduced",
      "The derivatives dict of stability_derivatives at a given (x, u) (SI vectors, q = 0).");
}

}  // namespace aerolpv::python

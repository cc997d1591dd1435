// SPDX-License-Identifier: Apache-2.0
// Trim (trim/trim.h, trim_request.h), the trim functions of the State
// Transformation model (trim/trim_functions.h) and the trim map
// (trim/trim_map.h). Angles are in degrees at this boundary.

#include <atomic>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/trim/trim.h"
#include "aerolpv/trim/trim_functions.h"
#include "aerolpv/trim/trim_map.h"
#include "aerolpv/trim/trim_request.h"
#include "bind_options.h"
#include "bind_aircraft.h"

namespace aerolpv::python {

namespace {

using units::kDegToRad;
using units::kRadToDeg;

TrimOptions options_or_default(const std::optional<TrimOptions>& o) {
  TrimOptions out = o.value_or(TrimOptions{});
  out.Validate();
  return out;
}

/// Builds a (n_alpha, n_speed, n_altitude) array from the map points.
template <class T, class F>
py::array_t<T> map_array(const TrimMapResult& r, F&& value) {
  const auto na = static_cast<py::ssize_t>(r.alpha_rad.size());
  const auto nv = static_cast<py::ssize_t>(r.speed_m_s.size());
  const auto nh = static_cast<py::ssize_t>(r.altitude_m.size());
  py::array_t<T> out({na, nv, nh});
  auto v = out.template mutable_unchecked<3>();
  for (py::ssize_t ia = 0; ia < na; ++ia) {
    for (py::ssize_t iv = 0; iv < nv; ++iv) {
      for (py::ssize_t ih = 0; ih < nh; ++ih) {
        v(ia, iv, ih) = static_cast<T>(value(r.at(static_cast<size_t>(ia), static_cast<size_t>(iv),
                                                  static_cast<size_t>(ih))));
      }
    }
  }
  return out;
}

py::array_t<double> scaled_axis(const std::vector<double>& v, double scale) {
  py::array_t<double> out(static_cast<py::ssize_t>(v.size()));
  auto o = out.mutable_unchecked<1>();
  for (std::size_t i = 0; i < v.size(); ++i) o(static_cast<py::ssize_t>(i)) = v[i] * scale;
  return out;
}

void bind_trim_result(py::module_& m) {
  py::class_<TrimLimitViolation>(m, "TrimLimitViolation",
                                 "One limit a trim violates: which, the value, the bound and the "
                                 "excess (in `unit`, 'deg' or 'N').")
      .def_readonly("limit", &TrimLimitViolation::limit,
                    "'elevator_max', 'stabilizer_min', 'thrust_max', 'thrust_idle', 'alpha_max', ...")
      .def_readonly("value", &TrimLimitViolation::value)
      .def_readonly("bound", &TrimLimitViolation::bound)
      .def_readonly("excess", &TrimLimitViolation::excess, "|value - bound| > 0.")
      .def_readonly("unit", &TrimLimitViolation::unit)
      .def("describe", &TrimLimitViolation::describe, "One line, e.g. 'stabilizer 3.52 deg above ...'.")
      .def("to_dict",
           [](const TrimLimitViolation& v) {
             py::dict d;
             d["limit"] = v.limit;
             d["value"] = v.value;
             d["bound"] = v.bound;
             d["excess"] = v.excess;
             d["unit"] = v.unit;
             return d;
           })
      .def("__str__", &TrimLimitViolation::describe)
      .def("__repr__", [](const TrimLimitViolation& v) {
        return fmt::format("<TrimLimitViolation {}>", v.describe());
      });

  py::class_<TrimResult>(
      m, "TrimResult",
      "The outcome of a trim (trim/trim.h). Non-convergence and limit violations are\n"
      "reported here, never raised. str() is the one-line brief report, repr() the full\n"
      "report; to_dict() gives the JSON form of the CLI (`aerolpv trim --json`).")
      .def_property_readonly("mode", [](const TrimResult& r) { return std::string(to_string(r.mode)); },
                             "'paper', 'conventional', 'climb' or 'pull-up'.")
      .def_readonly("converged", &TrimResult::converged, "Residual below the tolerance.")
      .def_readonly("acceptable", &TrimResult::acceptable, "Converged and inside every limit.")
      .def_property_readonly("x", [](const TrimResult& r) { return Eigen::VectorXd(r.state.to_vector()); },
                             "Trimmed state, shape (5,), SI [alpha rad, q rad/s, V m/s, theta rad, h m].")
      .def_property_readonly("u", [](const TrimResult& r) { return Eigen::VectorXd(r.controls.to_vector()); },
                             "Trim controls, shape (3,), [elevator rad, stabilizer rad, thrust N per engine].")
      .def_property_readonly("alpha_deg", [](const TrimResult& r) { return r.state.alpha_rad * kRadToDeg; })
      .def_property_readonly("q_deg_s", [](const TrimResult& r) { return r.state.q_rad_s * kRadToDeg; })
      .def_property_readonly("speed_m_s", [](const TrimResult& r) { return r.state.speed_m_s; })
      .def_property_readonly("theta_deg", [](const TrimResult& r) { return r.state.theta_rad * kRadToDeg; })
      .def_property_readonly("altitude_m", [](const TrimResult& r) { return r.state.altitude_m; })
      .def_property_readonly("elevator_deg", [](const TrimResult& r) { return r.controls.elevator_rad * kRadToDeg; })
      .def_property_readonly("stabilizer_deg",
                             [](const TrimResult& r) { return r.controls.stabilizer_rad * kRadToDeg; })
      .def_property_readonly("thrust_n", [](const TrimResult& r) { return r.controls.thrust_n; },
                             "Thrust per engine, N.")
      .def_property_readonly("gamma_deg", [](const TrimResult& r) { return r.gamma_rad * kRadToDeg; },
                             "Flight-path angle theta - alpha, deg (0 in paper mode).")
      .def_readonly("climb_rate_m_s", &TrimResult::climb_rate_m_s, "h' = V sin(gamma), m/s.")
      .def_readonly("load_factor", &TrimResult::load_factor, "n = cos(gamma) + q V / g, in g.")
      .def_property_readonly(
          "fixed_effector",
          [](const TrimResult& r) -> py::object {
            if (!r.fixed_effector) return py::none();
            return py::str(std::string(to_string(*r.fixed_effector)));
          },
          "'elevator' or 'stabilizer' (alpha-free modes), else None.")
      .def_property_readonly("residual", [](const TrimResult& r) { return Eigen::VectorXd(r.residual); },
                             "Scaled residual [V'/g, alpha' V/g, q' Iyy/(m g cbar)], g.")
      .def_readonly("residual_norm", &TrimResult::residual_norm, "Norm of `residual`, g.")
      .def_readonly("iterations", &TrimResult::iterations)
      .def_readonly("starts", &TrimResult::starts)
      .def_readonly("violations", &TrimResult::violations, "List of TrimLimitViolation.")
      .def_readonly("thrust_idle_n", &TrimResult::thrust_idle_n, "Idle thrust per engine here, N.")
      .def_readonly("thrust_max_n", &TrimResult::thrust_max_n, "Maximum thrust per engine here, N.")
      .def_readonly("clamped_lookups", &TrimResult::clamped_lookups,
                    "Table lookups outside the data at the solution (> 0: extrapolated).")
      .def_property_readonly(
          "outside_data",
          [](const TrimResult& r) -> py::object {
            if (r.clamped_lookups <= 0) return py::none();
            return json_to_dict(r.first_outside.to_json());
          },
          "The first lookup outside the data at the solution, {table, variable, value, lo, hi}, or None.")
      .def_readonly("message", &TrimResult::message)
      .def("brief_report", &TrimResult::BriefReport, "One line.")
      .def("full_report", &TrimResult::FullReport, "A multi-line table.")
      .def("to_dict", [](const TrimResult& r) { return json_to_dict(r.to_json()); },
           "The JSON form as a dict (alpha_deg, elevator_deg, ..., violations as strings).")
      .def("__str__", &TrimResult::BriefReport)
      .def("__repr__", &TrimResult::FullReport);
}

}  // namespace

void bind_trim(py::module_& m) {
  bind_options<TrimOptions>(m, "TrimOptions",
                            "Options of the trim solver (Newton on the exact AD Jacobian with line "
                            "search and restarts). Defaults work for the B747 envelope. Besides the fields,\n"
                            "two per-call warm starts: initial_guess (3,) [elevator rad, stabilizer rad,\n"
                            "thrust N] and initial_alpha_deg (the alpha-free modes).",
                            {"initial_guess", "initial_alpha_deg"})
      .def_property(
          "initial_guess",
          [](const TrimOptions& o) -> py::object {
            if (!o.initial_guess) return py::none();
            return py::cast(Eigen::VectorXd(o.initial_guess->to_vector()));
          },
          [](TrimOptions& o, py::handle v) {
            if (v.is_none()) {
              o.initial_guess.reset();
            } else {
              o.initial_guess = Input::from_vector(to_input(v, "initial_guess"));
            }
          },
          "Warm start of the controls, (3,) SI, or None.")
      .def_property(
          "initial_alpha_deg",
          [](const TrimOptions& o) -> std::optional<double> {
            if (!o.initial_alpha_rad) return std::nullopt;
            return *o.initial_alpha_rad * kRadToDeg;
          },
          [](TrimOptions& o, std::optional<double> v) {
            if (v) {
              o.initial_alpha_rad = finite("initial_alpha_deg", *v) * kDegToRad;
            } else {
              o.initial_alpha_rad.reset();
            }
          },
          "Warm start of alpha in the alpha-free modes, deg, or None.")
      .def("validate", &TrimOptions::Validate, "Raises InputError naming the bad field.");

  bind_trim_result(m);

  m.def(
      "trim_level_flight",
      [](const AircraftHandle& a, double alpha_deg, double speed_m_s, double altitude_m,
         py::handle aero, std::optional<TrimOptions> options) {
        return trim_level_flight(a.get(), to_aero(aero), finite("alpha_deg", alpha_deg) * kDegToRad,
                                 speed_m_s, altitude_m, options_or_default(options));
      },
      py::arg("aircraft"), py::arg("alpha_deg"), py::arg("speed_m_s"), py::arg("altitude_m"),
      py::arg("aero") = "reduced", py::arg("options") = py::none(),
      "The paper's trim: level flight at a given (alpha, V, h), solving (elevator,\n"
      "stabilizer, thrust) with q = 0 and theta = alpha.\n\n"
      "alpha_deg: angle of attack, deg, inside the aero data; speed_m_s: true airspeed, m/s,\n"
      "Mach inside the data; altitude_m: m, inside the data. Returns a TrimResult.\n"
      "Raises InputError for a non-finite or out-of-range argument.");

  m.def(
      "trim_conventional",
      [](const AircraftHandle& a, double speed_m_s, double altitude_m, double gamma_deg,
         const std::string& fixed, double fixed_value_deg, py::handle aero,
         std::optional<TrimOptions> options) {
        return trim_conventional(a.get(), to_aero(aero), speed_m_s, altitude_m,
                                 finite("gamma_deg", gamma_deg) * kDegToRad, parse_fixed_effector(fixed),
                                 finite("fixed_value_deg", fixed_value_deg) * kDegToRad,
                                 options_or_default(options));
      },
      py::arg("aircraft"), py::arg("speed_m_s"), py::arg("altitude_m"), py::arg("gamma_deg") = 0.0,
      py::arg("fixed") = "elevator", py::arg("fixed_value_deg") = 0.0, py::arg("aero") = "reduced",
      py::arg("options") = py::none(),
      "Conventional trim: straight flight at (V m/s, h m) and flight-path angle gamma_deg\n"
      "(in [-30, 30] deg) with one pitch effector ('elevator' or 'stabilizer') held at\n"
      "fixed_value_deg, solving alpha, the other effector and the thrust.");

  m.def(
      "trim_climb",
      [](const AircraftHandle& a, double speed_m_s, double altitude_m, double gamma_deg,
         const std::string& fixed, double fixed_value_deg, py::handle aero,
         std::optional<TrimOptions> options) {
        return trim_climb(a.get(), to_aero(aero), speed_m_s, altitude_m,
                          finite("gamma_deg", gamma_deg) * kDegToRad, parse_fixed_effector(fixed),
                          finite("fixed_value_deg", fixed_value_deg) * kDegToRad,
                          options_or_default(options));
      },
      py::arg("aircraft"), py::arg("speed_m_s"), py::arg("altitude_m"), py::arg("gamma_deg"),
      py::arg("fixed") = "elevator", py::arg("fixed_value_deg") = 0.0, py::arg("aero") = "reduced",
      py::arg("options") = py::none(),
      "Climb (gamma_deg > 0) or descent (< 0) at constant speed; the result reports the\n"
      "rate of climb h' = V sin(gamma) in climb_rate_m_s. Arguments as trim_conventional.");

  m.def(
      "trim_pull_up",
      [](const AircraftHandle& a, double speed_m_s, double altitude_m, double gamma_deg,
         double load_factor, const std::string& fixed, double fixed_value_deg, py::handle aero,
         std::optional<TrimOptions> options) {
        return trim_pull_up(a.get(), to_aero(aero), speed_m_s, altitude_m,
                            finite("gamma_deg", gamma_deg) * kDegToRad, finite("load_factor", load_factor),
                            parse_fixed_effector(fixed),
                            finite("fixed_value_deg", fixed_value_deg) * kDegToRad,
                            options_or_default(options));
      },
      py::arg("aircraft"), py::arg("speed_m_s"), py::arg("altitude_m"), py::arg("gamma_deg") = 0.0,
      py::arg("load_factor") = 1.0, py::arg("fixed") = "elevator", py::arg("fixed_value_deg") = 0.0,
      py::arg("aero") = "reduced", py::arg("options") = py::none(),
      "Pull-up (load_factor n > cos gamma) or push-over (n < cos gamma): the instantaneous\n"
      "equilibrium with steady pitch rate q = g (n - cos gamma) / V. load_factor in g, in\n"
      "[-1, 4]; other arguments as trim_conventional.");

  m.def(
      "trim",
      [](const AircraftHandle& a, const std::string& mode, std::optional<double> alpha_deg,
         double speed_m_s, double altitude_m, double gamma_deg, double load_factor,
         std::optional<double> pitch_rate_deg_s, const std::string& fixed, double fixed_value_deg,
         py::handle aero, std::optional<TrimOptions> options) {
        TrimRequest req;
        req.mode = parse_trim_mode(mode);
        if (req.mode == TrimMode::kPaper || req.mode == TrimMode::kAtAlpha) {
          if (!alpha_deg) throw InputError(fmt::format("trim mode '{}' needs alpha_deg", mode));
          req.alpha_rad = finite("alpha_deg", *alpha_deg) * kDegToRad;
        }
        req.speed_m_s = speed_m_s;
        req.altitude_m = altitude_m;
        req.gamma_rad = finite("gamma_deg", gamma_deg) * kDegToRad;
        req.load_factor = finite("load_factor", load_factor);
        if (pitch_rate_deg_s) req.pitch_rate_rad_s = finite("pitch_rate_deg_s", *pitch_rate_deg_s) * kDegToRad;
        req.fixed = parse_fixed_effector(fixed);
        req.fixed_value_rad = finite("fixed_value_deg", fixed_value_deg) * kDegToRad;
        return trim(a.get(), to_aero(aero), req, options_or_default(options));
      },
      py::arg("aircraft"), py::arg("mode") = "paper", py::arg("alpha_deg") = py::none(),
      py::arg("speed_m_s") = 203.0, py::arg("altitude_m") = 7000.0, py::arg("gamma_deg") = 0.0,
      py::arg("load_factor") = 1.0, py::arg("pitch_rate_deg_s") = py::none(),
      py::arg("fixed") = "elevator", py::arg("fixed_value_deg") = 0.0, py::arg("aero") = "reduced",
      py::arg("options") = py::none(),
      "Every trim mode through one entry point (trim/trim_request.h).\n\n"
      "mode: 'paper' (alpha_deg, speed_m_s, altitude_m given), 'conventional' / 'level',\n"
      "'climb' / 'descent' (gamma_deg), 'pull-up' / 'push-over' (load_factor in g, or\n"
      "pitch_rate_deg_s instead). fixed / fixed_value_deg: the effector held in the\n"
      "alpha-free modes. Unknown names raise InputError listing the allowed ones.");

  m.def(
      "trim_mode_infos",
      []() {
        py::list out;
        for (const TrimModeInfo& i : trim_mode_infos()) {
          py::dict d;
          d["name"] = std::string(i.name);
          d["summary"] = std::string(i.summary);
          d["given"] = std::string(i.given);
          d["solved"] = std::string(i.solved);
          out.append(d);
        }
        return out;
      },
      "The four trim modes: a list of dicts with name, summary, given, solved.");

  m.def(
      "scaled_trim_residual",
      [](const AircraftHandle& a, py::handle x, py::handle u, py::handle aero) {
        return Eigen::VectorXd(
            scaled_trim_residual(a.get(), to_aero(aero), to_state(x, "x"), to_input(u, "u")));
      },
      py::arg("aircraft"), py::arg("x"), py::arg("u"), py::arg("aero") = "reduced",
      "The scaled trim residual [V'/g, alpha' V/g, q' Iyy/(m g cbar)] (g) at (x, u), SI vectors.");

  // ------------------------------------------------------------ trim functions
  py::class_<TrimFunctionValue>(
      m, "TrimFunctionValue",
      "The trim functions of the State Transformation model at one z = [alpha, V, h]:\n"
      "w_eq = [q_eq rad/s, theta_eq rad], u_eq = [elevator rad, stabilizer rad, thrust N] and\n"
      "their derivatives by the implicit-function theorem (trim/trim_functions.h).")
      .def_readonly("trim", &TrimFunctionValue::trim, "The paper-mode TrimResult at z.")
      .def_property_readonly("w_eq", [](const TrimFunctionValue& v) { return Eigen::VectorXd(v.w_eq); })
      .def_property_readonly("u_eq", [](const TrimFunctionValue& v) { return Eigen::VectorXd(v.u_eq); })
      .def_property_readonly("dw_dz", [](const TrimFunctionValue& v) { return Eigen::MatrixXd(v.dw_dz); },
                             "d w_eq / d z, shape (2, 3), SI (z in rad, m/s, m).")
      .def_property_readonly("du_dz", [](const TrimFunctionValue& v) { return Eigen::MatrixXd(v.du_dz); },
                             "d u_eq / d z, shape (3, 3), SI (e.g. N per m/s).")
      .def_readonly("derivatives_valid", &TrimFunctionValue::derivatives_valid)
      .def("__repr__", [](const TrimFunctionValue& v) {
        return fmt::format("<TrimFunctionValue {} derivatives_valid={}>", v.trim.BriefReport(),
                           v.derivatives_valid ? "True" : "False");
      });

  m.def(
      "trim_function",
      [](const AircraftHandle& a, double alpha_deg, double speed_m_s, double altitude_m,
         py::handle aero, std::optional<TrimOptions> options) {
        const Eigen::Vector3d z(finite("alpha_deg", alpha_deg) * kDegToRad, speed_m_s, altitude_m);
        return trim_function(a.get(), to_aero(aero), z, options_or_default(options));
      },
      py::arg("aircraft"), py::arg("alpha_deg"), py::arg("speed_m_s"), py::arg("altitude_m"),
      py::arg("aero") = "reduced", py::arg("options") = py::none(),
      "w_eq(z), u_eq(z) and their derivatives at z = (alpha_deg, speed_m_s, altitude_m).\n"
      "A trim that fails is reported in `.trim`, never raised.");

  // ------------------------------------------------------------ trim map
  py::class_<TrimMapResult>(
      m, "TrimMapResult",
      "The paper-mode trim over a grid (trim/trim_map.h, the paper's Fig. 2). Grid arrays\n"
      "have shape (n_alpha, n_speed, n_altitude). `reason` holds TrimMapReason codes (the\n"
      "index into TRIM_MAP_REASONS). str() is the brief report, repr() the full report.")
      .def_property_readonly("alpha_deg", [](const TrimMapResult& r) { return scaled_axis(r.alpha_rad, kRadToDeg); })
      .def_property_readonly("speed_m_s", [](const TrimMapResult& r) { return scaled_axis(r.speed_m_s, 1.0); })
      .def_property_readonly("altitude_m", [](const TrimMapResult& r) { return scaled_axis(r.altitude_m, 1.0); })
      .def_property_readonly("shape", [](const TrimMapResult& r) {
        return py::make_tuple(r.alpha_rad.size(), r.speed_m_s.size(), r.altitude_m.size());
      })
      .def_property_readonly("reason", [](const TrimMapResult& r) {
        return map_array<int>(r, [](const TrimMapPoint& p) { return static_cast<int>(p.reason); });
      }, "TrimMapReason codes (int), index into TRIM_MAP_REASONS.")
      .def_property_readonly("acceptable", [](const TrimMapResult& r) {
        return map_array<bool>(r, [](const TrimMapPoint& p) { return p.acceptable; });
      })
      .def_property_readonly("converged", [](const TrimMapResult& r) {
        return map_array<bool>(r, [](const TrimMapPoint& p) { return p.converged; });
      })
      .def_property_readonly("elevator_deg", [](const TrimMapResult& r) {
        return map_array<double>(r, [](const TrimMapPoint& p) { return p.controls.elevator_rad * kRadToDeg; });
      })
      .def_property_readonly("stabilizer_deg", [](const TrimMapResult& r) {
        return map_array<double>(r, [](const TrimMapPoint& p) { return p.controls.stabilizer_rad * kRadToDeg; });
      })
      .def_property_readonly("thrust_n", [](const TrimMapResult& r) {
        return map_array<double>(r, [](const TrimMapPoint& p) { return p.controls.thrust_n; });
      }, "Thrust per engine, N (NaN where not computed).")
      .def_property_readonly("residual_norm", [](const TrimMapResult& r) {
        return map_array<double>(r, [](const TrimMapPoint& p) { return p.residual_norm; });
      })
      .def_property_readonly("iterations", [](const TrimMapResult& r) {
        return map_array<int>(r, [](const TrimMapPoint& p) { return p.iterations; });
      })
      .def_property_readonly("reason_counts", [](const TrimMapResult& r) {
        py::dict d;
        for (int i = 0; i < kNumTrimMapReasons; ++i) {
          d[py::str(std::string(to_string(static_cast<TrimMapReason>(i))))] = r.reason_counts[static_cast<size_t>(i)];
        }
        return d;
      }, "Number of points per reason name.")
      .def_readonly("converged_count", &TrimMapResult::converged)
      .def_readonly("acceptable_count", &TrimMapResult::acceptable)
      .def_readonly("threads", &TrimMapResult::threads)
      .def_readonly("wall_time_s", &TrimMapResult::wall_time_s)
      .def_readonly("cancelled", &TrimMapResult::cancelled)
      .def_readonly("message", &TrimMapResult::message)
      .def("acceptable_fraction",
           [](const TrimMapResult& r, std::optional<size_t> altitude_index) {
             if (!altitude_index) return r.acceptable_fraction();
             if (*altitude_index >= r.altitude_m.size()) {
               throw InputError(fmt::format("altitude_index = {} is outside [0, {})", *altitude_index,
                                            r.altitude_m.size()));
             }
             return r.acceptable_fraction(*altitude_index);
           },
           py::arg("altitude_index") = py::none(),
           "Acceptable / total points (at one altitude index if given).")
      .def("violations",
           [](const TrimMapResult& r, size_t ia, size_t iv, size_t ih) {
             if (ia >= r.alpha_rad.size() || iv >= r.speed_m_s.size() || ih >= r.altitude_m.size()) {
               throw InputError(fmt::format("index ({}, {}, {}) is outside the map shape ({}, {}, {})", ia, iv, ih,
                                            r.alpha_rad.size(), r.speed_m_s.size(), r.altitude_m.size()));
             }
             return r.at(ia, iv, ih).violations;
           },
           py::arg("ia"), py::arg("iv"), py::arg("ih"), "The limit violations of one point.")
      .def("brief_report", &TrimMapResult::BriefReport)
      .def("full_report", &TrimMapResult::FullReport)
      .def("to_dict", [](const TrimMapResult& r, bool with_points) { return json_to_dict(r.to_json(with_points)); },
           py::arg("with_points") = false, "Grid, counts, fractions, timing (and every point).")
      .def("__str__", &TrimMapResult::BriefReport)
      .def("__repr__", &TrimMapResult::FullReport);

  {
    py::tuple reasons(kNumTrimMapReasons);
    for (int i = 0; i < kNumTrimMapReasons; ++i) {
      reasons[static_cast<size_t>(i)] = py::str(std::string(to_string(static_cast<TrimMapReason>(i))));
    }
    m.attr("TRIM_MAP_REASONS") = reasons;
  }

  m.def(
      "compute_trim_map",
      [](const AircraftHandle& a, py::handle alpha_deg, py::handle speed_m_s, py::handle altitude_m,
         py::handle aero, int threads, bool warm_start, std::optional<TrimOptions> options) {
        TrimMapOptions o;
        for (double v : to_axis(alpha_deg, "alpha_deg")) o.alpha_rad.push_back(v * kDegToRad);
        o.speed_m_s = to_axis(speed_m_s, "speed_m_s");
        o.altitude_m = to_axis(altitude_m, "altitude_m");
        o.threads = threads;
        o.warm_start = warm_start;
        if (options) {
          if (options->initial_guess) throw InputError("compute_trim_map: options.initial_guess must be unset");
          o.trim = *options;
        }
        const AeroOptions opt = to_aero(aero);
        o.Validate();
        // Ctrl-C cancels the map: the progress callback (run after every line)
        // checks for a pending signal with the GIL held.
        std::atomic<bool> cancel{false};
        bool interrupted = false;
        o.cancel = &cancel;
        o.progress = [&](size_t, size_t) {
          py::gil_scoped_acquire gil;
          if (PyErr_CheckSignals() != 0) {
            PyErr_Clear();
            interrupted = true;
            cancel = true;
          }
        };
        TrimMapResult result;
        {
          py::gil_scoped_release release;
          result = compute_trim_map(a.get(), opt, o);
        }
        if (interrupted) {
          PyErr_SetNone(PyExc_KeyboardInterrupt);
          throw py::error_already_set();
        }
        return result;
      },
      py::arg("aircraft"), py::arg("alpha_deg"), py::arg("speed_m_s"), py::arg("altitude_m"),
      py::arg("aero") = "reduced", py::arg("threads") = 0, py::arg("warm_start") = true,
      py::arg("options") = py::none(),
      "The paper-mode trim over the grid alpha_deg x speed_m_s x altitude_m (each a number\n"
      "or a strictly increasing 1-D array; alpha in deg), in parallel (threads = 0: all).\n"
      "Each point gets a reason (TRIM_MAP_REASONS). Raises InputError for an empty,\n"
      "non-finite or non-increasing axis, or an axis outside the aero data. Ctrl-C cancels\n"
      "(KeyboardInterrupt).");
}

}  // namespace aerolpv::python

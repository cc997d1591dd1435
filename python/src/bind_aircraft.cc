// SPDX-License-Identifier: Apache-2.0
// aerolpv.Aircraft, its constants and limits, the aerodynamic options, the
// loaders, and the model right-hand side and Jacobians (model/, linear/jacobian).

#include <filesystem>
#include <optional>

#include <fmt/format.h>

#include "aerolpv/aircraft/aircraft_loader.h"
#include "aerolpv/aircraft/jsbsim_loader.h"
#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/core/validate.h"
#include "aerolpv/linear/jacobian.h"
#include "aerolpv/model/longitudinal_dynamics.h"
#include "aerolpv/trim/paper_point.h"
#include "bind_aircraft.h"
#include "bind_options.h"

namespace aerolpv::python {

namespace {

using units::kDegToRad;
using units::kRadToDeg;

/// Applies the mass / inertia / cg overrides with the CLI's ranges.
AircraftHandle with_overrides(Aircraft ac, std::optional<double> mass_kg,
                              std::optional<double> iyy_kg_m2, std::optional<double> xcg_mac) {
  if (mass_kg) {
    require_in_range("mass_kg", *mass_kg, 1e5, 5e5, "kg");
    ac.params.mass_kg = *mass_kg;
  }
  if (iyy_kg_m2) {
    require_in_range("iyy_kg_m2", *iyy_kg_m2, 1e6, 1e9, "kg m^2");
    ac.params.iyy_kg_m2 = *iyy_kg_m2;
  }
  if (xcg_mac) {
    require_in_range("xcg_mac", *xcg_mac, 0.05, 0.45);
    ac.params.xcg_mac = *xcg_mac;
  }
  return {std::make_shared<const Aircraft>(std::move(ac))};
}

std::filesystem::path path_or_empty(const std::optional<std::string>& p) {
  return p ? std::filesystem::path(*p) : std::filesystem::path();
}

py::dict params_dict(const AircraftParams& p) {
  py::dict d;
  d["name"] = p.name;
  d["wing_area_m2"] = p.wing_area_m2;
  d["mean_chord_m"] = p.mean_chord_m;
  d["span_m"] = p.span_m;
  d["alpha_w_offset_rad"] = p.alpha_w_offset_rad;
  d["moment_reference_mac"] = p.moment_reference_mac;
  d["mass_kg"] = p.mass_kg;
  d["iyy_kg_m2"] = p.iyy_kg_m2;
  d["xcg_mac"] = p.xcg_mac;
  d["engines"] = p.engines;
  d["thrust_arm_m"] = p.thrust_arm_m;
  d["thrust_inclination_rad"] = p.thrust_inclination_rad;
  d["sls_thrust_per_engine_n"] = p.sls_thrust_per_engine_n;
  return d;
}

py::dict limits_dict(const AircraftLimits& l) {
  py::dict d;
  d["elevator_min_deg"] = l.elevator_min_rad * kRadToDeg;
  d["elevator_max_deg"] = l.elevator_max_rad * kRadToDeg;
  d["stabilizer_min_deg"] = l.stabilizer_min_rad * kRadToDeg;
  d["stabilizer_max_deg"] = l.stabilizer_max_rad * kRadToDeg;
  d["alpha_min_deg"] = l.alpha_min_rad * kRadToDeg;
  d["alpha_max_deg"] = l.alpha_max_rad * kRadToDeg;
  d["altitude_min_m"] = l.altitude_min_m;
  d["altitude_max_m"] = l.altitude_max_m;
  d["mach_min"] = l.mach_min;
  d["mach_max"] = l.mach_max;
  return d;
}

}  // namespace

void bind_aircraft(py::module_& m) {
  // ------------------------------------------------------------ names
  auto names = [](const auto& arr) {
    py::tuple t(arr.size());
    for (std::size_t i = 0; i < arr.size(); ++i) t[i] = py::str(std::string(arr[i]));
    return t;
  };
  m.attr("STATE_NAMES") = names(kStateNames);
  m.attr("STATE_UNITS") = names(kStateUnits);
  m.attr("INPUT_NAMES") = names(kInputNames);
  m.attr("INPUT_UNITS") = names(kInputUnits);
  {
    py::dict paper;  // trim/paper_point.h, the one definition
    paper["alpha_deg"] = PaperPoint::kAlphaDeg;
    paper["speed_m_s"] = PaperPoint::kSpeed_m_s;
    paper["altitude_m"] = PaperPoint::kAltitude_m;
    m.attr("_PAPER_TRIM_POINT") = paper;
  }

  // ------------------------------------------------------------ AeroOptions
  // The fields, their docs, keyword construction, repr and to_dict/from_dict
  // come from AeroOptions::Serialize (the schema of the CLI and JSON).
  bind_options<AeroOptions>(
      m, "AeroOptions",
      "Which aerodynamic model to evaluate (aero/aero_options.h): the paper's reduced set,\n"
      "eqs. (23)-(26), or the complete Hanke build-up; which CR-2144 corrections to apply;\n"
      "which build-up terms to keep; and how the tables interpolate. Every function taking\n"
      "`aero=` also accepts the names 'reduced' and 'complete'. AeroOptions('complete', ...)\n"
      "takes the model as its first argument.")
      .def(py::init([](const std::string& model, py::kwargs kwargs) {
             AeroOptions o;
             o.model = parse_aero_model_kind(model);
             set_from_kwargs(o, kwargs);
             return o;
           }),
           py::arg("model"))
      .def_static("cr2144_configuration", &AeroOptions::cr2144_configuration,
                  "The complete model with the cruise-drag, Cm(alpha, M) and Cm_M corrections on and the\n"
                  "load-factor terms off: the configuration validated against CR-2144's dynamics\n"
                  "(docs/validation.md).");

  // ------------------------------------------------------------ params and limits
  py::class_<AircraftParams>(m, "AircraftParams",
                             "Geometry, mass and propulsion constants of the aircraft, SI "
                             "(read-only; use load_b747(mass_kg=..., iyy_kg_m2=..., xcg_mac=...) "
                             "for another loading).")
      .def_readonly("name", &AircraftParams::name)
      .def_readonly("wing_area_m2", &AircraftParams::wing_area_m2, "Reference area S, m^2.")
      .def_readonly("mean_chord_m", &AircraftParams::mean_chord_m, "Mean aerodynamic chord, m.")
      .def_readonly("span_m", &AircraftParams::span_m, "Wing span, m.")
      .def_readonly("alpha_w_offset_rad", &AircraftParams::alpha_w_offset_rad,
                    "alpha_w = alpha + offset (wing design plane), rad.")
      .def_readonly("moment_reference_mac", &AircraftParams::moment_reference_mac,
                    "Reference point of the Cm tables, fraction of MAC.")
      .def_readonly("mass_kg", &AircraftParams::mass_kg, "Mass, kg.")
      .def_readonly("iyy_kg_m2", &AircraftParams::iyy_kg_m2, "Pitch moment of inertia, kg m^2.")
      .def_readonly("xcg_mac", &AircraftParams::xcg_mac, "Centre of gravity, fraction of MAC.")
      .def_readonly("engines", &AircraftParams::engines, "Number of engines.")
      .def_readonly("thrust_arm_m", &AircraftParams::thrust_arm_m,
                    "Thrust line below the cg, m (+ thrust pitches the nose up).")
      .def_readonly("thrust_inclination_rad", &AircraftParams::thrust_inclination_rad,
                    "Thrust line tilted nose-up from the body x axis, rad.")
      .def_property_readonly(
          "thrust_inclination_deg",
          [](const AircraftParams& p) { return p.thrust_inclination_rad * kRadToDeg; },
          "Thrust line inclination, deg.")
      .def_readonly("sls_thrust_per_engine_n", &AircraftParams::sls_thrust_per_engine_n,
                    "Sea-level static rated thrust per engine, N.")
      .def("to_dict", &params_dict, "Every constant as a dict.")
      .def("__repr__", [](const AircraftParams& p) {
        return fmt::format("AircraftParams(name='{}', mass_kg={}, iyy_kg_m2={}, xcg_mac={}, ...)",
                           p.name, p.mass_kg, p.iyy_kg_m2, p.xcg_mac);
      });

  py::class_<AircraftLimits>(m, "AircraftLimits",
                             "Control and envelope limits (read-only). Fields in SI/rad as in "
                             "C++; the *_deg properties give the angles in degrees.")
      .def_readonly("elevator_min_rad", &AircraftLimits::elevator_min_rad)
      .def_readonly("elevator_max_rad", &AircraftLimits::elevator_max_rad)
      .def_readonly("stabilizer_min_rad", &AircraftLimits::stabilizer_min_rad)
      .def_readonly("stabilizer_max_rad", &AircraftLimits::stabilizer_max_rad)
      .def_readonly("alpha_min_rad", &AircraftLimits::alpha_min_rad, "Range of the aero data, rad.")
      .def_readonly("alpha_max_rad", &AircraftLimits::alpha_max_rad, "Range of the aero data, rad.")
      .def_readonly("altitude_min_m", &AircraftLimits::altitude_min_m)
      .def_readonly("altitude_max_m", &AircraftLimits::altitude_max_m)
      .def_readonly("mach_min", &AircraftLimits::mach_min)
      .def_readonly("mach_max", &AircraftLimits::mach_max)
      .def_property_readonly("elevator_min_deg", [](const AircraftLimits& l) { return l.elevator_min_rad * kRadToDeg; })
      .def_property_readonly("elevator_max_deg", [](const AircraftLimits& l) { return l.elevator_max_rad * kRadToDeg; })
      .def_property_readonly("stabilizer_min_deg", [](const AircraftLimits& l) { return l.stabilizer_min_rad * kRadToDeg; })
      .def_property_readonly("stabilizer_max_deg", [](const AircraftLimits& l) { return l.stabilizer_max_rad * kRadToDeg; })
      .def_property_readonly("alpha_min_deg", [](const AircraftLimits& l) { return l.alpha_min_rad * kRadToDeg; })
      .def_property_readonly("alpha_max_deg", [](const AircraftLimits& l) { return l.alpha_max_rad * kRadToDeg; })
      .def("to_dict", &limits_dict, "The limits as a dict (angles in deg).")
      .def("__repr__", [](const AircraftLimits& l) {
        return fmt::format(
            "AircraftLimits(elevator_deg=[{:.4g}, {:.4g}], stabilizer_deg=[{:.4g}, {:.4g}], "
            "alpha_deg=[{:.4g}, {:.4g}], altitude_m=[{:.6g}, {:.6g}], mach=[{:.4g}, {:.4g}])",
            l.elevator_min_rad * kRadToDeg, l.elevator_max_rad * kRadToDeg,
            l.stabilizer_min_rad * kRadToDeg, l.stabilizer_max_rad * kRadToDeg,
            l.alpha_min_rad * kRadToDeg, l.alpha_max_rad * kRadToDeg, l.altitude_min_m,
            l.altitude_max_m, l.mach_min, l.mach_max);
      });

  // ------------------------------------------------------------ Aircraft
  py::class_<AircraftHandle>(
      m, "Aircraft",
      "An immutable aircraft: constants (`params`), limits (`limits`) and the aerodynamic\n"
      "tables, loaded once (load_b747, load_aircraft) and shared by every model.\n\n"
      "State vectors are SI in the order [alpha rad, q rad/s, V m/s, theta rad, h m];\n"
      "input vectors [elevator rad, stabilizer rad, thrust N per engine] (absolute).")
      .def_property_readonly("params", [](const AircraftHandle& a) { return a.get().params; },
                             "AircraftParams (a read-only copy).")
      .def_property_readonly("limits", [](const AircraftHandle& a) { return a.get().limits; },
                             "AircraftLimits (a read-only copy).")
      .def_property_readonly("name", [](const AircraftHandle& a) { return a.get().params.name; })
      .def_property_readonly("data_dir", [](const AircraftHandle& a) { return a.get().data_dir; },
                             "The directory (or JSBSim file) the aircraft was loaded from.")
      .def_property_readonly("has_stabilizer", [](const AircraftHandle& a) { return a.get().effectors.stabilizer; },
                             "Whether the aircraft has a stabilizer (pitch trim surface) input.")
      .def_property_readonly("import_notes", [](const AircraftHandle& a) { return a.get().import_notes; },
                             "What a JSBSim import fixed and noticed, one line each (empty otherwise).")
      .def(
          "derivatives",
          [](const AircraftHandle& a, py::handle x, py::handle u, py::handle aero) {
            const StateVectord xs = to_state(x, "x");
            const InputVectord us = to_input(u, "u");
            const AeroOptions opt = to_aero(aero);
            const StateVectord xdot = longitudinal_derivatives<double>(a.get(), opt, xs, us);
            return to_numpy(xdot.data(), kNumStates);
          },
          py::arg("x"), py::arg("u"), py::arg("aero") = "reduced",
          "The state derivative xdot = f(x, u) of the nonlinear model (paper eqs. 14-22).\n\n"
          "x: state, shape (5,), [alpha rad, q rad/s, V m/s, theta rad, h m], finite, V > 0.\n"
          "u: absolute input, shape (3,), [elevator rad, stabilizer rad, thrust N per engine].\n"
          "aero: 'reduced' (default), 'complete' or an AeroOptions.\n"
          "Returns xdot, shape (5,): [rad/s, rad/s^2, m/s^2, rad/s, m/s].\n"
          "Raises InputError (ValueError) for a wrong shape, a non-finite value or V <= 0.")
      .def(
          "jacobians",
          [](const AircraftHandle& a, py::handle x, py::handle u, py::handle aero) {
            const StateVectord xs = to_state(x, "x");
            const InputVectord us = to_input(u, "u");
            const ModelJacobians j = model_jacobians(a.get(), to_aero(aero), xs, us);
            return py::make_tuple(to_numpy(j.xdot.data(), kNumStates), to_numpy(j.a), to_numpy(j.b));
          },
          py::arg("x"), py::arg("u"), py::arg("aero") = "reduced",
          "The value and exact first derivatives of f at (x, u), by forward-mode automatic\n"
          "differentiation (linear/jacobian.h): returns (xdot, A, B) with xdot shape (5,),\n"
          "A = df/dx shape (5, 5), B = df/du shape (5, 3), SI units, StateIndex/InputIndex\n"
          "order. At a table breakpoint the derivative is that of the right-hand segment.\n"
          "Arguments as derivatives().")
      .def(
          "flight_quantities",
          [](const AircraftHandle& a, py::handle x, py::handle u, py::handle aero) {
            const StateVectord xs = to_state(x, "x");
            const InputVectord us = to_input(u, "u");
            LookupCounter counter;
            FlightQuantities<double> fq{};
            longitudinal_derivatives<double>(a.get(), to_aero(aero), xs, us, &counter, &fq);
            py::dict d;
            d["mach"] = fq.mach;
            d["dynamic_pressure_pa"] = fq.dynamic_pressure_pa;
            d["cl"] = fq.cl;
            d["cd"] = fq.cd;
            d["cl_star"] = fq.cl_star;
            d["cm"] = fq.cm;
            d["alpha_dot_deg_s"] = fq.alpha_dot_rad_s * kRadToDeg;
            d["load_factor"] = fq.load_factor;
            d["gamma_deg"] = fq.flight_path_rad * kRadToDeg;
            d["density_kg_m3"] = fq.density_kg_m3;
            d["clamped_lookups"] = counter.clamped;
            d["first_clamped_table"] = counter.first_table;
            return d;
          },
          py::arg("x"), py::arg("u"), py::arg("aero") = "reduced",
          "Derived quantities at (x, u) as a dict: mach, dynamic_pressure_pa, cl, cd, cl_star,\n"
          "cm, alpha_dot_deg_s, load_factor (g), gamma_deg, density_kg_m3, and the table\n"
          "lookups outside the data (clamped_lookups, first_clamped_table).")
      .def(
          "thrust_limits",
          [](const AircraftHandle& a, double mach, double altitude_m) {
            finite("mach", mach);
            finite("altitude_m", altitude_m);
            const ThrustLimits t = thrust_limits(a.get(), mach, altitude_m);
            py::dict d;
            d["idle_n"] = t.idle_n;
            d["max_n"] = t.max_n;
            return d;
          },
          py::arg("mach"), py::arg("altitude_m"),
          "Thrust available per engine, N, at a Mach number and altitude (m): "
          "{'idle_n': ..., 'max_n': ...}.")
      .def("__repr__", [](const AircraftHandle& a) {
        const auto& p = a.get().params;
        return fmt::format("<aerolpv.Aircraft '{}' mass {:.6g} kg, Iyy {:.6g} kg m^2, xcg {:.4g} MAC, from {}>",
                           p.name, p.mass_kg, p.iyy_kg_m2, p.xcg_mac, a.get().data_dir);
      });

  // ------------------------------------------------------------ loaders
  m.def(
      "default_data_dir", []() { return default_data_dir().string(); },
      "The directory holding the built-in data (it has b747/aircraft.json). Search order:\n"
      "$AEROLPV_DATA_DIR, the installed data directory, ../share/aerolpv/data next to the\n"
      "executable, the source tree aerolpv was built from. Raises DataError if none has it.");
  m.def(
      "load_b747",
      [](std::optional<std::string> data_dir, std::optional<double> mass_kg,
         std::optional<double> iyy_kg_m2, std::optional<double> xcg_mac) {
        return with_overrides(load_b747(path_or_empty(data_dir)), mass_kg, iyy_kg_m2, xcg_mac);
      },
      py::arg("data_dir") = py::none(), py::arg("mass_kg") = py::none(),
      py::arg("iyy_kg_m2") = py::none(), py::arg("xcg_mac") = py::none(),
      "Loads the built-in Boeing 747-100/200 (data_dir/b747; default: default_data_dir()).\n\n"
      "mass_kg (1e5..5e5 kg), iyy_kg_m2 (1e6..1e9 kg m^2) and xcg_mac (0.05..0.45, fraction\n"
      "of MAC) override the data set's loading, as the CLI's --mass-kg, --iyy-kg-m2, --xcg.\n"
      "Raises DataError naming the file for missing or malformed data, InputError for an\n"
      "override out of range.");
  m.def(
      "load_aircraft",
      [](const py::object& path_like, std::optional<double> mass_kg, std::optional<double> iyy_kg_m2,
         std::optional<double> xcg_mac, std::optional<py::dict> configuration) {
        // A str or any os.PathLike (pathlib.Path).
        const std::string path = py::str(py::module_::import("os").attr("fspath")(path_like));
        if (is_jsbsim_aircraft_path(path)) {
          if (mass_kg || iyy_kg_m2 || xcg_mac) {
            throw InputError("mass_kg, iyy_kg_m2 and xcg_mac are the Hanke 747's overrides; a JSBSim aircraft's "
                             "mass comes from its file and configuration['fuel_fraction']");
          }
          JsbsimConfiguration c;
          if (configuration) {
            for (const auto& [key, value] : *configuration) {
              const std::string k = py::str(key);
              if (k == "flaps") c.flap_norm = value.cast<double>();
              else if (k == "flap_deg") c.flap_deg = value.cast<double>();
              else if (k == "gear") c.gear_norm = value.cast<double>();
              else if (k == "speedbrake") c.speedbrake_norm = value.cast<double>();
              else if (k == "spoilers") c.spoiler_norm = value.cast<double>();
              else if (k == "fuel_fraction") c.fuel_fraction = value.cast<double>();
              else if (k == "height_over_span") c.height_over_span = value.cast<double>();
              else if (k == "properties") c.properties = value.cast<std::map<std::string, double>>();
              else {
                throw InputError(fmt::format("configuration: unknown entry '{}' (flaps, flap_deg, gear, speedbrake, "
                                             "spoilers, fuel_fraction, height_over_span, properties)",
                                             k));
              }
            }
          }
          return AircraftHandle{std::make_shared<const Aircraft>(load_jsbsim_aircraft(path, c))};
        }
        if (configuration) throw InputError("configuration is for JSBSim aircraft files");
        return with_overrides(load_aircraft(path), mass_kg, iyy_kg_m2, xcg_mac);
      },
      py::arg("path"), py::arg("mass_kg") = py::none(), py::arg("iyy_kg_m2") = py::none(),
      py::arg("xcg_mac") = py::none(), py::arg("configuration") = py::none(),
      "Loads an aircraft: a JSBSim definition (NAME.xml, or the directory NAME holding it;\n"
      "docs/aircraft.md) or an aerolpv data directory (aircraft.json and its tables).\n\n"
      "configuration (JSBSim only): a dict with flaps (0..1), flap_deg, gear (0 up .. 1),\n"
      "speedbrake, spoilers, fuel_fraction (0..1 of every tank), height_over_span (ground\n"
      "effect; default 100, far out of it) and properties {JSBSim name: value}.\n"
      "Overrides (aerolpv data only) as load_b747. Raises DataError naming the file and line.");
}

}  // namespace aerolpv::python

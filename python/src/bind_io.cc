// SPDX-License-Identifier: Apache-2.0
// Output: export of the gridded quasi-LPV models (io/lpv_export.h,
// io/mat_export.h) to MATLAB .mat, JSON and CSV.

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "aerolpv/core/error.h"
#include "aerolpv/io/atomic_file.h"
#include "aerolpv/io/lpv_export.h"
#include "aerolpv/qlpv/model_export.h"
#include "aerolpv/io/mat_export.h"
#include "bind_aircraft.h"
#include "bind_grid.h"
#include "bind_sim.h"

namespace aerolpv::python {

namespace {

/// A field's data as numpy: per point (na, nv, nh, *shape), else shape.
py::array field_array(const LpvExport& e, const LpvExportField& f) {
  std::vector<py::ssize_t> shape;
  if (f.per_point) {
    shape = {static_cast<py::ssize_t>(e.alpha_rad.size()), static_cast<py::ssize_t>(e.speed_m_s.size()),
             static_cast<py::ssize_t>(e.altitude_m.size())};
  }
  for (int s : f.shape) shape.push_back(s);
  const size_t ne = f.element_count();
  const size_t np = f.per_point ? e.size() : 1;
  py::array_t<double> out(shape);
  double* d = out.mutable_data();
  const size_t na = e.alpha_rad.size(), nv = e.speed_m_s.size(), nh = e.altitude_m.size();
  const int rows = f.shape.empty() ? 1 : f.shape[0];
  const int cols = f.shape.size() == 2 ? f.shape[1] : 1;
  for (size_t p = 0; p < np; ++p) {
    size_t q = 0;  // numpy (C-order) index of the point
    if (f.per_point) {
      const size_t i = p % na, j = (p / na) % nv, k = p / (na * nv);
      q = (i * nv + j) * nh + k;
    }
    const double* src = f.data.data() + ne * p;
    double* dst = d + ne * q;
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < cols; ++c) dst[r * cols + c] = src[r + rows * c];
    }
  }
  if (f.logical) return out.attr("astype")("bool");
  return out;
}

LpvExportFormat format_for(const std::optional<std::string>& format, const std::string& path) {
  return format ? parse_lpv_export_format(*format) : lpv_export_format_for_path(path);
}

}  // namespace

void bind_io(py::module_& m) {
  py::class_<LpvExportSummary>(m, "LpvExportSummary", "What an export wrote.")
      .def_readonly("model", &LpvExportSummary::model)
      .def_readonly("format", &LpvExportSummary::format)
      .def_property_readonly("path", [](const LpvExportSummary& s) { return s.path.string(); })
      .def_readonly("points", &LpvExportSummary::points)
      .def_readonly("usable", &LpvExportSummary::usable)
      .def_readonly("bytes", &LpvExportSummary::bytes)
      .def_readonly("build_time_s", &LpvExportSummary::build_time_s)
      .def_readonly("write_time_s", &LpvExportSummary::write_time_s)
      .def("brief_report", &LpvExportSummary::BriefReport)
      .def("to_dict", [](const LpvExportSummary& s) { return json_to_dict(s.to_json()); })
      .def("__str__", &LpvExportSummary::BriefReport)
      .def("__repr__", [](const LpvExportSummary& s) { return "<aerolpv.LpvExportSummary " + s.BriefReport() + ">"; });

  py::class_<LpvExport>(
      m, "LpvExport",
      "The data of one exported quasi-LPV model (io/lpv_export.h): at every grid point\n"
      "xdot = A (x - x_eq) + B (u - u_eq) in SI, the acceptable-trim mask and model-specific\n"
      "fields. Arrays have shape (n_alpha, n_speed, n_altitude, ...): A (.., 5, 5), B (.., 5,\n"
      "3), x_eq (.., 5), u_eq (.., 3), mask (..) bool; fields: dict name -> array. write()\n"
      "saves it as .mat (v5 or v7.3), JSON or CSV; see docs/export.md for the layouts.")
      .def_readonly("model", &LpvExport::model)
      .def_readonly("description", &LpvExport::description)
      .def_readonly("aircraft", &LpvExport::aircraft)
      .def_readonly("aero", &LpvExport::aero)
      .def_property_readonly("alpha_deg", [](const LpvExport& e) { return degrees(e.alpha_rad); })
      .def_property_readonly("alpha_rad", [](const LpvExport& e) { return as_vector(e.alpha_rad); })
      .def_property_readonly("speed_m_s", [](const LpvExport& e) { return as_vector(e.speed_m_s); })
      .def_property_readonly("altitude_m", [](const LpvExport& e) { return as_vector(e.altitude_m); })
      .def_property_readonly("shape", [](const LpvExport& e) {
        return py::make_tuple(e.alpha_rad.size(), e.speed_m_s.size(), e.altitude_m.size());
      })
      .def_property_readonly("A", [](const LpvExport& e) { return grid_array(e.alpha_rad.size(), e.speed_m_s.size(), e.altitude_m.size(), e.a); })
      .def_property_readonly("B", [](const LpvExport& e) { return grid_array(e.alpha_rad.size(), e.speed_m_s.size(), e.altitude_m.size(), e.b); })
      .def_property_readonly("x_eq", [](const LpvExport& e) { return grid_array(e.alpha_rad.size(), e.speed_m_s.size(), e.altitude_m.size(), e.x_eq); })
      .def_property_readonly("u_eq", [](const LpvExport& e) { return grid_array(e.alpha_rad.size(), e.speed_m_s.size(), e.altitude_m.size(), e.u_eq); })
      .def_property_readonly("mask", [](const LpvExport& e) { return grid_scalars<bool>(e.alpha_rad.size(), e.speed_m_s.size(), e.altitude_m.size(), e.mask); })
      .def_property_readonly("fields", [](const LpvExport& e) {
        py::dict d;
        for (const auto& f : e.fields) d[py::str(f.name)] = field_array(e, f);
        return d;
      }, "Model-specific arrays by name (per point: grid dimensions first).")
      .def_property_readonly("field_info", [](const LpvExport& e) {
        py::dict d;
        for (const auto& f : e.fields) {
          py::dict i;
          i["shape"] = f.shape;
          i["per_point"] = f.per_point;
          i["logical"] = f.logical;
          i["unit"] = f.unit;
          i["description"] = f.description;
          d[py::str(f.name)] = i;
        }
        return d;
      }, "Per field: shape, per_point, logical, unit, description.")
      .def_property_readonly("size", &LpvExport::size, "Number of grid points.")
      .def("num_usable", &LpvExport::num_usable, "Number of points with mask True.")
      .def(
          "write",
          [](const LpvExport& e, const std::string& path, std::optional<std::string> format) {
            const LpvExportFormat f = format_for(format, path);
            py::gil_scoped_release release;
            return write_lpv_export(e, f, path);
          },
          py::arg("path"), py::arg("format") = py::none(),
          "Writes the export atomically; format 'mat' (v5, default for .mat), 'mat73',\n"
          "'json' or 'csv' (default: from the extension). Returns an LpvExportSummary.\n"
          "Raises OutputError for an unwritable path, InputError for an unknown format.")
      .def("to_dict", [](const LpvExport& e) { return json_to_dict(e.to_json()); }, "The JSON form as a dict.")
      .def("__repr__", [](const LpvExport& e) {
        return fmt::format("<aerolpv.LpvExport '{}' {} x {} x {} points, {} usable, {} fields>", e.model,
                           e.alpha_rad.size(), e.speed_m_s.size(), e.altitude_m.size(), e.num_usable(),
                           e.fields.size());
      });

  m.def(
      "lpv_export",
      [](py::object model, std::optional<AircraftHandle> aircraft, py::handle aero, py::handle alpha_deg,
         py::handle speed_m_s, py::handle altitude_m, py::kwargs kw) {
        const AeroOptions opt = to_aero(aero);
        const std::string ac_name = aircraft ? aircraft->get().params.name : std::string();
        if (py::isinstance<GriddedLpvModel>(model)) {
          return make_lpv_export(model.cast<const GriddedLpvModel&>(), ac_name, opt);
        }
        if (py::isinstance<FunctionSubstitutionModel>(model)) {
          const auto& fs = model.cast<const FunctionSubstitutionModel&>();
          py::gil_scoped_release release;
          return make_lpv_export(fs, aircraft ? &aircraft->get() : nullptr, opt);
        }
        if (py::isinstance<StateTransformationModel>(model)) {
          LpvGridOptions defaults;
          SchedulingGrid grid{defaults.alpha_rad, defaults.speed_m_s, defaults.altitude_m};
          if (!alpha_deg.is_none()) {
            grid.alpha_rad = to_axis(alpha_deg, "alpha_deg");
            for (double& v : grid.alpha_rad) v *= units::kDegToRad;
          }
          if (!speed_m_s.is_none()) grid.speed_m_s = to_axis(speed_m_s, "speed_m_s");
          if (!altitude_m.is_none()) grid.altitude_m = to_axis(altitude_m, "altitude_m");
          const auto& st = model.cast<const StateTransformationModel&>();
          py::gil_scoped_release release;
          return make_lpv_export(st, grid, ac_name, opt);
        }
        if (!py::isinstance<py::str>(model)) {
          throw InputError("lpv_export: model must be 'jacobian-grid', 'state', 'function', a GriddedLpvModel, "
                           "a StateTransformationModel or a FunctionSubstitutionModel");
        }
        // By name, with make_model's keyword options; the grid keywords set the
        // grid of the model (jacobian_grid for jacobian-grid and state, function_grid for function).
        const std::string name = model.cast<std::string>();
        py::dict d(kw);
        py::dict grid;
        if (!alpha_deg.is_none()) grid["alpha_deg"] = alpha_deg;
        if (!speed_m_s.is_none()) grid["speed_m_s"] = speed_m_s;
        if (!altitude_m.is_none()) grid["altitude_m"] = altitude_m;
        if (py::len(grid) > 0) {
          const char* key = name == "function" ? "function_grid" : "jacobian_grid";
          if (d.contains(key)) throw InputError(fmt::format("lpv_export: give the grid either as {} or as alpha_deg/speed_m_s/altitude_m", key));
          d[key] = grid;
        }
        const ModelFactoryOptions o = model_options_from(py::none(), d, {});
        const AircraftHandle ac = aircraft ? *aircraft
                                           : py::module_::import("aerolpv").attr("default_aircraft")().cast<AircraftHandle>();
        py::gil_scoped_release release;
        return build_lpv_export(name, ac.ptr, opt, o);
      },
      py::arg("model"), py::arg("aircraft") = py::none(), py::arg("aero") = "reduced",
      py::arg("alpha_deg") = py::none(), py::arg("speed_m_s") = py::none(), py::arg("altitude_m") = py::none(),
      "The export data of a quasi-LPV model: `model` is a name ('jacobian-grid', 'state',\n"
      "'function'; built with make_model's keyword options, the grid from alpha_deg /\n"
      "speed_m_s / altitude_m), or a GriddedLpvModel, FunctionSubstitutionModel, or\n"
      "StateTransformationModel (evaluated on the grid alpha_deg x speed_m_s x altitude_m,\n"
      "default the Jacobian grid's). Returns an LpvExport.");

  m.def(
      "export_lpv_model",
      [](py::object model, const std::string& path, std::optional<std::string> format,
         std::optional<AircraftHandle> aircraft, py::handle aero, py::handle alpha_deg, py::handle speed_m_s,
         py::handle altitude_m, py::kwargs kw) {
        const LpvExportFormat f = format_for(format, path);
        check_writable(path);
        py::object e = py::module_::import("aerolpv._core")
                           .attr("lpv_export")(model, aircraft ? py::cast(*aircraft) : py::none(), aero, alpha_deg,
                                               speed_m_s, altitude_m, **kw);
        const LpvExport& data = e.cast<const LpvExport&>();
        py::gil_scoped_release release;
        return write_lpv_export(data, f, path);
      },
      py::arg("model"), py::arg("path"), py::arg("format") = py::none(), py::arg("aircraft") = py::none(),
      py::arg("aero") = "reduced", py::arg("alpha_deg") = py::none(), py::arg("speed_m_s") = py::none(),
      py::arg("altitude_m") = py::none(),
      "lpv_export(model, ...).write(path, format): builds and writes in one call (the\n"
      "Python form of `aerolpv export --model NAME --format FORMAT --out FILE`).");

  m.def(
      "read_lpv_export",
      [](const std::string& path) { return read_lpv_export(path); },
      py::arg("path"),
      "Reads an export written by write() (.mat v5/v7.3 or .json) back into an LpvExport.\n"
      "Raises DataError naming the file and the missing or malformed variable.");
}

}  // namespace aerolpv::python

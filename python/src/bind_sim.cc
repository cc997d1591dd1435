// SPDX-License-Identifier: Apache-2.0
// Simulation (sim/simulator.h), input signals (sim/signals.h), models as
// Python objects (model/dynamic_model.h), the simulation CSV
// (io/simulation_csv.h) and the error index (analysis/error_index.h).

#include <filesystem>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "aerolpv/trim/paper_point.h"
#include "aerolpv/analysis/error_index.h"
#include "aerolpv/core/error.h"
#include "aerolpv/core/units.h"
#include "aerolpv/io/atomic_file.h"
#include "aerolpv/io/simulation_csv.h"
#include "aerolpv/model/nonlinear_model.h"
#include "aerolpv/sim/signals.h"
#include "aerolpv/sim/simulator.h"
#include "aerolpv/model/display_units.h"
#include "aerolpv/pipeline/trimmed_simulation.h"
#include "aerolpv/trim/trim.h"
#include "bind_grid.h"
#include "bind_options.h"
#include "bind_sim.h"

namespace aerolpv::python {

namespace {

using units::kDegToRad;
using units::kRadToDeg;

std::vector<std::string> to_specs(py::handle inputs) {
  std::vector<std::string> specs;
  if (inputs.is_none()) return specs;
  if (py::isinstance<py::str>(inputs)) return {inputs.cast<std::string>()};
  for (py::handle h : inputs) {
    if (!py::isinstance<py::str>(h)) {
      throw InputError(fmt::format("inputs must be a list of spec strings like 'elevator=step:2:-0.5', got a {}",
                                   py::str(py::type::handle_of(h).attr("__name__")).cast<std::string>()));
    }
    specs.push_back(h.cast<std::string>());
  }
  return specs;
}

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : "; ") + s;
  return out;
}

/// `inputs`: None, a spec string, a list of spec strings or an InputSignals.
InputSignals to_signals(py::handle inputs, const std::string& base_dir, std::string* description) {
  if (py::isinstance<InputSignals>(inputs)) {
    if (description) *description = "(InputSignals)";
    return inputs.cast<InputSignals>();
  }
  const std::vector<std::string> specs = to_specs(inputs);
  if (description) *description = join(specs);
  return parse_input_specs(specs, base_dir.empty() ? std::filesystem::current_path()
                                                   : std::filesystem::path(base_dir));
}

/// The simulation options from Python: `options` a SimulationOptions, a dict
/// or None, with keyword overrides (`rate_hz` is the old name of
/// `output_rate_hz`); validated.
SimulationOptions simulation_options_from(py::handle options, const py::kwargs& overrides) {
  py::dict kw;
  for (const auto& [key, value] : overrides) {
    const std::string k = py::str(key);
    kw[py::str(k == "rate_hz" ? "output_rate_hz" : k)] = value;
  }
  SimulationOptions o = options_from(options, kw, SimulationOptions{}, "options");
  o.Validate();
  return o;
}

/// A state column in its display unit (model/display_units.h).
Eigen::VectorXd column(const PySimulationResult& r, int i) {
  return r.x.col(i) * kStateDisplay[static_cast<size_t>(i)].from_si;
}

/// An input column in its display unit.
Eigen::VectorXd input_column(const PySimulationResult& r, int i) {
  return r.u.col(i) * kInputDisplay[static_cast<size_t>(i)].from_si;
}

/// (t, states) of a SimulationResult or a (t, x) pair of arrays.
void to_run(py::handle obj, const char* name, std::vector<double>& t, std::vector<StateVectord>& x) {
  if (py::isinstance<PySimulationResult>(obj)) {
    const auto& r = obj.cast<const PySimulationResult&>();
    t = r.raw.time_s;
    x = r.raw.states;
    return;
  }
  if (!py::isinstance<py::tuple>(obj) || py::len(obj) != 2) {
    throw InputError(fmt::format("{} must be a SimulationResult or a tuple (t, x) of arrays", name));
  }
  py::tuple tup = obj.cast<py::tuple>();
  const std::string tn = std::string(name) + "[0] (t)";
  const std::string xn = std::string(name) + "[1] (x)";
  const Eigen::VectorXd tv = to_vector(tup[0], tn.c_str());
  const Eigen::MatrixXd xm = to_matrix(tup[1], xn.c_str(), static_cast<int>(tv.size()), kNumStates);
  t.assign(tv.data(), tv.data() + tv.size());
  x.resize(static_cast<size_t>(tv.size()));
  for (Eigen::Index k = 0; k < tv.size(); ++k) x[static_cast<size_t>(k)] = xm.row(k).transpose();
}

}  // namespace

PySimulationResult make_result(SimulationResult r, std::optional<TrimResult> trim, AircraftPtr ac,
                               AeroOptions aero, std::string model_name, std::string inputs) {
  PySimulationResult out;
  const auto n = static_cast<Eigen::Index>(r.time_s.size());
  out.t.resize(n);
  out.x.resize(n, kNumStates);
  out.u.resize(n, kNumInputs);
  for (Eigen::Index k = 0; k < n; ++k) {
    const auto ks = static_cast<size_t>(k);
    out.t(k) = r.time_s[ks];
    out.x.row(k) = r.states[ks].transpose();
    out.u.row(k) = r.inputs[ks].transpose();
  }
  out.raw = std::move(r);
  out.trim = std::move(trim);
  out.aircraft = std::move(ac);
  out.aero = aero;
  out.model_name = std::move(model_name);
  out.inputs_description = std::move(inputs);
  return out;
}

void bind_sim(py::module_& m) {
  bind_options<SimulationOptions>(
      m, "SimulationOptions",
      "Settings of simulate() and simulate_model() (sim/simulator.h): the integrator\n"
      "('dopri5' adaptive, 'rk4' fixed step), the simulated time, the output rate and the\n"
      "integrator's tolerances and steps. The same fields as the CLI's simulation flags and\n"
      "the JSON form. Example: SimulationOptions(duration_s=20, integrator='rk4')");
  // ------------------------------------------------------------ signals
  py::class_<InputSignals>(
      m, "InputSignals",
      "Input increments added to the trim controls, per channel (sim/signals.h). Build\n"
      "with parse_input_specs(['elevator=step:2:-0.5', ...]). Amplitudes in the specs are in\n"
      "deg (elevator, stabilizer) and N per engine (thrust); values returned here are SI.")
      .def(
          "increment_at",
          [](const InputSignals& s, double t_s) {
            return Eigen::VectorXd(s.increment_at(finite("t_s", t_s)));
          },
          py::arg("t_s"), "Increment [elevator rad, stabilizer rad, thrust N] at t_s (right-continuous).")
      .def(
          "increment_left_of",
          [](const InputSignals& s, double t_s) {
            return Eigen::VectorXd(s.increment_left_of(finite("t_s", t_s)));
          },
          py::arg("t_s"), "Left limit of the increment at t_s.")
      .def(
          "increments",
          [](const InputSignals& s, py::handle t) {
            const Eigen::VectorXd tv = to_vector(t, "t");
            SampleMatrix3 out(tv.size(), kNumInputs);
            for (Eigen::Index k = 0; k < tv.size(); ++k) out.row(k) = s.increment_at(tv(k)).transpose();
            return out;
          },
          py::arg("t"), "Increments at each time of a 1-D array t (s): shape (N, 3), SI.")
      .def("discontinuities", &InputSignals::discontinuities, py::arg("t0_s"), py::arg("t1_s"),
           "Breakpoints of all signals strictly inside (t0_s, t1_s), s, ascending.")
      .def_property_readonly("piecewise_constant", &InputSignals::piecewise_constant)
      .def_property_readonly("empty", &InputSignals::empty)
      .def("__repr__", [](const InputSignals& s) {
        std::string d;
        for (const auto* ch : {&s.elevator, &s.stabilizer, &s.thrust}) {
          for (const Signal& sig : *ch) d += (d.empty() ? "" : ", ") + sig.description();
        }
        return "<InputSignals " + (d.empty() ? std::string("(none)") : d) + ">";
      });

  m.def(
      "parse_input_specs",
      [](py::handle specs, const std::string& base_dir) {
        return to_signals(specs, base_dir, nullptr);
      },
      py::arg("specs"), py::arg("base_dir") = "",
      "Parses input specs (the CLI's --input grammar): 'elevator=step:T:DEG',\n"
      "'stabilizer=pulses:T0-T1:DEG,...', 'stabilizer=doublet:T0:HALF_WIDTH_S:DEG',\n"
      "'thrust=step:T:N', 'elevator=csv:FILE' (relative to base_dir, default the current\n"
      "directory). Raises InputError quoting the spec for a malformed one, DataError for a\n"
      "bad CSV file.");

  // ------------------------------------------------------------ models
  py::class_<DynamicModel, ModelPtr>(
      m, "DynamicModel",
      "A simulatable model xdot = f(t, x, u) on the five states and three inputs\n"
      "(model/dynamic_model.h): the nonlinear model or a quasi-LPV model (make_model).")
      .def_property_readonly("name", &DynamicModel::name)
      .def(
          "derivatives",
          [](const DynamicModel& model, double t_s, py::handle x, py::handle u) {
            const StateVectord xs = to_state(x, "x");
            const InputVectord us = to_input(u, "u");
            StateVectord xdot;
            EvalDiagnostics diag;
            model.derivatives(finite("t_s", t_s), xs, us, xdot, diag);
            if (diag.stop_requested) throw Error(diag.stop_message);
            return to_numpy(xdot.data(), kNumStates);
          },
          py::arg("t_s"), py::arg("x"), py::arg("u"),
          "xdot at time t_s (s), state x (5,) and absolute input u (3,), SI. Raises\n"
          "aerolpv.Error with the model's message if the model cannot go on there (e.g. no\n"
          "trim for a State Transformation model).")
      .def("__repr__", [](const DynamicModel& model) { return "<aerolpv.DynamicModel '" + model.name() + "'>"; });

  m.def(
      "nonlinear_model",
      [](const AircraftHandle& a, py::handle aero) -> ModelPtr {
        return std::make_shared<NonlinearModel>(a.ptr, to_aero(aero));
      },
      py::arg("aircraft"), py::arg("aero") = "reduced", "The nonlinear model as a DynamicModel.");

  m.def("model_names", &model_names, "The model names simulate() and make_model() accept.");

  // ------------------------------------------------------------ summary
  py::class_<SimulationSummary>(
      m, "SimulationSummary",
      "What happened in a simulation (sim/simulator.h). str() brief, repr() full report.")
      .def_property_readonly("status", [](const SimulationSummary& s) { return std::string(to_string(s.status)); },
                             "'completed', 'stopped_by_model', 'step_size_collapse', "
                             "'non_finite_state', 'interrupted', 'completed_outside_data' or 'left_data'.")
      .def_property_readonly("completed", &SimulationSummary::completed,
                             "True when the run reached its end (status 'completed' or 'completed_outside_data').")
      .def_property_readonly("left_data", &SimulationSummary::left_data,
                             "True when the state left the data of a table (see data_exit).")
      .def_property_readonly(
          "data_exit",
          [](const SimulationSummary& s) -> py::object {
            if (!s.left_data()) return py::none();
            return json_to_dict(s.to_json()["left_data"]);
          },
          "Where the state first left the data: a dict {table, variable, value, lo, hi, time_s, "
          "inside_time_s} (the first accepted state outside, and the accepted state before it), or None.")
      .def_property_readonly("data_exit_report", &SimulationSummary::DataExitReport,
                             "'left the data of table ... at t = ... s: ...', or '' when it never left.")
      .def_readonly("message", &SimulationSummary::message)
      .def_readonly("model_name", &SimulationSummary::model_name)
      .def_readonly("final_time_s", &SimulationSummary::final_time_s)
      .def_readonly("output_samples", &SimulationSummary::output_samples)
      .def_readonly("segments", &SimulationSummary::segments)
      .def_readonly("accepted_steps", &SimulationSummary::accepted_steps)
      .def_readonly("rejected_steps", &SimulationSummary::rejected_steps)
      .def_readonly("rhs_evaluations", &SimulationSummary::rhs_evaluations)
      .def_readonly("min_step_s", &SimulationSummary::min_step_s)
      .def_readonly("max_step_s", &SimulationSummary::max_step_s)
      .def_readonly("clamped_lookups", &SimulationSummary::clamped_lookups)
      .def_readonly("first_clamped_table", &SimulationSummary::first_clamped_table)
      .def_readonly("trim_failures", &SimulationSummary::trim_failures)
      .def_readonly("first_trim_failure_time_s", &SimulationSummary::first_trim_failure_time_s)
      .def_readonly("wall_time_s", &SimulationSummary::wall_time_s)
      .def("brief_report", &SimulationSummary::BriefReport)
      .def("full_report", &SimulationSummary::FullReport)
      .def("to_dict", [](const SimulationSummary& s) { return json_to_dict(s.to_json()); })
      .def("__str__", &SimulationSummary::BriefReport)
      .def("__repr__", &SimulationSummary::FullReport);

  // ------------------------------------------------------------ result
  py::class_<PySimulationResult> result_class(
      m, "SimulationResult",
      "Samples of a simulation as numpy arrays: t (N,) s; x (N, 5) SI states [alpha rad,\n"
      "q rad/s, V m/s, theta rad, h m]; u (N, 3) absolute inputs [elevator rad, stabilizer\n"
      "rad, thrust N per engine] (read-only views). Named accessors in user units\n"
      "(alpha_deg, q_deg_s, speed_m_s, theta_deg, altitude_m, elevator_deg, stabilizer_deg,\n"
      "thrust_n), the summary, and the trim the run started from.");
  // One accessor per state and input, named and scaled by model/display_units.h.
  for (int i = 0; i < kNumStates; ++i) {
    const DisplayQuantity& d = kStateDisplay[static_cast<size_t>(i)];
    result_class.def_property_readonly(std::string(d.name).c_str(),
                                       [i](const PySimulationResult& r) { return column(r, i); },
                                       fmt::format("{}, {}, shape (N,).", kStateNames[static_cast<size_t>(i)], d.unit).c_str());
  }
  for (int i = 0; i < kNumInputs; ++i) {
    const DisplayQuantity& d = kInputDisplay[static_cast<size_t>(i)];
    result_class.def_property_readonly(std::string(d.name).c_str(),
                                       [i](const PySimulationResult& r) { return input_column(r, i); },
                                       fmt::format("{}, {} (thrust per engine), shape (N,).",
                                                   kInputNames[static_cast<size_t>(i)], d.unit).c_str());
  }
  result_class
      .def_property_readonly("t", [](const PySimulationResult& r) -> const Eigen::VectorXd& { return r.t; },
                             "Sample times, s, shape (N,).")
      .def_property_readonly("x", [](const PySimulationResult& r) -> const SampleMatrix5& { return r.x; },
                             "States, shape (N, 5), SI.")
      .def_property_readonly("u", [](const PySimulationResult& r) -> const SampleMatrix3& { return r.u; },
                             "Absolute inputs, shape (N, 3), SI.")
      .def_property_readonly("summary", [](const PySimulationResult& r) { return r.raw.summary; })
      .def_property_readonly("completed", [](const PySimulationResult& r) { return r.raw.summary.completed(); })
      .def_readonly("trim", &PySimulationResult::trim, "The TrimResult the run started from (or None).")
      .def_readonly("model_name", &PySimulationResult::model_name)
      .def_readonly("inputs", &PySimulationResult::inputs_description, "The input specs, joined by '; '.")
      .def(
          "to_csv",
          [](const PySimulationResult& r, const std::string& path) {
            if (!r.aircraft) throw InputError("this result has no aircraft attached; cannot write the CSV");
            AtomicFile file(path);
            write_simulation_csv(*r.aircraft, r.aero, r.raw, file.stream());
            file.commit();
          },
          py::arg("path"),
          "Writes the CLI's simulation CSV (time_s, alpha_deg, ..., gamma_deg) atomically.\n"
          "Raises OutputError for an unwritable path.")
      .def("to_dict",
           [](const PySimulationResult& r) {
             py::dict d;
             d["model"] = r.model_name;
             d["inputs"] = r.inputs_description;
             d["summary"] = json_to_dict(r.raw.summary.to_json());
             d["trim"] = r.trim ? py::object(json_to_dict(r.trim->to_json())) : py::object(py::none());
             d["t"] = r.t;
             d["x"] = r.x;
             d["u"] = r.u;
             return d;
           },
           "Summary, trim and the arrays (t, x, u) as a dict.")
      .def("__len__", [](const PySimulationResult& r) { return r.t.size(); })
      .def("__str__", [](const PySimulationResult& r) { return r.raw.summary.BriefReport(); })
      .def("__repr__", [](const PySimulationResult& r) {
        return fmt::format("<aerolpv.SimulationResult model '{}', {} samples, {}>", r.model_name,
                           r.t.size(), r.raw.summary.BriefReport());
      });

  // ------------------------------------------------------------ simulate
  m.def(
      "simulate",
      [](const std::string& model_name, double alpha_deg, double speed_m_s, double altitude_m,
         py::handle inputs, py::handle options, std::optional<AircraftHandle> aircraft, py::handle aero,
         py::handle model_options, const std::string& base_dir, bool allow_unacceptable_trim,
         py::kwargs overrides) {
        TrimmedSimulationOptions o;
        o.model = model_name;
        o.start = {finite("alpha_deg", alpha_deg) * kDegToRad, speed_m_s, altitude_m};
        o.unacceptable_start = allow_unacceptable_trim ? UnacceptableStart::kAccept : UnacceptableStart::kReject;
        o.sim = simulation_options_from(options, overrides);
        // The trim point of `function` / `qlpv-form` defaults to where the run starts.
        o.factory = model_options_from(model_options, py::dict(), factory_options_at({}, o.start));
        // Default: the package's cached built-in B747 (aerolpv.default_aircraft()).
        const AircraftHandle ac =
            aircraft ? *aircraft
                     : py::module_::import("aerolpv").attr("default_aircraft")().cast<AircraftHandle>();
        const AeroOptions opt = to_aero(aero);
        std::string description;
        const InputSignals signals = to_signals(inputs, base_dir, &description);
        TrimmedSimulation run;
        try {
          py::gil_scoped_release release;
          run = run_trimmed_simulation(ac.ptr, opt, o, signals);
        } catch (const InputError& e) {
          const std::string what = e.what();
          if (what.find("is not acceptable") == std::string::npos) throw;
          throw InputError(what + " (pass allow_unacceptable_trim=True to start from it anyway)");
        }
        return make_result(std::move(run.result), run.trim, ac.ptr, opt, run.model_name, description);
      },
      py::arg("model_name") = "nonlinear", py::arg("alpha_deg") = PaperPoint::kAlphaDeg,
      py::arg("speed_m_s") = PaperPoint::kSpeed_m_s, py::arg("altitude_m") = PaperPoint::kAltitude_m,
      py::arg("inputs") = py::none(), py::arg("options") = py::none(), py::arg("aircraft") = py::none(),
      py::arg("aero") = "reduced", py::arg("model_options") = py::none(), py::arg("base_dir") = "",
      py::arg("allow_unacceptable_trim") = false,
      "Trims in paper mode at (alpha_deg, speed_m_s, altitude_m), builds the model\n"
      "`model_name` (see model_names(): 'nonlinear' and the quasi-LPV models) at that trim,\n"
      "applies the input increments `inputs` (spec strings as the CLI's --input, e.g.\n"
      "['elevator=step:2:-0.5'], or an InputSignals) and integrates (pipeline/trimmed_simulation.h,\n"
      "the CLI's path). options: a SimulationOptions (or a dict of its fields); keyword\n"
      "arguments set single fields on top: simulate(duration_s=20, integrator='rk4',\n"
      "fixed_step_s=0.01) (rate_hz: the old name of output_rate_hz). model_options: a\n"
      "ModelFactoryOptions or a dict of its fields, its trim point defaulting to the start.\n"
      "aircraft: default default_aircraft(). Returns a SimulationResult; a run that stops\n"
      "early is reported in its summary, never raised. Raises InputError for bad arguments\n"
      "or a trim that is not acceptable (unless allow_unacceptable_trim=True), TypeError for\n"
      "an unknown option.");

  m.def(
      "simulate_model",
      [](const ModelPtr& model, py::handle x0, py::handle u_trim, py::handle inputs, py::handle options,
         const std::string& base_dir, std::optional<AircraftHandle> aircraft, py::handle aero,
         py::kwargs overrides) {
        if (!model) throw InputError("model is None");
        const SimulationOptions o = simulation_options_from(options, overrides);
        const StateVectord x = to_state(x0, "x0");
        const InputVectord u = to_input(u_trim, "u_trim");
        std::string description;
        const InputSignals signals = to_signals(inputs, base_dir, &description);
        SimulationResult r;
        {
          py::gil_scoped_release release;
          r = simulate(*model, x, u, signals, o);
        }
        return make_result(std::move(r), std::nullopt, aircraft ? aircraft->ptr : nullptr, to_aero(aero),
                           model->name(), description);
      },
      py::arg("model"), py::arg("x0"), py::arg("u_trim"), py::arg("inputs") = py::none(),
      py::arg("options") = py::none(), py::arg("base_dir") = "", py::arg("aircraft") = py::none(),
      py::arg("aero") = "reduced",
      "Simulates a DynamicModel from any state x0 (5,) with inputs u_trim (3,) + the\n"
      "increments `inputs` (SI vectors; options and keyword overrides as simulate()). Pass\n"
      "`aircraft` (and aero) to be able to write the CSV with to_csv().");

  // ------------------------------------------------------------ error index
  py::class_<ErrorIndex>(m, "ErrorIndex",
                         "The error index of Marcos & Balas eqs. (34)-(35) (analysis/error_index.h):\n"
                         "J (5,) in the paper's order J1 alpha, J2 V, J3 h, J4 theta, J5 q, and their sum.")
      .def_property_readonly("J", [](const ErrorIndex& e) {
        return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(e.j.data(), 5));
      }, "J_1..J_5 (alpha, V, h, theta, q).")
      .def_property_readonly_static("names", [](py::object) {
        py::tuple t(5);
        for (size_t i = 0; i < 5; ++i) t[i] = py::str(ErrorIndex::kNames[i]);
        return t;
      })
      .def_readonly("sum", &ErrorIndex::sum, "J = sum of J_i (the paper's 'average' column).")
      .def_readonly("t_final_s", &ErrorIndex::t_final_s)
      .def_readonly("t_common_s", &ErrorIndex::t_common_s)
      .def_readonly("coverage", &ErrorIndex::coverage, "t_common / t_final (1 for a complete run).")
      .def_readonly("samples", &ErrorIndex::samples)
      .def_readonly("floored_samples", &ErrorIndex::floored_samples)
      .def("brief_report", &ErrorIndex::BriefReport)
      .def("to_dict", [](const ErrorIndex& e) { return json_to_dict(e.to_json()); })
      .def("__str__", &ErrorIndex::BriefReport)
      .def("__repr__", [](const ErrorIndex& e) { return "<aerolpv.ErrorIndex " + e.BriefReport() + ">"; });

  m.def(
      "error_index",
      [](py::handle reference, py::handle other, double theta_floor_deg, double altitude_floor_m,
         double speed_floor_m_s) {
        std::vector<double> tr, to;
        std::vector<StateVectord> xr, xo;
        to_run(reference, "reference", tr, xr);
        to_run(other, "other", to, xo);
        ErrorIndexOptions o;
        o.theta_floor_rad = finite("theta_floor_deg", theta_floor_deg) * kDegToRad;
        o.altitude_floor_m = altitude_floor_m;
        o.speed_floor_m_s = speed_floor_m_s;
        o.Validate();
        return error_index(tr, xr, to, xo, o);
      },
      py::arg("reference"), py::arg("other"), py::arg("theta_floor_deg") = 1.0,
      py::arg("altitude_floor_m") = 1.0, py::arg("speed_floor_m_s") = 1.0,
      "The paper's error index of `other` against `reference` (the nonlinear run). Each is a\n"
      "SimulationResult or a tuple (t, x) with t (N,) s and x (N, 5) SI, on the same time\n"
      "grid. Floors replace |theta|, |h|, |V| of the reference where they are smaller.\n"
      "Raises InputError for different grids, empty or non-finite runs.");
}

}  // namespace aerolpv::python

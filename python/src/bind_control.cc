// SPDX-License-Identifier: Apache-2.0
// Python binding of the 747 LPV flight-control study
// (studies/b747_lpv_control/study.h): `aerolpv.control_study`.

#include "bind_common.h"

#include <filesystem>

#include "aerolpv/aircraft/aircraft_loader.h"
#include "b747_lpv_control/study.h"
#include "marcos_balas_2001/paper_data.h"

namespace aerolpv::python {

void bind_control_study(py::module_& m) {
  m.def(
      "_control_study",
      [](const std::string& out, const std::vector<std::string>& scenarios, const std::vector<double>& speed_grid_m_s,
         const std::vector<double>& altitude_grid_m, bool sensor_noise, const std::string& data_dir) {
        const Aircraft ac = load_b747(data_dir);
        const std::filesystem::path data = data_dir.empty() ? default_data_dir() : std::filesystem::path(data_dir);
        const PaperData paper = load_paper_data(data / "paper");
        studies::b747_control::ControlStudyOptions o;
        o.scenarios = scenarios;
        if (!speed_grid_m_s.empty()) o.envelope.speed_m_s = speed_grid_m_s;
        if (!altitude_grid_m.empty()) o.envelope.altitude_m = altitude_grid_m;
        o.closed_loop.sensor_noise = sensor_noise;
        studies::b747_control::ControlStudyResult r;
        {
          py::gil_scoped_release release;
          r = studies::b747_control::run_control_study(ac, paper, o);
          if (!out.empty()) studies::b747_control::write_control_study_data(r, out);
        }
        nlohmann::json j = r.to_json();
        j["timing"] = r.timing;
        return std::make_pair(json_to_py(j), py::cast(std::make_shared<studies::b747_control::ControlStudyResult>(std::move(r))));
      },
      py::arg("out"), py::arg("scenarios"), py::arg("speed_grid_m_s"), py::arg("altitude_grid_m"),
      py::arg("sensor_noise"), py::arg("data_dir"));
  py::class_<studies::b747_control::ControlStudyResult, std::shared_ptr<studies::b747_control::ControlStudyResult>>(
      m, "_ControlStudyResult")
      .def("write", [](const studies::b747_control::ControlStudyResult& r, const std::string& dir, bool figures) {
        studies::b747_control::write_control_study(r, dir, figures);
      });
}

}  // namespace aerolpv::python

// SPDX-License-Identifier: Apache-2.0
// The compiled part of the `aerolpv` Python package: `aerolpv._core`.
// One bind_<area>.cc per C++ area (Drake / Pinocchio style); the pure-Python
// package (python/aerolpv/__init__.py) re-exports everything and adds plots.

#include "bind_common.h"

#include <string>

#include "aerolpv/version.h"

PYBIND11_MODULE(_core, m) {
  namespace ap = aerolpv::python;
  m.doc() =
      "aerolpv._core: bindings of the aerolpv C++ library (B747 longitudinal model, trim,\n"
      "linearisation, quasi-LPV models, simulation, export). Use the `aerolpv` package.";
  m.attr("__version__") = std::string(aerolpv::kVersion);
  ap::bind_errors(m);
  ap::bind_aircraft(m);
  ap::bind_trim(m);
  ap::bind_linear(m);
  ap::bind_sim(m);
  ap::bind_qlpv(m);
  ap::bind_io(m);
  ap::bind_lpv(m);
  ap::bind_control_study(m);
}

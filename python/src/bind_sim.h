// SPDX-License-Identifier: Apache-2.0
/// @file
/// The simulation result as Python sees it (numpy arrays and the context
/// needed to write the CLI's CSV), and the hook that builds a simulatable
/// model by name (bind_qlpv.cc: the nonlinear model and the quasi-LPV models).
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>

#include "aerolpv/model/dynamic_model.h"
#include "aerolpv/sim/simulator.h"
#include "aerolpv/trim/trim.h"
#include "bind_aircraft.h"

namespace aerolpv::python {

using SampleMatrix5 = Eigen::Matrix<double, Eigen::Dynamic, kNumStates, Eigen::RowMajor>;
using SampleMatrix3 = Eigen::Matrix<double, Eigen::Dynamic, kNumInputs, Eigen::RowMajor>;

/// `aerolpv.SimulationResult`.
struct PySimulationResult {
  SimulationResult raw;           ///< as returned by aerolpv::simulate
  Eigen::VectorXd t;              ///< N sample times, s
  SampleMatrix5 x;                ///< N x 5 states, SI
  SampleMatrix3 u;                ///< N x 3 absolute inputs, SI
  std::optional<TrimResult> trim; ///< the trim the run started from (simulate() only)
  AircraftPtr aircraft;           ///< for the CSV's derived columns
  AeroOptions aero;
  std::string model_name;
  std::string inputs_description;
};

/// Wraps a C++ result.
PySimulationResult make_result(SimulationResult r, std::optional<TrimResult> trim, AircraftPtr ac,
                               AeroOptions aero, std::string model_name, std::string inputs);

/// A model handle bound to Python (`aerolpv.DynamicModel`).
using ModelPtr = std::shared_ptr<DynamicModel>;

/// The model names make_model and simulate accept.
std::vector<std::string> model_names();

}  // namespace aerolpv::python

// SPDX-License-Identifier: Apache-2.0
/// @file
/// The nonlinear B747 longitudinal model as a simulatable DynamicModel: the
/// aircraft data (shared, immutable) plus the aerodynamic options.
#pragma once

#include <memory>

#include "aerolpv/model/dynamic_model.h"
#include "aerolpv/model/longitudinal_dynamics.h"

namespace aerolpv {

/// `xdot = f(x, u)` of longitudinal_dynamics.h, behind the DynamicModel
/// interface. Holds a shared pointer to the aircraft so that many models and
/// threads share one copy of the tables.
class NonlinearModel final : public DynamicModel {
 public:
  NonlinearModel(std::shared_ptr<const Aircraft> aircraft, AeroOptions options)
      : aircraft_(std::move(aircraft)), options_(options) {}

  std::string name() const override { return "nonlinear"; }

  void derivatives(double t_s, const StateVectord& x, const InputVectord& u, StateVectord& xdot,
                   EvalDiagnostics& diag) const override;

  const Aircraft& aircraft() const { return *aircraft_; }
  const std::shared_ptr<const Aircraft>& aircraft_ptr() const { return aircraft_; }
  const AeroOptions& options() const { return options_; }

 private:
  std::shared_ptr<const Aircraft> aircraft_;
  AeroOptions options_;
};

}  // namespace aerolpv

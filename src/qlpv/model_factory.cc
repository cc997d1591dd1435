// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/qlpv/model_factory.h"

#include <fmt/format.h>

#include "aerolpv/core/error.h"
#include "aerolpv/core/validate.h"
#include "aerolpv/model/nonlinear_model.h"
#include "aerolpv/qlpv/function_substitution_model.h"
#include "aerolpv/qlpv/jacobian_grid_model.h"
#include "aerolpv/qlpv/jacobian_model.h"
#include "aerolpv/qlpv/qlpv_form_model.h"
#include "aerolpv/qlpv/state_transformation_model.h"

namespace aerolpv {

void ModelFactoryOptions::Validate() const {
  validate_options(*this, "ModelFactoryOptions");
  jacobian_grid.Validate();
  function_grid.Validate();
  // function_grid's own gamma, method and lambda are not used (make_model
  // takes the fields above): a value there that differs is an error, not a
  // silent override.
  const FunctionDecompositionOptions defaults;
  if (function_grid.gamma != defaults.gamma && function_grid.gamma != gamma) {
    throw InputError(fmt::format("ModelFactoryOptions.function_grid.gamma = {} is not used: set "
                                 "ModelFactoryOptions.gamma (now {})", function_grid.gamma, gamma));
  }
  if (function_grid.method != defaults.method && function_grid.method != decomposition_method) {
    throw InputError(fmt::format("ModelFactoryOptions.function_grid.method = {} is not used: set "
                                 "ModelFactoryOptions.decomposition_method (now {})",
                                 enum_name(function_grid.method), enum_name(decomposition_method)));
  }
  if (function_grid.lambda != defaults.lambda && function_grid.lambda != lambda) {
    throw InputError(fmt::format("ModelFactoryOptions.function_grid.lambda = {} is not used: set "
                                 "ModelFactoryOptions.lambda (now {})", function_grid.lambda, lambda));
  }
}

std::unique_ptr<DynamicModel> make_model(std::string_view name, std::shared_ptr<const Aircraft> aircraft,
                                         const AeroOptions& aero, const ModelFactoryOptions& options) {
  bool known = false;
  for (std::string_view n : kModelNames) known = known || n == name;
  if (!known) {
    std::string allowed;
    for (std::string_view n : kModelNames) allowed += (allowed.empty() ? "" : ", ") + std::string(n);
    throw InputError(fmt::format("unknown model '{}': allowed models are {}", name, allowed));
  }
  if (!aircraft) throw InputError("make_model: the aircraft is null");
  options.Validate();

  const RetrimOptions retrim = retrim_options(options);

  if (name == "nonlinear") return std::make_unique<NonlinearModel>(std::move(aircraft), aero);
  if (name == "qlpv-form") {
    // Level-flight expansion point: theta_eq = alpha_eq, q_eq = 0.
    return std::make_unique<QlpvFormModel>(std::move(aircraft), aero, options.trim_alpha_rad, 0.0);
  }
  if (name == "jacobian") {
    JacobianModelOptions o;
    o.retrim = retrim;
    return std::make_unique<JacobianModel>(std::move(aircraft), aero, o);
  }
  if (name == "jacobian-grid") {
    JacobianGridModelOptions o;
    o.grid = options.jacobian_grid;
    if (options.insert_trim_point && !o.grid.insert_point) {
      o.grid.insert_point = Eigen::Vector3d(options.trim_alpha_rad, options.trim_speed_m_s, options.trim_altitude_m);
    }
    o.policy = retrim.policy;
    o.criterion = options.grid_failure_criterion;
    return std::make_unique<JacobianGridModel>(std::move(aircraft), aero, o);
  }
  if (name == "state") {
    StateTransformationOptions o;
    o.retrim = retrim;
    return std::make_unique<StateTransformationModel>(std::move(aircraft), aero, o);
  }
  return std::make_unique<FunctionSubstitutionModel>(std::move(aircraft), aero, function_substitution_options(options));
}

RetrimOptions retrim_options(const ModelFactoryOptions& options) {
  RetrimOptions retrim;
  retrim.policy = options.trim_failure_policy;
  retrim.criterion = options.trim_failure_criterion;
  return retrim;
}

FunctionSubstitutionOptions function_substitution_options(const ModelFactoryOptions& options) {
  FunctionSubstitutionOptions o;
  o.trim_alpha_rad = options.trim_alpha_rad;
  o.trim_speed_m_s = options.trim_speed_m_s;
  o.trim_altitude_m = options.trim_altitude_m;
  o.decomposition = options.function_grid;
  o.decomposition.gamma = options.gamma;
  o.decomposition.method = options.decomposition_method;
  o.decomposition.lambda = options.lambda;
  return o;
}

}  // namespace aerolpv

// SPDX-License-Identifier: Apache-2.0
/// @file
/// Builds any simulatable model by name, for the CLI (`aerolpv simulate
/// --model NAME ...`) and the Python bindings: `nonlinear`, `qlpv-form`,
/// `jacobian`, `jacobian-grid`, `state`, `function`.
///
/// | name            | model                                   | options used                                  |
/// |-----------------|-----------------------------------------|-----------------------------------------------|
/// | `nonlinear`     | model/nonlinear_model.h                 | -                                             |
/// | `qlpv-form`     | eq. (31) form, qlpv/qlpv_form_model.h   | trim point: theta_eq = trim alpha, q_eq = 0   |
/// | `jacobian`      | re-trimming Jacobian, jacobian_model.h  | trim failure policy / criterion               |
/// | `jacobian-grid` | gridded Jacobian, jacobian_grid_model.h | jacobian_grid, trim point (a node), policy, grid criterion |
/// | `state`         | state_transformation_model.h            | trim failure policy / criterion               |
/// | `function`      | function_substitution_model.h           | trim point, gamma, method, lambda, function_grid |
///
/// The trim point (`--trim-alpha/--trim-speed/--trim-altitude`) is the
/// Function Substitution trim point, the expansion point of the eq. (31)
/// form (level flight: theta_eq = alpha, q_eq = 0) and a node of the
/// `jacobian-grid` grid: pass the trim the simulation starts from.
#pragma once

#include <array>
#include <memory>
#include <string_view>

#include "aerolpv/trim/paper_point.h"
#include "aerolpv/aero/aero_options.h"
#include "aerolpv/model/aircraft.h"
#include "aerolpv/core/units.h"
#include "aerolpv/model/dynamic_model.h"
#include "aerolpv/qlpv/function_decomposition.h"
#include "aerolpv/qlpv/function_substitution_model.h"
#include "aerolpv/qlpv/gridded_lpv_model.h"
#include "aerolpv/qlpv/trim_failure_policy.h"

namespace aerolpv {

/// The model names make_model() accepts.
inline constexpr std::array<std::string_view, 6> kModelNames = {"nonlinear", "qlpv-form", "jacobian",
                                                                "jacobian-grid", "state", "function"};

/// Options of make_model(); each model uses the fields in the file's table.
/// Described once in Serialize (core/options_schema.h): the CLI's model
/// flags (`--trim-alpha`, `--fs-gamma`, `--decomposition`, `--lambda`,
/// `--on-trim-failure`, the grids), the Python class
/// `aerolpv.ModelFactoryOptions` and JSON come from it.
struct ModelFactoryOptions {
  double trim_alpha_rad = PaperPoint::kAlphaRad;     ///< shown as trim_alpha_deg
  double trim_speed_m_s = PaperPoint::kSpeed_m_s;
  double trim_altitude_m = PaperPoint::kAltitude_m;
  double gamma = 0.1;                               ///< Function Substitution band Gamma
  DecompositionMethod decomposition_method = DecompositionMethod::kPerPoint;
  double lambda = 1e-3;                             ///< global LP smoothness weight
  TrimFailurePolicy trim_failure_policy = TrimFailurePolicy::kContinue;
  /// What counts as a trim failure in `jacobian` and `state`.
  TrimFailureCriterion trim_failure_criterion = TrimFailureCriterion::kNotAcceptable;
  /// What counts as a failed grid point in `jacobian-grid` (see
  /// JacobianGridModelOptions::criterion for why the default differs).
  TrimFailureCriterion grid_failure_criterion = TrimFailureCriterion::kNotConverged;
  LpvGridOptions jacobian_grid;                     ///< grid of `jacobian-grid`
  /// Insert the trim point into the `jacobian-grid` axes (unless
  /// jacobian_grid.insert_point is set): a simulation started at that trim is
  /// then at rest in the model (between nodes the interpolated trim is not an
  /// equilibrium).
  bool insert_trim_point = true;
  /// Grid (and insert_trim_point, scales) of `function`. Its gamma, method
  /// and lambda are the fields above: Validate rejects values set here that
  /// differ from them (instead of overriding them silently).
  FunctionDecompositionOptions function_grid;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit(field("trim_alpha_deg", &trim_alpha_rad).shown_in_degrees().on_command_line("trim-alpha")
                 .described("trim point alpha of `function` / `qlpv-form` and a `jacobian-grid` node"));
    a->Visit(field("trim_speed_m_s", &trim_speed_m_s).in_unit("m/s").on_command_line("trim-speed")
                 .described("trim point speed"));
    a->Visit(field("trim_altitude_m", &trim_altitude_m).in_unit("m").on_command_line("trim-altitude")
                 .described("trim point altitude"));
    a->Visit(field("gamma", &gamma).at_least(0).on_command_line("fs-gamma")
                 .described("Function Substitution tolerance Gamma"));
    a->Visit(field("decomposition_method", &decomposition_method).on_command_line("decomposition")
                 .described("Function Substitution LP: per-point or global"));
    a->Visit(field("lambda", &lambda).at_least(0).described("global LP smoothness weight"));
    a->Visit(field("trim_failure_policy", &trim_failure_policy).on_command_line("on-trim-failure")
                 .described("re-trimming models (jacobian, jacobian-grid, state) where trim fails: stop or continue"));
    a->Visit(field("trim_failure_criterion", &trim_failure_criterion)
                 .described("what counts as a trim failure in jacobian and state"));
    a->Visit(field("grid_failure_criterion", &grid_failure_criterion)
                 .described("what counts as a failed node in jacobian-grid"));
    a->Visit(field("insert_trim_point", &insert_trim_point)
                 .described("insert the trim point into the jacobian-grid axes"));
    a->Visit(field("jacobian_grid", &jacobian_grid).described("grid of jacobian-grid"));
    a->Visit(field("function_grid", &function_grid)
                 .described("grid of function (its gamma, method, lambda: the fields above)"));
  }

  /// @throws InputError naming the field.
  void Validate() const;
};

/// The options mapping of the factory, shared with the export builders
/// (qlpv/model_export.h): the re-trim settings of the re-trimming models and
/// the Function Substitution options.
RetrimOptions retrim_options(const ModelFactoryOptions& options);
FunctionSubstitutionOptions function_substitution_options(const ModelFactoryOptions& options);

/// A new model called `name` (one of kModelNames).
/// @throws InputError listing the allowed names for an unknown name, for a
///   null aircraft, invalid options, or a model that cannot be built (e.g. a
///   Function Substitution trim point that does not trim acceptably).
std::unique_ptr<DynamicModel> make_model(std::string_view name, std::shared_ptr<const Aircraft> aircraft,
                                         const AeroOptions& aero, const ModelFactoryOptions& options = {});

}  // namespace aerolpv

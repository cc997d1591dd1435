// SPDX-License-Identifier: Apache-2.0
/// @file
/// The per-model export builders: each quasi-LPV model of qlpv/ (the gridded
/// Jacobian, State Transformation and Function Substitution models) into the
/// model-independent export schema of io/lpv_export.h, which io writes as
/// `.mat`, JSON or CSV. The model-by-name entry points reuse the model
/// factory's options mapping (qlpv/model_factory.h).
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include "aerolpv/io/lpv_export.h"
#include "aerolpv/qlpv/function_substitution_model.h"
#include "aerolpv/qlpv/gridded_lpv_model.h"
#include "aerolpv/qlpv/model_factory.h"
#include "aerolpv/qlpv/scheduling_grid.h"
#include "aerolpv/qlpv/state_transformation_model.h"

namespace aerolpv {

/// The gridded Jacobian model as an export (A, B, x_eq, u_eq, mask =
/// acceptable; fields `xdot_eq`, `converged`).
LpvExport make_lpv_export(const GriddedLpvModel& model, std::string aircraft_name = "",
                          const AeroOptions& aero = {});

/// The State Transformation model evaluated at every point of `grid`
/// (StateTransformationModel::matrices_at, warm-started along alpha): A, B in
/// full-state form (see the file comment), the trim offsets and mask =
/// acceptable trim; fields `a12`, `a22`, `b1`, `b2`, `a22_transformed`,
/// `b2_transformed`, `dw_dz`, `du_dz`, `converged`, `derivatives_valid`.
/// @throws InputError for an invalid grid or a point outside the data range.
LpvExport make_lpv_export(const StateTransformationModel& model, const SchedulingGrid& grid,
                          std::string aircraft_name = "", const AeroOptions& aero = {});

/// The Function Substitution model on its decomposition grid: A(z), B(z)
/// (FunctionSubstitutionModel::matrices at the nodes), the constant trim
/// offsets, mask = every LP of the point solved; fields `f` (5x3 per point),
/// `F`, `eps`, `equality_residual`, `lp_status` (LpStatus codes), `degenerate`,
/// `held_components`, constants `z_eq`, `f_eq`, `gamma` and, when `ac` is
/// given, `trim_acceptable` (the paper-mode trim map on the same grid: where
/// the model extrapolates beyond acceptable trim).
LpvExport make_lpv_export(const FunctionSubstitutionModel& model, const Aircraft* ac = nullptr,
                          const AeroOptions& aero = {});

/// What export_lpv_model / export_model wrote.
/// export_lpv_model(model, format, path) = write_lpv_export(make_lpv_export(model), ...).
LpvExportSummary export_lpv_model(const GriddedLpvModel& model, LpvExportFormat format,
                                  const std::filesystem::path& path);
LpvExportSummary export_lpv_model(const StateTransformationModel& model, const SchedulingGrid& grid,
                                  LpvExportFormat format, const std::filesystem::path& path);
LpvExportSummary export_lpv_model(const FunctionSubstitutionModel& model, LpvExportFormat format,
                                  const std::filesystem::path& path);

/// Builds the export data of the model called `model_name` (`jacobian-grid`,
/// `state` or `function`) with the make_model options: `jacobian_grid` is the
/// grid of `jacobian-grid` and of `state`; `function` uses the trim point,
/// gamma, method, lambda and `function_grid`.
/// @throws InputError for another name (listing the allowed ones) or invalid options.
LpvExport build_lpv_export(std::string_view model_name, std::shared_ptr<const Aircraft> aircraft,
                           const AeroOptions& aero, const ModelFactoryOptions& options = {});

/// The CLI's `aerolpv export --model NAME --format FORMAT --out FILE`:
/// check_writable(path), build_lpv_export, write_lpv_export.
LpvExportSummary export_model(std::string_view model_name, std::shared_ptr<const Aircraft> aircraft,
                              const AeroOptions& aero, const ModelFactoryOptions& options,
                              LpvExportFormat format, const std::filesystem::path& path);

/// The model names build_lpv_export accepts.
inline constexpr std::array<std::string_view, 3> kExportModelNames = {"jacobian-grid", "state",
                                                                      "function"};
}  // namespace aerolpv

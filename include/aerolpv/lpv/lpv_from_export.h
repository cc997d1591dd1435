// SPDX-License-Identifier: Apache-2.0
/// @file
/// aerolpv's own quasi-LPV exports (io/lpv_export.h: `jacobian-grid`,
/// `state`, `function`, from `.mat` or JSON) as gridded LPV systems, so that
/// an exported model can be analysed and used for synthesis (lpv/).
///
/// The system is in deviation variables, `x - x_eq` and `u - u_eq`, with the
/// export's A and B at each node. Its outputs are the five states
/// (C = I, D = 0). The scheduling parameters are `alpha` (rad), `speed`
/// (m/s) and `altitude` (m) on the export's grid, with the given rate bounds,
/// and the export's mask is honoured. Kept apart from the generic lpv/ core,
/// which knows nothing of the aircraft.
#pragma once

#include <array>
#include <filesystem>
#include <limits>
#include <utility>

#include "aerolpv/io/lpv_export.h"
#include "aerolpv/lpv/gridded_lpv_system.h"

namespace aerolpv::lpv {

/// Rate bounds [min, max] of alpha (rad/s), speed (m/s^2) and altitude (m/s).
using ExportRateBounds = std::array<std::pair<double, double>, 3>;

inline constexpr ExportRateBounds kUnboundedRates = {
    std::pair{-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()},
    std::pair{-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()},
    std::pair{-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()}};

/// The export as a gridded LPV system. Throws InputError if the export is
/// invalid (LpvExport::Validate) or every point is masked out.
GriddedLpvSystem lpv_system_from_export(const LpvExport& e, const ExportRateBounds& rates = kUnboundedRates);

/// Reads `.mat` or `.json` (io/lpv_export.h) and converts it.
GriddedLpvSystem read_lpv_system(const std::filesystem::path& path, const ExportRateBounds& rates = kUnboundedRates);

/// Any LPV file aerolpv writes: an LPV system file (lpv/lpv_system_file.h,
/// e.g. a controller) as it is, or a model export (rate-unbounded; set rate
/// bounds with GriddedLpvSystem::with_rate_bounds). @throws DataError.
GriddedLpvSystem load_lpv_system(const std::filesystem::path& path);

}  // namespace aerolpv::lpv

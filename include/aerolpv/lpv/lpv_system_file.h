// SPDX-License-Identifier: Apache-2.0
/// @file
/// Gridded LPV systems (lpv/gridded_lpv_system.h) as files: JSON for Python
/// and people, `.mat` for MATLAB/Octave (LPVTools' pgrid/pss can be built
/// from it; docs/lpv.md). Written atomically, never a partial file. This is
/// how a controller from `aerolpv lpv-synthesize` is saved and how a plant is
/// given to `aerolpv lpv-norm`.
///
/// JSON (`"format": "aerolpv-lpv-system"`, `"version": 1`):
///   `parameters`: [{`name`, `unit`, `grid`: [...], `rate_min`, `rate_max`}]
///   (a rate bound of null is unbounded), `state_names`, `input_names`,
///   `output_names`, `mask` (optional, one flag per node), `nodes`: one
///   {`A`, `B`, `C`, `D`} per node (arrays of rows), first parameter fastest.
///
/// `.mat`: `A` (n x n x N_1 x ... x N_p), `B`, `C`, `D` likewise, `mask`
/// (N_1 x ... x N_p logical), `parameter_names`, `parameter_units`,
/// `state_names`, `input_names`, `output_names` (cells), `grid_1` ... `grid_p`
/// (column vectors), `rate_min`, `rate_max` (p x 1, +-Inf when unbounded),
/// `format` = 'aerolpv-lpv-system'.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "aerolpv/lpv/gridded_lpv_system.h"

namespace aerolpv::lpv {

inline constexpr const char* kLpvSystemFormat = "aerolpv-lpv-system";

nlohmann::json lpv_system_to_json(const GriddedLpvSystem& system);
/// @throws InputError naming `context`, the node and the field.
GriddedLpvSystem lpv_system_from_json(const nlohmann::json& j, const std::string& context = "LPV system");

/// Writes `.json` or `.mat` (by extension; anything else is an InputError).
void write_lpv_system(const GriddedLpvSystem& system, const std::filesystem::path& path);
/// Reads a file written by write_lpv_system. @throws DataError naming the file.
GriddedLpvSystem read_lpv_system_file(const std::filesystem::path& path);
/// Whether `path` is an LPV system file (rather than, e.g., a model export).
bool is_lpv_system_file(const std::filesystem::path& path);

}  // namespace aerolpv::lpv

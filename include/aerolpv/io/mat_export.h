// SPDX-License-Identifier: Apache-2.0
/// @file
/// MATLAB `.mat` files of an LpvExport (io/lpv_export.h), through matio: v5
/// (compressed, what MATLAB, Octave and scipy.io.loadmat read) or v7.3
/// (HDF5). The file is built in a private temporary and then written
/// atomically to its target (io/atomic_file.h): never a partial file.
///
/// ## Variables (top level, so `S = load(file)` gives a struct)
///
/// | variable                       | MATLAB size / class                 | meaning |
/// |--------------------------------|-------------------------------------|---------|
/// | `A`                            | 5 x 5 x Na x Nv x Nh double         | state matrix per grid point, SI |
/// | `B`                            | 5 x 3 x Na x Nv x Nh double         | input matrix per grid point, SI |
/// | `x_eq`, `u_eq`                 | 5 x Na x Nv x Nh, 3 x Na x Nv x Nh  | trim offsets, SI |
/// | `mask`                         | Na x Nv x Nh logical                | usable (acceptable trim) points |
/// | `alpha_deg`, `alpha_rad`, `speed_m_s`, `altitude_m` | N x 1 double   | grid vectors |
/// | `state_names`, `state_units`, `input_names`, `input_units`, `scheduling_names`, `scheduling_units` | 1 x n cell of char | names |
/// | `model`, `description`, `aircraft`, `aero`, `index_order` | char     | metadata |
/// | `field_names`, `field_units`, `field_descriptions` | 1 x n cell of char | the model-specific fields below |
/// | one variable per LpvExportField | shape x Na x Nv x Nh (per point) or shape | e.g. `a12`, `f`, `eps`, `z_eq` |
///
/// Trailing singleton dimensions (a one-point altitude axis) are written as
/// given; MATLAB drops them on load. See docs/export.md for the LPVTools
/// snippet (pgrid, rgrid, pmat, pss).
#pragma once

#include <filesystem>
#include <string>

#include "aerolpv/io/lpv_export.h"
#include "aerolpv/io/mat_file.h"

namespace aerolpv {


/// Writes `data` as a `.mat` file (see the file comment), atomically.
/// @throws InputError for invalid data (LpvExport::Validate), OutputError if
///   matio cannot create or write the file or the target cannot be written.
void write_lpv_mat(const LpvExport& data, const std::filesystem::path& path,
                   MatVersion version = MatVersion::kV5);

/// Reads the variables of write_lpv_mat back (A, B, x_eq, u_eq, mask, the
/// grid, the metadata strings and every field listed in `field_names`), for
/// round-trip checks and for loading an export into C++.
/// @throws DataError naming the file and the variable that is missing or has
///   the wrong size or class.
LpvExport read_lpv_mat(const std::filesystem::path& path);

}  // namespace aerolpv

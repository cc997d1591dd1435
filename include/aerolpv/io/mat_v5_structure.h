// SPDX-License-Identifier: Apache-2.0
/// @file
/// A structural check of a MAT 5 file before matio reads it. matio trusts a
/// variable's header: a crafted file that declares 16.7 million cells in a
/// few bytes makes it allocate and free as many, for seconds (a fuzzer found
/// one). The check walks every variable (inflating compressed ones) and
/// requires each matrix's declared elements to fit in the bytes it declares,
/// through cells and structs to any depth. It reads the MAT 5 layout only
/// (the 128-byte header, tagged data elements, miCOMPRESSED, miMATRIX);
/// values are left to matio. A MAT 7.3 file (HDF5) or a file that is not
/// MAT 5 is left to matio as well.
#pragma once

#include <cstddef>
#include <filesystem>

namespace aerolpv {

/// @param max_inflated_bytes the most a compressed variable may inflate to
/// @throws DataError naming the file, the byte offset of the variable and
///   what does not fit.
void check_mat_v5_structure(const std::filesystem::path& path, std::size_t max_inflated_bytes = 256u << 20);

}  // namespace aerolpv

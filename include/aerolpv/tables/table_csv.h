// SPDX-License-Identifier: Apache-2.0
/// @file
/// Reading lookup tables from the project's CSV format, with validation.
///
/// Format (the data set's, see data/b747/PROVENANCE.md): lines starting with
/// `#` are comments (provenance, units, layout). The first other line is the
/// header. A 1-D table has two columns `<x_name>,value`. A 2-D table has the
/// header `<row_name>\<col_name>,c_0,c_1,...` followed by rows
/// `r_i,z_i0,z_i1,...`. The names carry the units (`alpha_w_deg`, `alt_ft`)
/// and are checked against what the caller expects, so a table in the wrong
/// unit or orientation is rejected. Breakpoints must be strictly increasing
/// and every value finite. Every error names the file and line.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "aerolpv/tables/table.h"

namespace aerolpv {

/// Parses a 1-D table from CSV text. `source` names the text in errors.
/// @throws DataError on any malformed, non-finite or non-monotonic content,
/// or when the header is not `<expected_x>,value`.
Table1D parse_table1d_csv(std::string_view text, const std::string& source,
                          const std::string& table_name, const std::string& expected_x);

/// Parses a 2-D table from CSV text (header `<expected_row>\<expected_col>,...`).
/// @throws DataError as parse_table1d_csv.
Table2D parse_table2d_csv(std::string_view text, const std::string& source,
                          const std::string& table_name, const std::string& expected_row,
                          const std::string& expected_col);

/// Reads and parses a 1-D table file. @throws DataError (missing file too).
Table1D read_table1d_csv(const std::filesystem::path& path, const std::string& table_name,
                         const std::string& expected_x);

/// Reads and parses a 2-D table file. @throws DataError (missing file too).
Table2D read_table2d_csv(const std::filesystem::path& path, const std::string& table_name,
                         const std::string& expected_row, const std::string& expected_col);

/// Largest magnitude of a breakpoint or value in a table file: 1e300, so
/// that the differences the interpolation takes cannot overflow.
inline constexpr double kMaxTableMagnitude = 1e300;

/// Largest data file read_text_file accepts (64 MiB; the largest B747 table
/// is a few kB).
inline constexpr std::uintmax_t kMaxTextFileBytes = 64ull << 20;

/// Reads a whole text file. @throws DataError naming the path if it does not
/// exist, is not a regular file (a FIFO, a device, a directory), is larger
/// than kMaxTextFileBytes or cannot be read.
std::string read_text_file(const std::filesystem::path& path);

}  // namespace aerolpv

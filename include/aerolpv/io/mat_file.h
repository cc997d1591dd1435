// SPDX-License-Identifier: Apache-2.0
/// @file
/// MATLAB `.mat` files through matio, for any writer in aerolpv: named
/// double and logical arrays, text and cell arrays of text, written to a
/// private staging file and then atomically into place (io/atomic_file.h), so
/// a failure never leaves a partial file; and a bounds-checked reader whose
/// errors name the file and the variable. Used by the LPV model exports
/// (io/mat_export.h) and the LPV system files (lpv/lpv_system_file.h).
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace aerolpv {

/// MATLAB file version.
enum class MatVersion {
  kV5,   ///< MAT 5 with zlib compression
  kV73,  ///< MAT 7.3 (HDF5)
};

/// Builds a `.mat` file variable by variable; `commit()` puts it in place.
/// Without commit() (an exception on the way) the target is untouched.
/// @throws OutputError naming the variable or the file.
class MatFileWriter {
 public:
  MatFileWriter(const std::filesystem::path& target, const std::string& header,
                MatVersion version = MatVersion::kV5);
  ~MatFileWriter();
  MatFileWriter(const MatFileWriter&) = delete;
  MatFileWriter& operator=(const MatFileWriter&) = delete;

  /// Column-major `data` with MATLAB dimensions `dims`.
  void doubles(const std::string& name, std::vector<size_t> dims, std::vector<double> data);
  void logicals(const std::string& name, std::vector<size_t> dims, std::vector<uint8_t> data);
  void text(const std::string& name, const std::string& s);
  /// A 1 x n cell array of char.
  void cellstr(const std::string& name, const std::vector<std::string>& items);
  /// Closes the file and writes it atomically to the target.
  void commit();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Reads variables of a `.mat` file (a regular file of at most 1 GiB).
/// @throws DataError naming the file and the variable that is missing or
///   has the wrong size or class.
class MatFileReader {
 public:
  /// `what` names the kind of file in messages ("an export").
  explicit MatFileReader(const std::filesystem::path& path, const std::string& what = "a .mat file");
  ~MatFileReader();
  MatFileReader(const MatFileReader&) = delete;
  MatFileReader& operator=(const MatFileReader&) = delete;

  /// The numeric (double, logical, int32) data of `name`, `count` elements expected.
  std::vector<double> doubles(const char* name, size_t count);
  /// The numeric data of `name` and its MATLAB dimensions.
  std::vector<double> doubles(const char* name, std::vector<size_t>* dims);
  std::string text(const char* name);
  std::vector<std::string> cellstr(const char* name);
  /// A non-empty double vector.
  std::vector<double> axis(const char* name);
  bool has(const char* name);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace aerolpv

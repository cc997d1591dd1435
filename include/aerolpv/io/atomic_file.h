// SPDX-License-Identifier: Apache-2.0
/// @file
/// Output files written atomically: the content goes to a temporary file in
/// the same directory, renamed over the target only when complete, so an
/// interrupted or failed run never leaves a truncated CSV, `.mat` or report.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

namespace aerolpv {

/// A file being written. `stream()` writes to `<target>.tmp-<pid>-<n>`;
/// `commit()` flushes, checks and renames it to the target; the destructor
/// removes the temporary if commit() was not reached (error, exception,
/// interruption).
class AtomicFile {
 public:
  /// Opens the temporary next to `target`.
  /// @throws OutputError naming the path if it cannot be created.
  explicit AtomicFile(std::filesystem::path target, bool binary = false);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  const std::filesystem::path& temporary_path() const { return temp_; }
  const std::filesystem::path& target_path() const { return target_; }

  /// Flushes, closes and renames the temporary to the target.
  /// @throws OutputError if writing or renaming failed.
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temp_;
  std::ofstream out_;
  bool committed_ = false;
};

/// Writes `content` to `target` atomically. @throws OutputError.
void write_file_atomically(const std::filesystem::path& target, const std::string& content);

/// Throws OutputError unless a file can be created at `target` (its directory
/// exists and is writable). Lets a command fail before a long computation.
void check_writable(const std::filesystem::path& target);

}  // namespace aerolpv

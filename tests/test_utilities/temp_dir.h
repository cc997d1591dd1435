// SPDX-License-Identifier: Apache-2.0
// A unique temporary directory for one test, removed in every case.
//
// mkdtemp(3) gives each instance its own fresh directory under
// temp_directory_path() (TMPDIR), so concurrent runs of the same test (two
// ctest -j runs, two worktrees, a sanitizer build beside a normal one) never
// share or clobber each other's files, and a stale directory left by a
// killed run is never reused. The destructor removes the whole tree, also
// when the test fails or throws (a FAIL()/ASSERT_ returns through it). This
// is the scratch-directory helper of the tests (reliability/cli_process.h's
// ScratchDir is the same mkdtemp + remove_all for the process tests): no
// test writes to temp_directory_path() / "fixed_name" (issue 28;
// scripts/check_test_assertions.py, ctest test_assertions, keeps it so).
#pragma once

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace aerolpv::testing {

class TempDir {
 public:
  /// `tag` only makes the name readable (aerolpv_<tag>_XXXXXX).
  explicit TempDir(const std::string& tag = "test") {
    std::string tmpl = (std::filesystem::temp_directory_path() / ("aerolpv_" + tag + "_XXXXXX")).string();
    if (::mkdtemp(tmpl.data()) == nullptr)
      throw std::runtime_error("mkdtemp(" + tmpl + "): " + std::strerror(errno));
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

}  // namespace aerolpv::testing

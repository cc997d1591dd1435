// SPDX-License-Identifier: Apache-2.0
// Shared pieces of the libFuzzer targets (docs/reliability.md, "Fuzzing").
//
// Policy: an aerolpv::Error (DataError, InputError, OutputError) is the
// documented answer to bad input and is swallowed; any other exception
// escapes and libFuzzer reports it as a crash, as it does a sanitizer report,
// a violated invariant (FUZZ_CHECK) or a run longer than -timeout.
#pragma once

#include <stdlib.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace aerolpv::fuzz {

/// Aborts (a crash for libFuzzer) with a message when `cond` is false.
#define FUZZ_CHECK(cond, what)                                                      \
  do {                                                                              \
    if (!(cond)) {                                                                  \
      std::fprintf(stderr, "FUZZ_CHECK failed: %s (%s:%d): %s\n", #cond, __FILE__, \
                   __LINE__, what);                                                 \
      std::abort();                                                                 \
    }                                                                               \
  } while (false)

/// A private scratch directory for this process, removed at exit. In
/// /dev/shm when there is one (a file write there takes ~50 us, in a disk
/// /tmp up to 5 ms: the file-based targets would run 100 times slower).
inline const std::filesystem::path& scratch_dir() {
  static const std::filesystem::path dir = [] {
    std::error_code ec;
    const std::filesystem::path base = std::filesystem::is_directory("/dev/shm", ec) &&
                                               ::access("/dev/shm", W_OK) == 0
                                           ? std::filesystem::path("/dev/shm")
                                           : std::filesystem::temp_directory_path();
    std::string tmpl = (base / "aerolpv_fuzz_XXXXXX").string();
    if (::mkdtemp(tmpl.data()) == nullptr) {
      std::perror("mkdtemp");
      std::abort();
    }
    static std::filesystem::path keep = tmpl;
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(keep, ec);
    });
    return keep;
  }();
  return dir;
}

/// Writes `bytes` to `path` (binary, truncating).
inline void write_bytes(const std::filesystem::path& path, const uint8_t* data, size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) {
    std::perror(path.c_str());
    std::abort();
  }
}

}  // namespace aerolpv::fuzz

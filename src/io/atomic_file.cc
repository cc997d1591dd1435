// SPDX-License-Identifier: Apache-2.0
#include "aerolpv/io/atomic_file.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <system_error>

#include <fmt/format.h>
#include <unistd.h>

#include "aerolpv/core/error.h"

namespace aerolpv {
namespace {

namespace fs = std::filesystem;

fs::path temporary_for(const fs::path& target) {
  static std::atomic<int> counter{0};
  return fs::path(target.string() + fmt::format(".tmp-{}-{}", ::getpid(), counter++));
}

fs::path directory_of(const fs::path& target) {
  const fs::path parent = target.parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

}  // namespace

AtomicFile::AtomicFile(fs::path target, bool binary)
    : target_(std::move(target)), temp_(temporary_for(target_)) {
  std::error_code ec;
  if (fs::is_directory(target_, ec)) {
    throw OutputError(fmt::format("cannot write output file '{}': it is a directory", target_.string()));
  }
  out_.open(temp_, binary ? std::ios::out | std::ios::binary | std::ios::trunc
                          : std::ios::out | std::ios::trunc);
  if (!out_) {
    throw OutputError(fmt::format("cannot write output file '{}': {}", target_.string(),
                                  std::strerror(errno)));
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::error_code ec;
    fs::remove(temp_, ec);
  }
}

void AtomicFile::commit() {
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  if (!ok) {
    throw OutputError(fmt::format("writing '{}' failed (disk full?)", target_.string()));
  }
  std::error_code ec;
  fs::rename(temp_, target_, ec);
  if (ec) {
    throw OutputError(fmt::format("cannot move the output into place at '{}': {}", target_.string(),
                                  ec.message()));
  }
  committed_ = true;
}

void write_file_atomically(const fs::path& target, const std::string& content) {
  AtomicFile f(target);
  f.stream() << content;
  f.commit();
}

void check_writable(const fs::path& target) {
  std::error_code ec;
  const fs::path dir = directory_of(target);
  if (!fs::is_directory(dir, ec)) {
    throw OutputError(fmt::format("cannot write output file '{}': directory '{}' does not exist",
                                  target.string(), dir.string()));
  }
  if (fs::is_directory(target, ec)) {
    throw OutputError(fmt::format("cannot write output file '{}': it is a directory", target.string()));
  }
  if (::access(dir.c_str(), W_OK) != 0) {
    throw OutputError(fmt::format("cannot write output file '{}': directory '{}' is not writable",
                                  target.string(), dir.string()));
  }
}

}  // namespace aerolpv

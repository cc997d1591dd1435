// SPDX-License-Identifier: Apache-2.0
// Runs the aerolpv CLI (AEROLPV_CLI_PATH) through the shell as a user
// would, capturing exit code, stdout and stderr; and a per-process scratch
// directory for the files the tests write. The one CLI-runner helper of the
// tests (reliability/cli_process.h drives processes with signals instead).
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "test_utilities/temp_dir.h"

namespace aerolpv::testing {

struct CliRun {
  int code;
  std::string out;
  std::string err;
};

/// A unique directory of this test process (mkdtemp), created on first use
/// and removed at exit.
inline std::filesystem::path cli_scratch_dir() {
  static const TempDir scratch("cli_test");
  return scratch.path();
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// `aerolpv <args>` (args as shell words); `tag` keeps the capture files of
/// concurrent callers apart.
inline CliRun run_cli(const std::string& args, const std::string& tag = "run") {
  const auto out = cli_scratch_dir() / (tag + ".stdout"), err = cli_scratch_dir() / (tag + ".stderr");
  const std::string cmd = std::string(AEROLPV_CLI_PATH) + " " + args + " >" + out.string() + " 2>" + err.string();
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

}  // namespace aerolpv::testing

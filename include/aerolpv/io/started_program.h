// SPDX-License-Identifier: Apache-2.0
/// @file
/// A program started early that waits on its standard input for the word to
/// go on: `aerolpv reproduce` starts the figure script before the
/// reproduction, so that Python imports matplotlib while the experiments run,
/// and tells it to draw once the data files are written
/// (studies/marcos_balas_2001/figures.h). No shell: argv is passed as it is.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <sys/types.h>

namespace aerolpv {

/// argv as the NULL-terminated array posix_spawn takes (pointing into argv).
std::vector<char*> spawn_argv(const std::vector<std::string>& argv);

/// Waits for child `pid`: its exit status, 128 + N if signal N ended it, 127
/// if it cannot be waited for.
int wait_for_exit(pid_t pid);

/// argv quoted for a POSIX shell ('...' each), for messages.
std::string shell_quoted(const std::vector<std::string>& argv);

class StartedProgram {
 public:
  /// Starts argv[0] (a path, or a name looked up in PATH) with argv[1..], no
  /// shell, its standard input a pipe from this process; started() says
  /// whether that worked.
  explicit StartedProgram(const std::vector<std::string>& argv);
  /// Closes the pipe (the program reads end of file) and waits for it.
  ~StartedProgram();
  StartedProgram(const StartedProgram&) = delete;
  StartedProgram& operator=(const StartedProgram&) = delete;

  bool started() const { return pid_ > 0; }
  /// Writes `line` and a newline to its standard input and closes it. False if
  /// the program is gone (its exit status then tells why); never raises SIGPIPE.
  bool send_and_close(std::string_view line);
  /// Closes its standard input if still open and waits. Exit status: 128 + N
  /// if signal N ended it, 127 if it never started.
  int wait();

 private:
  pid_t pid_ = -1;
  int stdin_fd_ = -1;
  int status_ = 127;
  void close_stdin();
};

}  // namespace aerolpv

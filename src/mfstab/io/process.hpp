// Running another program (Gmsh, LAMMPS) without a shell: fork and exec with an argument vector, so
// that no character of a path or a value is ever interpreted (spaces, quotes, $, newlines reach
// the program as they are). The program runs in a given working folder, reads nothing (stdin is
// /dev/null) and writes its stderr, and its stdout unless asked not to, into a log file; how it
// ended is told in words: "exited with code 1", "killed by signal 9 (SIGKILL)".
//
//   ProcessRequest r;
//   r.argv = {"gmsh", "-3", "bar.geo", "-o", "bar.msh"};   // a name is searched on PATH
//   r.log = "bar.log";
//   require_success(run_process(r), r, "mesh generation"); // the log's last lines if it failed
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace mfstab {

struct ProcessRequest {
  /// argv[0] is the program: a path (with a '/'), or a name searched on PATH.
  std::vector<std::string> argv;
  /// The folder the program runs in ("": the caller's); it must exist.
  std::string working_dir;
  /// The file that receives the program's stderr (and stdout with log_stdout), truncated first;
  /// "": both discarded. A relative path is taken from the caller's folder, not working_dir.
  std::string log;
  bool log_stdout = true; // false: stdout discarded
};

struct ProcessResult {
  int exit_code = -1;   // the program's exit code (when it exited)
  int signal = 0;       // the signal that ended it (0: it exited)
  double seconds = 0.0; // wall time from start to end
  bool succeeded() const { return signal == 0 && exit_code == 0; }
  /// "exited with code 1", "killed by signal 9 (SIGKILL)".
  std::string status() const;
};

/// The program could not be started (not found, not executable, the working folder or the log
/// could not be opened); the message names the program and the reason.
class ProcessError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// Runs the program to its end. Throws ProcessError when it cannot be started; a program that
/// starts and fails is a result (its exit code or signal), not an exception.
ProcessResult run_process(const ProcessRequest& request);

/// Throws ProcessError "<what>: '<program>' <status>[; last lines of <log>:\n...]" unless the
/// program succeeded.
void require_success(const ProcessResult& result, const ProcessRequest& request,
                     const std::string& what, int tail_lines = 15);

/// "SIGKILL" for 9; "signal N" for a number without a name here.
std::string signal_name(int signal);

/// The last `lines` lines of a text file, each ending in a newline ("" if it cannot be read).
std::string file_tail(const std::string& path, int lines);

} // namespace mfstab

#include "mfstab/io/process.hpp"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace mfstab {

namespace {

// A descriptor closed when it goes out of scope.
struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

bool is_executable_file(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(path.c_str(), X_OK) == 0;
}

// The program's path: argv[0] as given when it holds a '/', else the first executable of that
// name in the PATH's folders (as execvp would find it, resolved before the fork).
std::string locate(const std::string& program) {
  if (program.empty()) throw ProcessError("cannot start a program with an empty name");
  if (program.find('/') != std::string::npos) return program;
  const char* path = std::getenv("PATH");
  std::string folders = path ? path : "/usr/local/bin:/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= folders.size()) {
    const std::size_t end = std::min(folders.find(':', start), folders.size());
    const std::string dir = end > start ? folders.substr(start, end - start) : ".";
    const std::string candidate = dir + "/" + program;
    if (is_executable_file(candidate)) return candidate;
    start = end + 1;
  }
  throw ProcessError("cannot start '" + program + "': no such program on the PATH");
}

// What the child reports through the pipe when it cannot exec: the step and errno.
struct ChildFailure {
  int step = 0; // 1 working folder, 2 exec
  int error = 0;
};

[[noreturn]] void child_fail(int pipe_fd, int step) {
  const ChildFailure f{step, errno};
  (void)!::write(pipe_fd, &f, sizeof f);
  ::_exit(127);
}

} // namespace

std::string signal_name(int signal) {
  static const struct {
    int number;
    const char* name;
  } names[] = {
      {SIGHUP, "SIGHUP"},   {SIGINT, "SIGINT"},   {SIGQUIT, "SIGQUIT"}, {SIGILL, "SIGILL"},
      {SIGTRAP, "SIGTRAP"}, {SIGABRT, "SIGABRT"}, {SIGBUS, "SIGBUS"},   {SIGFPE, "SIGFPE"},
      {SIGKILL, "SIGKILL"}, {SIGUSR1, "SIGUSR1"}, {SIGSEGV, "SIGSEGV"}, {SIGUSR2, "SIGUSR2"},
      {SIGPIPE, "SIGPIPE"}, {SIGALRM, "SIGALRM"}, {SIGTERM, "SIGTERM"}, {SIGXCPU, "SIGXCPU"}};
  for (const auto& n : names)
    if (n.number == signal) return n.name;
  return "signal " + std::to_string(signal);
}

std::string ProcessResult::status() const {
  if (signal != 0)
    return "killed by signal " + std::to_string(signal) + " (" + signal_name(signal) + ")";
  return "exited with code " + std::to_string(exit_code);
}

std::string file_tail(const std::string& path, int lines) {
  std::ifstream in(path);
  std::vector<std::string> all;
  for (std::string l; std::getline(in, l);)
    all.push_back(l);
  std::string out;
  const std::size_t n = lines > 0 ? std::size_t(lines) : 0;
  for (std::size_t i = all.size() > n ? all.size() - n : 0; i < all.size(); ++i)
    out += all[i] + "\n";
  return out;
}

ProcessResult run_process(const ProcessRequest& r) {
  if (r.argv.empty()) throw ProcessError("cannot start a program: no argument vector");
  const std::string program = locate(r.argv.front());
  if (!is_executable_file(program))
    throw ProcessError("cannot start '" + program + "': not an executable file");
  std::vector<char*> argv;
  for (const std::string& a : r.argv)
    argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  // every descriptor the child needs is opened here, before the fork (the child of a threaded
  // program may call only async-signal-safe functions)
  Fd in{::open("/dev/null", O_RDONLY | O_CLOEXEC)}, out, log;
  out.fd = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (!r.log.empty()) {
    log.fd = ::open(r.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (log.fd < 0)
      throw ProcessError("cannot start '" + program + "': its log '" + r.log +
                         "' cannot be written (" + std::strerror(errno) + ")");
  }
  const int err_fd = log.fd >= 0 ? log.fd : out.fd;
  const int out_fd = log.fd >= 0 && r.log_stdout ? log.fd : out.fd;
  int report[2];
  if (::pipe2(report, O_CLOEXEC) != 0)
    throw ProcessError("cannot start '" + program + "': " + std::strerror(errno));
  Fd report_read{report[0]}, report_write{report[1]};
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) throw ProcessError("cannot start '" + program + "': " + std::strerror(errno));
  if (pid == 0) { // the child: descriptors, folder, exec; nothing else
    if (::dup2(in.fd, 0) < 0 || ::dup2(out_fd, 1) < 0 || ::dup2(err_fd, 2) < 0)
      child_fail(report[1], 2);
    if (!r.working_dir.empty() && ::chdir(r.working_dir.c_str()) != 0) child_fail(report[1], 1);
    ::execv(program.c_str(), argv.data());
    child_fail(report[1], 2);
  }
  ::close(report_write.fd);
  report_write.fd = -1;
  ChildFailure failure;
  ssize_t got;
  do
    got = ::read(report_read.fd, &failure, sizeof failure);
  while (got < 0 && errno == EINTR);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (got == ssize_t(sizeof failure)) {
    const std::string reason = std::strerror(failure.error);
    if (failure.step == 1)
      throw ProcessError("cannot start '" + program + "' in the folder '" + r.working_dir +
                         "': " + reason);
    throw ProcessError("cannot start '" + program + "': " + reason);
  }
  ProcessResult result;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  return result;
}

void require_success(const ProcessResult& result, const ProcessRequest& request,
                     const std::string& what, int tail_lines) {
  if (result.succeeded()) return;
  std::string message = what + ": '" + request.argv.front() + "' " + result.status();
  if (!request.log.empty()) {
    const std::string tail = file_tail(request.log, tail_lines);
    message += tail.empty() ? "; its log '" + request.log + "' is empty"
                            : "; last lines of " + request.log + ":\n" + tail;
  }
  throw ProcessError(message);
}

} // namespace mfstab

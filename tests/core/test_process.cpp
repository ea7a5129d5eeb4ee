// The process helper (src/mfstab/io/process.hpp): programs started without a shell, in a working
// folder, their output in a log, their end in words. Every string of the argument vector and the
// folder reaches the program unchanged, whatever it holds (issue 31: the injection case).
#include "mfstab/io/process.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace mfstab;
namespace fs = std::filesystem;
using Catch::Contains;

namespace {

// A fresh folder under the system's temporary folder.
fs::path scratch(const std::string& name) {
  const fs::path p =
      fs::temp_directory_path() / ("mfstab_process_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string read_all(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

} // namespace

TEST_CASE("process: exit codes and signals are reported in words", "[process]") {
  ProcessRequest ok;
  ok.argv = {"true"}; // found on the PATH
  const ProcessResult done = run_process(ok);
  CHECK(done.succeeded());
  CHECK(done.status() == "exited with code 0");

  const fs::path dir = scratch("codes");
  ProcessRequest failing;
  failing.argv = {"/bin/sh", "-c", "echo first line; echo 'the reason' >&2; exit 3"};
  failing.log = (dir / "failing.log").string();
  const ProcessResult three = run_process(failing);
  CHECK_FALSE(three.succeeded());
  CHECK(three.exit_code == 3);
  CHECK(three.status() == "exited with code 3");
  CHECK(read_all(failing.log) == "first line\nthe reason\n"); // stdout and stderr, in order
  CHECK_THROWS_WITH(require_success(three, failing, "the step"),
                    Contains("the step: '/bin/sh' exited with code 3") &&
                        Contains("last lines of " + failing.log) && Contains("the reason"));

  ProcessRequest killed;
  killed.argv = {"/bin/sh", "-c", "kill -KILL $$"};
  const ProcessResult nine = run_process(killed);
  CHECK(nine.signal == 9);
  CHECK(nine.status() == "killed by signal 9 (SIGKILL)");
  CHECK_THROWS_WITH(require_success(nine, killed, "the step"),
                    Contains("killed by signal 9 (SIGKILL)"));
  killed.argv = {"/bin/sh", "-c", "kill -TERM $$"};
  CHECK(run_process(killed).status() == "killed by signal 15 (SIGTERM)");
  CHECK(signal_name(2) == "SIGINT");
  fs::remove_all(dir);
}

TEST_CASE("process: a program that cannot start is named with the reason", "[process]") {
  ProcessRequest r;
  r.argv = {"mfstab_no_such_program"};
  CHECK_THROWS_WITH(run_process(r), Contains("'mfstab_no_such_program'") &&
                                        Contains("no such program on the PATH"));
  r.argv = {"/nonexistent/folder/lmp"};
  CHECK_THROWS_WITH(run_process(r),
                    Contains("'/nonexistent/folder/lmp'") && Contains("not an executable file"));
  r.argv = {"true"};
  r.working_dir = "/nonexistent/folder";
  CHECK_THROWS_WITH(run_process(r), Contains("in the folder '/nonexistent/folder'") &&
                                        Contains("No such file or directory"));
  r.working_dir.clear();
  r.log = "/nonexistent/folder/x.log";
  CHECK_THROWS_WITH(run_process(r), Contains("its log '/nonexistent/folder/x.log'"));
  CHECK_THROWS(run_process(ProcessRequest{}));
}

TEST_CASE("process: folders and arguments with spaces, quotes, $ and newlines pass unchanged",
          "[process]") {
  const fs::path top = scratch("names");
  // the injection case of issue 31 and the characters a shell would act on
  const std::string nasty_folder = "w'; touch INJECTED; echo '", nasty_file = "a b\"c $HOME\nd`e`";
  const fs::path work = top / nasty_folder / "sub $x";
  fs::create_directories(work);
  ProcessRequest r;
  r.argv = {"/bin/pwd", "-P"};
  r.working_dir = work.string();
  r.log = (top / (nasty_file + ".log")).string(); // a log name of the same kind
  REQUIRE(run_process(r).succeeded());
  CHECK(read_all(r.log) == fs::canonical(work).string() + "\n");

  r.argv = {"touch", "--", nasty_file, "-dash"};
  r.log.clear();
  REQUIRE(run_process(r).succeeded());
  CHECK(fs::exists(work / nasty_file)); // one file of exactly that name
  CHECK(fs::exists(work / "-dash"));
  // the argument is one argument: printf sees it whole
  r.argv = {"printf", "%s|", nasty_file, "$HOME", "'x'"};
  r.log = (top / "printf.log").string();
  REQUIRE(run_process(r).succeeded());
  CHECK(read_all(r.log) == nasty_file + "|$HOME|'x'|");
  // no shell ever ran the folder's name
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(top))
    CHECK(e.path().filename() != "INJECTED");
  CHECK_FALSE(fs::exists("INJECTED"));

  // stdout kept out of the log when asked
  r.argv = {"/bin/sh", "-c", "echo out; echo err >&2"};
  r.log_stdout = false;
  REQUIRE(run_process(r).succeeded());
  CHECK(read_all(r.log) == "err\n");
  fs::remove_all(top);
}

// run(): explicit dynamics of a scene file (mfstab run), its summary.json as a dict.
#include "arrays.hpp"
#include "calls.hpp"
#include "version.hpp" // the program's (cli/version.hpp.in): version and git revision

#include "mfstab/all_scene_kinds.hpp"
#include "mfstab/in_run_audit.hpp"

#include <pybind11/stl.h>

#include <atomic>

namespace mfstab::python {

namespace {

namespace keyword {
inline constexpr OptionName output{"output", "", "",
                                   "the run folder (default: the scene's run.output)"};
inline constexpr OptionName dry_run{"dry_run", "", "", "validate and return the scene's values"};
inline constexpr OptionName no_resume{"no_resume", "", "", "start afresh, ignoring a checkpoint"};
inline constexpr OptionName overwrite{"overwrite", "", "", "replace a finished run's folder"};
} // namespace keyword

RunOptions read_run_options(const OptionSource& s) {
  RunOptions opt;
  opt.output_dir = s.text(keyword::output, "");
  opt.dry_run = s.flag(keyword::dry_run, false);
  opt.resume = !s.flag(keyword::no_resume, false);
  opt.overwrite = s.flag(keyword::overwrite, false);
  return opt;
}

} // namespace

void run_keywords(const OptionSource& s) {
  read_run_options(s);
}

py::object run(const std::string& scene_file, py::object overrides, const py::kwargs& kw) {
  KeywordOptions o("run", kw);
  RunOptions opt = read_run_options(o);
  py::object log = o.object("log");
  o.finish();
  Scene scene = Scene::from_file(scene_file);
  opt.overrides = assignments(overrides, "overrides"); // recorded in summary.json
  for (const std::string& a : opt.overrides)
    scene.set(a);
  // Ctrl-C: checked between steps through the progress callback, then a checkpoint and
  // KeyboardInterrupt (as SIGINT makes mfstab run checkpoint and exit 130)
  std::atomic<bool> stop{false};
  opt.stop = &stop;
  opt.progress = [&stop](double) {
    if (PyErr_CheckSignals() != 0) {
      PyErr_Clear();
      stop.store(true);
    }
  };
  opt.log = [log](const std::string& line) {
    if (log.is_none())
      py::module_::import("sys").attr("stderr").attr("write")("mfstab: " + line + "\n");
    else
      log(line);
  };
  // summary.json records who ran it, as the CLI's
  const std::string argv =
      py::cast<std::string>(py::str(" ").attr("join")(py::module_::import("sys").attr("argv")));
  opt.provenance = {
      {"program", "mfstab (Python module)"},
      {"version", MFSTAB_VERSION},
      {"git_revision", MFSTAB_GIT_REVISION},
      {"command_line", "mfstab.run(" + py::cast<std::string>(py::repr(py::str(scene_file))) + ", " +
                           py::cast<std::string>(py::repr(overrides)) + ") in python " + argv}};
  const RunResult r = run_scene_with_audit(std::move(scene), opt, all_scene_kinds());
  if (r.status == RunResult::Status::interrupted) {
    PyErr_SetString(PyExc_KeyboardInterrupt, r.message.c_str());
    throw py::error_already_set();
  }
  return from_json(r.summary);
}

} // namespace mfstab::python

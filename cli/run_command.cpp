// mfstab run: explicit dynamics of a scene file; a periodic patch is checked against the
// dispersion prediction (the twin check). SIGINT/SIGTERM write a checkpoint; a rerun resumes.
#include "command.hpp"
#include "output.hpp"

#include "mfstab/all_scene_kinds.hpp"
#include "mfstab/audit.hpp"
#include "mfstab/in_run_audit.hpp"

#include <atomic>
#include <csignal>
#include <iostream>
#include <sstream>
#include <unistd.h>

namespace mfstab::cli {

namespace {

std::atomic<bool> stop_requested{false};
extern "C" void request_stop(int) {
  stop_requested.store(true);
}

class RunCommand : public Command {
public:
  RunCommand(CLI::App& app, Invocation inv)
      : Command(app.add_subcommand("run", "explicit dynamics of a scene file (TOML) with the same "
                                          "discretisation; SIGINT/SIGTERM checkpoint, a rerun "
                                          "resumes"),
                inv) {
    app_->add_option("scene", scene_, "scene file, e.g. solver/scenes/periodic_patch.toml")
        ->required();
    app_->add_option("--set", sets_, "override a scene key: section.key=value (repeatable)");
    app_->add_flag("--dry-run", dry_run_,
                   "print the parsed set-up (every key with its value) and stop");
    app_->add_option("--output", output_, "output folder (default: the scene's run.output)");
    app_->add_flag("--no-resume", no_resume_,
                   "ignore an existing checkpoint and start afresh (with --overwrite)");
    app_->add_flag("--preflight", preflight_,
                   "analyse the initial state of every quadrature point and the [audit] range "
                   "(lambda1/lambda2/lambda3 or states), print a verdict table and stop; exit 4 "
                   "when the discretisation is unstable there while the material is stable");
    app_->add_flag("--overwrite", overwrite_,
                   "replace the run in the output folder: its summary, time series, checkpoint "
                   "and VTK frames are removed first (without it, a folder holding a run is "
                   "refused unless its checkpoint is resumed)");
  }

  int run() override {
    Scene scene = Scene::from_file(scene_);
    for (const std::string& a : sets_)
      scene.set(a);
    if (preflight_) return run_preflight(scene);
    RunOptions opt;
    opt.output_dir = output_;
    opt.dry_run = dry_run_;
    opt.resume = !no_resume_;
    opt.overwrite = overwrite_;
    opt.overrides = sets_;
    opt.stop = &stop_requested;
    opt.provenance = run_provenance(invocation_.argc, invocation_.argv); // into summary.json
    opt.log = [](const std::string& line) { std::cerr << "mfstab: " << line << "\n"; };
    if (::isatty(2)) opt.progress = progress_bar;
    std::signal(SIGINT, request_stop);
    std::signal(SIGTERM, request_stop);
    const RunResult r = run_scene_with_audit(std::move(scene), opt, all_scene_kinds());
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    if (r.status == RunResult::Status::dry_run) {
      std::cout << r.summary.dump(2) << "\n";
      return 0;
    }
    if (r.status == RunResult::Status::interrupted) {
      std::cerr << "mfstab: " << r.message << "\n";
      return 130;
    }
    std::cout << r.result->report(r.output_dir); // the kind's typed result
    if (r.status == RunResult::Status::fault) {
      std::cerr << "mfstab: " << r.message << "\n";
      return 3;
    }
    return 0;
  }

private:
  std::string scene_, output_;
  std::vector<std::string> sets_;
  bool dry_run_ = false, no_resume_ = false, overwrite_ = false, preflight_ = false;

  // The verdicts of the scene's initial states and of its declared [audit] range, one row per
  // distinct state.
  static int run_preflight(Scene& scene) {
    const RunAudit a = preflight(scene, all_scene_kinds(), AuditOptions{});
    const auto& d = a.report["discretisation"];
    std::cout << "preflight: " << d["kernel"].get<std::string>() << " kernel, "
              << d["integration"].get<std::string>() << ", " << d["gradient"].get<std::string>()
              << " gradients, " << d["arrangement"].get<std::string>() << ", "
              << d["material"].get<std::string>() << "\n"
              << "states    F                                         verdict     material    "
                 "growth (1/s)  points\n";
    bool bad = false;
    for (const AuditSample& s : a.samples) {
      std::ostringstream F;
      F << "[";
      for (int i = 0; i < a.dim; ++i)
        for (int j = 0; j < a.dim; ++j)
          F << (i || j ? " " : "") << fmt(s.F(i, j));
      F << "]";
      char line[256];
      std::snprintf(line, sizeof line, "%-9s %-41s %-11s %-11s %12.6g  %ld%s\n",
                    s.frame == -1 ? "initial" : "declared", F.str().c_str(),
                    to_string(s.state.verdict).c_str(), to_string(s.state.material).c_str(),
                    s.state.growth_rate, s.points,
                    s.state.method_only_unstable() ? "  <- method-only instability" : "");
      std::cout << line;
      bad = bad || s.state.method_only_unstable();
    }
    if (bad) {
      std::cerr << "mfstab: preflight: the discretisation is unstable at a state where the "
                   "material is stable\n";
      return audit_failure_exit_code;
    }
    std::cout << "preflight: no method-only instability\n";
    return 0;
  }

  static void progress_bar(double f) {
    const int width = 40, done = static_cast<int>(f * width + 0.5);
    std::cerr << "\r[" << std::string(done, '#') << std::string(width - done, ' ') << "] "
              << static_cast<int>(100 * f + 0.5) << "%" << std::flush;
    if (f >= 1.0) std::cerr << "\n";
  }
};

} // namespace

std::unique_ptr<Command> add_run_command(CLI::App& app, Invocation inv) {
  return std::make_unique<RunCommand>(app, inv);
}

} // namespace mfstab::cli

// mfstab run: explicit dynamics of a scene file; a periodic patch is checked against the
// dispersion prediction (the twin check). SIGINT/SIGTERM write a checkpoint; a rerun resumes.
#include "command.hpp"
#include "output.hpp"

#include "mfstab/audit.hpp"
#include "mfstab/twin_check.hpp"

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
    opt.log = [](const std::string& line) { std::cerr << "mfstab: " << line << "\n"; };
    if (::isatty(2)) opt.progress = progress_bar;
    std::signal(SIGINT, request_stop);
    std::signal(SIGTERM, request_stop);
    RunResult r = run_scene_with_twin_check(std::move(scene), opt);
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
    record_provenance(r.summary);
    print_summary(r.summary);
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
    const RunAudit a = preflight(scene, AuditOptions{});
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

  // summary.json (written by the library) gains the program's version, git revision and command
  // line, as every sidecar of the program records them.
  void record_provenance(nlohmann::json& summary) const {
    const nlohmann::json p = provenance(invocation_.argc, invocation_.argv);
    for (const char* key : {"program", "version", "git_revision", "command_line", "created_utc"})
      summary[key] = p[key];
    if (!summary.contains("output_dir")) return;
    write_file_atomically(summary["output_dir"].get<std::string>() + "/summary.json",
                          summary.dump(2) + "\n");
  }

  static void progress_bar(double f) {
    const int width = 40, done = static_cast<int>(f * width + 0.5);
    std::cerr << "\r[" << std::string(done, '#') << std::string(width - done, ' ') << "] "
              << static_cast<int>(100 * f + 0.5) << "%" << std::flush;
    if (f >= 1.0) std::cerr << "\n";
  }

  static void print_summary(const nlohmann::json& s) {
    if (s.contains("chain")) { // the molecular chain (chain_scene.hpp)
      const auto& r = s["result"];
      std::cout << "chain (" << s["chain"]["model"].get<std::string>()
                << "): " << r["steps"].get<long>() << " steps in "
                << fmt(r["integration_seconds"].get<double>())
                << " s; at t = " << fmt(r["measure_time_tau"].get<double>()) << " tau: reflected "
                << fmt(r["reflected_fraction"].get<double>()) << ", into the continuum "
                << fmt(r["transmitted_fraction"].get<double>()) << ", in the overlap "
                << fmt(r["held_in_overlap_fraction"].get<double>()) << ", absorbed "
                << fmt(r["absorbed_fraction"].get<double>()) << " of E0; max |g| "
                << fmt(r["max_constraint_residual_sigma"].get<double>()) << "\nwrote "
                << s["output_dir"].get<std::string>() << "/summary.json\n";
      return;
    }
    if (s.contains("result") && s["result"].contains("stress_points")) { // the nanoplate
      const auto& r = s["result"];
      std::cout << "nanoplate: " << r["particles"].get<long>() << " particles, "
                << r["stress_points"].get<long>() << " stress points, quasi-static in "
                << fmt(r["seconds"].get<double>()) << " s; final strain energy "
                << fmt(r["final_strain_energy_epsilon"].get<double>()) << " epsilon"
                << (r["newton_converged_every_step"].get<bool>() ? ""
                                                                 : " (Newton did NOT converge)")
                << "\nwrote " << s["output_dir"].get<std::string>()
                << "/energy.csv, summary.json\n";
      return;
    }
    const auto& t = s["timing"];
    std::cout << "run: " << s["steps"].get<long>()
              << " steps to t = " << fmt(s["final_time_s"].get<double>()) << " s; "
              << fmt(t["particle_steps_per_s"].get<double>()) << " particle-steps/s; wall "
              << fmt(t["wall_s_this_session"].get<double>()) << " s (integration "
              << fmt(t["integration_s"].get<double>()) << " s, output "
              << fmt(t["output_s"].get<double>()) << " s)\n";
    if (s.contains("twin_check"))
      std::cout << "twin check: " << s["twin_check"].get<std::string>() << " (predicted "
                << s["prediction"]["verdict"].get<std::string>() << ", growth "
                << fmt(s["prediction"]["growth_rate_per_s"].get<double>()) << " 1/s; measured "
                << s["measured"]["behaviour"].get<std::string>() << ", growth "
                << fmt(s["measured"]["growth_rate_per_s"].get<double>()) << " 1/s)\n";
    if (s.contains("measured_wave_speed_m_per_s"))
      std::cout << "wave speed: measured " << fmt(s["measured_wave_speed_m_per_s"].get<double>())
                << " m/s, continuum " << fmt(s["continuum_wave_speed_m_per_s"].get<double>())
                << " m/s (relative error " << fmt(s["relative_error"].get<double>()) << ")\n";
    std::cout << "energy balance: max |E - E0| / largest energy term = "
              << fmt(s["energy"]["relative_balance_error"].get<double>()) << "\nwrote "
              << s["output_dir"].get<std::string>() << "/summary.json\n";
  }
};

} // namespace

std::unique_ptr<Command> add_run_command(CLI::App& app, Invocation inv) {
  return std::make_unique<RunCommand>(app, inv);
}

} // namespace mfstab::cli

// mfstab dt-study: the twin check of the critical time step (issue 25 item 5). The blow-up dt of
// mfstab's solver on periodic patches, bisected, against the analysis' prediction, at three
// states of each scheme (diagnostics/mfstab/blow_up_study.hpp: the Xiao-Yang leapfrog and PySPH's
// EPEC rate form); writes the rows and their provenance (with the machine's load) as JSON.
//
//   mfstab dt-study --output docs/validation/data/critical_steps.json
//   mfstab dt-study --steps 1000 --resolution 4e-3 --output quick.json
#include "command.hpp"
#include "output.hpp"

#include "mfstab/blow_up_study.hpp"
#include "mfstab/io/atomic_file.hpp"

#include <fstream>
#include <iostream>

namespace mfstab::cli {

namespace {

double load_average() {
  std::ifstream in("/proc/loadavg");
  double one = -1.0;
  in >> one;
  return one;
}

class DtStudyCommand : public Command {
public:
  DtStudyCommand(CLI::App& app, Invocation inv)
      : Command(app.add_subcommand("dt-study", "the solver's blow-up time step on periodic "
                                               "patches, bisected, against the predicted "
                                               "critical step (three states, two schemes)"),
                inv) {
    app_->add_option("--output", output_, "JSON file of the rows")->required();
    app_->add_option("--steps", search_.steps, "steps per trial run (>= 10)")
        ->capture_default_str();
    app_->add_option("--resolution", search_.resolution,
                     "the bisection's final bracket over the prediction, (0, 0.1]")
        ->capture_default_str();
    app_->add_option("--cells", cells_, "patch cells per side, at least (>= 4)")
        ->capture_default_str();
  }

  int run() override {
    search_.validate();
    if (cells_ < 4) throw InvalidInput("--cells = " + std::to_string(cells_) + ": allowed >= 4");
    const double load_before = load_average();
    const std::vector<BlowUpRow> rows = critical_step_study(search_, cells_);
    nlohmann::json study;
    study["provenance"] = provenance(invocation_.argc, invocation_.argv);
    study["provenance"]["source"] = "mfstab dt-study (this file's writer)";
    study["provenance"]["load_average"] = {load_before, load_average()};
    study["search"] = {{"steps", search_.steps},
                       {"growth", search_.growth},
                       {"amplitude", search_.amplitude},
                       {"resolution", search_.resolution},
                       {"probe_fraction", search_.probe_fraction},
                       {"seed", search_.seed},
                       {"min_cells", cells_}};
    for (const BlowUpRow& r : rows) {
      study["rows"].push_back(to_json(r));
      print(r);
    }
    nlohmann::json j{{"about", "The blow-up time step of mfstab's solver on periodic patches, "
                               "bisected, against the predicted critical step (mfstab dt-study; "
                               "docs/validation/time_steps.md)"},
                     {"study", study}};
    write_file_atomically(output_, j.dump(1) + "\n");
    std::cout << "wrote " << output_ << "\n";
    return 0;
  }

private:
  BlowUpSearch search_{4000, 1e3, 1e-8, 1e-3};
  int cells_ = 8;
  std::string output_;

  static void print(const BlowUpRow& r) {
    const BlowUpStep& b = r.step;
    std::cout << r.scheme << " " << r.integrator << ", " << r.state << " F = diag("
              << fmt(r.F(0, 0)) << ", " << fmt(r.F(1, 1)) << "), " << b.cells << " cells: ";
    if (b.predicted_patch > 0.0)
      std::cout << "predicted " << fmt(b.predicted_patch / b.dt_unit) << " (zone "
                << fmt(b.predicted_zone / b.dt_unit) << "), blow-up " << fmt(b.bisected / b.dt_unit)
                << " x the unit step, relative difference " << fmt(b.relative_difference) << "\n";
    else
      std::cout << "no stable dt predicted (growth " << fmt(b.growth_rate) << " 1/s); the run at "
                << fmt(b.probe_dt / b.dt_unit) << " x the unit step "
                << (b.probe_blew_up ? "blew up" : "stayed bounded") << "\n";
  }
};

} // namespace

std::unique_ptr<Command> add_dt_study_command(CLI::App& app, Invocation inv) {
  return std::make_unique<DtStudyCommand>(app, inv);
}

} // namespace mfstab::cli

// mfstab taylor-bar: the paper's Taylor bar (section 4.1) at one or more resolutions: runs the
// scene (solver/scenes/taylor_bar.toml), draws Figure 6 (equivalent plastic strain on the
// mid-section at 15, 30, 60 us) and the time history, and writes Table 1 beside ours into
// <output-dir>/paper_numbers.json, the runs' cost and error in speed_accuracy.csv. With --methods
// the same bar also with the Eulerian kernel and with nodal integration (where the methods fail),
// in the same table.
//   mfstab taylor-bar --resolution coarse --output-dir figures/taylor_bar
//   mfstab taylor-bar --resolution coarse,paper --methods --output-dir figures/taylor_bar
#include "command.hpp"
#include "shipped_files.hpp"

#include "mfstab/taylor_bar_study.hpp"

#include <iostream>

namespace mfstab::cli {

namespace {

class TaylorBarCommand : public Command {
public:
  TaylorBarCommand(CLI::App& app, Invocation inv)
      : Command(app.add_subcommand("taylor-bar",
                                   "the paper's Taylor bar (Table 1, Figure 6): run, draw the "
                                   "mid-section and time history, compare with Table 1"),
                inv) {
    app_->add_option("--scene", o_.scene, "the scene file")->capture_default_str();
    app_->add_option("--resolution", o_.resolutions,
                     "coarse, paper, fine (comma-separated for several)")
        ->delimiter(',')
        ->capture_default_str();
    app_->add_option("--model", o_.model,
                     "quarter (mirror particles at its two symmetry planes), full (the whole bar "
                     "on its own mesh) or unfolded (the whole bar on the quarter's mesh mirrored)")
        ->capture_default_str();
    app_->add_option("--set", o_.sets, "override a scene key: section.key=value (repeatable)");
    app_->add_option("--output-dir", o_.dir, "folder for figures, data and runs")
        ->capture_default_str();
    app_->add_option("--threads", o_.threads, "threads of the force assembly")
        ->capture_default_str();
    app_->add_flag("--methods", o_.methods,
                   "also the Eulerian kernel and nodal integration at the first resolution");
  }

  int run() override {
    if (o_.scene == "solver/scenes/taylor_bar.toml")
      o_.scene = shipped_path(o_.scene, "--scene FILE");
    o_.validate();
    o_.log = [](const std::string& l) { std::cerr << "mfstab: " << l << "\n"; };
    std::cout << run_taylor_bar_study(o_).report();
    return 0;
  }

private:
  TaylorBarStudyOptions o_;
};

} // namespace

std::unique_ptr<Command> add_taylor_bar_command(CLI::App& app, Invocation inv) {
  return std::make_unique<TaylorBarCommand>(app, inv);
}

} // namespace mfstab::cli

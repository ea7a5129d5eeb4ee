// mfstab bridging: the molecular chain of the paper's example 4.2 (issue 13), one command per
// figure, reading the parameters from the chain scenes (solver/scenes/chain_*.toml):
//   mfstab bridging figure7    the initial wave
//   mfstab bridging figure8    snapshots, (a) handshake and (b) bridging against the full MD chain
//   mfstab bridging energy     energy by region against time; writes paper_numbers.json
//   mfstab bridging spectrum   reflection coefficient R(k) of single-wavenumber packets
//   mfstab bridging speed      the coupled models against the full MD chain, time and ratio
#include "command.hpp"
#include "output.hpp"
#include "shipped_files.hpp"

#include "mfstab/bridging_study.hpp"

#include <iostream>

namespace mfstab::cli {

namespace {

class BridgingCommand : public Command {
public:
  BridgingCommand(CLI::App& app, Invocation inv)
      : Command(app.add_subcommand("bridging",
                                   "the molecular chain of example 4.2: bridging domain against "
                                   "the handshake (Figures 7-8), energy, R(k), speed"),
                inv) {
    app_->add_option("what", o_.what, "figure7, figure8, energy, spectrum or speed")->required();
    app_->add_option("--scenes", o_.scenes, "folder of chain_full_md/bridging/handshake.toml")
        ->capture_default_str();
    app_->add_option("--output-dir", o_.dir, "folder for figures and data")->capture_default_str();
  }

  int run() override {
    if (o_.scenes == "solver/scenes") o_.scenes = shipped_path(o_.scenes, "--scenes FOLDER");
    o_.provenance = provenance(invocation_.argc, invocation_.argv);
    std::cout << run_bridging_study(o_).report();
    return 0;
  }

private:
  BridgingStudyOptions o_;
};

} // namespace

std::unique_ptr<Command> add_bridging_command(CLI::App& app, Invocation inv) {
  return std::make_unique<BridgingCommand>(app, inv);
}

} // namespace mfstab::cli

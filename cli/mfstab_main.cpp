// mfstab: linearised (plane-wave) stability of meshfree particle discretisations of solids.
//
// Sample runs:
//   mfstab figure1                     # both panels of the paper's Figure 1 under figures/
//   mfstab map --kernel eulerian --lambda1 0.5:3:41 --lambda2 0.5:3:41 --output eul.csv
//   mfstab exact --lambda1 0.5:3:101 --lambda2 0.5:3:101 --output exact.csv
//   mfstab point --kernel eulerian --lambda1 1.2 --lambda2 1.0 --plot branches
//   mfstab chain --kernel eulerian --gradient shepard --stretch 1.1
//   mfstab run solver/scenes/periodic_patch.toml   # the dynamic twin of `mfstab point`
//   mfstab modes --mesh analysis/meshes/plate_with_hole.msh --output modes
//
// Steps (each subcommand, cli/<name>_command.cpp): (1) parse and validate the options, (2) call
// one library function, (3) write the results atomically with a JSON sidecar that records every
// parameter. Errors go to stderr, exit code 2 for bad input (a usage error included: an unknown
// subcommand or option is named with the nearest known one, usage_error.hpp), 1 for anything else.
#include "commands.hpp"
#include "usage_error.hpp"

#include "mfstab/types.hpp"

#include <CLI/CLI.hpp>

#include <iostream>

int main(int argc, char** argv) {
  CLI::App app{
      "mfstab: plane-wave stability analysis of meshfree particle discretisations "
      "(Xiao & Yang 2006). Lengths in m, moduli in MPa on the command line, omega in rad/s."};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("mfstab ") + mfstab::cli::version_string());
  mfstab::cli::Commands commands(app, argc, argv);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return mfstab::cli::report_parse_error("mfstab", app, e);
  }
  try {
    return commands.run();
  } catch (const mfstab::InvalidInput& e) {
    std::cerr << "mfstab: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "mfstab: error: " << e.what() << "\n";
    return 1;
  }
}

// mfstab nanoplate-mm: the molecular-mechanics reference of the paper's cracked nanoplate
// (section 4.2) on LAMMPS: the atomic plate (reduced LJ units, spacing r0; 270 x 322 atoms for
// the paper's 270 x 280 nm and 86,915 atoms), the crack's bonds excluded, bottom row fixed, top
// row displaced in steps up to the final strain, energy minimised at each step. Writes
// <dir>/mm_energy.csv (potential energy per step), <dir>/mm.json (times, model) and keeps LAMMPS'
// files and per-atom frames in --work-dir.
//
//   mfstab nanoplate-mm --output-dir figures/nanoplate            (the full plate: minutes)
//   mfstab nanoplate-mm --nx 40 --ny 46 --output-dir /tmp/small   (seconds)
#include "command.hpp"
#include "output.hpp"

#include "mfstab/nanoplate_mm_study.hpp"

#include <iostream>

namespace mfstab::cli {

namespace {

class NanoplateMmCommand : public Command {
public:
  NanoplateMmCommand(CLI::App& app, Invocation inv)
      : Command(app.add_subcommand("nanoplate-mm",
                                   "molecular mechanics of the cracked nanoplate on LAMMPS "
                                   "(paper section 4.2, the reference of Figures 9-11)"),
                inv) {
    app_->add_option("--nx", o_.nx, "atoms per row (270: the paper's 270 nm at a = 1.002 nm)")
        ->capture_default_str();
    app_->add_option("--ny", o_.ny, "rows (322: 280 nm)")->capture_default_str();
    app_->add_option("--crack-fraction", o_.crack_fraction,
                     "crack length over plate width (135 / 270 nm)")
        ->capture_default_str();
    app_->add_option("--strain", o_.strain, "final nominal strain of the top row")
        ->capture_default_str();
    app_->add_option("--steps", o_.steps, "load steps")->capture_default_str();
    app_->add_option("--ftol", o_.ftol, "LAMMPS minimize force tolerance (epsilon/sigma)")
        ->capture_default_str();
    app_->add_option("--lmp", o_.lmp, "LAMMPS executable")->capture_default_str();
    app_->add_option("--work-dir", o_.work, "folder for LAMMPS' files and per-atom frames")
        ->capture_default_str();
    app_->add_option("--output-dir", o_.dir, "folder for mm_energy.csv and mm.json")
        ->capture_default_str();
  }

  int run() override {
    o_.validate();
    o_.provenance = provenance(invocation_.argc, invocation_.argv);
    std::cout << run_nanoplate_mm(o_).report();
    return 0;
  }

private:
  NanoplateMmOptions o_;
};

} // namespace

std::unique_ptr<Command> add_nanoplate_mm_command(CLI::App& app, Invocation inv) {
  return std::make_unique<NanoplateMmCommand>(app, inv);
}

} // namespace mfstab::cli

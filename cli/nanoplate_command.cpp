// mfstab nanoplate: the meshfree Cauchy-Born nanoplate against molecular mechanics on LAMMPS, side
// by side in one run (paper section 4.2, Figures 9-11; nanoplate_comparison.hpp). Reads the scene
// (solver/scenes/nanoplate.toml: material constants, discretisation, plate, loading), runs LAMMPS
// on the atomic plate and the meshfree models for each --particles count, and writes into
// --output-dir: energy.csv, l2_error.csv, convergence.csv, stress_yy_step<k>.csv, nanoplate.json,
// the figures fig9_energy, fig10_l2_error, fig11_stress_yy (the last step) and, when MM's crack
// has advanced before it, fig11_stress_yy_intact (the last step before) (.png, .svg, .gp), rows into
// --paper-numbers (the rows of other runs are kept; this run's label replaces its own rows).
//
//   mfstab nanoplate --nx 90 --ny 108 --output-dir figures/nanoplate/quick   (a minute)
//   mfstab nanoplate --output-dir figures/nanoplate                          (the paper's plate)
#include "command.hpp"
#include "output.hpp"
#include "shipped_files.hpp"

#include "mfstab/nanoplate_study.hpp"

#include <iostream>

namespace mfstab::cli {

namespace {

class NanoplateCommand : public Command {
public:
  NanoplateCommand(CLI::App& app, Invocation inv)
      : Command(app.add_subcommand("nanoplate",
                                   "the meshfree Cauchy-Born nanoplate against molecular "
                                   "mechanics on LAMMPS, side by side (paper Figures 9-11)"),
                inv) {
    app_->add_option("--scene", o_.scene, "the nanoplate scene")->capture_default_str();
    app_->add_option("--set", o_.sets, "override a scene key: section.key=value (repeatable)");
    app_->add_option("--nx", o_.nx, "atoms per row (0: the scene's plate.atoms_x)");
    app_->add_option("--ny", o_.ny, "rows of atoms (0: the scene's plate.atoms_y)");
    app_->add_option("--steps", o_.steps, "load steps (0: the scene's loading.steps)");
    app_->add_option("--particles", o_.particles, "meshfree particles per side, comma separated")
        ->delimiter(',')
        ->capture_default_str();
    app_->add_option("--crack-rules", o_.rules,
                     "the meshfree models' crack rules, comma separated: visibility, diffraction "
                     "(default: the scene's plate.crack_rule, then the other one); the first "
                     "gives Figure 10's fit and Figure 11")
        ->delimiter(',');
    app_->add_option("--stress-particles", o_.stress_particles,
                     "the meshfree model (particles per side) of Figure 11")
        ->capture_default_str();
    app_->add_option("--stress-radius", o_.stress_radius,
                     "MM stress: average the virials over this radius (lattice spacings)")
        ->capture_default_str();
    app_->add_option("--ftol", o_.ftol, "LAMMPS minimize force tolerance (epsilon/sigma)")
        ->capture_default_str();
    app_->add_option("--lmp", o_.lmp, "LAMMPS executable")->capture_default_str();
    app_->add_option("--work-dir", o_.work, "folder for LAMMPS' files")->capture_default_str();
    app_->add_option("--output-dir", o_.dir, "folder for the CSVs, JSON and figures")
        ->capture_default_str();
    app_->add_option(
        "--paper-numbers", o_.paper_numbers,
        "the paper_numbers.json to add rows to (default <output-dir>/paper_numbers.json)");
  }

  int run() override {
    if (o_.scene == "solver/scenes/nanoplate.toml")
      o_.scene = shipped_path(o_.scene, "--scene FILE");
    o_.provenance = provenance(invocation_.argc, invocation_.argv);
    std::cout << run_nanoplate_study(o_).report();
    return 0;
  }

private:
  NanoplateStudyOptions o_;
};

} // namespace

std::unique_ptr<Command> add_nanoplate_command(CLI::App& app, Invocation inv) {
  return std::make_unique<NanoplateCommand>(app, inv);
}

} // namespace mfstab::cli

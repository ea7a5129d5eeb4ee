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

#include "mfstab/io/atomic_file.hpp"
#include "mfstab/lammps_driver.hpp"

#include <filesystem>
#include <iostream>
#include <sstream>

namespace mfstab::cli {

namespace {

class NanoplateMmCommand : public Command {
public:
  NanoplateMmCommand(CLI::App& app, Invocation inv)
      : Command(app.add_subcommand("nanoplate-mm",
                                   "molecular mechanics of the cracked nanoplate on LAMMPS "
                                   "(paper section 4.2, the reference of Figures 9-11)"),
                inv) {
    app_->add_option("--nx", nx_, "atoms per row (270: the paper's 270 nm at a = 1.002 nm)")
        ->capture_default_str();
    app_->add_option("--ny", ny_, "rows (322: 280 nm)")->capture_default_str();
    app_->add_option("--crack-fraction", crack_fraction_,
                     "crack length over plate width (135 / 270 nm)")
        ->capture_default_str();
    app_->add_option("--strain", strain_, "final nominal strain of the top row")
        ->capture_default_str();
    app_->add_option("--steps", steps_, "load steps")->capture_default_str();
    app_->add_option("--ftol", ftol_, "LAMMPS minimize force tolerance (epsilon/sigma)")
        ->capture_default_str();
    app_->add_option("--lmp", lmp_, "LAMMPS executable")->capture_default_str();
    app_->add_option("--work-dir", work_, "folder for LAMMPS' files and per-atom frames")
        ->capture_default_str();
    app_->add_option("--output-dir", dir_, "folder for mm_energy.csv and mm.json")
        ->capture_default_str();
  }

  int run() override {
    if (steps_ < 1 || steps_ > 1000)
      throw InvalidInput("--steps = " + std::to_string(steps_) + ": allowed 1 to 1000");
    if (!(strain_ > 0.0 && strain_ < 0.2))
      throw InvalidInput("--strain = " + num(strain_) + ": allowed (0, 0.2)");
    if (!(crack_fraction_ >= 0.0 && crack_fraction_ < 1.0))
      throw InvalidInput("--crack-fraction = " + num(crack_fraction_) +
                         ": must lie inside the plate, [0, 1)");
    if (!lammps_available(lmp_))
      throw InvalidInput("--lmp = '" + lmp_ + "': not an executable (apt-get install lammps)");
    const LennardJones lj;
    const double a = lj.equilibrium_distance();
    AtomicPlate probe = make_atomic_plate(nx_, ny_, a, 0.0);
    const AtomicPlate plate = make_atomic_plate(nx_, ny_, a, crack_fraction_ * probe.width());
    LammpsLoading load;
    load.force_tolerance = ftol_;
    for (int k = 1; k <= steps_; ++k)
      load.top_displacement.push_back(strain_ * plate.height() * k / steps_);
    std::filesystem::create_directories(dir_);
    const LammpsRun run = run_lammps_plate(lmp_, work_, plate, lj, load);
    std::ostringstream csv;
    csv << "step,top_displacement_sigma,strain,potential_energy_epsilon,"
           "strain_energy_epsilon,minimiser_iterations\n";
    for (std::size_t k = 0; k < run.frames.size(); ++k) {
      const LammpsFrame& f = run.frames[k];
      csv << k << "," << fmt(f.top_displacement) << "," << fmt(f.top_displacement / plate.height())
          << "," << fmt(f.energy) << "," << fmt(f.energy - run.frames[0].energy) << ","
          << f.iterations << "\n";
    }
    write_file_atomically(dir_ + "/mm_energy.csv", csv.str());
    nlohmann::json j = provenance(invocation_.argc, invocation_.argv);
    j["what"] = "molecular mechanics of the cracked nanoplate on LAMMPS";
    j["atoms"] = plate.x.size();
    j["nx"] = nx_, j["ny"] = ny_;
    j["spacing_sigma"] = a;
    j["width_sigma"] = plate.width(), j["height_sigma"] = plate.height();
    j["crack_length_sigma"] = plate.crack_length;
    j["lammps_seconds"] = run.seconds;
    j["force_tolerance"] = ftol_;
    j["work_dir"] = work_;
    write_file_atomically(dir_ + "/mm.json", j.dump(2) + "\n");
    std::cout << "nanoplate-mm: " << plate.x.size() << " atoms, " << steps_ << " steps to strain "
              << fmt(strain_) << ": LAMMPS " << fmt(run.seconds) << " s; strain energy at the end "
              << fmt(run.frames.back().energy - run.frames[0].energy) << " epsilon; wrote " << dir_
              << "/mm_energy.csv, mm.json\n";
    return 0;
  }

private:
  int nx_ = 270, ny_ = 322, steps_ = 10;
  double crack_fraction_ = 0.5, strain_ = 0.02, ftol_ = 1e-6;
  std::string lmp_ = "/usr/bin/lmp", work_ = "build/nanoplate_mm", dir_ = "figures/nanoplate";
};

} // namespace

std::unique_ptr<Command> add_nanoplate_mm_command(CLI::App& app, Invocation inv) {
  return std::make_unique<NanoplateMmCommand>(app, inv);
}

} // namespace mfstab::cli

#include "mfstab/nanoplate_mm_study.hpp"

#include "mfstab/io/atomic_file.hpp"
#include "mfstab/lammps_driver.hpp"

#include <filesystem>
#include <sstream>

namespace mfstab {

void NanoplateMmOptions::validate() const {
  if (steps < 1 || steps > 1000)
    throw InvalidInput("--steps = " + std::to_string(steps) + ": allowed 1 to 1000");
  if (!(strain > 0.0 && strain < 0.2))
    throw InvalidInput("--strain = " + num(strain) + ": allowed (0, 0.2)");
  if (!(crack_fraction >= 0.0 && crack_fraction < 1.0))
    throw InvalidInput("--crack-fraction = " + num(crack_fraction) +
                       ": must lie inside the plate, [0, 1)");
  if (!lammps_available(lmp))
    throw InvalidInput("--lmp = '" + lmp + "': not an executable (apt-get install lammps)");
}

NanoplateMm run_nanoplate_mm(const NanoplateMmOptions& o) {
  o.validate();
  const LennardJones lj;
  const double a = lj.equilibrium_distance();
  AtomicPlate probe = make_atomic_plate(o.nx, o.ny, a, 0.0);
  const AtomicPlate plate = make_atomic_plate(o.nx, o.ny, a, o.crack_fraction * probe.width());
  LammpsLoading load;
  load.force_tolerance = o.ftol;
  for (int k = 1; k <= o.steps; ++k)
    load.top_displacement.push_back(o.strain * plate.height() * k / o.steps);
  std::filesystem::create_directories(o.dir);
  const LammpsRun run = run_lammps_plate(o.lmp, o.work, plate, lj, load);
  std::ostringstream csv;
  csv << "step,top_displacement_sigma,strain,potential_energy_epsilon,"
         "strain_energy_epsilon,minimiser_iterations\n";
  for (std::size_t k = 0; k < run.frames.size(); ++k) {
    const LammpsFrame& f = run.frames[k];
    csv << k << "," << fmt(f.top_displacement) << "," << fmt(f.top_displacement / plate.height())
        << "," << fmt(f.energy) << "," << fmt(f.energy - run.frames[0].energy) << ","
        << f.iterations << "\n";
  }
  write_file_atomically(o.dir + "/mm_energy.csv", csv.str());
  nlohmann::json j = o.provenance;
  j["what"] = "molecular mechanics of the cracked nanoplate on LAMMPS";
  j["atoms"] = plate.x.size();
  j["nx"] = o.nx, j["ny"] = o.ny;
  j["spacing_sigma"] = a;
  j["width_sigma"] = plate.width(), j["height_sigma"] = plate.height();
  j["crack_length_sigma"] = plate.crack_length;
  j["lammps_seconds"] = run.seconds;
  j["force_tolerance"] = o.ftol;
  j["work_dir"] = o.work;
  write_file_atomically(o.dir + "/mm.json", j.dump(2) + "\n");
  std::ostringstream s;
  s << "nanoplate-mm: " << plate.x.size() << " atoms, " << o.steps << " steps to strain "
    << fmt(o.strain) << ": LAMMPS " << fmt(run.seconds) << " s; strain energy at the end "
    << fmt(run.frames.back().energy - run.frames[0].energy) << " epsilon; wrote " << o.dir
    << "/mm_energy.csv, mm.json\n";
  return NanoplateMm{s.str()};
}

} // namespace mfstab

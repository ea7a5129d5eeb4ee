// Molecular mechanics of the atomic plate on LAMMPS (the reference of the paper's section 4.2):
// writes LAMMPS' data file and input script, runs the `lmp` executable, and reads back per-atom
// positions, energies and virials after each load step.
//
// The model (reduced LJ units): `units lj`, `dimension 2`, `boundary f f p`, `atom_style atomic`,
// the plate's atoms read from a data file (types: 1 interior, 2 bottom, 3 top, 4 lower and 5
// upper crack face), unit masses, `pair_style lj/cut` with the potential's cutoff (unshifted, as
// pair_energy), `neigh_modify exclude group lower upper` for the crack (the bonds plate_bonds
// removes), the bottom and top rows held by `fix setforce 0 0 0`. Frame 0 is the unloaded plate
// minimised; at each later step the plate is stretched homogeneously by the displacement increment
// (`displace_atoms all ramp`: bottom row 0, top row the increment) and the energy minimised
// (`min_style cg`) with both rows held. Per atom: `compute pe/atom` (e_i) and
// `compute stress/atom NULL` (pair part only; after minimisation there are no velocities), which in
// LAMMPS' sign is W_i = 1/2 sum phi'(r)/r d (x) d of atoms.hpp, energy units.
//
// Example:
//   LammpsLoading load;  load.top_displacement = {0.5, 1.0};
//   LammpsRun run = run_lammps_plate("/usr/bin/lmp", "work/mm", plate, lj, load);
#pragma once

#include "mfstab/atomic_plate.hpp"

#include <string>
#include <vector>

namespace mfstab {

struct LammpsLoading {
  std::vector<double> top_displacement; // cumulative y displacement of the top row per step
  double force_tolerance = 1e-10;       // minimize ftol (force norm, epsilon/sigma)
  int max_iterations = 200000;          // minimize maxiter (maxeval is 10 times it)
  std::string min_style = "cg";         // LAMMPS min_style
  void validate() const;                // throws InvalidInput naming the value
};

struct LammpsFrame {
  double top_displacement = 0.0;
  double energy = 0.0; // LAMMPS' total potential energy (epsilon), printed at 17 digits
  std::vector<Vec<2>> x;
  std::vector<double> atom_energy;
  std::vector<Mat<2>> atom_virial;
  int iterations = 0; // minimiser iterations of this step
};

struct LammpsRun {
  std::vector<LammpsFrame> frames; // frame 0: unloaded, minimised
  double seconds = 0.0;            // wall time of the lmp process
};

/// Whether `lmp` names an executable file.
bool lammps_available(const std::string& lmp);

/// Runs the plate on LAMMPS in `work_dir` (created; its files are overwritten). Throws
/// std::runtime_error naming the file and LAMMPS' last log lines if LAMMPS fails.
LammpsRun run_lammps_plate(const std::string& lmp, const std::string& work_dir,
                           const AtomicPlate& plate, const LennardJones& potential,
                           const LammpsLoading& loading);

} // namespace mfstab

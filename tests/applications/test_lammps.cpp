// Molecular mechanics on LAMMPS against the in-house pair evaluator: a small cracked plate, loaded
// in two steps and minimised by LAMMPS; at LAMMPS' positions pair_energy over plate_bonds (the
// crack's bonds removed, as LAMMPS' neigh_modify exclude) gives LAMMPS' energy to 1e-10 relative,
// and its per-atom energies and virials LAMMPS' pe/atom and stress/atom. Skipped (with a message)
// where /usr/bin/lmp is missing. Also the plate's bad input.
#include "mfstab/lammps_driver.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <unistd.h>

using namespace mfstab;

TEST_CASE("LAMMPS plate: in-house pair energy, per-atom energies and virials agree", "[lammps]") {
  const std::string lmp = "/usr/bin/lmp";
  if (!lammps_available(lmp)) {
    WARN("SKIPPED: " << lmp << " not found (scripts/install_dependencies.sh installs lammps)");
    return;
  }
  const LennardJones lj; // reduced units, cutoff 1.5 r0
  const double a = lj.equilibrium_distance();
  const AtomicPlate plate = make_atomic_plate(16, 18, a, 5.0 * a);
  LammpsLoading load;
  load.top_displacement = {0.15, 0.3};
  const std::string dir = (std::filesystem::temp_directory_path() /
                           ("mfstab_lammps_test_" + std::to_string(::getpid())))
                              .string();
  const LammpsRun run = run_lammps_plate(lmp, dir, plate, lj, load);
  REQUIRE(run.frames.size() == 3u);
  for (const LammpsFrame& f : run.frames) {
    const std::vector<Bond<2>> bonds = plate_bonds(plate, f.x, lj.cutoff);
    PairOutputs<2> out;
    const double E = pair_energy(lj, bonds, f.x, Mat<2>(Mat<2>::Identity()), &out);
    double de = 0.0, dw = 0.0, emax = 0.0, wmax = 0.0;
    for (std::size_t i = 0; i < f.x.size(); ++i) {
      de = std::max(de, std::abs(out.atom_energy[i] - f.atom_energy[i]));
      dw = std::max(dw, (out.atom_virial[i] - f.atom_virial[i]).cwiseAbs().maxCoeff());
      emax = std::max(emax, std::abs(f.atom_energy[i]));
      wmax = std::max(wmax, f.atom_virial[i].cwiseAbs().maxCoeff());
    }
    INFO("u_top = " << f.top_displacement << ": E(LAMMPS) = " << f.energy << ", E(in-house) = " << E
                    << ", max |de_i| = " << de << ", max |dW_i| = " << dw << " of " << wmax << ", "
                    << f.iterations << " minimiser iterations");
    CHECK(std::abs(E - f.energy) <= 1e-10 * std::abs(f.energy));
    CHECK(de <= 1e-12 * std::max(emax, 1.0));
    CHECK(dw <= 1e-10 * std::max(wmax, 1.0)); // unloaded: W_i = 0 (bonds at r0)
    // the top row moved as prescribed, the bottom row stayed
    CHECK(f.x.back()(1) - plate.x.back()(1) == Approx(f.top_displacement).margin(1e-12));
    CHECK(std::abs(f.x.front()(1) - plate.x.front()(1)) < 1e-12);
  }
  // the crack is open: the same positions with the crack's bonds kept give a lower energy
  const LammpsFrame& last = run.frames.back();
  PeriodicBox<2> open_box;
  open_box.periodic = {false, false};
  open_box.cell = 1e3 * Mat<2>::Identity();
  const double E_uncut =
      pair_energy(lj, find_bonds(last.x, open_box, lj.cutoff), last.x, open_box.cell);
  CHECK(E_uncut < last.energy - 1.0);
  std::filesystem::remove_all(dir);
}

TEST_CASE("Atomic plate: groups, crack bonds and bad input", "[lammps]") {
  const double a = LennardJones{}.equilibrium_distance();
  const AtomicPlate p = make_atomic_plate(12, 10, a, 4.0 * a);
  int lower = 0, upper = 0;
  for (AtomGroup g : p.group)
    lower += g == AtomGroup::lower_face, upper += g == AtomGroup::upper_face;
  // |x - xc| <= 2a, xc = 5.75 a: row 4 (x = i a) i = 4..7, row 5 (x = (i + 1/2) a) i = 4..7
  CHECK(lower == 4);
  CHECK(upper == 4);
  // each face atom has two bonds across the line (the triangle's diagonals); the faces' atoms
  // pair up into 7 removed bonds (3 + 4, the ends lose one)
  PeriodicBox<2> box;
  box.periodic = {false, false};
  box.cell = 1e3 * Mat<2>::Identity();
  const std::vector<Bond<2>> cut = plate_bonds(p, p.x, 1.5 * a);
  CHECK(find_bonds(p.x, box, 1.5 * a).size() - cut.size() == 7u);
  CHECK_THROWS_WITH(make_atomic_plate(12, 10, -1.0, 0.0), Catch::Contains("spacing a = -1"));
  CHECK_THROWS_WITH(make_atomic_plate(12, 10, a, 100.0 * a), Catch::Contains("crack length"));
  CHECK_THROWS_WITH(make_atomic_plate(2, 10, a, 0.0), Catch::Contains("at least 4 x 4"));
}

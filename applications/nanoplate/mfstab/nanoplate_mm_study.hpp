// The molecular-mechanics reference of the paper's cracked nanoplate (section 4.2) on LAMMPS
// (mfstab nanoplate-mm): the atomic plate (reduced LJ units, spacing r0; 270 x 322 atoms for the
// paper's 270 x 280 nm and 86,915 atoms), the crack's bonds excluded, bottom row fixed, top row
// displaced in steps up to the final strain, energy minimised at each step
// (lammps_driver.hpp). Writes <dir>/mm_energy.csv (potential energy per step), <dir>/mm.json
// (times, model) and keeps LAMMPS' files and per-atom frames in the work folder.
//
//   NanoplateMmOptions o;  o.nx = 40;  o.ny = 46;  o.dir = "/tmp/small";
//   std::cout << run_nanoplate_mm(o).report();
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace mfstab {

struct NanoplateMmOptions {
  int nx = 270, ny = 322, steps = 10; // atoms per row, rows, load steps
  double crack_fraction = 0.5;        // crack length over plate width (135 / 270 nm)
  double strain = 0.02;               // final nominal strain of the top row
  double ftol = 1e-6;                 // LAMMPS minimize force tolerance (epsilon/sigma)
  std::string lmp = "/usr/bin/lmp", work = "build/nanoplate_mm", dir = "figures/nanoplate";
  nlohmann::json provenance = nlohmann::json::object(); // recorded in mm.json
  /// Throws InvalidInput naming the option (--steps, --strain, --crack-fraction, --lmp).
  void validate() const;
};

struct NanoplateMm {
  std::string text;
  std::string report() const { return text; }
};

NanoplateMm run_nanoplate_mm(const NanoplateMmOptions& options);

} // namespace mfstab

// The nanoplate study (mfstab nanoplate): the meshfree Cauchy-Born nanoplate against molecular
// mechanics on LAMMPS, side by side in one run (paper section 4.2, Figures 9-11;
// nanoplate_comparison.hpp). Reads the scene (material constants, discretisation, plate,
// loading), runs LAMMPS on the atomic plate and the meshfree models for each particle count and
// crack rule, and writes into `dir`: energy.csv, l2_error.csv, convergence.csv,
// stress_yy_step<k>.csv, fig10_points.csv, nanoplate.json, the figures fig9_energy,
// fig10_l2_error, fig11_stress_yy (the last step) and, when MM's crack has advanced before it,
// fig11_stress_yy_intact (the last step before) (.png, .svg, .gp), and rows into the paper
// numbers (the rows of other runs are kept; this run's label replaces its own rows).
//
//   NanoplateStudyOptions o;  o.scene = "solver/scenes/nanoplate.toml";  o.nx = 90;  o.ny = 108;
//   std::cout << run_nanoplate_study(o).report();
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace mfstab {

struct NanoplateStudyOptions {
  std::string scene = "solver/scenes/nanoplate.toml";
  std::vector<std::string> sets;                 // scene overrides, section.key=value
  int nx = 0, ny = 0, steps = 0;                 // atoms per row, rows, load steps (0: the scene's)
  std::vector<int> particles = {20, 30, 40, 60}; // meshfree particles per side
  std::vector<std::string> rules; // crack rules (empty: the scene's, then the other one)
  int stress_particles = 30;      // the model of Figure 11 (one of particles)
  double stress_radius = 2.0;     // lattice spacings: MM's virials averaged over this radius
  double ftol = 1e-6;             // LAMMPS minimize force tolerance (epsilon/sigma)
  std::string lmp = "/usr/bin/lmp", work = "build/nanoplate", dir = "figures/nanoplate";
  std::string paper_numbers;                            // "": <dir>/paper_numbers.json
  nlohmann::json provenance = nlohmann::json::object(); // recorded in nanoplate.json
};

struct NanoplateStudy {
  std::string text; // what it measured, in a few lines
  std::string report() const { return text; }
};

/// Throws InvalidInput naming the option or scene key for bad values (before LAMMPS runs).
NanoplateStudy run_nanoplate_study(const NanoplateStudyOptions& options);

} // namespace mfstab

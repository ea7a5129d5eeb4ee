// The nanoplate's meshfree models against molecular mechanics on the same plate (paper section
// 4.2, Figures 9-11), run side by side in one process so that their times compare:
//   - LAMMPS on the atomic plate (lammps_driver.hpp), the reference;
//   - the meshfree Cauchy-Born plate (nanoplate_scene.hpp) for each crack rule (visibility,
//     diffraction) and particle count, timed;
//   - per load step and model: the strain energy (potential energy minus the unloaded plate's:
//     the surface energy the Cauchy-Born rule does not see cancels), and the l2 error of eq.
//     20-21, |u_MM - u_PM| / |u_MM| over the atoms, u_PM the particle approximation eq. 2 at the
//     atoms' reference positions (every atom carries the same area V0, so eq. 21's integral is the
//     sum over atoms);
//   - MM's broken bonds per step: bonds of the unloaded plate longer than the cutoff (the crack
//     has advanced: the continuum, which cannot fracture, is no longer the same problem); the
//     last step without one is the last intact step;
//   - at the last intact step and at the last step the stresses at the atoms: MM's per-atom virials W_i (eq. 22-23, LAMMPS'
//     stress/atom) averaged over the atoms within `stress_radius` of atom i that it sees past the
//     crack, sigma_i = sum_j W_j / (n V0 det F_i), F_i the least-squares deformation of that
//     neighbourhood (so the volume is the current one); and the meshfree Cauchy stress
//     sigma = P F^T / J at the atoms (ParticleProbe).
// Reduced LJ units: lengths sigma, energies epsilon, 2D stresses epsilon/sigma^2.
//
// Example:
//   NanoplateComparisonOptions o;  o.particles = {20, 30};
//   NanoplateComparison c = compare_nanoplate(settings, o);
#pragma once

#include "mfstab/lammps_driver.hpp"
#include "mfstab/nanoplate_scene.hpp"

#include <string>
#include <vector>

namespace mfstab {

struct NanoplateComparisonOptions {
  std::vector<int> particles = {20, 30, 40, 60}; // per side
  /// The crack rules of the meshfree models; the first one's model of `stress_particles` gives the
  /// stresses. Empty: the settings' rule.
  std::vector<CrackRule> rules;
  std::string lmp = "/usr/bin/lmp";
  std::string work_dir = "build/nanoplate";
  double force_tolerance = 1e-6; // LAMMPS minimize ftol (epsilon/sigma)
  double stress_radius = 2.0;    // averaging radius of the virial stress, in lattice spacings
  int stress_particles = 30;     // the meshfree model whose stresses are compared (per side)
  void validate() const;         // throws InvalidInput naming the value
};

struct MeshfreeComparison {
  CrackRule rule = CrackRule::visibility;
  NanoplateRun run;
  std::vector<double> l2_error;                     // per step (step 0: 0)
  std::vector<std::vector<Mat<2>>> stress_at_atoms; // per stress step (if this model is compared)
  double probe_seconds = 0.0; // evaluating eq. 2 and the stresses at the atoms
};

struct NanoplateComparison {
  AtomicPlate plate;
  LammpsRun mm;
  std::vector<double> mm_strain_energy;       // per step
  std::vector<int> mm_broken_bonds;           // per step
  std::size_t last_intact = 0;                // the last step without a broken bond
  std::vector<std::size_t> stress_steps;      // last_intact and the last step (once if equal)
  std::vector<std::vector<Mat<2>>> mm_stress; // averaged virial stress per atom, per stress step
  std::vector<MeshfreeComparison> meshfree;   // per rule, per particle count, in the options' order
  double mm_seconds = 0.0, meshfree_seconds_total = 0.0;
};

/// Per-atom virials W (energy, positive in tension) averaged as described above (epsilon/sigma^2).
std::vector<Mat<2>> averaged_virial_stress(const AtomicPlate& plate, const std::vector<Vec<2>>& x,
                                           const std::vector<Mat<2>>& W, double radius);

/// Runs LAMMPS and the meshfree models on the plate of `p` along load_path(p).
NanoplateComparison compare_nanoplate(const NanoplateSettings& p,
                                      const NanoplateComparisonOptions& options);

} // namespace mfstab

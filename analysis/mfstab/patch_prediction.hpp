// What the dispersion analysis predicts for a finite periodic patch of `cells` x `cells` lattice
// cells at the homogeneous state F: the zone verdict of the infinite lattice (stability.hpp), and
// every wave vector the patch can carry,
//   k = 2 pi m / (cells h),   m_a integer in (-cells/2, cells/2], k != 0,
// each with the eigenvalues mu of D(k) and their growth rates gamma = sqrt((|mu| - Re mu)/(2 m))
// (growth_rate.hpp). The seeded mode is the one the perturbation excites: the fastest growing (or,
// if none grows, the softest, smallest Re omega^2), or the one at a given index m; a noise seed
// excites all, so its predicted growth is the patch's fastest.
//
//   const PatchPrediction<2> p = predict_patch<2>(spec, material, plane_stretch(1.2, 0.9), 8, {});
//   if (p.unstable) std::cout << p.growth_rate << " 1/s\n";
#pragma once

#include "mfstab/stability.hpp"

#include <complex>

namespace mfstab {

/// Which mode a patch's perturbation seeds.
struct PatchSeedChoice {
  bool noise = false;    // a random perturbation: every mode
  bool by_index = false; // the mode at k = 2 pi (m1, m2) / (cells h), else the fastest
  long m1 = 1, m2 = 0;
};

/// One Bloch mode the patch carries.
template <int dim>
struct PatchMode {
  Vec<dim> k = Vec<dim>::Zero();               // rad/m
  std::complex<double> mu = 0.0;               // eigenvalue of D(k), Pa m^(dim-2)
  ComplexVec<dim> g = ComplexVec<dim>::Zero(); // polarisation (normalised)
  double growth = 0.0;                         // 1/s
};

template <int dim>
struct PatchPrediction {
  StateResult<dim> zone;      // the verdict over the whole Brillouin zone
  PatchMode<dim> seeded;      // the mode the perturbation excites
  double fastest_patch = 0.0; // largest growth rate among the patch's modes, 1/s
  double growth_rate = 0.0;   // predicted growth of the perturbation, 1/s
  bool unstable = false;      // growth_rate > 0 and the zone is unstable
  double mass = 0.0;          // rho0 V0, kg m^(dim-3)
};

/// The prediction for a patch of `cells` cells per direction at F (default StabilityOptions).
template <int dim>
PatchPrediction<dim> predict_patch(const DiscretisationSpec& spec, const Material& material,
                                   const Mat<dim>& F, long cells, const PatchSeedChoice& choice);

} // namespace mfstab

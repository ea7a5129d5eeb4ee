// The discretisation of a meshfree model, as both users see it: the dispersion analysis
// (analysis/) linearises it, the dynamics solver (solver/) integrates it.
//
// A DiscretisationSpec names the arrangement of particles, the integration (nodal or stress
// points), the kernel, the spacing h and the density rho0; periodic_patch builds the periodic
// model of `cells` lattice cells per direction from it.
//
//   DiscretisationSpec spec;                      // 2D, centre arrangement, h = 1 mm
//   spec.kernel.frame = KernelFrame::eulerian;
//   ParticleModel<2> patch = periodic_patch<2>(spec, 8);
#pragma once

#include "mfstab/arrangement.hpp"
#include "mfstab/internal_force.hpp"

namespace mfstab {

/// Everything `mfstab map` needs to describe the discretisation.
struct DiscretisationSpec {
  int dim = 2;                                   // 1 (chain), 2 or 3 (lattices)
  Arrangement arrangement = Arrangement::centre; // 2D: centre, triangles; 3D: centre, tetrahedra
  Integration integration = Integration::stress_points;
  KernelSettings kernel;
  double spacing = 1.0e-3; // h (m)
  double density = 1000.0; // rho0 (kg/m^3)
  void validate() const;
};

/// The periodic unit-cell model of one arrangement (one particle per lattice cell).
template <int dim>
ParticleModel<dim> periodic_patch(const DiscretisationSpec& spec, int cells);

/// Lumped mass per particle rho0 V0 = rho0 h^dim (kg m^(dim-3)).
double particle_mass(const DiscretisationSpec& spec);

} // namespace mfstab

#include "mfstab/discretisation.hpp"

#include <cmath>

namespace mfstab {

void DiscretisationSpec::validate() const {
  if (dim < 1 || dim > 3)
    throw InvalidInput("dimension " + std::to_string(dim) + ": allowed 1, 2, 3");
  if (dim == 2 && arrangement == Arrangement::tetrahedra)
    throw InvalidInput("arrangement 'tetrahedra' is 3D: in 2D allowed are centre, triangles");
  if (dim == 3 && arrangement == Arrangement::triangles)
    throw InvalidInput("arrangement 'triangles' is 2D: in 3D allowed are centre, tetrahedra");
  if (!(spacing > 0.0) || !std::isfinite(spacing))
    throw InvalidInput("particle spacing h = " + num(spacing) + " m: must be positive");
  if (!(density > 0.0) || !std::isfinite(density))
    throw InvalidInput("density rho0 = " + num(density) + " kg/m^3: must be positive");
  kernel.validate();
  if (kernel.pair_penalty.active() && integration != Integration::nodal)
    throw InvalidInput("pair penalty " + to_string(kernel.pair_penalty.kind) + " with " +
                       to_string(integration) +
                       " integration: offered with nodal integration only (a pair term between "
                       "particles that each carry F, as TLSPH)");
}

double particle_mass(const DiscretisationSpec& spec) {
  return spec.density * std::pow(spec.spacing, spec.dim);
}

template <int dim>
ParticleModel<dim> periodic_patch(const DiscretisationSpec& spec, int cells) {
  if constexpr (dim == 1) {
    return make_chain(cells, spec.spacing, spec.integration, true);
  } else if constexpr (dim == 2) {
    return make_lattice(spec.arrangement, cells, cells, spec.spacing, spec.integration, true);
  } else {
    return make_lattice(spec.arrangement, cells, cells, cells, spec.spacing, spec.integration,
                        true);
  }
}

template ParticleModel<1> periodic_patch<1>(const DiscretisationSpec&, int);
template ParticleModel<2> periodic_patch<2>(const DiscretisationSpec&, int);
template ParticleModel<3> periodic_patch<3>(const DiscretisationSpec&, int);

} // namespace mfstab

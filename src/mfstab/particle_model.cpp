#include "mfstab/particle_model.hpp"

namespace mfstab {

template <int dim>
double ParticleModel<dim>::quadrature_volume() const {
  double v = 0.0;
  for (const auto& q : quadrature)
    v += q.volume;
  return v;
}

template <int dim>
double ParticleModel<dim>::total_mass_volume() const {
  double v = 0.0;
  for (double m : mass_volume)
    v += m;
  return v;
}

template struct ParticleModel<1>;
template struct ParticleModel<2>;
template struct ParticleModel<3>;

} // namespace mfstab

#include "mfstab/particle_model.hpp"

namespace mfstab {

std::string to_string(Integration i) {
  return i == Integration::nodal ? "nodal" : "stress-points";
}

Integration integration_from_string(const std::string& name) {
  if (name == "nodal") return Integration::nodal;
  if (name == "stress-points") return Integration::stress_points;
  throw InvalidInput("unknown integration '" + name + "': allowed are nodal, stress-points");
}

std::string to_string(CrackRule rule) {
  return rule == CrackRule::visibility ? "visibility" : "diffraction";
}

CrackRule crack_rule_from_string(const std::string& name) {
  if (name == "visibility") return CrackRule::visibility;
  if (name == "diffraction") return CrackRule::diffraction;
  throw InvalidInput("unknown crack rule '" + name + "': allowed are visibility, diffraction");
}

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

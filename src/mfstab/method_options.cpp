#include "mfstab/method_options.hpp"

namespace mfstab {

DiscretisationSpec read_discretisation(const OptionSource& s, int dim) {
  const DiscretisationSpec d; // the defaults
  DiscretisationSpec spec;
  spec.dim = dim;
  spec.kernel.frame = s.choice(option::kernel, d.kernel.frame);
  spec.integration = s.choice(option::integration, d.integration);
  spec.arrangement = s.choice(option::arrangement, d.arrangement);
  spec.kernel.weight = s.choice(option::weight, d.kernel.weight);
  spec.kernel.support_ratio = s.number(option::support, d.kernel.support_ratio, allowed::support);
  spec.kernel.gradient = s.choice(option::gradient, d.kernel.gradient);
  spec.kernel.eulerian_support = s.choice(option::eulerian_support, d.kernel.eulerian_support);
  spec.kernel.stabilisation =
      s.number(option::stabilisation, d.kernel.stabilisation, allowed::stabilisation);
  spec.spacing = s.number(option::spacing, d.spacing, allowed::spacing);
  spec.density = read_density(s);
  spec.validate();
  return spec;
}

double read_density(const OptionSource& s) {
  return s.number(option::density, DiscretisationSpec{}.density, allowed::density);
}

Material read_material(const OptionSource& s) {
  const MaterialKind kind = s.choice(option::material, MaterialKind::paper);
  const double mu = s.si_number(option::mu, 1.0, allowed::mu);
  const double lambda = s.si_number(option::lame_lambda, 1.0, allowed::lame_lambda);
  return make_material(kind, mu, lambda);
}

} // namespace mfstab

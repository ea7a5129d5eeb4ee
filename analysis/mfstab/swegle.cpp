#include "mfstab/swegle.hpp"

namespace mfstab {

SweglePrediction swegle_prediction(WeightKind weight, double stretch, double spacing,
                                   double current_support_radius, double sigma) {
  SweglePrediction p;
  p.q = stretch * spacing / current_support_radius;
  p.curvature = weight_curvature(weight, p.q);
  p.stress = sigma;
  p.destabilising = p.curvature * sigma > 0.0;
  return p;
}

SweglePrediction swegle_check(const DiscretisationSpec& spec, const Material& material,
                              double stretch) {
  const Mat3 F3 = embed_in_3d<1, double>(Mat<1>::Constant(stretch));
  const double sigma = first_piola(material, F3)(0, 0) * stretch / F3.determinant();
  double Rc = spec.kernel.support_ratio * spec.spacing;
  if (spec.kernel.frame == KernelFrame::eulerian &&
      spec.kernel.eulerian_support == EulerianSupport::scaled)
    Rc *= stretch;
  if (spec.kernel.frame == KernelFrame::lagrangian)
    Rc *= stretch; // Lagrangian support is fixed in X
  return swegle_prediction(spec.kernel.weight, stretch, spec.spacing, Rc, sigma);
}

} // namespace mfstab

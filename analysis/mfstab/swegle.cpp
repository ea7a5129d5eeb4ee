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

} // namespace mfstab

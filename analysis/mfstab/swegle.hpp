// Swegle's criterion for the tensile instability of uncorrected SPH in 1D (Swegle, Hicks & Attaway
// 1995): the stress contribution to the stiffness of an Eulerian-kernel chain is destabilising when
//   W''(r) sigma > 0
// at the nearest-neighbour distance r (current frame): tension is unstable where the weight is
// convex (W'' > 0), compression where it is concave. The criterion ignores the material stiffness,
// so it predicts the sign of the stress term, and the instability itself where that term dominates.
#pragma once

#include "mfstab/discretisation.hpp"
#include "mfstab/weight_function.hpp"

namespace mfstab {

struct SweglePrediction {
  double q;           // r / R0 of the nearest neighbour
  double curvature;   // W''(q) (per q^2)
  double stress;      // sigma (Pa)
  bool destabilising; // W''(q) sigma > 0
};

/// r = stretch * h, R0 = support radius in the current frame.
SweglePrediction swegle_prediction(WeightKind weight, double stretch, double spacing,
                                   double current_support_radius, double sigma);

/// The criterion for a chain of `spec` under the uniaxial stretch: the Cauchy stress
/// sigma = P_11 stretch / J of the material, and the support radius in the current frame,
/// R0 = support_ratio h, times the stretch for the Lagrangian kernel (its support is fixed in X)
/// and for the scaled Eulerian one.
SweglePrediction swegle_check(const DiscretisationSpec& spec, const Material& material,
                              double stretch);

} // namespace mfstab

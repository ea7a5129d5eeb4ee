#include "mfstab/weight_function.hpp"

#include "mfstab/types.hpp"

#include <cmath>

namespace mfstab {

double weight_slope(WeightKind kind, double q) {
  if (kind == WeightKind::spiky) return q < 1.0 ? -3.0 * (1.0 - q) * (1.0 - q) : 0.0;
  return q * weight_slope_over_q(kind, q);
}

double weight_curvature(WeightKind kind, double q) {
  if (q >= 1.0) return 0.0;
  switch (kind) {
  case WeightKind::quartic: // W'' = -12 + 48 q - 36 q^2
    return -12.0 + 48.0 * q - 36.0 * q * q;
  case WeightKind::cubic: {
    const double s = 2.0 * q;
    if (s < 1.0) return 4.0 * (-3.0 + 4.5 * s);
    return 4.0 * 1.5 * (2.0 - s);
  }
  case WeightKind::wendland_c2: // W'' = -20 (1 - q)^2 (1 - 4q)
    return -20.0 * (1.0 - q) * (1.0 - q) * (1.0 - 4.0 * q);
  case WeightKind::wendland_c4: // W'' = -56/3 (1 - q)^4 (1 + 4q - 35q^2)
    return (-56.0 / 3.0) * std::pow(1.0 - q, 4) * (1.0 + q * (4.0 - 35.0 * q));
  case WeightKind::wendland_c6: // W'' = -22 (1 - q)^6 (1 + 6q - 15q^2 - 160q^3)
    return -22.0 * std::pow(1.0 - q, 6) * (1.0 + q * (6.0 - q * (15.0 + 160.0 * q)));
  case WeightKind::spiky: // W'' = 6 (1 - q)
    return 6.0 * (1.0 - q);
  }
  return 0.0;
}

double weight_integral(WeightKind kind, int dim) {
  if (dim < 1 || dim > 3)
    throw InvalidInput("dimension " + std::to_string(dim) + ": allowed 1, 2, 3");
  // 8-point Gauss-Legendre on [0, 1/2] and [1/2, 1]: exact for the pieces' W(q) q^2 (degree <= 13
  // for Wendland C6; the rule integrates degree 15 exactly).
  static const double node[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                 0.9602898564975362};
  static const double weight[4] = {0.3626837833783618, 0.3137066458778871, 0.2223810344533743,
                                   0.1012285362903767};
  double integral = 0.0;
  for (int piece = 0; piece < 2; ++piece)
    for (int g = 0; g < 8; ++g) {
      const double x = g < 4 ? -node[3 - g] : node[g - 4];
      const double w = g < 4 ? weight[3 - g] : weight[g - 4];
      const double q = 0.25 + 0.5 * piece + 0.25 * x;
      integral += 0.25 * w * weight_value(kind, q) * std::pow(q, dim - 1);
    }
  const double pi = std::acos(-1.0);
  const double sphere = dim == 1 ? 2.0 : (dim == 2 ? 2.0 * pi : 4.0 * pi);
  return sphere * integral;
}

} // namespace mfstab

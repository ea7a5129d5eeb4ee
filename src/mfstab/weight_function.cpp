#include "mfstab/weight_function.hpp"

#include "mfstab/types.hpp"

#include <cmath>

namespace mfstab {

double weight_slope(WeightKind kind, double q) {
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
  }
  return 0.0;
}

double weight_integral(WeightKind kind, int dim) {
  if (dim < 1 || dim > 3)
    throw InvalidInput("dimension " + std::to_string(dim) + ": allowed 1, 2, 3");
  // 6-point Gauss-Legendre on [0, 1/2] and [1/2, 1]: exact for the pieces' W(q) q^2 (degree <= 7).
  static const double node[6] = {-0.9324695142031521, -0.6612093864662645, -0.2386191860831969,
                                 0.2386191860831969,  0.6612093864662645,  0.9324695142031521};
  static const double weight[6] = {0.1713244923791704, 0.3607615730481386, 0.4679139345726910,
                                   0.4679139345726910, 0.3607615730481386, 0.1713244923791704};
  double integral = 0.0;
  for (int piece = 0; piece < 2; ++piece)
    for (int g = 0; g < 6; ++g) {
      const double q = 0.25 + 0.5 * piece + 0.25 * node[g];
      integral += 0.25 * weight[g] * weight_value(kind, q) * std::pow(q, dim - 1);
    }
  const double pi = std::acos(-1.0);
  const double sphere = dim == 1 ? 2.0 : (dim == 2 ? 2.0 * pi : 4.0 * pi);
  return sphere * integral;
}

} // namespace mfstab

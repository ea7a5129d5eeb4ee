#include "mfstab/weight_function.hpp"

#include "mfstab/types.hpp"

namespace mfstab {

std::string to_string(WeightKind kind) {
  switch (kind) {
  case WeightKind::quartic:
    return "quartic";
  case WeightKind::cubic:
    return "cubic";
  case WeightKind::wendland_c2:
    return "wendland-c2";
  }
  return "?";
}

WeightKind weight_kind_from_string(const std::string& name) {
  for (WeightKind k : all_weight_kinds)
    if (to_string(k) == name) return k;
  throw InvalidInput("unknown weight function '" + name +
                     "': allowed are quartic, cubic, wendland-c2");
}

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

} // namespace mfstab

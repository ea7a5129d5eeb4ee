#include "mfstab/sph_kernel.hpp"

#include <array>
#include <utility>

namespace mfstab {

SphKernel::SphKernel(WeightKind profile_, double support_in_h_, double h_, int dim_)
    : profile(profile_), support_in_h(support_in_h_), h(h_), dim(dim_) {
  if (!(h > 0.0) || !std::isfinite(h))
    throw InvalidInput("smoothing length h = " + num(h) + " m: must be positive and finite");
  if (!(support_in_h > 0.0) || !std::isfinite(support_in_h))
    throw InvalidInput("kernel support = " + num(support_in_h) + " h: must be positive and finite");
  if (dim < 1 || dim > 3)
    throw InvalidInput("kernel dimension " + std::to_string(dim) + ": allowed 1, 2, 3");
  const double R0 = support();
  constant = 1.0 / (weight_integral(profile, dim) * std::pow(R0, dim));
}

double SphKernel::first_derivative(double r) const {
  const double R0 = support();
  return constant * weight_slope(profile, r / R0) / R0;
}

double SphKernel::second_derivative(double r) const {
  const double R0 = support();
  return constant * weight_curvature(profile, r / R0) / (R0 * R0);
}

WeightKind pysph_kernel_profile(const std::string& pysph_class) {
  static const std::array<std::pair<const char*, const char*>, 4> names{
      {{"CubicSpline", "cubic"},
       {"WendlandQuintic", "wendland-c2"},
       {"WendlandQuinticC4", "wendland-c4"},
       {"WendlandQuinticC6", "wendland-c6"}}};
  std::string allowed;
  for (const auto& [pysph, profile] : names) {
    if (pysph_class == pysph) return weight_kind_from_string(profile);
    allowed += std::string(allowed.empty() ? "" : ", ") + pysph;
  }
  throw InvalidInput("PySPH kernel '" + pysph_class + "': allowed are " + allowed +
                     " (QuinticSpline, support 3h, has no mfstab profile)");
}

} // namespace mfstab

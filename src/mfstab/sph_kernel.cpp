#include "mfstab/sph_kernel.hpp"

namespace mfstab {

SphKernel::SphKernel(KernelCode code, WeightKind profile_, double h_, int dim_)
    : profile(profile_), h(h_), dim(dim_) {
  if (!(h > 0.0) || !std::isfinite(h))
    throw InvalidInput("smoothing length h = " + num(h) + " m: must be positive and finite");
  if (dim < 1 || dim > 3)
    throw InvalidInput("kernel dimension " + std::to_string(dim) + ": allowed 1, 2, 3");
  const KernelConvention& convention = kernel_convention(code, profile);
  support_in_h = convention.support_in_h;
  constant = convention.normalisation(dim) / std::pow(h, dim);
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
  std::string allowed;
  for (const KernelConvention& c : kernel_conventions()) {
    if (c.code != KernelCode::pysph || c.name_in_code == "WendlandQuinticC2_1D") continue;
    if (c.name_in_code == pysph_class) return c.profile;
    allowed += (allowed.empty() ? "" : ", ") + c.name_in_code;
  }
  throw InvalidInput("PySPH kernel '" + pysph_class + "': allowed are " + allowed +
                     " (QuinticSpline, support 3h, has no mfstab profile)");
}

} // namespace mfstab

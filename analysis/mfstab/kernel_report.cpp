#include "mfstab/kernel_report.hpp"

#include "mfstab/numerics/bracketed_root.hpp"
#include "mfstab/types.hpp"

#include <cmath>

namespace mfstab {

void KernelReportRequest::validate() const {
  if (dim < 1 || dim > 3)
    throw InvalidInput("dimension " + std::to_string(dim) + ": allowed are 1, 2, 3");
  if (!(support_ratio > 0.0) || !std::isfinite(support_ratio))
    throw InvalidInput("support R0/dx = " + num(support_ratio) +
                       ": must be a finite number > 0 (the support radius over the spacing)");
  if (!(spacing > 0.0) || !std::isfinite(spacing))
    throw InvalidInput("spacing = " + num(spacing) + " m: must be a finite number > 0");
  kernel_convention(code, weight).normalisation(dim); // throws for a kernel or dimension it lacks
}

std::vector<double> curvature_sign_changes(WeightKind weight) {
  const NamedFunction curvature{"W'' of the " + to_string(weight) + " weight",
                                [weight](double u) { return weight_curvature(weight, u); }};
  const int intervals = 1000; // W'' is a polynomial of low degree on each piece
  std::vector<double> changes;
  // the last point with W'' != 0; u = 1, where W'' = 0 for every weight, is left out
  double u0 = 1e-12, c0 = curvature.f(u0);
  for (int i = 1; i < intervals; ++i) {
    const double u1 = double(i) / intervals, c1 = curvature.f(u1);
    if (c1 == 0.0) continue;
    if (c0 * c1 < 0.0) changes.push_back(find_root_bracketed(curvature, u0, u1, 1e-14).x);
    u0 = u1;
    c0 = c1;
  }
  return changes;
}

KernelReport kernel_report(const KernelReportRequest& request) {
  request.validate();
  KernelReport r;
  r.request = request;
  r.convention = kernel_convention(request.code, request.weight);
  const int d = request.dim;
  const double s = r.convention.support_in_h;
  r.h_over_dx = request.support_ratio / s;
  r.h = r.h_over_dx * request.spacing;
  r.support_radius = request.support_ratio * request.spacing;
  r.normalisation_constant = r.convention.normalisation(d);
  r.normalisation = normalisation_integral(r.convention, d);
  r.fixed_rule_integral =
      r.normalisation_constant * std::pow(s, d) * weight_integral(request.weight, d);
  r.curvature_sign_changes = curvature_sign_changes(request.weight);
  r.tension = swegle_prediction(request.weight, 1.0, request.spacing, r.support_radius, 1.0);
  r.compression = swegle_prediction(request.weight, 1.0, request.spacing, r.support_radius, -1.0);
  r.fourier = transform_minimum(kernel_profile(r.convention, d), d);
  return r;
}

} // namespace mfstab

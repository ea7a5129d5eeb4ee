// The normalised SPH kernel of the rate-form (updated-Lagrangian) schemes, in a production code's
// convention (kernel_convention.hpp: the one table of the codes' kernels, their support in h and
// their constants C_d, each checked there by quadrature):
//
//   W(r; h) = C_d / h^d  p(r / (s h)),   0 <= r < s h,  zero beyond,
//
// with r the pair distance (m), h the code's smoothing length (m), s = support_in_h (2 for PySPH's
// kernels; 1 for LAMMPS SMD's spiky kernel, whose h is the support radius) and p the weight profile
// of weight_function.hpp. Here only the evaluation, templated on the scalar for automatic
// differentiation; the gradient is
//
//   grad_a W_ab = W'(r_ab) x_ab / r_ab = C_d / h^d  (p'(q)/q) x_ab / (s h)^2,   q = r_ab / (s h),
//
// evaluated through weight_slope_over_q, so it is finite (zero) at r = 0, as PySPH's DWIJ is.
#pragma once

#include "mfstab/kernel_convention.hpp"
#include "mfstab/types.hpp"
#include "mfstab/weight_function.hpp"

#include <cmath>
#include <string>

namespace mfstab {

struct SphKernel {
  WeightKind profile = WeightKind::cubic;
  double support_in_h = 2.0; // s: support radius / h
  double h = 1.0;            // smoothing length (m)
  int dim = 2;
  double constant = 0.0; // C_d / h^d (1/m^d)

  /// The kernel of `profile` as `code` defines it (kernel_convention), at h in dimension dim;
  /// InvalidInput for h <= 0, a profile the code lacks or a dimension it has no constant for.
  SphKernel(KernelCode code, WeightKind profile, double h, int dim);
  double support() const { return support_in_h * h; } // m

  /// W(r) (1/m^d), r >= 0 (m).
  template <class S>
  S value(const S& r) const {
    return constant * weight_value<S>(profile, S(r / support()));
  }
  /// grad_a W_ab for the offset x_ab = x_a - x_b (1/m^(d+1)).
  template <class S, class V>
  V gradient(const V& x_ab, const S& r) const {
    const double R0 = support();
    return x_ab * (constant * weight_slope_over_q<S>(profile, S(r / R0)) / (R0 * R0));
  }
  /// dW/dr and d2W/dr2 (double only: the closed forms and tests).
  double first_derivative(double r) const;
  double second_derivative(double r) const;
};

/// The profile of a PySPH kernel class (kernel_conventions' name_in_code: CubicSpline,
/// WendlandQuintic, WendlandQuinticC4, WendlandQuinticC6); InvalidInput naming the class and the
/// classes allowed otherwise.
WeightKind pysph_kernel_profile(const std::string& pysph_class);

} // namespace mfstab

// The normalised SPH kernel of the rate-form (updated-Lagrangian) schemes, in the production
// codes' convention:
//
//   W(r; h) = C_d / h^d  p(r / (s h)),   0 <= r < s h,  zero beyond,      C_d = 1 / (s^d c_d),
//
// with r the pair distance (m), h the smoothing length (m), s = support_in_h (the support radius
// in units of h: 2 for PySPH's kernels, 1 for LAMMPS SMD's spiky kernel, whose h is the support
// radius), p the weight profile of weight_function.hpp (p(0) = 1, p(1) = 0) and c_d =
// weight_integral(p, d), so that int W dV = 1 (W in 1/m^d). In PySPH's q = r/h this is
// pysph/base/kernels.py: CubicSpline = profile "cubic" (sigma_2 = 10/(7 pi), sigma_3 = 1/pi),
// WendlandQuintic = "wendland-c2" (sigma_2 = 7/(4 pi), sigma_3 = 21/(16 pi)); the tests check
// these constants. The gradient is
//
//   grad_a W_ab = W'(r_ab) x_ab / r_ab = C_d / h^d  (p'(q)/q) x_ab / (s h)^2,   q = r_ab / (s h),
//
// evaluated through weight_slope_over_q, so it is finite (zero) at r = 0, as PySPH's DWIJ is.
//
// A profile is named as weight_function.hpp names it ("cubic", "wendland-c2", and whatever that
// file adds: the Wendland C4/C6 and the spiky profile plug in by name, with C_d from the same
// weight_integral), or by PySPH's class name (pysph_kernel_profile). QuinticSpline (support 3h)
// has no mfstab profile.
#pragma once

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

  /// The kernel of `profile` with support s h in dimension dim; InvalidInput for h <= 0, s <= 0 or
  /// a dimension outside 1..3.
  SphKernel(WeightKind profile, double support_in_h, double h, int dim);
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

/// The mfstab profile of a PySPH kernel class: CubicSpline -> cubic, WendlandQuintic ->
/// wendland-c2, WendlandQuinticC4 -> wendland-c4, WendlandQuinticC6 -> wendland-c6 (the last two
/// resolved by name through weight_kind_from_string, so they exist once weight_function.hpp has
/// them). InvalidInput naming the class and the classes allowed otherwise.
WeightKind pysph_kernel_profile(const std::string& pysph_class);

} // namespace mfstab

// Radial weight functions W(q), q = R / R0, with R0 the support radius: W(q) = 0 for q >= 1.
//
// Support convention (one for all weights): R0 is the radius beyond which W vanishes. All weights
// are scaled so that W(0) = 1; the Shepard kernel (eq. 3) divides by sum W, so no normalisation
// constant is needed. The "support ratio" used by the programs is R0 / h, h the particle spacing.
//
//   quartic     W = 1 - 6q^2 + 8q^3 - 3q^4                     (paper eq. 4), C2 at q = 1
//   cubic       cubic B-spline: with s = 2q,
//               W = 1 - 3/2 s^2 + 3/4 s^3 (s < 1), 1/4 (2 - s)^3 (1 <= s < 2)
//   wendland-c2 W = (1 - q)^4 (1 + 4q)                          (Wendland C2)
//   wendland-c4 W = (1 - q)^6 (1 + 6q + 35/3 q^2)               (Wendland C4)
//   wendland-c6 W = (1 - q)^8 (1 + 8q + 25q^2 + 32q^3)          (Wendland C6)
//   spiky       W = (1 - q)^3                                   (LAMMPS SMD's spiky kernel)
// The Wendland functions are those positive definite in 3D (Wendland 1995), used here in every
// dimension. How the production codes scale and normalise each one: kernel_convention.hpp.
//
// Besides W, dW/dq and d2W/dq2, each weight provides W'(q)/q, finite at q = 0, so that gradients
// grad_x W = W'(q)/(q R0^2) (x - x_J) are evaluated without dividing by R. The spiky kernel has a
// cusp at q = 0 (W'(0+) = -3): its W'(q)/q is -3 (1 - q)^2 / q for q > 0, and 0 at q = 0 exactly,
// where it multiplies a zero offset (the point's own particle; the cusp's gradient is zero by
// symmetry).
#pragma once

#include "mfstab/enum_names.hpp"

#include <array>
#include <string>

namespace mfstab {

enum class WeightKind { quartic, cubic, wendland_c2, wendland_c4, wendland_c6, spiky };
/// The weights' names (enum_names.hpp: to_string, parse_enum).
constexpr std::array<EnumName<WeightKind>, 6> names_of(WeightKind) {
  return {{{WeightKind::quartic, "quartic"},
           {WeightKind::cubic, "cubic"},
           {WeightKind::wendland_c2, "wendland-c2"},
           {WeightKind::wendland_c4, "wendland-c4"},
           {WeightKind::wendland_c6, "wendland-c6"},
           {WeightKind::spiky, "spiky"}}};
}
inline constexpr std::array<WeightKind, 6> all_weight_kinds = all_values<WeightKind>();

/// Value W(q), dimensionless, q = r / R0 (eq. 4 for the quartic spline). Zero for q >= 1. q must
/// be >= 0.
template <class S>
S weight_value(WeightKind kind, const S& q);
/// W'(q) / q, finite at q = 0 (W'(0) = 0 but for the spiky kernel, see above). Zero for q >= 1.
template <class S>
S weight_slope_over_q(WeightKind kind, const S& q);

/// First derivative dW/dq (double only; used by analysis and tests); W'(0+) at q = 0.
double weight_slope(WeightKind kind, double q);
/// Second derivative d2W/dq2 (double only); W''(0+) at q = 0.
double weight_curvature(WeightKind kind, double q);

/// Volume integral of the weight over its support for a unit support radius,
///   c_dim = int_{|y| < 1} W(|y|) dy = S_dim int_0^1 W(q) q^(dim-1) dq,  S = 2, 2 pi, 4 pi,
/// so that W(R/R0) / (c_dim R0^dim) integrates to one: the normalisation of the plain SPH kernel
/// (dimensionless; dim = 1, 2 or 3). Exact: 8-point Gauss-Legendre on each polynomial piece.
double weight_integral(WeightKind kind, int dim);

// ---- implementation (templated on the scalar so that automatic differentiation passes through)
// ----

template <class S>
S weight_value(WeightKind kind, const S& q) {
  if (q >= 1.0) return S(0.0);
  switch (kind) {
  case WeightKind::quartic: { // 1 - 6q^2 + 8q^3 - 3q^4 = (1 - q)^3 (1 + 3q), exact near q = 1
    const S t = 1.0 - q;
    return t * t * t * (1.0 + 3.0 * q);
  }
  case WeightKind::cubic: {
    const S s = 2.0 * q;
    if (s < 1.0) return 1.0 - 1.5 * s * s + 0.75 * s * s * s;
    const S t = 2.0 - s;
    return 0.25 * t * t * t;
  }
  case WeightKind::wendland_c2: {
    const S t = 1.0 - q;
    const S t2 = t * t;
    return t2 * t2 * (1.0 + 4.0 * q);
  }
  case WeightKind::wendland_c4: {
    const S t = 1.0 - q;
    const S t2 = t * t;
    return t2 * t2 * t2 * (1.0 + q * (6.0 + q * (35.0 / 3.0)));
  }
  case WeightKind::wendland_c6: {
    const S t = 1.0 - q;
    const S t4 = t * t * t * t;
    return t4 * t4 * (1.0 + q * (8.0 + q * (25.0 + q * 32.0)));
  }
  case WeightKind::spiky: {
    const S t = 1.0 - q;
    return t * t * t;
  }
  }
  return S(0.0);
}

template <class S>
S weight_slope_over_q(WeightKind kind, const S& q) {
  if (q >= 1.0) return S(0.0);
  switch (kind) {
  case WeightKind::quartic: { // W' = -12 q (1 - q)^2
    const S t = 1.0 - q;
    return -12.0 * t * t;
  }
  case WeightKind::cubic: { // dW/dq = 2 dW/ds
    const S s = 2.0 * q;
    if (s < 1.0) return -12.0 + 9.0 * s;
    const S t = 2.0 - s;
    return -3.0 * t * t / s;
  }
  case WeightKind::wendland_c2: { // W' = -20 q (1 - q)^3
    const S t = 1.0 - q;
    return -20.0 * t * t * t;
  }
  case WeightKind::wendland_c4: { // W' = -56/3 q (1 - q)^5 (1 + 5q)
    const S t = 1.0 - q;
    const S t2 = t * t;
    return (-56.0 / 3.0) * t2 * t2 * t * (1.0 + 5.0 * q);
  }
  case WeightKind::wendland_c6: { // W' = -22 q (1 - q)^7 (1 + 7q + 16q^2)
    const S t = 1.0 - q;
    const S t2 = t * t;
    return -22.0 * t2 * t2 * t2 * t * (1.0 + q * (7.0 + 16.0 * q));
  }
  case WeightKind::spiky: { // W' = -3 (1 - q)^2; 0 at q = 0 (see the header)
    if (!(q > 0.0)) return S(0.0);
    const S t = 1.0 - q;
    return -3.0 * t * t / q;
  }
  }
  return S(0.0);
}

} // namespace mfstab

// The normalised SPH kernels of the production codes, in each code's own convention:
//
//   W(r; h) = C_d / h^d  p(r / (s h)),     0 <= r < s h,  zero beyond,
//
// with r the distance (m), h the code's length (m), s = support_in_h (the support radius in units
// of h), p the mfstab weight profile of weight_function.hpp (p(0) = 1, p(1) = 0), d = 1, 2, 3, and
// C_d chosen so that int W dV = 1 over the support (checked by adaptive quadrature in the tests).
// In q = r/h the profiles read as the codes print them (q < 2 for s = 2):
//
//   code, kernel (its name)      p in q = r/h, s = 2              C_1D   C_2D        C_3D
//   PySPH CubicSpline,           1 - 3/2 q^2 + 3/4 q^3 (q < 1),   2/3    10/(7 pi)   1/pi
//   SPHinXsys KernelCubicBSpline 1/4 (2 - q)^3 (1 <= q < 2)
//   PySPH WendlandQuintic (C2)   (1 - q/2)^4 (1 + 2q)             -      7/(4 pi)    21/(16 pi)
//   SPHinXsys KernelWendlandC2   the same, in every dimension     3/4    7/(4 pi)    21/(16 pi)
//   PySPH WendlandQuinticC4      (1 - q/2)^6 (1 + 3q + 35/12 q^2) -      9/(4 pi)    495/(256 pi)
//   PySPH WendlandQuinticC6      (1 - q/2)^8 (1 + 4q + 25/4 q^2   -      39/(14 pi)  1365/(512 pi)
//                                  + 4 q^3)
//   PySPH WendlandQuinticC2_1D   (1 - q/2)^3 (1 + 3/2 q), 1D only 5/8    -           -
//                                (mfstab's quartic, paper eq. 4)
//   LAMMPS SMD spiky kernel      (1 - r/h)^3, s = 1               -      10/pi       15/pi
//   mfstab, every weight         p(r / R0), h = R0, s = 1         1/c_1  1/c_2       1/c_3
//                                (c_d = weight_integral(weight, d))
//
// PySPH and SPHinXsys: h is the smoothing length, support 2h, h = hdx dx (SPHinXsys default
// h = 1.3 dx, `SPHAdaptation` h_spacing_ratio; PySPH leaves hdx to the user, 1.3 in its solid
// examples). Files: pysph/base/kernels.py; SPHinXsys src/shared/kernels/kernel_cubic_B_spline.cpp
// and kernel_wendland_c2.cpp.
//
// LAMMPS SMD (src/MACHDYN/smd_kernels.h, spiky_kernel_and_derivative; used by pair smd/tlsph via
// fix_smd_tlsph_reference_configuration.cpp): h = radius_i + radius_j is the support radius, and
// W = 10 (h - r)^3 / (pi h^5) in 2D vanishes at r = h. Input scripts set "diameter" = h per
// particle, so radius = h/2 and the pair's h is the value typed. mfstab's --support (R0/dx, the
// support radius over the spacing) is LAMMPS's h/dx: LAMMPS's shipped h = 2.01 dx is
// `--support 2.01`. In 3D the normalised constant is C_3D = 15/pi, and W' = -(45/pi)(h - r)^2/h^6;
// LAMMPS writes the 3D derivative's constant as a decimal with two digits transposed relative to
// 45/pi, which makes its 3D W and W' about 2 % low (it is not copied here; the test of this file
// checks 15/pi and 45/pi by quadrature and by difference). LAMMPS SMD has no 1D kernel.
//
// The Wendland functions of all three codes are the ones positive definite in 3D; PySPH refuses
// them in 1D ("Dim 1 not supported") and has separate 1D functions (WendlandQuinticC2_1D, C4_1D,
// C6_1D: the true 1D Wendland functions of lower degree). SPHinXsys, and mfstab, use the 3D
// function in 1D as well: one weight means one function in every dimension, so a 1D chain is the
// restriction of the 2D and 3D discretisations, and a function positive definite in 3D stays so in
// 1D (its 1D Fourier transform is non-negative too). Of PySPH's 1D functions mfstab has the C2 one
// (its quartic weight); the 1D C4 and C6 are not provided.
#pragma once

#include "mfstab/numerics/quadrature.hpp"
#include "mfstab/weight_function.hpp"

#include <array>
#include <string>
#include <vector>

namespace mfstab {

/// Whose convention: the code that defines h, the support and the constant.
enum class KernelCode { mfstab, pysph, sphinxsys, lammps };
/// The codes' names (enum_names.hpp: to_string, parse_enum).
constexpr std::array<EnumName<KernelCode>, 4> names_of(KernelCode) {
  return {{{KernelCode::mfstab, "mfstab"},
           {KernelCode::pysph, "pysph"},
           {KernelCode::sphinxsys, "sphinxsys"},
           {KernelCode::lammps, "lammps"}}};
}
inline constexpr std::array<KernelCode, 4> all_kernel_codes = all_values<KernelCode>();

/// One kernel as one code defines it: W(r; h) = C_d / h^d p(r / (s h)).
struct KernelConvention {
  KernelCode code = KernelCode::mfstab;
  WeightKind profile = WeightKind::quartic; // p
  std::string name_in_code;                 // "CubicSpline", "KernelWendlandC2", ...
  std::string source_file;                  // where the code defines it
  std::string h_meaning;                    // what h is in that code
  double support_in_h = 1.0;                // s: support radius / h
  std::array<double, 3> constant{};         // C_1D, C_2D, C_3D; NaN where the code has none
  std::string missing_dimensions;           // why a constant is NaN ("" if none is)
  double default_h_over_dx = 1.0;           // the code's default (or shipped) h / dx
  std::string default_source;               // where that default comes from
  bool has_dimension(int dim) const;
  /// C_d; InvalidInput naming the code, the kernel and missing_dimensions if it has none.
  double normalisation(int dim) const;
  /// W(r; h) in 1/m^dim, r >= 0 and h > 0 in m.
  double value(int dim, double r, double h) const;
};

/// Every convention mfstab knows: each weight in mfstab's, then the production codes' kernels.
const std::vector<KernelConvention>& kernel_conventions();

/// The convention of `code` for the weight `profile`; InvalidInput naming what `code` offers.
const KernelConvention& kernel_convention(KernelCode code, WeightKind profile);

/// The polynomial pieces of p on [0, 1]: {0, 1}, or {0, 1/2, 1} for the cubic spline.
std::vector<double> weight_breakpoints(WeightKind profile);

/// int W dV over the support at h = 1 (dimensionless; 1 when C_d is right), S_d C_d int_0^s
/// p(q/s) q^(d-1) dq, S_d = 2, 2 pi, 4 pi, by adaptive quadrature (quadrature.hpp) on each piece.
QuadratureResult normalisation_integral(const KernelConvention& kernel, int dim,
                                        const QuadratureTolerance& tolerance = {});

} // namespace mfstab

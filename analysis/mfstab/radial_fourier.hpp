// Fourier transform of a radial function of compact support, and its minimum over k: the check
// of Dehnen & Aly (2012, MNRAS 425, 1068, sect. 3 and fig. 2) that a kernel whose transform goes
// negative allows the pairing instability of SPH (a density-summation, fluid-type instability).
//
// For f(r), 0 <= r < H (zero beyond), the d-dimensional transform F(k) = int f(|x|) e^{-i k.x} dx
// is, with k = |k| (units: those of f times length^d; k in 1/length):
//   1D:  F(k) = 2 int_0^H f(r) cos(kr) dr                  (gsl_integration_qawo, cosine)
//   2D:  F(k) = 2 pi int_0^H f(r) J0(kr) r dr              (gsl_integration_qag, gsl_sf_bessel_J0)
//   3D:  F(k) = (4 pi / k) int_0^H f(r) sin(kr) r dr       (gsl_integration_qawo, sine),
//        F(0) = 4 pi int_0^H f(r) r^2 dr.
// F(0) = int f dV: 1 for a normalised kernel.
//
// The minimum over k (transform_minimum) is found by a scan then a refinement. F is entire of
// exponential type H (f vanishes beyond H), so by Bernstein's inequality |F'(k)| <= H max|F|: a
// scan in steps of pi / (8H) (16 points per period 2 pi / H) cannot step over a lobe. The scan runs
// until max |F| over the last period falls below envelope_tolerance F(0) (after at least four
// periods), or to k_max; each local minimum of the scan is refined by Brent's method
// (bracketed_minimum.hpp, k to 1e-7 relative) and the lowest is returned (the first of minima
// equal within 1e-11 F(0), e.g. the zeros of the 1D cubic B-spline's sinc^4); if F has no local
// minimum in the scan (it falls all the way), F at the scan's end is. Negative values smaller in
// magnitude than envelope_tolerance F(0) beyond the scan's end are not looked for; the end and
// the envelope there are reported.
#pragma once

#include "mfstab/kernel_convention.hpp"
#include "mfstab/numerics/quadrature.hpp"

#include <functional>
#include <string>
#include <vector>

namespace mfstab {

/// f(r) on [0, H]: `breakpoints` = {0, ..., H}, the ends of its smooth pieces (H the support).
struct RadialProfile {
  std::string name;
  std::function<double(double)> f;
  std::vector<double> breakpoints;
  double support() const { return breakpoints.back(); }
};

/// The kernel of `convention` in `dim` dimensions at h = 1 (so k is in 1/h), as a radial profile.
RadialProfile kernel_profile(const KernelConvention& convention, int dim);

/// F(k) of `profile` in `dim` = 1, 2, 3 dimensions, k >= 0, with its quadrature error estimate.
/// The absolute tolerance is 1e-13 int |f| dV (computed once per call), the relative 1e-10.
QuadratureResult radial_fourier_transform(const RadialProfile& profile, int dim, double k);

struct TransformScan {
  double step_per_period = 16;        // scan points per period 2 pi / H
  double k_max_times_support = 400.0; // k_max H: the scan's hard end
  double envelope_tolerance = 1e-8;   // stop when max |F| over a period < this F(0)
  void validate() const;
};

struct TransformMinimum {
  double transform_at_zero = 0.0; // F(0) = int f dV
  double k = 0.0;                 // the lowest local minimum (1/length of r), or the scan's end
  double value = 0.0;             // F(k)
  double relative = 0.0;          // value / F(0)
  bool interior = false;          // a local minimum (false: the scan's end, F still falling)
  double k_scanned = 0.0;         // the scan's end (1/length of r)
  double envelope_at_end = 0.0;   // max |F| / F(0) over the last period scanned
  int samples = 0;                // transforms evaluated (scan and refinement)
  /// Below -1e-11 F(0): a hundred times the transforms' absolute tolerance, so that round-off at
  /// a zero that F only touches (the 1D cubic B-spline's transform is sinc^4) is not negative.
  bool negative() const { return relative < -negligible_relative; }
  static constexpr double negligible_relative = 1e-11;
};

/// The lowest value of F over k in (0, k_scanned] (see above). F(0) must be > 0.
TransformMinimum transform_minimum(const RadialProfile& profile, int dim,
                                   const TransformScan& scan = {});

} // namespace mfstab

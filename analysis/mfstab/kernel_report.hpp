// What `mfstab kernel` reports for one kernel in one code's convention (kernel_convention.hpp) at
// a support-to-spacing ratio R0/dx:
//
// 1. Normalisation: int W dV over the support by adaptive quadrature (GSL qag), with its error
//    estimate, beside the same integral by the fixed Gauss-Legendre rule of weight_integral.
// 2. Swegle's criterion (Swegle, Hicks & Attaway 1995; swegle.hpp): uncorrected SPH is unstable
//    where sigma W''(r) > 0 at the nearest-neighbour distance r = dx, so in tension where W is
//    convex there and in compression where it is concave. The points u = r/R0 in (0, 1) where W''
//    changes sign are found by a scan of W'' and Brent's method (bracketed_root.hpp); the
//    neighbour sits at u = dx / R0 = 1 / (R0/dx).
// 3. Dehnen & Aly (2012): the minimum over k of the kernel's Fourier transform (radial_fourier.hpp;
//    negative values allow the pairing instability), computed at h = 1 so that k is in 1/h.
//
//   KernelReportRequest r;             // cubic spline, PySPH's convention, 2D
//   r.weight = WeightKind::cubic; r.code = KernelCode::pysph; r.support_ratio = 2 * 1.3;
//   const KernelReport report = kernel_report(r);
#pragma once

#include "mfstab/kernel_convention.hpp"
#include "mfstab/radial_fourier.hpp"
#include "mfstab/swegle.hpp"

#include <vector>

namespace mfstab {

struct KernelReportRequest {
  WeightKind weight = WeightKind::quartic;
  KernelCode code = KernelCode::mfstab;
  int dim = 2;                // 1, 2 or 3
  double support_ratio = 2.0; // R0 / dx: the support radius over the particle spacing, > 0
  double spacing = 1.0e-3;    // dx (m), > 0
  /// InvalidInput naming the value and what is allowed (also for a kernel the code lacks).
  void validate() const;
};

struct KernelReport {
  KernelReportRequest request;
  KernelConvention convention;
  double h_over_dx = 0.0;                     // the convention's h / dx = (R0/dx) / support_in_h
  double h = 0.0;                             // m
  double support_radius = 0.0;                // R0 (m)
  double normalisation_constant = 0;          // C_d
  QuadratureResult normalisation;             // int W dV, adaptive (1 when C_d is right)
  double fixed_rule_integral = 0.0;           // the same by the fixed Gauss-Legendre rule
  std::vector<double> curvature_sign_changes; // u = r/R0 in (0, 1) where W'' changes sign
  SweglePrediction tension;                   // at the neighbour, sigma = +1 Pa
  SweglePrediction compression;               // at the neighbour, sigma = -1 Pa
  TransformMinimum fourier;                   // k in 1/h (the convention's h)
};

/// The points u = r/R0 in (0, 1) where W''(u) changes sign, ascending (to 1e-13 in u).
std::vector<double> curvature_sign_changes(WeightKind weight);

KernelReport kernel_report(const KernelReportRequest& request);

} // namespace mfstab

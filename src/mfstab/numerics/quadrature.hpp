// Adaptive quadrature of a function of one variable, with an error estimate (GSL's QUADPACK).
//
//   integrate:              int_a^b f(x) dx  (gsl_integration_qag: 61-point Gauss-Kronrod on
//                           adaptively bisected subintervals)
//   integrate_pieces:       the same, summed over [x_0, x_1], [x_1, x_2], ... (put the breakpoints
//                           of a piecewise f, e.g. a spline's knots, between the pieces)
//   integrate_oscillatory:  int_a^b f(x) cos(omega x) dx, or sin  (gsl_integration_qawo: modified
//                           Clenshaw-Curtis with Chebyshev moments of the weight, for large omega)
//
// Each result carries GSL's estimate of its absolute error and the number of evaluations of f.
// Converged means |value - I| <= max(absolute, relative |I|) by GSL's estimate. Otherwise (too many
// subintervals, roundoff, a divergent or non-integrable f, a tolerance GSL cannot reach) the call
// throws NumericalFailure naming the integrand, the interval, the tolerance and GSL's reason; it
// never aborts (gsl_status.hpp). An f that throws, or returns NaN or infinity, ends the quadrature
// with that exception (NumericalFailure naming x for a non-finite value). Thread-safe.
//
//   const Integrand parabola{"x^2", [](double x) { return x * x; }};
//   const QuadratureResult r = integrate(parabola, 0.0, 1.0);  // r.value = 1/3
#pragma once

#include "mfstab/numerics/named_function.hpp"

#include <cstddef>
#include <vector>

namespace mfstab {

/// A function to integrate and the name its error messages use.
using Integrand = NamedFunction;

struct QuadratureTolerance {
  double absolute = 0.0;           // in the units of the integral; >= 0
  double relative = 1e-12;         // >= 0; GSL needs >= 50 machine epsilon when absolute = 0
  std::size_t max_intervals = 500; // subintervals GSL may create, >= 1
};

struct QuadratureResult {
  double value = 0.0;
  double error_estimate = 0.0; // GSL's estimate of |value - integral|
  std::size_t evaluations = 0; // calls of f
};

QuadratureResult integrate(const Integrand& f, double a, double b,
                           const QuadratureTolerance& tolerance = {});

/// Sum of integrate() over consecutive pieces; `breakpoints` ascending, at least two.
QuadratureResult integrate_pieces(const Integrand& f, const std::vector<double>& breakpoints,
                                  const QuadratureTolerance& tolerance = {});

enum class Oscillation { cosine, sine };

/// int_a^b f(x) w(omega x) dx with w = cos or sin (x itself, not x - a, in the weight), a < b.
QuadratureResult integrate_oscillatory(const Integrand& f, double a, double b, double omega,
                                       Oscillation weight,
                                       const QuadratureTolerance& tolerance = {});

} // namespace mfstab

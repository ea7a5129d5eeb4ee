// A root of f(x) = 0 inside a bracket [lo, hi] where f changes sign, by Brent's method (GSL's
// gsl_root_fsolver_brent: inverse quadratic interpolation safeguarded by bisection).
//
// Converged when the bracket is shorter than x_absolute + x_relative |x| (gsl_root_test_interval).
// A bracket without a sign change is InvalidInput; no convergence in max_iterations, or a GSL
// error, is NumericalFailure naming f and the bracket (never an abort, gsl_status.hpp).
//
//   const RootResult r = find_root_bracketed({"x^2 - 2", [](double x) { return x * x - 2; }},
//                                            1.0, 2.0, 1e-14);  // r.x = sqrt(2)
#pragma once

#include "mfstab/numerics/named_function.hpp"

#include <cstddef>

namespace mfstab {

struct RootResult {
  double x = 0.0;  // the root's estimate, inside [lo, hi]
  double lo = 0.0; // the final bracket
  double hi = 0.0;
  std::size_t iterations = 0;
};

RootResult find_root_bracketed(const NamedFunction& f, double lo, double hi, double x_absolute,
                               double x_relative = 0.0, std::size_t max_iterations = 200);

} // namespace mfstab

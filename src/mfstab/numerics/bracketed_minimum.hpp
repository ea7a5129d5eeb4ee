// A local minimum of f(x) inside a bracket lo < guess < hi with f(guess) below f(lo) and f(hi),
// by Brent's method (GSL's gsl_min_fminimizer_brent: golden section with parabolic steps).
//
// Converged when the bracket is shorter than x_absolute + x_relative |x| (gsl_min_test_interval).
// f is flat at a minimum, so x is found to about sqrt(machine epsilon) |x| ~ 1.5e-8 |x| at best:
// a smaller tolerance ends in "not converged".
// A bracket that does not enclose a minimum is InvalidInput; no convergence in max_iterations, or
// a GSL error, is NumericalFailure naming f and the bracket (never an abort, gsl_status.hpp).
//
//   const MinimumResult m = find_minimum_bracketed({"cos", [](double x) { return std::cos(x); }},
//                                                  3.0, 3.1, 3.5, 1e-10);  // m.x = pi
#pragma once

#include "mfstab/numerics/named_function.hpp"

#include <cstddef>

namespace mfstab {

struct MinimumResult {
  double x = 0.0;     // where the minimum is
  double value = 0.0; // f(x)
  std::size_t iterations = 0;
};

MinimumResult find_minimum_bracketed(const NamedFunction& f, double lo, double guess, double hi,
                                     double x_absolute, double x_relative = 0.0,
                                     std::size_t max_iterations = 200);

} // namespace mfstab

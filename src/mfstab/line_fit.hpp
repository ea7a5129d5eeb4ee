// Least-squares straight lines through logarithms: exponential growth y = A e^{b x} (log y on x:
// a perturbation's growth rate) and power laws y = C x^b (log y on log x: a convergence rate).
//
// Over the n points (u_i, v_i), u = x or log x, v = log y:
//   b = (n sum u v - sum u sum v) / (n sum u^2 - (sum u)^2),   a = (sum v - b sum u) / n,
//   se(b) = sqrt( sum (v_i - a - b u_i)^2 / (n - 2) / sum (u_i - mean u)^2 )   (n > 2).
//
//   const LineFit f = fit_log_linear(t, amplitude);   // f.slope: growth rate (1/s if t in s)
//   const LineFit p = fit_log_log(N, error);          // error ~ exp(p.intercept) N^p.slope
#pragma once

#include <vector>

namespace mfstab {

struct LineFit {
  double slope = 0.0, intercept = 0.0;
  /// The slope's standard error; NaN with fewer than three points.
  double slope_standard_error = 0.0;
  int points = 0;  // the points used (y > 0)
  bool ok = false; // at least two points with distinct u: slope and intercept are defined
};

/// log y = a + b x over the points with y > 0.
LineFit fit_log_linear(const std::vector<double>& x, const std::vector<double>& y);
/// log y = a + b log x over the points with y > 0 (x > 0).
LineFit fit_log_log(const std::vector<double>& x, const std::vector<double>& y);

} // namespace mfstab

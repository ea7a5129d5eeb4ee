#include "mfstab/line_fit.hpp"

#include <cmath>
#include <limits>

namespace mfstab {

namespace {

// The line v = a + b u through the points (u(x_i), log y_i) with y_i > 0.
template <class U>
LineFit fit(const std::vector<double>& x, const std::vector<double>& y, U u_of) {
  double su = 0, sv = 0, suu = 0, suv = 0;
  int n = 0;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
    if (!(y[i] > 0.0)) continue;
    const double u = u_of(x[i]), v = std::log(y[i]);
    su += u, sv += v, suu += u * u, suv += u * v, ++n;
  }
  LineFit f;
  f.points = n;
  const double den = n * suu - su * su;
  f.ok = n >= 2 && den > 0.0;
  if (!f.ok) {
    f.slope = f.intercept = f.slope_standard_error = std::numeric_limits<double>::quiet_NaN();
    return f;
  }
  f.slope = (n * suv - su * sv) / den;
  f.intercept = (sv - f.slope * su) / n;
  double residuals = 0.0;
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i)
    if (y[i] > 0.0) {
      const double r = std::log(y[i]) - f.intercept - f.slope * u_of(x[i]);
      residuals += r * r;
    }
  f.slope_standard_error =
      n > 2 ? std::sqrt(residuals / (n - 2) / (den / n)) : std::numeric_limits<double>::quiet_NaN();
  return f;
}

} // namespace

LineFit fit_log_linear(const std::vector<double>& x, const std::vector<double>& y) {
  return fit(x, y, [](double v) { return v; });
}

LineFit fit_log_log(const std::vector<double>& x, const std::vector<double>& y) {
  return fit(x, y, [](double v) { return std::log(v); });
}

} // namespace mfstab

// The one log-linear least-squares fit (line_fit.hpp): a growth rate (log y on x) and a
// convergence rate (log y on log x), against data whose line is known exactly.
#include "mfstab/line_fit.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace mfstab;

TEST_CASE("log-linear fits recover an exponential and a power law", "[fit]") {
  // y = 3 e^{2.5 x}: slope 2.5, intercept log 3, no residual
  std::vector<double> x, y;
  for (int i = 0; i < 7; ++i) {
    x.push_back(0.1 * i);
    y.push_back(3.0 * std::exp(2.5 * 0.1 * i));
  }
  const LineFit e = fit_log_linear(x, y);
  CHECK(e.ok);
  CHECK(e.points == 7);
  CHECK(e.slope == Approx(2.5).epsilon(1e-13));
  CHECK(e.intercept == Approx(std::log(3.0)).epsilon(1e-13));
  CHECK(e.slope_standard_error == Approx(0.0).margin(1e-12));
  // e = 2 N^-1.5 but one point off the line by a factor e^0.3 and one of zero error (left out):
  // against the least squares computed here by hand, and a positive standard error
  const std::vector<double> N{10, 20, 40, 80, 160},
      err{2 * std::pow(10.0, -1.5) * std::exp(0.3), 2 * std::pow(20.0, -1.5), 0.0,
          2 * std::pow(80.0, -1.5), 2 * std::pow(160.0, -1.5)};
  const LineFit p = fit_log_log(N, err);
  CHECK(p.points == 4);
  // the exact least squares of v = log e on u = log N over the four points
  double su = 0, sv = 0, suu = 0, suv = 0;
  for (int i : {0, 1, 3, 4}) {
    const double u = std::log(N[i]), v = std::log(err[i]);
    su += u, sv += v, suu += u * u, suv += u * v;
  }
  const double b = (4 * suv - su * sv) / (4 * suu - su * su), a = (sv - b * su) / 4;
  CHECK(p.slope == Approx(b).epsilon(1e-14));
  CHECK(p.intercept == Approx(a).epsilon(1e-14));
  double rss = 0;
  for (int i : {0, 1, 3, 4}) {
    const double r = std::log(err[i]) - a - b * std::log(N[i]);
    rss += r * r;
  }
  CHECK(p.slope_standard_error == Approx(std::sqrt(rss / 2 / (suu - su * su / 4))).epsilon(1e-12));
  CHECK(p.slope_standard_error > 0.0);
  // too few points or one abscissa: no line
  CHECK(!fit_log_linear({1.0}, {2.0}).ok);
  CHECK(!fit_log_linear({1.0, 1.0}, {2.0, 3.0}).ok);
  CHECK(std::isnan(fit_log_linear({0.0, 1.0}, {1.0, 2.0}).slope_standard_error)); // n = 2
}

#include "mfstab/critical_step.hpp"

#include "mfstab/types.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace mfstab {

double leapfrog_critical_step(double omega_max) {
  if (!(omega_max > 0.0) || !std::isfinite(omega_max))
    throw InvalidInput("omega_max = " + num(omega_max) + " rad/s: allowed > 0 and finite");
  return 2.0 / omega_max;
}

DampedMode damped_mode(std::complex<double> lambda) {
  const double size = std::abs(lambda);
  if (!(size > 0.0) || !std::isfinite(size))
    throw InvalidInput("root lambda = " + num(lambda.real()) + " + " + num(lambda.imag()) +
                       "i 1/s: allowed a finite nonzero root");
  if (lambda.real() > 0.0)
    throw InvalidInput("root lambda = " + num(lambda.real()) + " + " + num(lambda.imag()) +
                       "i 1/s grows: no time step is stable (allowed Re(lambda) <= 0)");
  return {size, -lambda.real() / size};
}

double damped_leapfrog_critical_step(const DampedMode& m, VelocityEstimate velocity) {
  if (!(m.xi >= 0.0) || !std::isfinite(m.xi))
    throw InvalidInput("damping ratio xi = " + num(m.xi) + ": allowed >= 0 and finite");
  const double counted = velocity == VelocityEstimate::extrapolated ? 2.0 * m.xi : m.xi;
  return leapfrog_critical_step(m.omega) * (std::sqrt(1.0 + counted * counted) - counted);
}

double damped_leapfrog_critical_step(const std::vector<DampedMode>& modes,
                                     VelocityEstimate velocity) {
  if (modes.empty()) throw InvalidInput("damped critical step: no modes");
  double dt = HUGE_VAL;
  for (const DampedMode& m : modes)
    dt = std::min(dt, damped_leapfrog_critical_step(m, velocity));
  return dt;
}

std::complex<double> runge_kutta_amplification(std::complex<double> z, int order) {
  std::complex<double> term = 1.0, sum = 1.0;
  for (int j = 1; j <= order; ++j) {
    term *= z / static_cast<double>(j);
    sum += term;
  }
  return sum;
}

namespace {

// Coefficients c_n (n = 0..2p) of |P(s w)|^2 = sum_n c_n s^n for the unit direction w:
// c_n = sum_{j + l = n} Re(a_j conj(a_l)), a_j = w^j / j!.
std::vector<double> squared_modulus_coefficients(std::complex<double> w, int order) {
  std::vector<std::complex<double>> a(order + 1);
  a[0] = 1.0;
  for (int j = 1; j <= order; ++j)
    a[j] = a[j - 1] * w / static_cast<double>(j);
  std::vector<double> c(2 * order + 1, 0.0);
  for (int j = 0; j <= order; ++j)
    for (int l = 0; l <= order; ++l)
      c[j + l] += (a[j] * std::conj(a[l])).real();
  return c;
}

double polynomial(const std::vector<double>& c, double s) {
  double v = 0.0;
  for (std::size_t n = c.size(); n-- > 0;)
    v = v * s + c[n];
  return v;
}

// The smallest real root s > 0 of sum_n c_n s^n (c_0 < 0 < c_top): eigenvalues of the companion
// matrix, then Newton steps to full precision.
double smallest_positive_root(const std::vector<double>& c) {
  const int d = static_cast<int>(c.size()) - 1;
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(d, d);
  for (int i = 1; i < d; ++i)
    companion(i, i - 1) = 1.0;
  for (int i = 0; i < d; ++i)
    companion(i, d - 1) = -c[i] / c[d];
  const Eigen::VectorXcd roots =
      Eigen::EigenSolver<Eigen::MatrixXd>(companion, false).eigenvalues();
  double best = HUGE_VAL;
  for (const std::complex<double>& r : roots)
    if (r.real() > 0.0 && std::abs(r.imag()) <= 1e-6 * std::abs(r)) best = std::min(best, r.real());
  std::vector<double> dc(d);
  for (int n = 1; n <= d; ++n)
    dc[n - 1] = n * c[n];
  for (int it = 0; it < 4 && std::isfinite(best); ++it) {
    const double slope = polynomial(dc, best);
    if (slope != 0.0) best -= polynomial(c, best) / slope;
  }
  return best;
}

} // namespace

ModeStep runge_kutta_critical_step(const std::vector<std::complex<double>>& roots, int order,
                                   double tolerance, double rest_fraction) {
  if (order < 1 || order > 4)
    throw InvalidInput("Runge-Kutta order " + std::to_string(order) + ": allowed 1 to 4");
  if (!(tolerance > 0.0) || !(tolerance < 1.0))
    throw InvalidInput("amplification tolerance = " + num(tolerance) + ": allowed (0, 1)");
  double largest = 0.0;
  for (const std::complex<double>& l : roots)
    largest = std::max(largest, std::abs(l));
  if (!(largest > 0.0)) throw InvalidInput("Runge-Kutta critical step: no nonzero roots");
  ModeStep out;
  out.critical_dt = HUGE_VAL;
  for (const std::complex<double>& l : roots) {
    const double size = std::abs(l);
    if (!(size > rest_fraction * largest)) continue; // a rest root
    const bool grows = l.real() > rest_fraction * size;
    const bool undamped = l.real() >= -rest_fraction * size && l.imag() != 0.0;
    if (grows || (order <= 2 && undamped)) {
      out.unstable_for_every_dt = true, out.critical_dt = 0.0, out.lambda_critical = l;
      return out;
    }
    std::vector<double> c = squared_modulus_coefficients(l / size, order);
    c[0] -= (1.0 + tolerance) * (1.0 + tolerance);
    const double dt = smallest_positive_root(c) / size;
    if (dt < out.critical_dt) out.critical_dt = dt, out.lambda_critical = l;
  }
  return out;
}

} // namespace mfstab

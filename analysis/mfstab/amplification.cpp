#include "mfstab/amplification.hpp"

#include "mfstab/rate_stability.hpp"

#include <algorithm>
#include <cmath>

#include <lapacke.h>

namespace mfstab {

ComplexDynMat epec_amplification(const ComplexDynMat& J, double dt) {
  const ComplexDynMat Jdt = dt * J;
  return ComplexDynMat::Identity(J.rows(), J.cols()) + Jdt + 0.5 * Jdt * Jdt;
}

ComplexDynMat leapfrog_amplification(const ComplexDynMat& J, const std::vector<bool>& kicked,
                                     double dt, VelocityEstimate estimate) {
  const int m = static_cast<int>(J.rows());
  if (static_cast<int>(kicked.size()) != m)
    throw InvalidInput("kicked flags for " + std::to_string(kicked.size()) + " unknowns, J has " +
                       std::to_string(m));
  std::vector<int> K;
  for (int i = 0; i < m; ++i)
    if (kicked[i]) K.push_back(i);
  const int nk = static_cast<int>(K.size());
  // One step of rate_integration.hpp's leapfrog form on y' = J y, extended state z = (y, v*).
  auto kick_rate = [&](const Eigen::VectorXcd& y_est) {
    Eigen::VectorXcd a(nk);
    for (int c = 0; c < nk; ++c)
      a(c) = (J.row(K[c]) * y_est).value();
    return a;
  };
  auto step = [&](const Eigen::VectorXcd& z) {
    Eigen::VectorXcd y = z.head(m), y_est = y;
    for (int c = 0; c < nk; ++c)
      y_est(K[c]) = z(m + c);
    const Eigen::VectorXcd a = kick_rate(y_est);
    Eigen::VectorXcd drift_at = y; // (q_n, v_{n+1/2})
    for (int c = 0; c < nk; ++c)
      drift_at(K[c]) = y(K[c]) + 0.5 * dt * a(c);
    const Eigen::VectorXcd drift = J * drift_at;
    Eigen::VectorXcd out(m + nk);
    Eigen::VectorXcd next_est(m);
    for (int i = 0; i < m; ++i)
      if (!kicked[i]) out(i) = next_est(i) = y(i) + dt * drift(i);
    for (int c = 0; c < nk; ++c) {
      const std::complex<double> half = drift_at(K[c]);
      next_est(K[c]) = half + (estimate == VelocityEstimate::extrapolated ? 0.5 * dt * a(c) : 0.0);
      out(m + c) = next_est(K[c]);
    }
    const Eigen::VectorXcd a_next = kick_rate(next_est);
    for (int c = 0; c < nk; ++c)
      out(K[c]) = drift_at(K[c]) + 0.5 * dt * a_next(c);
    return out;
  };
  ComplexDynMat G(m + nk, m + nk);
  for (int j = 0; j < m + nk; ++j)
    G.col(j) = step(Eigen::VectorXcd::Unit(m + nk, j));
  return G;
}

double spectral_radius(const ComplexDynMat& G) {
  double r = 0.0;
  for (const std::complex<double>& g : lapack_eigenvalues(G, false))
    r = std::max(r, std::abs(g));
  return r;
}

namespace {

double epec_radius(const std::vector<std::complex<double>>& roots, double dt) {
  double r = 0.0;
  for (const std::complex<double>& l : roots) {
    const std::complex<double> z = l * dt;
    r = std::max(r, std::abs(1.0 + z + 0.5 * z * z));
  }
  return r;
}

} // namespace

namespace {

// D^-1 J D with LAPACK's diagonal balancing D (zgebal, scaling only): the same roots, and, since
// the leapfrog step treats each unknown alone, the same rho(G). J's units (m, m/s, kg/m^3, Pa) span
// fifteen decades; unbalanced, the leapfrog G's cluster of eigenvalues at 1 (the rest roots) is
// resolved only to ~1e-8, the amplification tolerance.
ComplexDynMat balanced(const ComplexDynMat& J) {
  ComplexDynMat B = J;
  const lapack_int n = static_cast<lapack_int>(J.rows());
  lapack_int lo = 0, hi = 0;
  std::vector<double> scale(n);
  const lapack_int info =
      LAPACKE_zgebal(LAPACK_COL_MAJOR, 'S', n, reinterpret_cast<lapack_complex_double*>(B.data()),
                     n, &lo, &hi, scale.data());
  if (info != 0) return J;
  return B;
}

double leapfrog_radius(const ComplexDynMat& J, const std::vector<bool>& kicked, double dt,
                       VelocityEstimate estimate) {
  return spectral_radius(leapfrog_amplification(J, kicked, dt, estimate));
}

} // namespace

double step_spectral_radius(const ComplexDynMat& J, const std::vector<bool>& kicked, double dt,
                            RateIntegrator integrator, VelocityEstimate estimate) {
  if (integrator == RateIntegrator::epec) return epec_radius(lapack_eigenvalues(J, false), dt);
  return leapfrog_radius(balanced(J), kicked, dt, estimate);
}

template <int dim>
TimeStepLimit<dim> critical_time_step(const BlochOperator<dim>& op,
                                      const std::vector<Vec<dim>>& samples,
                                      const TimeStepOptions& options) {
  if (samples.empty()) throw InvalidInput("critical time step: no wave vectors to sample");
  if (!(options.tolerance > 0.0) || !(options.tolerance < 1.0))
    throw InvalidInput("amplification tolerance = " + num(options.tolerance) + ": allowed (0, 1)");
  std::vector<ComplexDynMat> J;
  std::vector<std::vector<std::complex<double>>> roots;
  TimeStepLimit<dim> out;
  for (const Vec<dim>& xi : samples) {
    J.push_back(balanced(bloch_matrix(op, xi)));
    roots.push_back(lapack_eigenvalues(J.back(), false));
    for (const std::complex<double>& l : roots.back())
      out.max_abs_lambda = std::max(out.max_abs_lambda, std::abs(l));
  }
  // the first sample with rho(G) > 1 + tolerance at dt, or -1
  auto exceeding = [&](double dt) {
    for (std::size_t s = 0; s < samples.size(); ++s) {
      const double r =
          options.integrator == RateIntegrator::epec
              ? epec_radius(roots[s], dt)
              : spectral_radius(leapfrog_amplification(J[s], op.kicked, dt, options.estimate));
      if (r > 1.0 + options.tolerance) return static_cast<int>(s);
    }
    return -1;
  };
  if (!(out.max_abs_lambda > 0.0)) throw InvalidInput("critical time step: J(k) vanishes");
  // no dt helps a growing root, nor EPEC an undamped oscillation (|g|^2 = 1 + (omega dt)^4 / 4);
  // roots below 1e-8 max|lambda| are rest roots, zero to round-off
  const double small = 1e-8;
  for (std::size_t s = 0; s < samples.size(); ++s)
    for (const std::complex<double>& l : roots[s]) {
      if (!(std::abs(l) > small * out.max_abs_lambda)) continue;
      const bool grows = l.real() > small * std::abs(l);
      const bool undamped = l.real() >= -small * std::abs(l) && std::abs(l.imag()) > 0.0;
      if (grows || (options.integrator == RateIntegrator::epec && undamped)) {
        out.unstable_for_every_dt = true;
        out.xi_critical = samples[s];
        return out;
      }
    }
  double lo = 1e-6 / out.max_abs_lambda;
  out.smallest_dt_tried = lo;
  int bad = exceeding(lo);
  if (bad >= 0) { // damped so weakly that even this step exceeds the tolerance
    out.unstable_for_every_dt = true;
    out.xi_critical = samples[bad];
    return out;
  }
  double hi = lo;
  while (bad < 0) {
    lo = hi;
    hi *= hi * out.max_abs_lambda < 1e-2 ? 2.0 : 1.02;
    if (hi * out.max_abs_lambda > 1e3)
      throw InvalidInput("critical time step: stable beyond dt = 1e3 / max|lambda|");
    bad = exceeding(hi);
  }
  out.xi_critical = samples[bad];
  while (hi - lo > 1e-7 * hi) {
    const double mid = 0.5 * (lo + hi);
    const int b = exceeding(mid);
    if (b >= 0)
      hi = mid, out.xi_critical = samples[b];
    else
      lo = mid;
  }
  out.critical_dt = lo;
  return out;
}

template TimeStepLimit<2> critical_time_step<2>(const BlochOperator<2>&, const std::vector<Vec<2>>&,
                                                const TimeStepOptions&);
template TimeStepLimit<3> critical_time_step<3>(const BlochOperator<3>&, const std::vector<Vec<3>>&,
                                                const TimeStepOptions&);

} // namespace mfstab

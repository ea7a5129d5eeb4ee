#include "mfstab/rate_stability.hpp"

#include <algorithm>
#include <cmath>

namespace mfstab {

void RateStabilityOptions::validate() const {
  if (k_samples < 1 || k_samples > 4096)
    throw InvalidInput("k samples per half axis = " + std::to_string(k_samples) +
                       ": allowed 1 to 4096");
  if (!(zero_tolerance > 0.0) || !(zero_tolerance < 1.0))
    throw InvalidInput("zero tolerance = " + num(zero_tolerance) + ": allowed (0, 1)");
}

namespace {

// Integer points i in (-n, n]^dim with the half i_dim >= 0 (and, where i_dim = 0 or n, the half of
// the remaining axes, recursively: k and -k, and xi_a = -1 and 1, give the same roots), i != 0.
template <int dim>
std::vector<Vec<dim>> half_zone(int n, double scale) {
  std::vector<Vec<dim>> out;
  Eigen::Matrix<int, dim, 1> i = Eigen::Matrix<int, dim, 1>::Constant(-n + 1);
  while (true) {
    bool keep = !i.isZero();
    for (int a = dim - 1; a >= 0 && keep; --a) {
      if (i(a) < 0) keep = false;
      if (i(a) > 0 && i(a) < n) break; // this axis decides: the rest is free
    }
    if (keep) out.push_back(scale * i.template cast<double>());
    int a = 0;
    for (; a < dim; ++a) {
      if (++i(a) <= n) break;
      i(a) = -n + 1;
    }
    if (a == dim) break;
  }
  return out;
}

} // namespace

template <int dim>
std::vector<Vec<dim>> reduced_zone_samples(int n) {
  if (n < 1) throw InvalidInput("k samples = " + std::to_string(n) + ": allowed >= 1");
  return half_zone<dim>(n, 1.0 / n);
}

template <int dim>
std::vector<Vec<dim>> patch_zone_samples(int cells) {
  if (cells < 2 || cells % 2 != 0)
    throw InvalidInput("patch cells = " + std::to_string(cells) + ": allowed even, >= 2");
  return half_zone<dim>(cells / 2, 2.0 / cells);
}

template <int dim>
std::vector<std::complex<double>> rate_roots(const BlochOperator<dim>& op, const Vec<dim>& xi,
                                             ComplexDynMat* vectors) {
  return lapack_eigenvalues(bloch_matrix(op, xi), false, vectors);
}

namespace {

struct Probe {
  double growth = -1e300;     // max Re(lambda), 1/s
  double normalised = -1e300; // its ratio to s(k)
  std::complex<double> lambda;
  int near_zero = 0; // roots with |lambda| <= tol s(k)
  double max_abs = 0.0;
};

template <int dim>
Probe probe(const BlochOperator<dim>& op, const Vec<dim>& xi, double speed, double tolerance) {
  const double s = speed * wave_vector(op, xi).norm();
  Probe p;
  for (const std::complex<double>& l : rate_roots(op, xi)) {
    if (l.real() > p.growth) p.growth = l.real(), p.lambda = l;
    if (std::abs(l) <= tolerance * s) ++p.near_zero;
    p.max_abs = std::max(p.max_abs, std::abs(l));
  }
  p.normalised = p.growth / s;
  return p;
}

} // namespace

template <int dim>
RateStabilityResult<dim> analyse_rates(const BlochOperator<dim>& op, double reference_speed,
                                       const RateStabilityOptions& options) {
  options.validate();
  if (!(reference_speed > 0.0))
    throw InvalidInput("reference speed = " + num(reference_speed) + " m/s: must be positive");
  const double tol = options.zero_tolerance;
  RateStabilityResult<dim> res;
  Probe best;
  bool zero_energy = false;
  for (const Vec<dim>& xi : reduced_zone_samples<dim>(options.k_samples)) {
    const Probe p = probe(op, xi, reference_speed, tol);
    ++res.evaluations;
    res.max_abs_lambda = std::max(res.max_abs_lambda, p.max_abs);
    if (p.normalised > best.normalised) best = p, res.xi_critical = xi;
    if (!zero_energy && p.near_zero > op.rest_roots) zero_energy = true, res.xi_zero_energy = xi;
  }
  const bool unstable = best.normalised > tol;
  if (unstable && options.refine) {
    const double step_min = 1e-2 / options.k_samples;
    for (double step = 1.0 / options.k_samples; step > step_min && res.evaluations < 400;) {
      bool moved = false;
      for (int a = 0; a < dim && !moved; ++a)
        for (double sign : {1.0, -1.0}) {
          Vec<dim> xi = res.xi_critical;
          xi(a) += sign * step;
          if (std::abs(xi(a)) > 1.0 || xi.isZero()) continue; // stay inside the zone
          const Probe p = probe(op, xi, reference_speed, tol);
          ++res.evaluations;
          if (p.growth > best.growth) {
            best = p, res.xi_critical = xi, moved = true;
            break;
          }
        }
      if (!moved) step *= 0.5;
    }
  }
  res.growth_rate = best.growth;
  res.normalised_growth = best.normalised;
  res.lambda_critical = best.lambda;
  res.k_critical = wave_vector(op, res.xi_critical);
  ComplexDynMat vectors;
  const std::vector<std::complex<double>> roots = rate_roots(op, res.xi_critical, &vectors);
  std::size_t pick = 0;
  for (std::size_t r = 1; r < roots.size(); ++r)
    if (roots[r].real() > roots[pick].real()) pick = r;
  res.mode = vectors.col(static_cast<Eigen::Index>(pick));
  res.verdict = unstable ? Verdict::unstable : (zero_energy ? Verdict::neutral : Verdict::stable);
  return res;
}

template std::vector<Vec<2>> reduced_zone_samples<2>(int);
template std::vector<Vec<3>> reduced_zone_samples<3>(int);
template std::vector<Vec<2>> patch_zone_samples<2>(int);
template std::vector<Vec<3>> patch_zone_samples<3>(int);
template std::vector<std::complex<double>> rate_roots<2>(const BlochOperator<2>&, const Vec<2>&,
                                                         ComplexDynMat*);
template std::vector<std::complex<double>> rate_roots<3>(const BlochOperator<3>&, const Vec<3>&,
                                                         ComplexDynMat*);
template RateStabilityResult<2> analyse_rates<2>(const BlochOperator<2>&, double,
                                                 const RateStabilityOptions&);
template RateStabilityResult<3> analyse_rates<3>(const BlochOperator<3>&, double,
                                                 const RateStabilityOptions&);

} // namespace mfstab

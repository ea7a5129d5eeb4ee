#include "mfstab/radial_fourier.hpp"

#include "mfstab/numerics/bessel.hpp"
#include "mfstab/numerics/bracketed_minimum.hpp"
#include "mfstab/types.hpp"

#include <algorithm>
#include <cmath>

namespace mfstab {

namespace {

const double pi = std::acos(-1.0);

void check(const RadialProfile& p, int dim) {
  if (dim < 1 || dim > 3)
    throw InvalidInput("dimension " + std::to_string(dim) + ": allowed are 1, 2, 3");
  if (!p.f || p.breakpoints.size() < 2 || p.breakpoints.front() != 0.0 ||
      !std::is_sorted(p.breakpoints.begin(), p.breakpoints.end()) || !(p.support() > 0.0))
    throw InvalidInput("radial profile '" + p.name +
                       "': needs a function and ascending breakpoints from 0 to its support > 0");
}

double sphere(int dim) {
  return dim == 1 ? 2.0 : (dim == 2 ? 2.0 * pi : 4.0 * pi);
}

// int |f| dV, the scale of the transform's absolute tolerance.
double absolute_integral(const RadialProfile& p, int dim) {
  const Integrand g{"|" + p.name + "| r^(d-1)",
                    [&](double r) { return std::abs(p.f(r)) * std::pow(r, dim - 1); }};
  return sphere(dim) * integrate_pieces(g, p.breakpoints, {0.0, 1e-10}).value;
}

// F(k) to the absolute tolerance `tolerance` (units of F).
QuadratureResult transform(const RadialProfile& p, int dim, double k, double tolerance) {
  const std::string at = p.name + ", " + std::to_string(dim) + "D, k = " + num(k);
  if (k == 0.0) {
    const Integrand g{at + ": r^(d-1) f(r)",
                      [&](double r) { return p.f(r) * std::pow(r, dim - 1); }};
    QuadratureResult r = integrate_pieces(g, p.breakpoints, {tolerance / sphere(dim), 1e-10});
    r.value *= sphere(dim);
    r.error_estimate *= sphere(dim);
    return r;
  }
  QuadratureResult sum;
  auto add = [&](const QuadratureResult& piece, double factor) {
    sum.value += factor * piece.value;
    sum.error_estimate += std::abs(factor) * piece.error_estimate;
    sum.evaluations += piece.evaluations;
  };
  const std::size_t pieces = p.breakpoints.size() - 1;
  for (std::size_t i = 0; i < pieces; ++i) {
    const double a = p.breakpoints[i], b = p.breakpoints[i + 1];
    if (dim == 1) {
      const double factor = 2.0;
      const QuadratureTolerance t{tolerance / (factor * pieces), 1e-10};
      add(integrate_oscillatory({at + ": f(r)", p.f}, a, b, k, Oscillation::cosine, t), factor);
    } else if (dim == 2) {
      const double factor = 2.0 * pi;
      const QuadratureTolerance t{tolerance / (factor * pieces), 1e-10};
      const Integrand g{at + ": f(r) J0(kr) r",
                        [&](double r) { return p.f(r) * bessel_j0(k * r) * r; }};
      add(integrate(g, a, b, t), factor);
    } else {
      const double factor = 4.0 * pi / k;
      const QuadratureTolerance t{tolerance / (factor * pieces), 1e-10};
      const Integrand g{at + ": f(r) r", [&](double r) { return p.f(r) * r; }};
      add(integrate_oscillatory(g, a, b, k, Oscillation::sine, t), factor);
    }
  }
  return sum;
}

} // namespace

RadialProfile kernel_profile(const KernelConvention& convention, int dim) {
  const double C = convention.normalisation(dim);
  const double s = convention.support_in_h;
  RadialProfile p;
  p.name = to_string(convention.code) + " " + convention.name_in_code;
  p.f = [C, s, w = convention.profile](double r) { return C * weight_value(w, r / s); };
  p.breakpoints = weight_breakpoints(convention.profile);
  for (double& b : p.breakpoints)
    b *= s;
  return p;
}

QuadratureResult radial_fourier_transform(const RadialProfile& profile, int dim, double k) {
  check(profile, dim);
  if (!(k >= 0.0) || !std::isfinite(k))
    throw InvalidInput("Fourier transform of '" + profile.name + "' at k = " + num(k) +
                       ": k must be finite and >= 0");
  return transform(profile, dim, k, 1e-13 * absolute_integral(profile, dim));
}

void TransformScan::validate() const {
  if (!(step_per_period >= 4.0) || !(k_max_times_support > 0.0) || !(envelope_tolerance > 0.0))
    throw InvalidInput("transform scan with " + num(step_per_period) +
                       " points per period, k_max H = " + num(k_max_times_support) +
                       ", envelope tolerance " + num(envelope_tolerance) +
                       ": needs >= 4 points per period, k_max H > 0 and a tolerance > 0");
}

TransformMinimum transform_minimum(const RadialProfile& profile, int dim,
                                   const TransformScan& scan) {
  check(profile, dim);
  scan.validate();
  const double H = profile.support();
  const double tolerance = 1e-13 * absolute_integral(profile, dim);
  TransformMinimum m;
  auto F = [&](double k) {
    ++m.samples;
    return transform(profile, dim, k, tolerance).value;
  };
  m.transform_at_zero = F(0.0);
  if (!(m.transform_at_zero > 0.0))
    throw InvalidInput("Fourier transform of '" + profile.name + "': F(0) = int f dV = " +
                       num(m.transform_at_zero) + " must be > 0 to scale the minimum");
  const double step = 2.0 * pi / (H * scan.step_per_period);
  const int per_period = static_cast<int>(std::ceil(scan.step_per_period));
  const double k_max = scan.k_max_times_support / H;
  std::vector<double> k{0.0}, value{m.transform_at_zero};
  double envelope = 0.0;
  for (int i = 1; i * step <= k_max * (1.0 + 1e-12); ++i) {
    k.push_back(i * step);
    value.push_back(F(k.back()));
    envelope = std::max(envelope, std::abs(value.back()));
    if (i % per_period != 0) continue;
    if (i >= 4 * per_period && envelope < scan.envelope_tolerance * m.transform_at_zero) break;
    envelope = 0.0;
  }
  const std::size_t last = value.size() > std::size_t(per_period) ? value.size() - per_period : 0;
  m.envelope_at_end = 0.0;
  for (std::size_t i = last; i < value.size(); ++i)
    m.envelope_at_end = std::max(m.envelope_at_end, std::abs(value[i]) / m.transform_at_zero);
  m.k_scanned = k.back();
  m.k = k.back();
  m.value = value.back();
  const NamedFunction transform_of_k{"F(k) of " + profile.name, F};
  for (std::size_t i = 1; i + 1 < k.size(); ++i) {
    if (!(value[i] < value[i - 1] && value[i] <= value[i + 1])) continue;
    MinimumResult local{k[i], value[i], 0};
    if (value[i] < value[i + 1])
      local = find_minimum_bracketed(transform_of_k, k[i - 1], k[i], k[i + 1], 1e-8 / H, 1e-7);
    // a later minimum must be lower by more than round-off: of equal ones the first is kept
    const double margin = TransformMinimum::negligible_relative * m.transform_at_zero;
    if (!m.interior || local.value < m.value - margin) {
      m.k = local.x;
      m.value = local.value;
      m.interior = true;
    }
  }
  m.relative = m.value / m.transform_at_zero;
  return m;
}

} // namespace mfstab

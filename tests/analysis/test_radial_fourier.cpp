// Fourier transforms of radial functions (radial_fourier.hpp) against closed forms in 1D, 2D and
// 3D, and the facts Dehnen & Aly (2012) state: the Wendland functions have non-negative
// transforms, the cubic B-spline has negative lobes.
#include "mfstab/kernel_convention.hpp"
#include "mfstab/numerics/bessel.hpp"
#include "mfstab/radial_fourier.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <vector>

using namespace mfstab;

namespace {

const double pi = std::acos(-1.0);
using Poly = std::vector<double>; // coefficients of 1, r, r^2, ...

Poly times(const Poly& a, const Poly& b) {
  Poly c(a.size() + b.size() - 1, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j)
      c[i + j] += a[i] * b[j];
  return c;
}
Poly power(const Poly& a, int n) {
  return n == 0 ? Poly{1.0} : times(a, power(a, n - 1));
}
Poly derivative(const Poly& p) {
  Poly d(std::max<std::size_t>(p.size(), 2) - 1, 0.0);
  for (std::size_t i = 1; i < p.size(); ++i)
    d[i - 1] = i * p[i];
  return d;
}

// int_a^b g(r) e^{ikr} dr exactly, in long double: for k b > 6 by parts, sum_n (-1)^n g^(n)(r)
// e^{ikr} / (ik)^(n+1) between the ends; else by the Taylor series of e^{ikr}, sum_m (ik)^m / m!
// int_a^b g(r) r^m dr (each series well conditioned where it is used).
std::complex<double> exact_exponential_integral(Poly g, double a, double b, double k) {
  using C = std::complex<long double>;
  const C ik(0.0L, k);
  C sum = 0.0L;
  if (k * b > 6.0) {
    C denominator = ik;
    const int terms = static_cast<int>(g.size()); // g^(n) = 0 beyond the degree
    for (int n = 0; n < terms; ++n) {
      long double gb = 0.0L, ga = 0.0L;
      for (std::size_t i = g.size(); i-- > 0;) {
        gb = gb * b + g[i];
        ga = ga * a + g[i];
      }
      sum += (n % 2 ? -1.0L : 1.0L) *
             (gb * std::exp(ik * (long double)b) - ga * std::exp(ik * (long double)a)) /
             denominator;
      denominator *= ik;
      g = derivative(g);
    }
  } else {
    C term_factor = 1.0L; // (ik)^m / m!
    for (int m = 0; m < 80; ++m) {
      long double moment = 0.0L; // int_a^b g(r) r^m dr
      for (std::size_t i = 0; i < g.size(); ++i)
        moment += g[i] *
                  (std::pow((long double)b, (long double)(i + m + 1)) -
                   std::pow((long double)a, (long double)(i + m + 1))) /
                  (long double)(i + m + 1);
      sum += term_factor * moment;
      term_factor *= ik / (long double)(m + 1);
    }
  }
  return {static_cast<double>(sum.real()), static_cast<double>(sum.imag())};
}

// The kernel's pieces as polynomials in r at h = 1 (expanded here, independently of
// weight_value): {start, end, polynomial}.
struct Piece {
  double a, b;
  Poly p;
};
std::vector<Piece> pieces(const KernelConvention& c, int d) {
  const double C = c.normalisation(d), s = c.support_in_h;
  const Poly one_minus_u{1.0, -1.0 / s}, u{0.0, 1.0 / s};
  auto scaled = [C](Poly p) {
    for (double& x : p)
      x *= C;
    return p;
  };
  switch (c.profile) {
  case WeightKind::cubic: // 1 - 6u^2 + 6u^3, then 2 (1 - u)^3
    return {{0.0, 0.5 * s, scaled({1.0, 0.0, -6.0 / (s * s), 6.0 / (s * s * s)})},
            {0.5 * s, s, scaled(times({2.0}, power(one_minus_u, 3)))}};
  case WeightKind::wendland_c2:
    return {{0.0, s, scaled(times(power(one_minus_u, 4), {1.0, 4.0 / s}))}};
  case WeightKind::wendland_c4:
    return {{0.0, s, scaled(times(power(one_minus_u, 6), {1.0, 6.0 / s, 35.0 / (3 * s * s)}))}};
  case WeightKind::wendland_c6:
    return {
        {0.0, s,
         scaled(times(power(one_minus_u, 8), {1.0, 8.0 / s, 25.0 / (s * s), 32.0 / (s * s * s)}))}};
  case WeightKind::quartic:
    return {{0.0, s, scaled(times(power(one_minus_u, 3), {1.0, 3.0 / s}))}};
  case WeightKind::spiky:
    return {{0.0, s, scaled(power(one_minus_u, 3))}};
  }
  return {};
}

// 1D: 2 Re int W e^{ikr}; 3D: (4 pi / k) Im int W r e^{ikr}.
double exact_transform(const KernelConvention& c, int d, double k) {
  double F = 0.0;
  for (const Piece& piece : pieces(c, d)) {
    if (d == 1) F += 2.0 * exact_exponential_integral(piece.p, piece.a, piece.b, k).real();
    if (d == 3)
      F += 4.0 * pi / k *
           exact_exponential_integral(times(piece.p, {0.0, 1.0}), piece.a, piece.b, k).imag();
  }
  return F;
}

RadialProfile top_hat() {
  return {"top hat", [](double) { return 1.0; }, {0.0, 1.0}};
}

} // namespace

TEST_CASE("the transforms of a top hat are 2 sin k / k, 2 pi J1(k) / k, 4 pi (sin k - k cos k) "
          "/ k^3",
          "[kernel][gsl]") {
  for (double k : {0.0, 0.7, 5.0, 31.0, 120.0}) {
    INFO("k = " << k);
    const double F1 = k == 0 ? 2.0 : 2.0 * std::sin(k) / k;
    const double F2 = k == 0 ? pi : 2.0 * pi * bessel_j1(k) / k;
    const double F3 =
        k == 0 ? 4.0 * pi / 3.0 : 4.0 * pi * (std::sin(k) - k * std::cos(k)) / (k * k * k);
    CHECK(radial_fourier_transform(top_hat(), 1, k).value == Approx(F1).margin(1e-12));
    CHECK(radial_fourier_transform(top_hat(), 2, k).value == Approx(F2).margin(1e-12));
    CHECK(radial_fourier_transform(top_hat(), 3, k).value == Approx(F3).margin(1e-12));
  }
}

TEST_CASE("2D: the transform of (1 - r^2)^nu is Sonine's 2 pi 2^nu nu! J_(nu+1)(k) / k^(nu+1)",
          "[kernel][gsl]") {
  for (int nu : {1, 2, 3}) {
    const RadialProfile p{"(1 - r^2)^" + std::to_string(nu),
                          [nu](double r) { return std::pow(1.0 - r * r, nu); },
                          {0.0, 1.0}};
    for (double k : {0.4, 3.0, 17.0, 90.0}) {
      INFO("nu = " << nu << ", k = " << k);
      const double factorial = nu == 1 ? 1.0 : (nu == 2 ? 2.0 : 6.0);
      const double sonine =
          2.0 * pi * std::pow(2.0, nu) * factorial * bessel_jnu(nu + 1, k) / std::pow(k, nu + 1);
      CHECK(radial_fourier_transform(p, 2, k).value == Approx(sonine).margin(1e-13));
    }
  }
}

TEST_CASE("1D and 3D transforms of every kernel equal the exact integrals of its polynomials",
          "[kernel][gsl]") {
  for (const KernelConvention& c : kernel_conventions())
    for (int d : {1, 3}) {
      if (!c.has_dimension(d)) continue;
      const RadialProfile p = kernel_profile(c, d);
      for (double k : {0.3, 2.5, 9.0, 40.0}) {
        INFO(to_string(c.code) << " " << c.name_in_code << " " << d << "D, k h = " << k);
        CHECK(radial_fourier_transform(p, d, k).value ==
              Approx(exact_transform(c, d, k)).margin(1e-12));
      }
    }
}

TEST_CASE("the 1D cubic B-spline transform is sinc^4 (four boxes of width h convolved)",
          "[kernel][gsl]") {
  const RadialProfile p =
      kernel_profile(kernel_convention(KernelCode::pysph, WeightKind::cubic), 1);
  for (double k : {0.5, 2.0, 2 * pi, 11.0}) {
    const double sinc = std::sin(k / 2) / (k / 2);
    CHECK(radial_fourier_transform(p, 1, k).value == Approx(std::pow(sinc, 4)).margin(1e-13));
  }
}

TEST_CASE("2D transforms agree with the projection-slice theorem (no Bessel function)",
          "[kernel][gsl]") {
  // F_2D(k) = F_1D of the projection A(x) = 2 int_0^sqrt(H^2 - x^2) f(sqrt(x^2 + y^2)) dy
  for (WeightKind w : {WeightKind::cubic, WeightKind::wendland_c2, WeightKind::spiky}) {
    const KernelCode code = w == WeightKind::spiky ? KernelCode::lammps : KernelCode::pysph;
    const RadialProfile p = kernel_profile(kernel_convention(code, w), 2);
    const double H = p.support();
    const RadialProfile projection{
        "projection",
        [&](double x) {
          const Integrand g{"slice", [&](double y) { return p.f(std::hypot(x, y)); }};
          return 2.0 *
                 integrate(g, 0.0, std::sqrt(std::max(0.0, H * H - x * x)), {1e-15, 1e-12}).value;
        },
        {0.0, H}};
    for (double k : {1.0, 4.0, 9.5}) {
      INFO(to_string(w) << " k h = " << k);
      CHECK(radial_fourier_transform(p, 2, k).value ==
            Approx(radial_fourier_transform(projection, 1, k).value).margin(1e-10));
    }
  }
}

TEST_CASE("every normalised kernel's transform is 1 at k = 0", "[kernel][gsl]") {
  for (const KernelConvention& c : kernel_conventions())
    for (int d = 1; d <= 3; ++d)
      if (c.has_dimension(d))
        CHECK(radial_fourier_transform(kernel_profile(c, d), d, 0.0).value ==
              Approx(1.0).epsilon(1e-12));
}

TEST_CASE("the minimum of the 3D top hat's transform is at the first zero of j2", "[kernel][gsl]") {
  TransformScan scan;
  scan.k_max_times_support = 40.0;
  const TransformMinimum m = transform_minimum(top_hat(), 3, scan);
  const double k = 5.763459196894550; // j2(k) = 0: d/dk (j1(k)/k) = -j2(k)/k
  CHECK(m.interior);
  CHECK(m.k == Approx(k).epsilon(1e-6));
  CHECK(m.value == Approx(4.0 * pi * (std::sin(k) - k * std::cos(k)) / (k * k * k)).epsilon(1e-10));
  CHECK(m.relative == Approx(m.value / (4.0 * pi / 3.0)));
}

TEST_CASE("Dehnen & Aly: Wendland transforms are non-negative in 2D and 3D, the cubic spline's "
          "go negative",
          "[kernel][gsl]") {
  for (WeightKind w : {WeightKind::wendland_c2, WeightKind::wendland_c4, WeightKind::wendland_c6})
    for (int d : {2, 3}) {
      const TransformMinimum m =
          transform_minimum(kernel_profile(kernel_convention(KernelCode::pysph, w), d), d);
      INFO(to_string(w) << " " << d << "D: min " << m.value << " at k h = " << m.k
                        << ", scanned to " << m.k_scanned << ", envelope " << m.envelope_at_end);
      CHECK_FALSE(m.negative());
      CHECK(m.envelope_at_end < 1e-8);
    }
  const RadialProfile cubic3 =
      kernel_profile(kernel_convention(KernelCode::pysph, WeightKind::cubic), 3);
  const TransformMinimum m3 = transform_minimum(cubic3, 3);
  INFO("cubic 3D: min " << m3.value << " at k h = " << m3.k);
  CHECK(m3.negative());
  CHECK(m3.interior);
  // the refined minimum is a stationary point of the exact transform
  const KernelConvention& cubic = kernel_convention(KernelCode::pysph, WeightKind::cubic);
  const double e = 1e-4;
  CHECK(std::abs(exact_transform(cubic, 3, m3.k + e) - exact_transform(cubic, 3, m3.k - e)) < 1e-9);
  CHECK(m3.value == Approx(exact_transform(cubic, 3, m3.k)).margin(1e-12));
}

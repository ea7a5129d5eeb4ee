// The plane-wave analysis of the rate-form SPH (analysis/mfstab/ulsph_analysis.hpp), by the AD of
// its rate function, against independent results:
//   - the Bloch blocks reproduce the whole periodic patch's spectrum (AD of every particle);
//   - long waves travel at beta c_L and beta c_T, the linearised Hooke + EOS speeds scaled by the
//     lattice sum beta = sum_b V_b |W'(r_b)| x_b^2 / r_b of the uncorrected gradient (derived
//     below);
//   - at the zone boundary the roots equal SCHEME.md section 10's closed form (written here from
//     its equations with the kernel's W, W', W''), and the pattern linearisation of the switched
//     viscosity equals half the always-on one there;
//   - artificial viscosity never cures a tension instability: a positive root remains for every
//     alpha of a sweep, and equals (-C + sqrt(C^2 + 4 Gamma M)) / 2 at (pi, 0);
//   - the verdicts of an unstretched (zero-energy modes), a stretched and a compressed lattice.
#include "mfstab/ulsph_analysis.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>

using namespace mfstab;

namespace {

const double pi = std::acos(-1.0);

// SCHEME.md section 10, for a diagonal lattice cell and state: the roots of
// [[0, Gamma I], [M, -C]] at a zone-boundary xi, C with the switch's 1/2 (visc_weight).
std::vector<std::complex<double>> closed_form_roots(const UlsphSettings& s, const Mat<2>& cell,
                                                    const UlsphUniformState& st, const Vec<2>& xi,
                                                    double visc_weight) {
  const SphKernel W = s.sph_kernel(2);
  const double rho = st.rho, m = rho * cell.determinant(), h = s.smoothing_length();
  const double p = s.bulk_modulus() / s.reference_density * (rho - s.reference_density);
  Mat<2> sigma = st.dev.topLeftCorner<2, 2>() - p * Mat<2>::Identity();
  const double eps = s.artificial_stress_eps, wdp = eps > 0.0 ? s.kernel_at_deltap(2) : 1.0;
  const Mat<2> R = -eps * sigma.cwiseMax(0.0) / (rho * rho); // diagonal: principal already
  const int n = s.artificial_stress_exponent;
  auto hessian = [](double d1, double d2, const Vec<2>& x) {
    const double r = x.norm();
    const Mat<2> ee = x * x.transpose() / (r * r);
    return Mat<2>(d2 * ee + d1 / r * (Mat<2>::Identity() - ee));
  };
  Mat<2> M = Mat<2>::Zero(), C = Mat<2>::Zero();
  double gamma = 1.0;
  for (int i = -6; i <= 6; ++i)
    for (int j = -6; j <= 6; ++j) {
      const Vec<2> x = cell * Vec<2>(i, j);
      const double r = x.norm();
      if (r == 0.0 || r >= W.support()) continue;
      const double w = 1.0 - std::cos(pi * (xi(0) * i + xi(1) * j));
      const double W0 = W.value(r), W1 = W.first_derivative(r), W2 = W.second_derivative(r);
      const double f = W0 / wdp;
      const double phi1 = std::pow(f, n) * W1;
      const double phi2 = std::pow(f, n) * W2 + n * std::pow(f, n - 1) * W1 * W1 / wdp;
      M += w * 2.0 * m * (sigma * hessian(W1, W2, x) / (rho * rho) + R * hessian(phi1, phi2, x));
      C += w * visc_weight * m * s.alpha * s.bulk_sound_speed() * h * std::abs(W1) /
           (rho * r * (r * r + s.eta * s.eta * h * h)) * x * x.transpose();
      gamma -= w * s.xsph_eps * m / rho * W0;
    }
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  A.topRightCorner<2, 2>() = gamma * Mat<2>::Identity();
  A.bottomLeftCorner<2, 2>() = M;
  A.bottomRightCorner<2, 2>() = -C;
  const Eigen::Vector4cd e = Eigen::EigenSolver<Eigen::Matrix4d>(A).eigenvalues();
  return {e(0), e(1), e(2), e(3)};
}

// Every closed-form root is a root of J(xi), and J(xi) has no other non-zero root.
void check_roots(const std::vector<std::complex<double>>& expected,
                 const std::vector<std::complex<double>>& roots, double scale) {
  for (const std::complex<double>& e : expected) {
    double gap = 1e300;
    for (const std::complex<double>& l : roots)
      gap = std::min(gap, std::abs(l - e));
    CHECK(gap <= 1e-8 * scale);
  }
  int nonzero = 0;
  for (const std::complex<double>& l : roots)
    if (std::abs(l) > 1e-8 * scale) ++nonzero;
  int expected_nonzero = 0;
  for (const std::complex<double>& e : expected)
    if (std::abs(e) > 1e-8 * scale) ++expected_nonzero;
  CHECK(nonzero == expected_nonzero);
}

} // namespace

TEST_CASE("ULSPH analysis: the Bloch blocks give the whole periodic patch's spectrum", "[ulsph]") {
  UlsphSettings s;
  s.artificial_stress_eps = 0.3;
  const Mat<2> F = plane_stretch(1.05, 0.98);
  const UlsphUniformState st = prestressed_state<2>(s, F);
  const UlsphAnalyser<2> analyser(s, 0.002 * F, st);
  const BlochOperator<2> bloch = analyser.bloch(ViscosityLinearisation::always_on);
  // the full Jacobian of an 8 x 8 patch, every particle differentiated
  const UlsphModel<2> model(s);
  const UlsphLattice<2> lat = uniform_lattice<2>(0.002 * F, 8, st);
  const UlsphRateOperator<2> op(model, lat.patch, lat.state,
                                [](int, std::size_t, double) { return 1.0; });
  constexpr int m = UlsphLayout<2>::unknowns;
  const int N = lat.patch.particles() * m;
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(N, N);
  for (int a = 0; a < lat.patch.particles(); ++a)
    for (const RateBlock<2>& b : local_rate_jacobian(op, lat.state, a))
      J.block(a * m, b.particle * m, m, m) += b.J;
  // the same eigenvalues in consistent units (x by dx, v by c_L, rho by rho, S by rho c_L^2):
  // Eigen's solver does not balance, and the units span fifteen decades
  const double cL = s.longitudinal_speed();
  Eigen::VectorXd unit(N);
  for (int i = 0; i < N; ++i) {
    const int u = i % m;
    unit(i) = u < 2 ? s.spacing : u < 4 ? cL : u == 4 ? st.rho : st.rho * cL * cL;
  }
  J = unit.cwiseInverse().asDiagonal() * J * unit.asDiagonal();
  const Eigen::VectorXcd full = Eigen::EigenSolver<Eigen::MatrixXd>(J, false).eigenvalues();
  double scale = 0.0;
  for (int i = 0; i < N; ++i)
    scale = std::max(scale, std::abs(full(i)));
  std::vector<Vec<2>> xis = patch_zone_samples<2>(8);
  CHECK(xis.size() == 33u); // of 64 wave vectors: 0 left out, the 3 self-conjugate ones, 30 pairs
  int matched = 0;
  for (const Vec<2>& xi : xis)
    for (const std::complex<double>& l : rate_roots(bloch, xi)) {
      double gap = 1e300;
      for (int i = 0; i < N; ++i)
        gap = std::min(gap, std::abs(full(i) - l));
      CHECK(gap <= 1e-10 * scale);
      ++matched;
    }
  CHECK(matched == 33 * m);
  double growth_full = -1e300, growth_bloch = -1e300;
  for (int i = 0; i < N; ++i)
    growth_full = std::max(growth_full, full(i).real());
  for (const Vec<2>& xi : xis)
    for (const std::complex<double>& l : rate_roots(bloch, xi))
      growth_bloch = std::max(growth_bloch, l.real());
  CHECK(growth_bloch == Approx(growth_full).epsilon(1e-8));
}

TEST_CASE("ULSPH analysis: long waves travel at beta c_L and beta c_T", "[ulsph]") {
  // Derivation: for y_b = y^ exp(i k.x_b) and small k, (grad v)_a -> i v^ (B^T k)^T and the
  // momentum's stress term -> (i/rho) sigma^ B^T k, with B_lj = sum_b V_b x_bl x_bj |W'(r_b)| / r_b
  // (x_b = x_b - x_a, V_b = m/rho), the uncorrected gradient's lattice sum; on the square lattice
  // B = beta I. Continuity gives drho^ = -i rho beta k.v^, so dp = c0^2 drho and Hooke's rate
  // 2G dev D: the linearised Hooke + EOS with every gradient scaled by beta. Hence, unstressed,
  // omega = beta c |k| with c_L = sqrt((K + 4G/3)/rho_ref), c_T = sqrt(G/rho_ref) (plane strain);
  // XSPH's Gamma = 1 - O(k^2) and the viscosity's damping O(k^2) do not change it.
  for (WeightKind kernel : {WeightKind::cubic, WeightKind::wendland_c2})
    for (double hdx : {1.3, 1.5}) {
      UlsphSettings s;
      s.kernel = kernel, s.hdx = hdx;
      const double dx = s.spacing;
      const UlsphAnalyser<2> analyser(s, dx * Mat<2>::Identity(),
                                      prestressed_state<2>(s, Mat<2>::Identity()));
      const SphKernel W = s.sph_kernel(2);
      double beta = 0.0;
      for (int i = -4; i <= 4; ++i)
        for (int j = -4; j <= 4; ++j) {
          const double r = dx * std::hypot(i, j);
          if (r > 0.0 && r < W.support())
            beta += dx * dx * std::abs(W.first_derivative(r)) * (dx * i) * (dx * i) / r;
        }
      CHECK(std::abs(beta - 1.0) < 0.05); // near one: the gradient is nearly consistent
      const double cL = s.longitudinal_speed();
      const double cT = std::sqrt(s.shear_modulus() / s.reference_density);
      const BlochOperator<2> op = analyser.bloch();
      for (const Vec<2>& direction : {Vec<2>(1.0, 0.0), Vec<2>(0.6, 0.8)}) {
        const Vec<2> xi = 1e-3 * direction;
        const double k = wave_vector(op, xi).norm();
        std::vector<double> speeds;
        for (const std::complex<double>& l : rate_roots(op, xi))
          if (l.imag() > 1e-6 * cT * k) speeds.push_back(l.imag() / k);
        REQUIRE(speeds.size() == 2u);
        std::sort(speeds.begin(), speeds.end());
        CHECK(speeds[0] == Approx(beta * cT).epsilon(1e-5));
        CHECK(speeds[1] == Approx(beta * cL).epsilon(1e-5));
      }
    }
}

TEST_CASE("ULSPH analysis: zone-boundary roots equal SCHEME.md's closed form", "[ulsph]") {
  struct Case {
    double stretch, eps, alpha, xsph, hdx;
    WeightKind kernel;
    bool reference_lattice;
  };
  for (const Case& c : {Case{1.05, 0.0, 0.0, 0.5, 1.3, WeightKind::cubic, false},
                        Case{1.05, 0.3, 1.0, 0.5, 1.3, WeightKind::cubic, false},
                        Case{0.95, 0.3, 1.0, 0.0, 1.5, WeightKind::cubic, true},
                        Case{1.08, 0.3, 2.0, 0.5, 1.3, WeightKind::wendland_c2, true},
                        Case{0.97, 0.0, 1.0, 0.2, 1.5, WeightKind::wendland_c2, false}}) {
    UlsphSettings s;
    s.artificial_stress_eps = c.eps, s.alpha = c.alpha, s.beta = c.alpha, s.xsph_eps = c.xsph;
    s.hdx = c.hdx, s.kernel = c.kernel;
    const Mat<2> F = plane_stretch(c.stretch, 1.0);
    const Mat<2> cell =
        c.reference_lattice ? Mat<2>(s.spacing * F) : Mat<2>(s.spacing * Mat<2>::Identity());
    const UlsphUniformState st = prestressed_state<2>(s, F);
    const UlsphAnalyser<2> analyser(s, cell, st);
    const double scale = s.longitudinal_speed() / s.spacing;
    const BlochOperator<2> half = analyser.bloch(ViscosityLinearisation::half);
    const BlochOperator<2> always = analyser.bloch(ViscosityLinearisation::always_on);
    for (const Vec<2>& xi : {Vec<2>(1, 0), Vec<2>(0, 1), Vec<2>(1, 1)}) {
      check_roots(closed_form_roots(s, cell, st, xi, 0.5), rate_roots(half, xi), scale);
      check_roots(closed_form_roots(s, cell, st, xi, 1.0), rate_roots(always, xi), scale);
      for (const Vec<2>& g : {Vec<2>(1, 0), Vec<2>(0, 1), Vec<2>(1, -1)}) {
        // the switch on this mode's approaching pairs: half the always-on viscosity, exactly
        const BlochOperator<2> pattern = analyser.bloch_on_pattern(xi, g);
        CHECK((bloch_matrix(pattern, xi) - bloch_matrix(half, xi)).norm() <=
              1e-12 * bloch_matrix(half, xi).norm());
      }
    }
  }
  const UlsphAnalyser<2> a(UlsphSettings{}, 0.002 * Mat<2>::Identity(),
                           prestressed_state<2>(UlsphSettings{}, Mat<2>::Identity()));
  CHECK_THROWS_WITH(a.bloch_on_pattern(Vec<2>(0.5, 0), Vec<2>(1, 0)),
                    Catch::Contains("zone-boundary"));
}

TEST_CASE("ULSPH analysis: artificial viscosity never cures a tension instability", "[ulsph]") {
  UlsphSettings s;
  s.artificial_stress_eps = 0.0;
  const Mat<2> F = plane_stretch(1.05, 1.0);
  const UlsphUniformState st = prestressed_state<2>(s, F);
  double previous = 1e300;
  for (double alpha : {0.0, 0.25, 1.0, 4.0, 16.0, 64.0, 256.0}) {
    s.alpha = s.beta = alpha;
    const UlsphAnalyser<2> analyser(s, s.spacing * Mat<2>::Identity(), st);
    RateStabilityOptions options;
    options.k_samples = 8;
    const RateStabilityResult<2> r = analyser.analyse(ViscosityLinearisation::always_on, options);
    INFO("alpha " << alpha << ": growth " << r.growth_rate << " 1/s at xi "
                  << format_point(r.xi_critical));
    CHECK(r.verdict == Verdict::unstable);
    CHECK(r.growth_rate > 0.0);
    CHECK(r.growth_rate < previous); // damped, more with alpha, never removed
    previous = r.growth_rate;
    // at (pi, 0) the longitudinal root is (-C + sqrt(C^2 + 4 Gamma M)) / 2 > 0 for every C >= 0
    const std::vector<std::complex<double>> cf =
        closed_form_roots(s, s.spacing * Mat<2>::Identity(), st, Vec<2>(1, 0), 1.0);
    double largest = -1e300;
    for (const std::complex<double>& l : cf)
      largest = std::max(largest, l.real());
    CHECK(largest > 0.0);
    double at_boundary = -1e300;
    for (const std::complex<double>& l : rate_roots(analyser.bloch(), Vec<2>(1, 0)))
      at_boundary = std::max(at_boundary, l.real());
    CHECK(at_boundary == Approx(largest).epsilon(1e-9));
  }
}

TEST_CASE("ULSPH analysis: verdicts of an unstretched, a stretched and a compressed lattice",
          "[ulsph]") {
  UlsphSettings s;
  RateStabilityOptions options;
  options.k_samples = 8;
  const Mat<2> cell = s.spacing * Mat<2>::Identity();
  // unstressed: sigma = 0, the zone-boundary modes cost nothing (M = 0): zero-energy modes
  const UlsphAnalyser<2> rest(s, cell, prestressed_state<2>(s, Mat<2>::Identity()));
  const RateStabilityResult<2> r0 = rest.analyse(ViscosityLinearisation::always_on, options);
  CHECK(r0.verdict == Verdict::neutral);
  CHECK(std::abs(r0.xi_zero_energy.cwiseAbs().maxCoeff() - 1.0) < 1e-12);
  CHECK(r0.max_abs_lambda > 0.0);
  // stretched 5 %, the defaults (eps = 0.3, alpha = beta = 1): the transverse zig-zag grows
  const UlsphAnalyser<2> t(s, cell, prestressed_state<2>(s, plane_stretch(1.05, 1.0)));
  const RateStabilityResult<2> r1 = t.analyse(ViscosityLinearisation::half, options);
  CHECK(r1.verdict == Verdict::unstable);
  const double unit = s.longitudinal_speed() / s.spacing;
  CHECK(r1.growth_rate / unit >= 0.04106 * (1.0 - 1e-6)); // at least PySPH's zig-zag
  // compressed 5 %: the (pi, pi) modes grow slowly
  const UlsphAnalyser<2> c(s, cell, prestressed_state<2>(s, plane_stretch(0.95, 1.0)));
  const RateStabilityResult<2> r2 = c.analyse(ViscosityLinearisation::half, options);
  CHECK(r2.verdict == Verdict::unstable);
  double at_boundary = -1e300; // PySPH: pipi-x +0.00238 c_L/dx
  for (const std::complex<double>& l :
       rate_roots(c.bloch(ViscosityLinearisation::half), Vec<2>(1, 1)))
    at_boundary = std::max(at_boundary, l.real());
  CHECK(at_boundary / unit == Approx(0.00238).epsilon(0.01));
  CHECK(r2.growth_rate >= at_boundary * (1.0 - 1e-12));
  CHECK(reduced_zone_samples<2>(8).size() == 129u); // (2n)^2 / 2 + 1: 0 left out
}

// The rate-form SPH's right-hand side (src/mfstab/ulsph_rates.hpp): PySPH's kernel constants and
// a quadrature of each kernel, the settings' refusals, the positive part's AD derivative, the
// uniform prestressed state at rest as an exact equilibrium, and the AD Jacobian of the rate
// function (what the analysis linearises) equal to central differences of the very same function
// in double (what the solver integrates), at a random, moving, non-uniform state.
#include "mfstab/rate_jacobian.hpp"
#include "mfstab/stability.hpp"
#include "mfstab/ulsph_analysis.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace mfstab;

namespace {

const double pi = std::acos(-1.0);

// 2 pi int_0^R W(r) r dr (2D) or 4 pi int W r^2 dr (3D) by a fine midpoint rule.
double kernel_integral(const SphKernel& W) {
  const int n = 200000;
  const double dr = W.support() / n;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double r = (i + 0.5) * dr;
    sum += W.value(r) * (W.dim == 2 ? 2.0 * pi * r : 4.0 * pi * r * r) * dr;
  }
  return sum;
}

std::string message_of(const UlsphSettings& s) {
  try {
    s.validate();
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

} // namespace

TEST_CASE("ULSPH kernels: PySPH's normalisation constants, unit integral, gradient = W' e",
          "[ulsph]") {
  const double h = 2.6e-3;
  struct Case {
    WeightKind profile;
    int dim;
    double sigma; // PySPH's W(0) h^d
  };
  for (const Case& c :
       {Case{WeightKind::cubic, 2, 10.0 / (7.0 * pi)}, Case{WeightKind::cubic, 3, 1.0 / pi},
        Case{WeightKind::wendland_c2, 2, 7.0 / (4.0 * pi)},
        Case{WeightKind::wendland_c2, 3, 21.0 / (16.0 * pi)}}) {
    const SphKernel W(KernelCode::pysph, c.profile, h, c.dim);
    CHECK(W.value(0.0) * std::pow(h, c.dim) == Approx(c.sigma).epsilon(1e-13));
    CHECK(kernel_integral(W) == Approx(1.0).epsilon(1e-8));
    CHECK(W.value(2.0 * h) == 0.0);
    for (double r : {0.3 * h, 0.9 * h, 1.4 * h, 1.9 * h}) {
      const Vec<2> x(0.6 * r, 0.8 * r);
      const Vec<2> g = W.gradient(x, r);
      CHECK((g - W.first_derivative(r) * x / r).norm() <= 1e-12 * g.norm());
      const double d = 1e-6 * h; // W'' by central differences of W'
      CHECK(
          W.second_derivative(r) ==
          Approx((W.first_derivative(r + d) - W.first_derivative(r - d)) / (2 * d)).epsilon(1e-6));
    }
  }
  // PySPH's cubic spline in its own form, sigma_2 w(q) / h^2, q = r/h
  const SphKernel W(KernelCode::pysph, WeightKind::cubic, h, 2);
  for (double q : {0.2, 0.7, 1.3, 1.8}) {
    const double w = q < 1.0 ? 1.0 - 1.5 * q * q + 0.75 * q * q * q : 0.25 * std::pow(2.0 - q, 3);
    CHECK(W.value(q * h) == Approx(10.0 / (7.0 * pi * h * h) * w).epsilon(1e-13));
  }
  CHECK(pysph_kernel_profile("CubicSpline") == WeightKind::cubic);
  CHECK(pysph_kernel_profile("WendlandQuintic") == WeightKind::wendland_c2);
  CHECK_THROWS_WITH(pysph_kernel_profile("QuinticSpline"),
                    Catch::Contains("QuinticSpline") && Catch::Contains("CubicSpline"));
  CHECK_THROWS_AS(SphKernel(KernelCode::pysph, WeightKind::cubic, -1.0, 2), InvalidInput);
}

TEST_CASE("ULSPH settings: bad values are refused, naming the value and the range", "[ulsph]") {
  CHECK(message_of(UlsphSettings{}).empty());
  auto with = [](auto change) {
    UlsphSettings s;
    change(s);
    return message_of(s);
  };
  CHECK_THAT(with([](UlsphSettings& s) { s.artificial_stress_eps = -0.1; }),
             Catch::Contains("artificial_stress_eps = -0.1") && Catch::Contains(">= 0"));
  CHECK_THAT(with([](UlsphSettings& s) { s.artificial_stress_exponent = 0; }),
             Catch::Contains("n = 0") && Catch::Contains("n >= 1"));
  CHECK_THAT(with([](UlsphSettings& s) { s.alpha = -1; }), Catch::Contains("alpha = -1"));
  CHECK_THAT(with([](UlsphSettings& s) { s.beta = -2; }), Catch::Contains("beta = -2"));
  CHECK_THAT(with([](UlsphSettings& s) { s.hdx = 0; }),
             Catch::Contains("hdx = 0") && Catch::Contains("> 0"));
  CHECK_THAT(with([](UlsphSettings& s) { s.poisson_ratio = 0.5; }),
             Catch::Contains("nu = 0.5") && Catch::Contains("(-1, 0.5)"));
  CHECK_THAT(with([](UlsphSettings& s) { s.deltap_over_dx = 3.0; }),
             Catch::Contains("deltap / dx = 3") && Catch::Contains("(0, 2.6)"));
  CHECK(with([](UlsphSettings& s) { s.deltap_over_dx = 3.0, s.artificial_stress_eps = 0; }) == "");
  CHECK_THAT(with([](UlsphSettings& s) { s.xsph_eps = -0.5; }), Catch::Contains("xsph_eps"));
  CHECK_THAT(with([](UlsphSettings& s) { s.eta = std::nan(""); }), Catch::Contains("not finite"));
  CHECK_THAT(with([](UlsphSettings& s) { s.youngs_modulus = 0; }), Catch::Contains("E = 0"));
  UlsphSettings bad;
  bad.hdx = -1.0;
  CHECK_THROWS_AS(UlsphModel<2>(bad), InvalidInput); // the model validates what it is given
}

TEST_CASE("positive part: value and AD derivative equal central differences, any multiplicity",
          "[ulsph]") {
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 6, 1>>;
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  const Mat3 Q = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().matrix();
  for (const Vec3& eig : {Vec3(2.0, -1.0, 0.5), Vec3(1.0, 1.0, -2.0), Vec3(-1.0, -1.0, 3.0),
                          Vec3(2.0, 2.0, 2.0), Vec3(-1.0, -3.0, -3.0)}) {
    const Mat3 sigma = Q * eig.asDiagonal() * Q.transpose();
    Mat3 expected = Q * eig.cwiseMax(0.0).asDiagonal() * Q.transpose();
    CHECK((positive_part<double>(sigma) - expected).norm() <= 1e-14 * 4.0);
    // six symmetric directions
    Mat<3, AD> s;
    int c = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = i; j < 3; ++j, ++c) {
        s(i, j) = AD(sigma(i, j), Eigen::Matrix<double, 6, 1>::Unit(c));
        s(j, i) = s(i, j);
      }
    const Mat<3, AD> p = positive_part<AD>(s);
    c = 0;
    const double d = 1e-6;
    for (int i = 0; i < 3; ++i)
      for (int j = i; j < 3; ++j, ++c) {
        Mat3 E = Mat3::Zero();
        E(i, j) = E(j, i) = 1.0;
        const Mat3 fd =
            (positive_part<double>(sigma + d * E) - positive_part<double>(sigma - d * E)) / (2 * d);
        for (int k = 0; k < 3; ++k)
          for (int l = 0; l < 3; ++l)
            CHECK(p(k, l).derivatives()(c) == Approx(fd(k, l)).margin(1e-8));
      }
  }
}

TEST_CASE("ULSPH: the uniform prestressed lattice at rest has zero rates", "[ulsph]") {
  UlsphSettings s;
  for (double eps : {0.0, 0.3})
    for (const Mat<2>& F : {plane_stretch(1.05, 1.0), plane_stretch(0.95, 1.02),
                            plane_state(1.04, 0.98, 0.05, 0.4)}) {
      s.artificial_stress_eps = eps;
      const UlsphUniformState state = prestressed_state<2>(s, F);
      // SCHEME.md section 10: p = K (1/J - 1), sigma = S - p I, S deviatoric
      const double J = F.determinant();
      CHECK(state.rho == Approx(s.reference_density / J));
      CHECK(std::abs(state.dev.trace()) <= 1e-9 * state.dev.norm());
      for (const Mat<2>& lattice : {Mat<2>(0.002 * Mat<2>::Identity()), Mat<2>(0.002 * F)}) {
        const UlsphAnalyser<2> a(s, lattice, state);
        CHECK(a.uniform_state_residual() < 1e-14);
      }
    }
  // the harness's tension state (results.json "derived"): rho, p and S of lambda_x = 1.05
  const UlsphUniformState t = prestressed_state<2>(s, plane_stretch(1.05, 1.0));
  const double p = s.bulk_modulus() / s.reference_density * (t.rho - s.reference_density);
  CHECK(t.rho == Approx(952.3809523809523).epsilon(1e-14));
  CHECK(p == Approx(-154858.6914440575).epsilon(1e-12));
  CHECK(t.dev(0, 0) == Approx(46549.947925516564).epsilon(1e-12));
  CHECK(t.dev(2, 2) == Approx(-23274.973962758286).epsilon(1e-12));
}

TEST_CASE("ULSPH: the AD Jacobian of the rate function equals its central differences", "[ulsph]") {
  UlsphSettings s;
  s.artificial_stress_eps = 0.3;
  const Mat<2> F = plane_state(1.04, 0.97, 0.03, 0.3);
  const UlsphUniformState base = prestressed_state<2>(s, F);
  const UlsphModel<2> model(s);
  UlsphLattice<2> lat = uniform_lattice<2>(0.002 * F, 8, base);
  // a moving, non-uniform state: every unknown perturbed
  constexpr int m = UlsphLayout<2>::unknowns;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double cL = s.longitudinal_speed();
  for (int a = 0; a < lat.patch.particles(); ++a)
    for (int i = 0; i < m; ++i) {
      const double scale = i < 2 ? 0.05 * 0.002 : i < 4 ? 0.01 * cL : i == 4 ? 10.0 : 2e4;
      lat.state(a * m + i) += scale * u(rng);
    }
  for (ViscositySwitch sw : {ViscositySwitch::approaching, ViscositySwitch::always}) {
    s.viscosity_switch = sw;
    const UlsphModel<2> mdl(s);
    const UlsphRateOperator<2> op(mdl, lat.patch, lat.state, settings_switch(s));
    for (int a : {0, 13, 37}) {
      const std::vector<RateBlock<2>> blocks = local_rate_jacobian(op, lat.state, a);
      CHECK(blocks.size() == op.neighbours()[a].size() + 1);
      auto rate_of = [&](const Eigen::VectorXd& y) {
        return op.template rate<double>(
            a, [&](int b) { return Eigen::Matrix<double, m, 1>(y.segment<m>(b * m)); });
      };
      // the double path of the operator is the solver's evaluation
      Eigen::VectorXd all;
      ulsph_rates<2>(mdl, lat.patch, lat.state, all);
      CHECK((rate_of(lat.state) - all.segment<m>(a * m)).norm() <=
            1e-13 * all.segment<m>(a * m).norm());
      // the scale of each rate (x: c_L, v: c_L^2/dx, rho: rho c_L/dx, S: rho c_L^3/dx)
      const double dx = 0.002, rho = base.rho;
      const double scale[m] = {cL,
                               cL,
                               cL * cL / dx,
                               cL * cL / dx,
                               rho * cL / dx,
                               rho * cL * cL * cL / dx,
                               rho * cL * cL * cL / dx,
                               rho * cL * cL * cL / dx,
                               rho * cL * cL * cL / dx};
      for (const RateBlock<2>& b : blocks)
        for (int j = 0; j < m; ++j) {
          const double d = 1e-6 * std::max(std::abs(lat.state(b.particle * m + j)), 1e-3);
          Eigen::VectorXd up = lat.state, down = lat.state;
          up(b.particle * m + j) += d;
          down(b.particle * m + j) -= d;
          const Eigen::VectorXd fd = (rate_of(up) - rate_of(down)) / (2 * d);
          for (int i = 0; i < m; ++i) // central differences carry round-off ~1e-16 scale / d
            CHECK(b.J(i, j) == Approx(fd(i)).epsilon(1e-6).margin(1e-12 * scale[i] / d));
        }
    }
  }
}

TEST_CASE("ULSPH in 3D: the uniform state at rest is an equilibrium, long waves at beta c",
          "[ulsph]") {
  UlsphSettings s;
  const double dx = s.spacing;
  for (const Mat<3>& F :
       {Mat<3>(Mat<3>::Identity()), Mat<3>(Vec3(1.03, 0.99, 1.01).asDiagonal())}) {
    const UlsphAnalyser<3> a(s, dx * F, prestressed_state<3>(s, F));
    CHECK(a.uniform_state_residual() < 1e-14);
  }
  // unstressed, k along x: omega = beta c_L, beta c_T (test_ulsph_analysis.cpp derives it), with
  // beta = sum_b V_b |W'(r_b)| x_b^2 / r_b over the cubic lattice
  const UlsphAnalyser<3> a(s, dx * Mat<3>::Identity(), prestressed_state<3>(s, Mat<3>::Identity()));
  const SphKernel W = s.sph_kernel(3);
  double beta = 0.0;
  for (int i = -3; i <= 3; ++i)
    for (int j = -3; j <= 3; ++j)
      for (int k = -3; k <= 3; ++k) {
        const double r = dx * std::sqrt(double(i * i + j * j + k * k));
        if (r > 0.0 && r < W.support())
          beta += std::pow(dx, 3) * std::abs(W.first_derivative(r)) * (dx * i) * (dx * i) / r;
      }
  const BlochOperator<3> op = a.bloch();
  const Vec3 xi(1e-3, 0.0, 0.0);
  const double kx = wave_vector(op, xi).norm();
  std::vector<double> speeds;
  for (const std::complex<double>& l : rate_roots(op, xi))
    if (l.imag() > 1e-3 * kx) speeds.push_back(l.imag() / kx);
  REQUIRE(speeds.size() == 3u); // two shear waves and one longitudinal
  std::sort(speeds.begin(), speeds.end());
  const double cT = std::sqrt(s.shear_modulus() / s.reference_density);
  CHECK(speeds[0] == Approx(beta * cT).epsilon(1e-5));
  CHECK(speeds[1] == Approx(beta * cT).epsilon(1e-5));
  CHECK(speeds[2] == Approx(beta * s.longitudinal_speed()).epsilon(1e-5));
}

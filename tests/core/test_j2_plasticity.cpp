// J2 plasticity (Hencky, multiplicative, exponential-map radial return): the uniaxial stress path
// against its closed form, the return on the yield surface, objectivity, the consistent tangent
// against finite differences, work conjugacy of the energies, and the constants' checks.
#include "mfstab/history_material.hpp"
#include "mfstab/j2_plasticity.hpp"

#include "test_helpers.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace mfstab;

namespace {

const J2Plasticity copper{117e9, 0.35, 400e6, 100e6};

// Uniaxial stress along x: F = diag(l, lt, lt) with lt found so that tau_yy = 0 (Newton on lt).
J2Update uniaxial(const J2Plasticity& m, double l, const J2State& s) {
  double lt = 1.0;
  J2Update u;
  for (int it = 0; it < 50; ++it) {
    auto at = [&](double t) { return j2_update(m, Vec3(l, t, t).asDiagonal().toDenseMatrix(), s); };
    u = at(lt);
    const double r = u.tau(1, 1), d = 1e-7;
    if (std::abs(r) < 1e-6) break;
    const double slope = (at(lt + d).tau(1, 1) - at(lt - d).tau(1, 1)) / (2 * d);
    lt -= r / slope;
  }
  return u;
}

Mat3 rotation(double a, const Vec3& axis) {
  return Eigen::AngleAxisd(a, axis.normalized()).toRotationMatrix();
}

} // namespace

TEST_CASE("J2: the uniaxial stress path follows the closed form (yield, hardening slope)", "[j2]") {
  // Hencky + exponential map: under a fixed principal frame the log strains add, so the axial
  // Kirchhoff stress against eps = ln(lambda) is tau = E eps below sigma_y / E and
  // tau = sigma_y + E H / (E + H) (eps - sigma_y / E) above, eps_p = eps - tau / E.
  const double E = copper.youngs_modulus, sy = copper.yield_stress, H = copper.hardening_modulus;
  J2State s;
  double first_yield = -1.0, max_err = 0.0;
  for (int k = 1; k <= 400; ++k) {
    const double eps = 1e-4 * k; // to 4 % strain in steps of 1e-4
    const J2Update u = uniaxial(copper, std::exp(eps), s);
    const double tau = u.tau(0, 0);
    const double exact = eps < sy / E ? E * eps : sy + E * H / (E + H) * (eps - sy / E);
    max_err = std::max(max_err, std::abs(tau - exact) / sy);
    if (u.dgamma > 0 && first_yield < 0) first_yield = eps;
    CHECK(u.state.eps_p == Approx(std::max(0.0, eps - tau / E)).margin(1e-12));
    s = u.state;
  }
  INFO("largest error " << max_err << " of sigma_y; first plastic step at eps = " << first_yield);
  CHECK(max_err < 1e-9);
  CHECK(first_yield == Approx(std::ceil(sy / E / 1e-4) * 1e-4));
  // one large step from the virgin state lands on the same curve (exact for linear hardening)
  const double eps = 0.5;
  const J2Update big = uniaxial(copper, std::exp(eps), J2State{});
  CHECK(big.tau(0, 0) == Approx(sy + E * H / (E + H) * (eps - sy / E)).epsilon(1e-9));
}

TEST_CASE("J2: the radial return lands on the yield surface, plastic flow is isochoric", "[j2]") {
  std::mt19937 rng(11);
  J2State s;
  int plastic = 0;
  for (int k = 0; k < 200; ++k) {
    const Mat3 F = test::random_deformation(rng, 0.2);
    const J2Update u = j2_update(copper, F, s);
    const double q = von_mises(u.tau);
    if (u.dgamma > 0) {
      ++plastic;
      CHECK(q == Approx(copper.flow_stress(u.state.eps_p)).epsilon(1e-10));
    } else {
      CHECK(q <= copper.flow_stress(s.eps_p) * (1 + 1e-12));
    }
    CHECK(u.state.plastic_metric_inverse.determinant() == Approx(1.0).epsilon(1e-10));
    CHECK(u.state.eps_p >= s.eps_p);
    // the returned state is a fixed point: evaluating again from it at the same F flows no more
    const J2Update again = j2_update(copper, F, u.state);
    CHECK(again.dgamma < 1e-12);
    CHECK((again.P - u.P).norm() <= 1e-8 * u.P.norm());
    s = u.state;
  }
  CHECK(plastic > 100);
}

TEST_CASE("J2: a rigid rotation of a plastically deformed point leaves its von Mises stress",
          "[j2]") {
  std::mt19937 rng(5);
  J2State s;
  Mat3 F = Mat3::Identity();
  for (int k = 0; k < 20; ++k) { // a plastic path
    F = test::random_deformation(rng, 0.05) * F;
    s = j2_update(copper, F, s).state;
  }
  REQUIRE(s.eps_p > 0.05);
  const J2Update u = j2_update(copper, F, s);
  for (double a : {0.3, 1.2, 3.0}) {
    const Mat3 Q = rotation(a, Vec3(1.0, -2.0, 0.5));
    const J2Update r = j2_update(copper, Q * F, s);
    CHECK(von_mises(r.tau) == Approx(von_mises(u.tau)).epsilon(1e-10));
    CHECK((r.tau - Q * u.tau * Q.transpose()).norm() <= 1e-9 * u.tau.norm());
    CHECK((r.P - Q * u.P).norm() <= 1e-9 * u.P.norm());
    CHECK(r.state.eps_p == Approx(u.state.eps_p).epsilon(1e-12));
    CHECK((r.state.plastic_metric_inverse - u.state.plastic_metric_inverse).norm() < 1e-10);
  }
}

TEST_CASE("J2: the consistent tangent of the return matches finite differences", "[j2]") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double size : {1e-3, 2e-2}) { // elastic, then far past yield (sigma_y / 2G ~ 4.6e-3)
    for (double eps_p : {0.0, 0.7}) {
      Mat3 e;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          e(i, j) = size * u(rng);
      e = 0.5 * (e + e.transpose());
      const Tensor4<3> D = j2_return_tangent(copper, e, eps_p);
      double worst = 0.0;
      for (int k = 0; k < 3; ++k)
        for (int l = k; l < 3; ++l) { // symmetric perturbations
          Mat3 d = Mat3::Zero();
          d(k, l) = d(l, k) = 1e-7;
          const Mat3 fd =
              (j2_return(copper, e + d, eps_p).tau - j2_return(copper, e - d, eps_p).tau) /
              (2.0 * 1e-7);
          Mat3 an = Mat3::Zero();
          for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
              for (int a = 0; a < 3; ++a)
                for (int b = 0; b < 3; ++b)
                  an(i, j) += D(i * 3 + j, a * 3 + b) * d(a, b) / 1e-7;
          worst = std::max(worst, (fd - an).norm() / D.norm());
        }
      const bool plastic = j2_return(copper, e, eps_p).dgamma > 0;
      INFO("size " << size << ", eps_p " << eps_p << ", plastic " << plastic << ": worst "
                   << worst);
      CHECK(worst < 1e-6);
    }
  }
}

TEST_CASE("J2: the work of P on F equals elastic energy plus plastic work", "[j2]") {
  // d/dt (psi^e + w^p) = P : dF/dt along any path (exact in the continuum); the path is taken in
  // many small steps, the work by the trapezoidal rule.
  const Mat3 F_end = (Mat3() << 1.3, 0.2, 0.0, -0.1, 0.85, 0.1, 0.05, 0.0, 0.9).finished();
  const int n = 4000;
  J2State s;
  Mat3 P_prev = Mat3::Zero(), F_prev = Mat3::Identity();
  double work = 0.0;
  for (int k = 1; k <= n; ++k) {
    const Mat3 F = Mat3::Identity() + (F_end - Mat3::Identity()) * (double(k) / n);
    const J2Update u = j2_update(copper, F, s);
    work += 0.5 * (u.P + P_prev).cwiseProduct(F - F_prev).sum();
    P_prev = u.P, F_prev = F, s = u.state;
  }
  const double stored = j2_elastic_energy(copper, F_end, s) + j2_plastic_work(copper, s.eps_p);
  INFO("work " << work << " J/m^3, stored " << stored << " J/m^3, eps_p " << s.eps_p);
  CHECK(s.eps_p > 0.2);
  CHECK(work == Approx(stored).epsilon(2e-3));
}

TEST_CASE("J2: constants out of range are refused by name", "[j2]") {
  auto bad = [](J2Plasticity m) { return [m] { m.validate(); }; };
  CHECK_THROWS_WITH(bad({117e9, 0.5, 400e6, 100e6})(), Catch::Contains("nu = 0.5"));
  CHECK_THROWS_WITH(bad({117e9, 0.35, -1e6, 100e6})(), Catch::Contains("sigma_y = -1e+06"));
  CHECK_THROWS_WITH(bad({0.0, 0.35, 400e6, 100e6})(), Catch::Contains("E = 0"));
  CHECK_THROWS_WITH(bad({117e9, 0.35, 400e6, -1.0})(), Catch::Contains("H = -1"));
  CHECK_THROWS_AS(J2HistoryMaterial(J2Plasticity{117e9, 0.6, 400e6, 0.0}), InvalidInput);
}

TEST_CASE("J2: the closed-form eigen-decomposition agrees with the iterative one, double roots too",
          "[j2]") {
  // j2_update splits the trial b^e with the closed-form 3x3 solver (the characteristic cubic) and
  // Rayleigh quotients; the reference here takes Eigen's iterative QR solver for the same trial
  // b^e, returns in principal axes with j2_return and rebuilds tau: an independent path.
  auto reference = [](const Mat3& F, const J2State& s) {
    Mat3 be = F * s.plastic_metric_inverse * F.transpose();
    be = 0.5 * (be + be.transpose());
    const Eigen::SelfAdjointEigenSolver<Mat3> eig(be);
    const Vec3 eps = 0.5 * eig.eigenvalues().array().log().matrix();
    const J2Return r = j2_return(copper, eps.asDiagonal().toDenseMatrix(), s.eps_p);
    return Mat3(eig.eigenvectors() * r.tau.diagonal().asDiagonal() *
                eig.eigenvectors().transpose());
  };
  std::mt19937 rng(11);
  std::vector<std::pair<Mat3, J2State>> cases;
  J2State s;
  Mat3 F = Mat3::Identity();
  for (int k = 0; k < 12; ++k) { // generic plastic states
    F = test::random_deformation(rng, 0.08) * F;
    cases.push_back({F, s});
    s = j2_update(copper, F, s).state;
  }
  const Mat3 Q = rotation(0.7, Vec3(0.3, 1.0, -0.4));
  for (double l :
       {1.0 + 1e-9, 0.999, 0.9, 0.3, 0.07}) // axisymmetric: a double root (l = 1: triple)
    cases.push_back(
        {Q * Vec3(l, 1.0 / std::sqrt(l), 1.0 / std::sqrt(l)).asDiagonal() * Q.transpose(),
         J2State{}});
  cases.push_back({Q * Vec3(0.07, 3.8, 3.8).asDiagonal() * Q.transpose(), s}); // the face's centre
  for (const auto& [Fc, sc] : cases) {
    const Mat3 tau = j2_update(copper, Fc, sc).tau, ref = reference(Fc, sc);
    INFO("F =\n" << Fc << "\ntau =\n" << tau << "\nreference =\n" << ref);
    // the cubic's eigenvectors carry about 1e-9 relative round-off (the iterative solver's 1e-15);
    // a wrong root or axis would be off by the order of |tau|
    CHECK((tau - ref).norm() <= 1e-8 * (ref.norm() + copper.yield_stress));
  }
}

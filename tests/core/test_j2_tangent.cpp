// The consistent tangent of the J2 return (J2Point::tangent, forward AD through j2_update) against
// central differences of the return-mapped stress P(F) with the history frozen, at states in
// plastic loading, in elastic unloading and on the yield surface (there one-sided differences on
// each side); the Hencky material's closed-form tangent against the same; a virgin J2 state inside
// the yield surface against Hencky; the history checks.
#include "mfstab/hencky.hpp"
#include "mfstab/j2_point.hpp"

#include <catch2/catch.hpp>

#include <functional>
#include <random>

using namespace mfstab;

namespace {

const J2Plasticity copper{117e9, 0.35, 400e6, 100e6};
using Stress = std::function<Mat3(const Mat3&)>;

Mat3 random_matrix(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Mat3 M;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      M(i, j) = scale * u(rng);
  return M;
}

// dP/dF by central differences, step h in each F_kL.
Tensor4<3> central_differences(const Stress& P, const Mat3& F, double h = 1e-6) {
  Tensor4<3> A;
  for (int k = 0; k < 3; ++k)
    for (int L = 0; L < 3; ++L) {
      Mat3 d = Mat3::Zero();
      d(k, L) = h;
      const Mat3 dP = (P(F + d) - P(F - d)) / (2.0 * h);
      for (int i = 0; i < 3; ++i)
        for (int J = 0; J < 3; ++J)
          A(i * 3 + J, k * 3 + L) = dP(i, J);
    }
  return A;
}

double relative_error(const Tensor4<3>& A, const Tensor4<3>& B) {
  return (A - B).norm() / B.norm();
}

Mat3 contract(const Tensor4<3>& A, const Mat3& dF) {
  Mat3 r = Mat3::Zero();
  for (int i = 0; i < 3; ++i)
    for (int J = 0; J < 3; ++J)
      for (int k = 0; k < 3; ++k)
        for (int L = 0; L < 3; ++L)
          r(i, J) += A(i * 3 + J, k * 3 + L) * dF(k, L);
  return r;
}

// A plastic history: one update from the virgin state at F0 (beyond yield).
J2State plastic_history(const Mat3& F0) {
  const J2Update u = j2_update(copper, F0, J2State{});
  REQUIRE(u.dgamma > 0.0);
  return u.state;
}

Stress solver_stress(const J2State& h) {
  return [h](const Mat3& F) { return j2_update(copper, F, h).P; };
}

double trial_yield_function(const Mat3& F, const J2State& h) {
  return j2_point_pair(copper, F, h).yield_function;
}

} // namespace

TEST_CASE("J2 consistent tangent equals central differences in plastic loading", "[j2][tangent]") {
  std::mt19937 rng(11);
  const Mat3 shear = (Mat3() << 1.0, 0.01, 0, 0, 1.0, 0, 0, 0, 1.0).finished();
  const Mat3 uniaxial = Vec3(0.99, 1.0, 1.0).asDiagonal(); // a double principal stretch
  for (const Mat3& F0 : {shear, uniaxial, Mat3(Mat3::Identity() + random_matrix(rng, 0.01))}) {
    const J2State h = plastic_history(F0);
    // further along the same path: the trial is beyond yield by a finite margin
    const Mat3 F = F0 + 0.5 * (F0 - Mat3::Identity());
    REQUIRE(trial_yield_function(F, h) > 1e-3);
    const J2PointPair pair = j2_point_pair(copper, F, h);
    const Tensor4<3> ad = pair.loading.tangent(F, 3);
    const Tensor4<3> fd = central_differences(solver_stress(h), F);
    INFO("F0 = " << F0 << ", dgamma = " << pair.update.dgamma);
    CHECK(relative_error(ad, fd) < 1e-6);
    // the loading branch at a plastic trial is the solver's own branch
    CHECK((pair.loading.first_piola<double>(F) - pair.update.P).norm() <=
          1e-12 * pair.update.P.norm());
    // and differs from the elastic tangent by a plastic part of relative size O(1)
    CHECK(relative_error(pair.unloading.tangent(F, 3), ad) > 0.1);
  }
}

TEST_CASE("J2 tangent equals central differences in elastic unloading", "[j2][tangent]") {
  std::mt19937 rng(12);
  for (int trial = 0; trial < 3; ++trial) {
    const Mat3 F0 = Mat3::Identity() + random_matrix(rng, 0.01);
    const J2State h = plastic_history(F0);
    const Mat3 F = F0 - 0.3 * (F0 - Mat3::Identity()); // back towards the origin: elastic
    REQUIRE(trial_yield_function(F, h) < -1e-3);
    const J2PointPair pair = j2_point_pair(copper, F, h);
    const Tensor4<3> fd = central_differences(solver_stress(h), F);
    CHECK(relative_error(pair.loading.tangent(F, 3), fd) < 1e-6);
    CHECK(relative_error(pair.unloading.tangent(F, 3), fd) < 1e-6);
  }
}

TEST_CASE("J2 tangent on the yield surface: loading and unloading one-sided derivatives",
          "[j2][tangent]") {
  std::mt19937 rng(13);
  const double t = 1e-6;
  int loading_sides = 0, unloading_sides = 0;
  for (int trial = 0; trial < 4; ++trial) {
    const Mat3 F = Mat3::Identity() + random_matrix(rng, 0.01);
    const J2State h = plastic_history(F); // committed at F: the trial at F is on the surface
    const J2PointPair pair = j2_point_pair(copper, F, h);
    REQUIRE(std::abs(pair.yield_function) <= yield_tolerance);
    const Tensor4<3> A_load = pair.loading.tangent(F, 3), A_unload = pair.unloading.tangent(F, 3);
    const Stress P = solver_stress(h);
    for (int dir = 0; dir < 4; ++dir) {
      const Mat3 dF = random_matrix(rng, 1.0);
      for (double side : {1.0, -1.0}) {
        // second-order one-sided difference along side * dF: (-3 P0 + 4 P1 - P2) / (2 t)
        const Mat3 d = side * dF;
        const Mat3 slope = (-3.0 * P(F) + 4.0 * P(F + t * d) - P(F + 2.0 * t * d)) / (2.0 * t);
        const bool loads = trial_yield_function(F + t * d, h) > 0.0;
        const Mat3 predicted = contract(loads ? A_load : A_unload, d);
        INFO("side " << side << (loads ? " loads" : " unloads"));
        CHECK((slope - predicted).norm() < 1e-6 * predicted.norm());
        (loads ? loading_sides : unloading_sides) += 1;
      }
    }
  }
  CHECK(loading_sides > 4); // both sides were exercised
  CHECK(unloading_sides > 4);
}

TEST_CASE("Hencky closed-form tangent equals AD and central differences", "[j2][hencky]") {
  std::mt19937 rng(14);
  const Hencky m{43e9, 101e9};
  const Mat3 R = Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  for (const Mat3& F : {Mat3(Mat3::Identity() + random_matrix(rng, 0.2)),
                        Mat3(R * Vec3(1.3, 0.8, 0.8).asDiagonal()), Mat3(Mat3::Identity())}) {
    const Tensor4<3> closed = m.tangent(F, 3);
    const Tensor4<3> fd =
        central_differences([&](const Mat3& G) { return m.first_piola<double>(G); }, F);
    CHECK(relative_error(closed, fd) < 1e-6);
    // P = dpsi/dF: central differences of the energy
    const double h = 1e-6;
    Mat3 P_fd;
    for (int k = 0; k < 3; ++k)
      for (int L = 0; L < 3; ++L) {
        Mat3 d = Mat3::Zero();
        d(k, L) = h;
        P_fd(k, L) = (m.energy(F + d) - m.energy(F - d)) / (2.0 * h);
      }
    CHECK((P_fd - m.first_piola<double>(F)).norm() < 1e-6 * m.mu);
  }
}

TEST_CASE("A virgin J2 state inside the yield surface is Hencky with the same moduli",
          "[j2][hencky]") {
  const Mat3 F = (Mat3() << 1.001, 0.0005, 0, -0.0002, 0.999, 0, 0, 0, 1.0).finished();
  const J2PointPair pair = j2_point_pair(copper, F, J2State{});
  REQUIRE(pair.yield_function < -0.1);
  const Hencky hencky{copper.shear_modulus(), copper.lame_lambda()};
  const Tensor4<3> A = hencky.tangent(F, 3);
  CHECK(relative_error(pair.loading.tangent(F, 3), A) < 1e-10);
  CHECK(relative_error(pair.unloading.tangent(F, 3), A) < 1e-10);
  CHECK((pair.update.P - hencky.first_piola<double>(F)).norm() < 1e-10 * pair.update.P.norm());
}

TEST_CASE("J2 histories are checked against F", "[j2][input]") {
  const Mat3 F = Vec3(1.01, 1.0, 1.0).asDiagonal();
  J2State h;
  h.eps_p = -0.1;
  CHECK_THROWS_WITH(require_j2_history(F, h), Catch::Contains("eps_p = -0.1"));
  h.eps_p = 0.1;
  h.plastic_metric_inverse = Vec3(1.1, 1.0, 1.0).asDiagonal();
  CHECK_THROWS_WITH(require_j2_history(F, h), Catch::Contains("det C^p^-1 = 1.1"));
  const Mat3 not_spd = Vec3(-1.0, -1.0, 1.0).asDiagonal();
  CHECK_THROWS_WITH(j2_history_from_elastic(F, not_spd, 0.0),
                    Catch::Contains("b^e has eigenvalue"));
  CHECK_THROWS_WITH(j2_history_from_elastic(F, Mat3::Identity(), 0.0),
                    Catch::Contains("does not match F"));
  // b^e = F F^T (no plastic flow) gives C^p^-1 = I
  const J2State ok = j2_history_from_elastic(F, F * F.transpose(), 0.0);
  CHECK((ok.plastic_metric_inverse - Mat3::Identity()).norm() < 1e-14);
}

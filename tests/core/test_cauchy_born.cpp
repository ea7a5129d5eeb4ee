// The Cauchy-Born materials (eq. 13-14 with eq. 19): P and A against finite differences and
// against automatic differentiation, w_c and P against the pair energy and virial of a
// homogeneously deformed periodic atomic lattice (atoms.hpp, an independent path), the stress-free
// reference with mu = lambda = sqrt(3)/4 phi''(r0), the lattice's 60-degree symmetry, bad input.
#include "mfstab/atoms.hpp"
#include "mfstab/material.hpp"
#include "test_helpers.hpp"

#include <catch2/catch.hpp>
#include <unsupported/Eigen/AutoDiff>

#include <cmath>

using namespace mfstab;

namespace {

Mat3 plane_F(double a, double b, double c, double d) {
  Mat3 F = Mat3::Identity();
  F(0, 0) = a, F(0, 1) = b, F(1, 0) = c, F(1, 1) = d;
  return F;
}

const Mat3 test_states[] = {plane_F(1.0, 0.0, 0.0, 1.0), plane_F(1.04, 0.03, -0.02, 0.97),
                            plane_F(1.08, 0.0, 0.0, 1.02), plane_F(0.95, 0.1, 0.05, 1.05),
                            plane_F(0.9, -0.04, 0.0, 0.93)};

} // namespace

TEST_CASE("Cauchy-Born LJ: P = dw/dF and A = dP/dF against finite differences", "[cauchy-born]") {
  const Material mats[] = {CauchyBornTriangular{}, CauchyBornChain{}};
  for (const Material& m : mats)
    for (const Mat3& F0 : test_states) {
      const bool chain = std::holds_alternative<CauchyBornChain>(m);
      const int d = chain ? 1 : 2;
      const Mat3 F = chain ? plane_F(F0(0, 0), 0, 0, 1) : F0;
      const Mat3 P = first_piola(m, F);
      const Tensor4<3> A = tangent_moduli(m, F, d);
      const double e = 1e-6;
      Mat3 P_fd = Mat3::Zero();
      Tensor4<3> A_fd = Tensor4<3>::Zero();
      for (int k = 0; k < d; ++k)
        for (int L = 0; L < d; ++L) {
          Mat3 Fp = F, Fm = F;
          Fp(k, L) += e, Fm(k, L) -= e;
          P_fd(k, L) = (strain_energy(m, Fp) - strain_energy(m, Fm)) / (2 * e);
          const Mat3 dP = (first_piola(m, Fp) - first_piola(m, Fm)) / (2 * e);
          for (int i = 0; i < d; ++i)
            for (int J = 0; J < d; ++J)
              A_fd(i * 3 + J, k * 3 + L) = dP(i, J);
        }
      INFO(material_name(m) << " F = " << F.topLeftCorner(2, 2) << " |P| = " << P.norm()
                            << " |A| = " << A.norm());
      CHECK((P - P_fd).norm() <= 1e-7 * (1.0 + P.norm()));
      CHECK((A - A_fd).norm() <= 1e-7 * A.norm());
      // entries outside the plane stay zero: the material is 2D (1D)
      CHECK(P.bottomRightCorner(1, 1).norm() == 0.0);
    }
}

TEST_CASE("Cauchy-Born LJ: the templated P under automatic differentiation is A", "[cauchy-born]") {
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 4, 1>>;
  const CauchyBornTriangular cb;
  const Material m = cb;
  for (const Mat3& F : test_states) {
    Mat<3, AD> Fa = F.cast<AD>();
    for (int k = 0; k < 2; ++k)
      for (int L = 0; L < 2; ++L)
        Fa(k, L).derivatives() = Eigen::Matrix<double, 4, 1>::Unit(k * 2 + L);
    const Mat<3, AD> Pa = first_piola(m, Fa);
    const Tensor4<3> A = tangent_moduli(m, F, 2);
    double err = 0.0;
    for (int i = 0; i < 2; ++i)
      for (int J = 0; J < 2; ++J)
        for (int k = 0; k < 2; ++k)
          for (int L = 0; L < 2; ++L)
            err = std::max(err,
                           std::abs(Pa(i, J).derivatives()(k * 2 + L) - A(i * 3 + J, k * 3 + L)));
    INFO("max |dP/dF (AD) - A| = " << err);
    CHECK(err <= 1e-12 * A.norm());
  }
}

TEST_CASE("Cauchy-Born LJ: w_c and P F^T are the periodic lattice's energy and virial per area",
          "[cauchy-born]") {
  const CauchyBornTriangular cb;
  const Material m = cb;
  const double a = cb.spacing;
  for (const Mat3& F3 : test_states) {
    const Mat<2> F = F3.topLeftCorner<2, 2>();
    PeriodicBox<2> box;
    const std::vector<Vec<2>> x = test::triangular_lattice(8, a, F, box);
    const std::vector<Bond<2>> bonds = find_bonds(x, box, cb.potential.cutoff);
    PairOutputs<2> out;
    const double E = pair_energy(cb.potential, bonds, x, box.cell, &out);
    const double area0 = x.size() * cb.reference_volume();
    Mat<2> W = Mat<2>::Zero();
    for (const Mat<2>& w : out.atom_virial)
      W += w;
    const Mat3 P = first_piola(m, F3);
    const Mat<2> PFt = P.topLeftCorner<2, 2>() * F.transpose();
    INFO("E/area0 = " << E / area0 << " w_c = " << strain_energy(m, F3));
    CHECK(strain_energy(m, F3) == Approx(E / area0).epsilon(1e-13));
    // virial sum_i W_i = sum_bonds phi'/r d (x) d = V0 N P F^T (Kirchhoff stress times area0)
    CHECK((PFt - W / area0).norm() <= 1e-12 * (1.0 + PFt.norm()));
    for (const Vec<2>& f : out.force)
      CHECK(f.norm() < 1e-11); // homogeneous state: each atom in equilibrium
  }
}

TEST_CASE("Cauchy-Born LJ chain: w_c is the chain's energy per length", "[cauchy-born]") {
  const CauchyBornChain ch;
  const Material m = ch;
  for (double s : {1.0, 1.05, 0.9, 0.7}) { // 0.7: second neighbours inside the cutoff
    const int n = 12;
    std::vector<Vec<1>> x;
    for (int i = 0; i < n; ++i)
      x.push_back(Vec<1>::Constant(i * ch.spacing * s));
    PeriodicBox<1> box;
    box.cell(0, 0) = n * ch.spacing * s;
    box.periodic = {true};
    const double E =
        pair_energy(ch.potential, find_bonds(x, box, ch.potential.cutoff), x, box.cell);
    INFO("stretch " << s);
    CHECK(strain_energy(m, plane_F(s, 0, 0, 1)) == Approx(E / (n * ch.spacing)).epsilon(1e-13));
  }
  // psi = phi(F11 r0)/r0 with nearest neighbours only
  CHECK(strain_energy(m, plane_F(1.1, 0, 0, 1)) ==
        Approx(ch.potential.energy(1.1 * ch.spacing) / ch.spacing).epsilon(1e-14));
}

TEST_CASE("Cauchy-Born LJ: stress-free at F = I, mu = lambda = sqrt(3)/4 phi''(r0), 60-degree "
          "symmetry",
          "[cauchy-born]") {
  const CauchyBornTriangular cb;
  const Material m = cb;
  CHECK(first_piola(m, Mat3(Mat3::Identity())).norm() < 1e-12);
  const double k = cb.potential.second_derivative(cb.spacing);
  CHECK(shear_modulus(m) == Approx(std::sqrt(3.0) / 4.0 * k).epsilon(1e-12));
  CHECK(lame_lambda(m) == Approx(std::sqrt(3.0) / 4.0 * k).epsilon(1e-12));
  CHECK(strain_energy(m, Mat3::Identity()) ==
        Approx(3.0 * cb.potential.energy(cb.spacing) / cb.reference_volume()).epsilon(1e-14));
  // the lattice is invariant under a reference rotation by 60 degrees, not by 30 (anisotropy at
  // finite strain): w(F R) = w(F)
  auto rot = [](double t) {
    Mat3 R = Mat3::Identity();
    R(0, 0) = std::cos(t), R(0, 1) = -std::sin(t), R(1, 0) = std::sin(t), R(1, 1) = std::cos(t);
    return R;
  };
  const Mat3 F = plane_F(1.06, 0.0, 0.0, 1.0);
  CHECK(strain_energy(m, F * rot(M_PI / 3)) == Approx(strain_energy(m, F)).epsilon(1e-13));
  CHECK(std::abs(strain_energy(m, F * rot(M_PI / 6)) - strain_energy(m, F)) >
        1e-4 * std::abs(strain_energy(m, F)));
  // names and bad input
  CHECK(material_name(make_material("cauchy-born-lj")) == "cauchy-born-lj");
  CHECK(material_name(make_material("cauchy-born-lj-chain")) == "cauchy-born-lj-chain");
  CauchyBornTriangular bad;
  bad.spacing = -1.0;
  CHECK_THROWS_WITH(bad.check(), Catch::Contains("spacing a = -1"));
  bad = CauchyBornTriangular{};
  bad.potential.epsilon = 0.0;
  CHECK_THROWS_WITH(bad.check(), Catch::Contains("epsilon = 0"));
}

TEST_CASE("Cauchy-Born LJ: compressed far enough, second neighbours enter as in the lattice",
          "[cauchy-born]") {
  // (0.8, 0.8): the second shell sqrt(3) a 0.8 = 1.39 a < cutoff 1.5 a
  CauchyBornTriangular cb;
  const Mat3 F = plane_F(0.8, 0.0, 0.0, 0.8);
  PeriodicBox<2> box;
  const std::vector<Vec<2>> x =
      test::triangular_lattice(8, cb.spacing, F.topLeftCorner<2, 2>(), box);
  const std::vector<Bond<2>> bonds = find_bonds(x, box, cb.potential.cutoff);
  CHECK(bonds.size() == 6u * x.size());
  const double E = pair_energy(cb.potential, bonds, x, box.cell);
  CHECK(strain_energy(Material(cb), F) ==
        Approx(E / (x.size() * cb.reference_volume())).epsilon(1e-13));
  cb.potential.cutoff = 5.0 * cb.spacing; // more vectors than the half lattice holds
  cb.update();
  CHECK_THROWS_WITH(cb.check(), Catch::Contains("cutoff = "));
}

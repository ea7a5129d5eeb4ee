// Atoms: the LJ potential's derivatives against finite differences and its minimum; pair forces
// against finite differences of the energy; Newton's third law; the virial of a uniformly
// stretched periodic triangular lattice against phi'(r) r per bond; the cutoff and the skin.
#include "mfstab/atoms.hpp"
#include "test_helpers.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace mfstab;

TEST_CASE("LJ: eq. 19 derivatives by finite differences, minimum at 2^(1/6) sigma", "[atoms]") {
  const LennardJones lj{0.7, 1.3, 3.0};
  for (double r : {1.0, 1.2, 1.46, 1.9, 2.5}) {
    const double e = 1e-6;
    CHECK(lj.derivative(r) ==
          Approx((lj.energy(r + e) - lj.energy(r - e)) / (2 * e)).epsilon(1e-7));
    CHECK(lj.second_derivative(r) ==
          Approx((lj.derivative(r + e) - lj.derivative(r - e)) / (2 * e)).epsilon(1e-7));
  }
  const double r0 = lj.equilibrium_distance();
  CHECK(std::abs(lj.derivative(r0)) < 1e-12);
  CHECK(lj.energy(r0) == Approx(-0.7).epsilon(1e-14));
  CHECK(lj.second_derivative(r0) == Approx(72.0 * 0.7 / (r0 * r0)).epsilon(1e-13));
  CHECK_THROWS_AS((LennardJones{1.0, 1.0, 1.0}.check()), InvalidInput);
  CHECK_THROWS_AS((LennardJones{-1.0, 1.0, 2.0}.check()), InvalidInput);
}

using test::triangular_lattice;

TEST_CASE("Pair forces are -dE/dx and sum to zero; the triangular lattice's virial", "[atoms]") {
  const LennardJones lj; // sigma = 1, cutoff 1.5 r0: nearest neighbours only
  const double r0 = lj.equilibrium_distance();
  PeriodicBox<2> box;
  Mat<2> F;
  F << 1.03, 0.02, -0.01, 0.98;
  std::vector<Vec<2>> x = triangular_lattice(6, r0, F, box);
  const std::vector<Bond<2>> bonds = find_bonds(x, box, lj.cutoff);
  REQUIRE(bonds.size() == 3u * x.size()); // three bonds per atom in the triangular lattice

  // uniform state: per-bond virial sum = sum_bonds phi'(r)/r d (x) d; the three bond vectors
  PairOutputs<2> out;
  const double E = pair_energy(lj, bonds, x, box.cell, &out);
  Mat<2> W = Mat<2>::Zero(), expected = Mat<2>::Zero();
  double e_expected = 0.0;
  for (const auto& w : out.atom_virial)
    W += w;
  for (double angle : {0.0, M_PI / 3.0, 2.0 * M_PI / 3.0}) {
    const Vec<2> d = F * Vec<2>(r0 * std::cos(angle), r0 * std::sin(angle));
    expected += lj.derivative(d.norm()) / d.norm() * d * d.transpose();
    e_expected += lj.energy(d.norm());
  }
  expected *= static_cast<double>(x.size());
  CHECK((W - expected).norm() < 1e-12 * expected.norm());
  CHECK(E == Approx(e_expected * x.size()).epsilon(1e-13));
  // uniform state: every atom's force vanishes by symmetry
  for (const auto& f : out.force)
    CHECK(f.norm() < 1e-11);

  // perturbed: forces against central differences of the energy, and Newton's third law
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  for (auto& xi : x)
    xi += Vec<2>(u(rng), u(rng));
  pair_energy(lj, bonds, x, box.cell, &out);
  Vec<2> total = Vec<2>::Zero();
  for (const auto& f : out.force)
    total += f;
  CHECK(total.norm() < 1e-11);
  for (int i : {0, 7, 20}) {
    for (int a = 0; a < 2; ++a) {
      const double e = 1e-6;
      std::vector<Vec<2>> xp = x, xm = x;
      xp[i][a] += e;
      xm[i][a] -= e;
      const double fd =
          -(pair_energy(lj, bonds, xp, box.cell) - pair_energy(lj, bonds, xm, box.cell)) / (2 * e);
      CHECK(out.force[i][a] == Approx(fd).epsilon(1e-6).margin(1e-8));
    }
  }
}

TEST_CASE("A bond list with a skin gives the energy of the exact list", "[atoms]") {
  const LennardJones lj;
  const double r0 = lj.equilibrium_distance();
  std::vector<Vec<1>> x;
  for (int i = 0; i < 10; ++i)
    x.push_back(Vec<1>(1.2 * r0 * i)); // spacing inside the cutoff (1.5 r0)
  PeriodicBox<1> open;
  const auto exact = find_bonds(x, open, lj.cutoff);
  const auto skinned = find_bonds(x, open, 2.5 * r0); // also holds second neighbours (2.4 r0)
  CHECK(exact.size() == 9u);
  CHECK(skinned.size() == 17u);
  const double e = pair_energy(lj, exact, x, Mat<1>(Mat<1>::Identity()));
  CHECK(pair_energy(lj, skinned, x, Mat<1>(Mat<1>::Identity())) == Approx(e).epsilon(1e-15));
  CHECK(e == Approx(9.0 * lj.energy(1.2 * r0)).epsilon(1e-14));
}

// Materials: P against finite differences of psi, A against finite differences of P at random F,
// A at F = I against the small-strain moduli, and the acoustic tensor against a closed form.
#include "mfstab/material.hpp"
#include "mfstab/material_stability.hpp"
#include "test_helpers.hpp"

#include <catch2/catch.hpp>

using namespace mfstab;

namespace {

std::vector<Material> materials() {
  return {PaperHyperelastic{}, NeoHookean{0.8e6, 2.5e6}, StVenantKirchhoff{1.2e6, 0.7e6}};
}

} // namespace

TEST_CASE("P = dpsi/dF by central differences at random F") {
  std::mt19937 rng(12345);
  for (const Material& m : materials())
    for (int trial = 0; trial < 5; ++trial) {
      const Mat3 F = test::random_deformation(rng);
      const Mat3 P = first_piola(m, F);
      Mat3 fd;
      const double e = 1e-6;
      for (int i = 0; i < 3; ++i)
        for (int J = 0; J < 3; ++J) {
          Mat3 Fp = F, Fm = F;
          Fp(i, J) += e;
          Fm(i, J) -= e;
          fd(i, J) = (strain_energy(m, Fp) - strain_energy(m, Fm)) / (2 * e);
        }
      INFO(material_name(m) << " |P - FD| = " << (P - fd).norm() << " of |P| = " << P.norm());
      CHECK((P - fd).norm() <= 1e-6 * P.norm() + 1e-3);
    }
}

TEST_CASE("A = dP/dF by central differences at random F") {
  std::mt19937 rng(777);
  for (const Material& m : materials())
    for (int trial = 0; trial < 5; ++trial) {
      const Mat3 F = test::random_deformation(rng);
      const Tensor4<3> A = tangent_moduli(m, F);
      Tensor4<3> fd;
      const double e = 1e-6;
      for (int k = 0; k < 3; ++k)
        for (int L = 0; L < 3; ++L) {
          Mat3 Fp = F, Fm = F;
          Fp(k, L) += e;
          Fm(k, L) -= e;
          const Mat3 dP = (first_piola(m, Fp) - first_piola(m, Fm)) / (2 * e);
          for (int i = 0; i < 3; ++i)
            for (int J = 0; J < 3; ++J)
              fd(i * 3 + J, k * 3 + L) = dP(i, J);
        }
      INFO(material_name(m) << " |A - FD| / |A| = " << (A - fd).norm() / A.norm());
      CHECK((A - fd).norm() <= 1e-6 * A.norm());
      // major symmetry of a hyperelastic tangent
      CHECK((A - A.transpose()).norm() <= 1e-10 * A.norm());
    }
}

TEST_CASE("the in-plane tangent equals the corresponding block of the full tangent") {
  std::mt19937 rng(99);
  const Mat3 F = test::random_deformation(rng);
  for (const Material& m : materials()) {
    const Tensor4<3> full = tangent_moduli(m, F), plane = tangent_moduli(m, F, 2);
    for (int i = 0; i < 2; ++i)
      for (int J = 0; J < 2; ++J)
        for (int k = 0; k < 2; ++k)
          for (int L = 0; L < 2; ++L)
            CHECK(plane(i * 3 + J, k * 3 + L) == Approx(full(i * 3 + J, k * 3 + L)).margin(1e-9));
  }
}

TEST_CASE("A at F = I equals the small-strain isotropic moduli") {
  // paper eq. (10) expanded about C = I (by hand): mu = c1 + c2, lambda_L = 2 lambda - 2/3 (c1 +
  // c2)
  const PaperHyperelastic p;
  const std::vector<std::tuple<Material, double, double>> cases = {
      {p, p.c1 + p.c2, 2 * p.lambda - 2.0 / 3.0 * (p.c1 + p.c2)},
      {NeoHookean{0.8e6, 2.5e6}, 0.8e6, 2.5e6},
      {StVenantKirchhoff{1.2e6, 0.7e6}, 1.2e6, 0.7e6}};
  for (const auto& [m, mu, lam] : cases) {
    const Tensor4<3> A = tangent_moduli(m, Mat3::Identity());
    INFO(material_name(m));
    CHECK(first_piola(m, Mat3(Mat3::Identity())).norm() < 1e-9 * mu); // stress free
    for (int i = 0; i < 3; ++i)
      for (int J = 0; J < 3; ++J)
        for (int k = 0; k < 3; ++k)
          for (int L = 0; L < 3; ++L) {
            const double iso =
                lam * (i == J) * (k == L) + mu * ((i == k) * (J == L) + (i == L) * (J == k));
            CHECK(A(i * 3 + J, k * 3 + L) == Approx(iso).margin(1e-6 * mu));
          }
  }
  // the numbers quoted in the reference notes
  CHECK(p.c1 + p.c2 == Approx(0.13572e6));
  CHECK(2 * p.lambda - 2.0 / 3.0 * (p.c1 + p.c2) + 2 * (p.c1 + p.c2) ==
        Approx(20.421e6).epsilon(1e-4));
}

TEST_CASE("acoustic tensor of neo-Hookean equals its closed form") {
  // P = mu (F - F^-T) + lambda ln J F^-T gives Q(N) = mu I + (mu + lambda (1 - ln J)) m (x) m, m =
  // F^-T N
  const double mu = 0.8e6, lam = 2.5e6;
  const Material m = NeoHookean{mu, lam};
  std::mt19937 rng(4);
  for (int trial = 0; trial < 5; ++trial) {
    const Mat3 F = test::random_deformation(rng);
    const Tensor4<3> A = tangent_moduli(m, F);
    const Vec3 N = Vec3::Random().normalized();
    const Vec3 mv = F.inverse().transpose() * N;
    const Mat3 closed = mu * Mat3::Identity() +
                        (mu + lam * (1.0 - std::log(F.determinant()))) * mv * mv.transpose();
    CHECK((acoustic_tensor<3>(A, N) - closed).norm() <= 1e-9 * closed.norm());
  }
}

TEST_CASE(
    "least acoustic eigenvalue over directions: isotropic value and a stretched closed form") {
  // At F = I the least eigenvalue is the shear modulus for every direction.
  const Material paper = PaperHyperelastic{};
  const auto am = minimum_acoustic_eigenvalue<2>(tangent_moduli(paper, Mat3::Identity()));
  CHECK(am.min_eigenvalue == Approx(0.13572e6).epsilon(1e-9));
  // Neo-Hookean, F = diag(a, b, 1): Q(N) = mu I + c m m with c > 0 here, so min = mu (shear)
  const double mu = 1e6, lam = 1e6;
  const Material nh = NeoHookean{mu, lam};
  Mat3 F = Mat3::Identity();
  F(0, 0) = 1.3;
  F(1, 1) = 0.8;
  CHECK(minimum_acoustic_eigenvalue<2>(tangent_moduli(nh, F)).min_eigenvalue ==
        Approx(mu).epsilon(1e-9));
  // With ln J > 1 + mu/lambda, c < 0 and the minimum is mu + c |m|^2 minimised over N: along the
  // direction of largest |F^-T N|, i.e. N = e2 for F = diag(5, 2): min = mu + c / 2^2.
  F(0, 0) = 5.0;
  F(1, 1) = 2.0;
  const double c = mu + lam * (1.0 - std::log(10.0));
  CHECK(c < 0.0);
  CHECK(minimum_acoustic_eigenvalue<2>(tangent_moduli(nh, F)).min_eigenvalue ==
        Approx(mu + c / 4.0).epsilon(1e-8));
}

TEST_CASE("material factory refuses bad constants") {
  CHECK_THROWS_WITH(make_material("neo-hookean", -1.0, 1.0), Catch::Contains("must be > 0"));
  CHECK_THROWS_WITH(make_material("rubber"),
                    Catch::Contains("paper, neo-hookean, stvk, cauchy-born-lj"));
}

// Phonons of the deformed LJ triangular lattice: the long-wave limit D(q)/|q|^2 -> V0 Q(N) of the
// Cauchy-Born tangent (an independent cross-check: the lattice sum against the material's A);
// the reference lattice is stable; every state where the Cauchy-Born continuum loses strong
// ellipticity is phonon-unstable (the long-wave end of the zone); bad options.
#include "mfstab/lattice_phonons.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace mfstab;

TEST_CASE("Lattice phonons: long waves are the Cauchy-Born acoustic tensor", "[phonons]") {
  const CauchyBornTriangular cb;
  const Material m = cb;
  for (const Mat<2>& F : {Mat<2>(Mat<2>::Identity()), plane_state(1.05, 0.97, 0.04, 0.3),
                          plane_state(1.1, 1.0, 0.0, 0.0), plane_state(0.93, 1.02, -0.05, 1.1)}) {
    const Tensor4<3> A = tangent_moduli(m, embed_in_3d<2, double>(F), 2);
    for (double t : {0.0, 0.4, 1.3, 2.2}) {
      const Vec<2> N(std::cos(t), std::sin(t));
      const Mat<2> Q = acoustic_tensor<2>(A, N) * cb.reference_volume();
      double previous = 0.0;
      for (double eps : {1e-2, 5e-3}) {
        const Mat<2> D = lattice_dynamical_matrix(cb, F, eps * N) / (eps * eps);
        const double err = (D - Q).norm() / Q.norm();
        INFO("F = " << F << " N = " << N.transpose() << " |q| = " << eps << " error " << err);
        CHECK(err < 1e-3);
        if (previous > 1e-12) CHECK(err < 0.3 * previous); // O(q^2): halving q quarters it
        previous = err;
      }
    }
  }
}

TEST_CASE("Lattice phonons: stable at F = I, unstable where Cauchy-Born loses ellipticity",
          "[phonons]") {
  const CauchyBornTriangular cb;
  const Material m = cb;
  PhononOptions o;
  o.q_samples = 16;
  const StateResult<2> ref = phonon_state(cb, Mat<2>::Identity(), o);
  CHECK(ref.verdict == Verdict::stable);
  CHECK(ref.min_normalised > 0.1);
  // the highest frequency at F = I: omega^2 = 6 k / m at the zone-edge midpoint M (on the grid),
  // k = phi''(r0) (D(M) = 4 k (n1 n1 + n2 n2) for the two bonds with q.A = pi)
  CHECK(ref.max_omega ==
        Approx(std::sqrt(6.0 * cb.potential.second_derivative(cb.spacing))).epsilon(1e-12));
  int checked = 0, long_wave_loss = 0;
  for (double l1 = 0.9; l1 <= 1.31; l1 += 0.05)
    for (double l2 = 0.9; l2 <= 1.31; l2 += 0.05) {
      const Mat<2> F = plane_stretch(l1, l2);
      const StateResult<2> ex = exact_state<2>(m, 1.0, F);
      const StateResult<2> ph = phonon_state(cb, F, o);
      ++checked;
      if (ex.verdict == Verdict::unstable && ex.min_normalised < -1e-3) {
        ++long_wave_loss;
        INFO("lambda = (" << l1 << ", " << l2 << ")");
        CHECK(ph.verdict == Verdict::unstable);
      }
    }
  CHECK(long_wave_loss > 0);
  CHECK(checked == 81);
  o.q_samples = 1;
  CHECK_THROWS_WITH(phonon_state(cb, Mat<2>::Identity(), o), Catch::Contains("q samples = 1"));
}

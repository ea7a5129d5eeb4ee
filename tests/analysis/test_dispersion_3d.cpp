// The dispersion analysis of 3D lattices: the cubic lattice with body-centre stress points and the
// tetrahedral (Kuhn) lattice with stress points by the finite-element mapping, nodal too, both
// kernels. The closed form against the general path at full 3 x 3 states, Lagrangian = Eulerian at
// F = I, the stress-free undeformed lattice, the long-wave limit V0 Q(N), Hermitian symmetry, the
// 3 x 3 eigenvalues against LAPACK, and the spurious zero modes of each arrangement counted over
// the commensurate wave vectors of a periodic patch, against the finite-body spectrum of that
// patch.
#include "mfstab/eigenvalues.hpp"
#include "mfstab/finite_body.hpp"
#include "mfstab/stability.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace mfstab;

namespace {

DiscretisationSpec spec3(KernelFrame frame, GradientKind g, Integration integ, Arrangement arr,
                         double support = 2.0) {
  DiscretisationSpec s;
  s.dim = 3;
  s.kernel.frame = frame;
  s.kernel.gradient = g;
  s.kernel.support_ratio = support;
  s.integration = integ;
  s.arrangement = arr;
  return s;
}

std::string name(const DiscretisationSpec& s) {
  return to_string(s.kernel.frame) + "/" + to_string(s.kernel.gradient) + "/" +
         to_string(s.integration) + "/" + to_string(s.arrangement) +
         "/R0=" + num(s.kernel.support_ratio) + "h";
}

Mat<3> general_state() {
  Mat<3> F;
  F << 1.12, 0.15, -0.05, 0.02, 0.93, 0.1, 0.04, -0.08, 1.05;
  return F;
}

} // namespace

TEST_CASE("3D: the Lagrangian closed form equals the general path at a full 3 x 3 F") {
  const Material mat = NeoHookean{1e6, 3e6};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (GradientKind g : {GradientKind::corrected, GradientKind::shepard, GradientKind::sph})
    for (Integration integ : {Integration::nodal, Integration::stress_points})
      for (Arrangement arr : {Arrangement::centre, Arrangement::tetrahedra}) {
        const DiscretisationSpec s = spec3(KernelFrame::lagrangian, g, integ, arr, 1.6);
        INFO(name(s));
        const LagrangianSymbol<3> symbol(s);
        for (const Mat<3>& F : {Mat<3>(Vec<3>(1.2, 0.9, 1.05).asDiagonal()), general_state()}) {
          const auto blocks = stiffness_blocks<3>(s, mat, F);
          const auto A = symbol.tangents(mat, F);
          double worst = 0.0;
          for (int t = 0; t < 6; ++t) {
            const Vec<3> k = Vec<3>(u(rng), u(rng), u(rng)) * M_PI / s.spacing;
            const ComplexMat<3> D = dispersion_matrix<3>(blocks, k);
            CHECK((D - D.adjoint()).norm() < 1e-9 * D.norm());
            worst = std::max(worst, (symbol.matrix(A, k) - D).norm() / D.norm());
          }
          INFO("max |D_closed - D_AD| / |D_AD| = " << worst);
          CHECK(worst < 1e-9);
        }
      }
}

TEST_CASE("3D: the undeformed lattice is stress-free and never unstable and the kernels "
          "coincide at F = I") {
  const Material mat = PaperHyperelastic{};
  const double mu0 = shear_modulus(mat);
  for (GradientKind g : {GradientKind::corrected, GradientKind::shepard})
    for (Integration integ : {Integration::nodal, Integration::stress_points})
      for (Arrangement arr : {Arrangement::centre, Arrangement::tetrahedra}) {
        const DiscretisationSpec s = spec3(KernelFrame::lagrangian, g, integ, arr, 1.6);
        INFO(name(s));
        const Mat<3> I = Mat<3>::Identity();
        for (const CellPointState<3>& p : cell_point_states<3>(s, mat, I)) {
          CHECK((p.F - I).cwiseAbs().maxCoeff() < 1e-12);
          CHECK(p.P.cwiseAbs().maxCoeff() < 1e-11 * mu0);
        }
        StabilityOptions o;
        o.k_samples = 6;
        const StateResult<3> r = StateAnalyser<3>(s, mat, o).analyse(I);
        INFO("verdict " << to_string(r.verdict) << " " << r.reason);
        CHECK(r.verdict != Verdict::unstable);
        CHECK(r.verdict != Verdict::degenerate);
        DiscretisationSpec e = s;
        e.kernel.frame = KernelFrame::eulerian;
        const auto lag = stiffness_blocks<3>(s, mat, I), eul = stiffness_blocks<3>(e, mat, I);
        for (const Vec<3>& k : {Vec<3>(700.0, 1300.0, -400.0), Vec<3>(3141.59, 0.0, 1000.0)}) {
          const double scale = mu0 * std::pow(s.spacing, 3) * k.squaredNorm();
          CHECK((dispersion_matrix<3>(lag, k) - dispersion_matrix<3>(eul, k)).norm() <
                1e-9 * scale);
        }
      }
}

TEST_CASE("3D: long-wave limit D(k)/|k|^2 -> V0 Q(N) with corrected gradients, both kernels") {
  const Material mat = PaperHyperelastic{};
  for (KernelFrame frame : {KernelFrame::lagrangian, KernelFrame::eulerian})
    for (Arrangement arr : {Arrangement::centre, Arrangement::tetrahedra}) {
      const DiscretisationSpec s =
          spec3(frame, GradientKind::corrected, Integration::stress_points, arr, 1.6);
      INFO(name(s));
      const Mat<3> F = Vec<3>(1.08, 0.96, 1.02).asDiagonal();
      const auto blocks = stiffness_blocks<3>(s, mat, F);
      const Tensor4<3> A = tangent_moduli(mat, F, 3);
      const double V0 = std::pow(s.spacing, 3);
      for (const Vec<3>& dir : {Vec<3>(1, 0, 0), Vec<3>(1, 2, 2), Vec<3>(-1, 0.5, 3)}) {
        const Vec<3> N = dir.normalized();
        const Mat<3> Q = acoustic_tensor(A, N) * V0;
        double prev = 1e300;
        for (double kh : {0.1, 0.01}) {
          const Vec<3> k = N * kh / s.spacing;
          const ComplexMat<3> D = dispersion_matrix<3>(blocks, k) / k.squaredNorm();
          const double err = (D.real() - Q).norm() / Q.norm();
          INFO("N = (" << N.transpose() << "), kh " << kh << ": relative error " << err);
          CHECK(err < 3.0 * kh * kh + 1e-6);
          CHECK(err < prev);
          prev = err;
        }
      }
    }
}

TEST_CASE("3 x 3 eigenvalues equal LAPACK's, Hermitian and general") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int t = 0; t < 20; ++t) {
    ComplexMat<3> G;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        G(i, j) = {u(rng), u(rng)};
    for (bool hermitian : {true, false}) {
      const ComplexMat<3> D = hermitian ? ComplexMat<3>(G + G.adjoint()) : G;
      const auto mine = small_eigenvalues<3>(D, hermitian);
      auto ref = lapack_eigenvalues(D, hermitian);
      std::sort(ref.begin(), ref.end(), [](auto a, auto b) { return a.real() < b.real(); });
      for (int a = 0; a < 3; ++a) {
        CHECK(std::abs(mine[a] - ref[a]) < 1e-12 * (1.0 + std::abs(ref[a])));
        const ComplexVec<3> v = small_eigenvector<3>(D, mine[a]);
        CHECK((D * v - mine[a] * v).norm() < 1e-10 * (1.0 + D.norm()));
      }
    }
  }
}

TEST_CASE("3D spurious zero-energy modes: counted over the commensurate k of a periodic patch, "
          "equal to the finite-body count",
          "[slow]") {
  // Nodal integration leaves the lattice's zone-boundary modes without energy; body-centre stress
  // points see some of them; the mapped tetrahedra see all.
  const Material mat = NeoHookean{1e6, 1e6};
  struct Case {
    Integration integ;
    Arrangement arr;
  };
  for (const Case c : {Case{Integration::nodal, Arrangement::centre},
                       Case{Integration::stress_points, Arrangement::centre},
                       Case{Integration::stress_points, Arrangement::tetrahedra}}) {
    const DiscretisationSpec s =
        spec3(KernelFrame::lagrangian, GradientKind::corrected, c.integ, c.arr, 1.5);
    INFO(name(s));
    const Mat<3> F = Vec<3>(1.05, 0.97, 1.02).asDiagonal();
    int cells = std::max(patch_cells_needed<3>(s, F), 8);
    cells += cells % 2; // even, so that k = pi/h is commensurate
    const double mass = particle_mass(s);
    const double omega0_sq = shear_modulus(mat) / (s.density * s.spacing * s.spacing);
    // dispersion count: eigenvalues of D(k) below 1e-6 omega0^2 at k = 2 pi m / (cells h)
    const auto blocks = stiffness_blocks<3>(s, mat, F);
    int zero = 0;
    for (int i = 0; i < cells; ++i)
      for (int j = 0; j < cells; ++j)
        for (int l = 0; l < cells; ++l) {
          const Vec<3> k = Vec<3>(i, j, l) * (2 * M_PI / (cells * s.spacing));
          for (auto mu : lapack_eigenvalues(dispersion_matrix<3>(blocks, k), true))
            if (std::abs(mu.real()) / mass < 1e-6 * omega0_sq) ++zero;
        }
    // finite-body count on the same periodic patch (ARPACK around a small negative shift)
    const InternalForce<3> force(periodic_patch<3>(s, cells), s.kernel, mat);
    ModesOptions o;
    o.modes = 2 * zero + 12; // room for ARPACK to resolve the degenerate zero cluster
    const ModesResult<3> body =
        lowest_modes<3>(force, homogeneous_configuration(force.model(), F), s.density, {}, o);
    INFO("dispersion zero modes " << zero << " (3 rigid), finite body: " << body.zero << " zero, "
                                  << body.spurious_zero << " spurious");
    CHECK(body.zero == zero);
    CHECK(body.spurious_zero == zero - 3);
    if (c.integ == Integration::nodal) CHECK(zero - 3 == 21); // 7 zone points x 3 polarisations
    if (c.arr == Arrangement::tetrahedra) CHECK(zero == 3);   // only the rigid translations
  }
}

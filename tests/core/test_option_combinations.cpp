// Every option, not only the defaults: a table over kernel x gradient x quadrature x arrangement x
// weight x support (option_combination.hpp). For each combination the undeformed lattice is
// stress-free and never unstable, the Lagrangian and Eulerian kernels coincide at F = I, the
// Lagrangian closed form equals the general path (AD of the force routine) at stretched, sheared
// and rotated states, the long-wave limit is the continuum's (exactly V0 Q(N) where the gradients
// are corrected, the lattice-moment form otherwise), a rigid rotation and a mirrored state give
// the expected verdicts. The dispersion matrix against the finite-body spectrum and the solver's
// growth, and the 1D closed forms, are in test_option_predictions.cpp.
#include "option_combination.hpp"

#include "mfstab/stability.hpp"
#include "mfstab/stability_map.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace mfstab;
using mfstab::test::all_combinations;
using mfstab::test::Combination;

namespace {

Mat<2> rotation(double theta) {
  Mat<2> R;
  R << std::cos(theta), -std::sin(theta), std::sin(theta), std::cos(theta);
  return R;
}

// The deformations of the comparisons: a stretch, a simple shear on a stretch, a stretch whose
// principal axes are at 0.5 rad to the lattice, and a rigidly rotated stretch.
std::vector<Mat<2>> test_states() {
  Mat<2> shear;
  shear << 1.1, 0.3, 0.0, 0.9;
  const Mat<2> U = plane_stretch(1.25, 0.85);
  return {plane_stretch(1.3, 0.8), shear, rotation(0.5) * U * rotation(-0.5), rotation(0.7) * U};
}

double relative(const ComplexMat<2>& a, const ComplexMat<2>& b) {
  return (a - b).norm() / std::max(b.norm(), 1e-300);
}

} // namespace

TEST_CASE("every option: the undeformed lattice is stress-free, never unstable, and the two "
          "kernels coincide at F = I") {
  const Material mat = PaperHyperelastic{};
  const double mu0 = shear_modulus(mat);
  int checked = 0;
  for (const Combination& c :
       all_combinations({1.5, 2.0, 2.7}, {all_weight_kinds.begin(), all_weight_kinds.end()})) {
    INFO(c.name());
    const DiscretisationSpec s = c.spec();
    const Mat<2> I = Mat<2>::Identity();
    // every quadrature point of the lattice at F = I carries F_q = I and P_q = 0
    const InternalForce<2> force(periodic_patch<2>(s, patch_cells_needed<2>(s, I)), s.kernel, mat);
    std::vector<Vec<2>> f;
    std::vector<Mat<2>> Fq, Pq;
    force.assemble(homogeneous_configuration(force.model(), I), f, &Fq, &Pq);
    double worst_F = 0.0, worst_P = 0.0;
    for (std::size_t q = 0; q < Fq.size(); ++q) {
      worst_F = std::max(worst_F, (Fq[q] - I).cwiseAbs().maxCoeff());
      worst_P = std::max(worst_P, Pq[q].cwiseAbs().maxCoeff() / mu0);
    }
    INFO("max |F_q - I| = " << worst_F << ", max |P_q|/mu0 = " << worst_P);
    CHECK(worst_F < 1e-12);
    CHECK(worst_P < 1e-11);
    const StateResult<2> r = StateAnalyser<2>(s, mat).analyse(I);
    INFO("verdict at F = I: " << to_string(r.verdict) << " " << r.reason);
    CHECK(r.verdict != Verdict::unstable);
    CHECK(r.verdict != Verdict::degenerate);
    // Lagrangian = Eulerian at F = I (the SPH gradient has no Eulerian form)
    if (c.frame == KernelFrame::lagrangian && c.gradient != GradientKind::sph) {
      DiscretisationSpec e = s;
      e.kernel.frame = KernelFrame::eulerian;
      const auto lag = stiffness_blocks<2>(s, mat, I), eul = stiffness_blocks<2>(e, mat, I);
      for (const Vec<2>& k : {Vec<2>(700.0, 1300.0), Vec<2>(3141.59, 0.0), Vec<2>(-2000, 2500)}) {
        // measured against the shear stiffness mu0 V0 |k|^2: near a zero-energy mode D -> 0
        const double scale = mu0 * s.spacing * s.spacing * k.squaredNorm();
        const ComplexMat<2> a = dispersion_matrix<2>(lag, k), b = dispersion_matrix<2>(eul, k);
        INFO("k = (" << k(0) << ", " << k(1)
                     << "): |D_L - D_E| / (mu0 V0 k^2) = " << (a - b).norm() / scale);
        CHECK((a - b).norm() < 1e-9 * scale);
      }
    }
    ++checked;
  }
  // (2 frames x 3 gradients - 1) x 2 x 2 x the weights x 3 supports
  CHECK(checked == int(2 * 2 * 3 * all_weight_kinds.size() * 5));
}

TEST_CASE("the Lagrangian closed form equals the general path for every option and state, and is "
          "used for the Lagrangian kernel only") {
  const Material mat = NeoHookean{1e6, 3e6};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const Combination& c :
       all_combinations({1.5, 2.0, 2.7}, {all_weight_kinds.begin(), all_weight_kinds.end()})) {
    INFO(c.name());
    const DiscretisationSpec s = c.spec();
    const StateAnalyser<2> an(s, mat);
    CHECK(an.closed_form() == (c.frame == KernelFrame::lagrangian));
    StabilityOptions general;
    general.fast_path = false;
    CHECK_FALSE(StateAnalyser<2>(s, mat, general).closed_form());
    if (c.frame != KernelFrame::lagrangian) continue;
    const LagrangianSymbol<2> symbol(s);
    for (const Mat<2>& F : test_states()) {
      const auto blocks = stiffness_blocks<2>(s, mat, F);
      const std::vector<Tensor4<3>> A = symbol.tangents(mat, F);
      double worst = 0.0;
      for (int t = 0; t < 6; ++t) {
        const Vec<2> k = Vec<2>(u(rng), u(rng)) * M_PI / s.spacing;
        const ComplexMat<2> D = dispersion_matrix<2>(blocks, k);
        worst = std::max(worst, relative(symbol.matrix(A, k), D));
        CHECK((D - D.adjoint()).norm() < 1e-9 * D.norm());
      }
      INFO("F = [" << F(0, 0) << " " << F(0, 1) << "; " << F(1, 0) << " " << F(1, 1)
                   << "]: max |D_closed - D_AD| / |D_AD| = " << worst);
      CHECK(worst < 1e-9);
    }
  }
}

TEST_CASE("fast and general paths give the same verdict and growth rate off the defaults") {
  const Material mat = PaperHyperelastic{};
  StabilityOptions general;
  general.fast_path = false;
  Mat<2> shear;
  shear << 1.2, 0.3, 0.0, 0.9;
  for (const Combination& c : all_combinations({2.0}, {WeightKind::quartic})) {
    if (c.frame != KernelFrame::lagrangian) continue;
    INFO(c.name());
    const StateAnalyser<2> fast(c.spec(), mat), slow(c.spec(), mat, general);
    for (const Mat<2>& F : {plane_stretch(1.5, 1.8), plane_stretch(2.2, 1.4), shear}) {
      const StateResult<2> a = fast.analyse(F), b = slow.analyse(F);
      INFO("fast " << to_string(a.verdict) << " " << a.growth_rate << " 1/s, general "
                   << to_string(b.verdict) << " " << b.growth_rate << " 1/s");
      CHECK(a.verdict == b.verdict);
      CHECK(a.growth_rate == Approx(b.growth_rate).epsilon(1e-6).margin(1e-6));
    }
  }
}

TEST_CASE("long-wave limit for every option: V0 Q(N) with corrected gradients, the lattice-moment "
          "form sum_s V_s A(F_s):(M_s^T N)(M_s^T N) without") {
  const Material mat = PaperHyperelastic{};
  for (const Combination& c : all_combinations({1.5, 2.0, 2.7}, {WeightKind::quartic})) {
    INFO(c.name());
    const DiscretisationSpec s = c.spec();
    const bool corrected = c.gradient == GradientKind::corrected;
    // Away from F = I only where the limit is known in closed form: the Lagrangian kernel, or
    // corrected gradients (both kernels are consistent there); otherwise F = I.
    const Mat<2> F = (corrected || c.frame == KernelFrame::lagrangian) ? plane_stretch(1.1, 0.95)
                                                                       : Mat<2>::Identity();
    const auto blocks = stiffness_blocks<2>(s, mat, F);
    const double V0 = s.spacing * s.spacing;
    // the limit tensor: sum over the cell's quadrature points of V_s A(F_s) acting on M_s^T N
    DiscretisationSpec lag = s;
    lag.kernel.frame = KernelFrame::lagrangian;
    const InternalForce<2> force(periodic_patch<2>(lag, patch_cells_needed<2>(lag, F)), lag.kernel,
                                 mat);
    for (double theta : {0.0, 0.4, 1.1}) {
      const Vec<2> N(std::cos(theta), std::sin(theta));
      Mat<2> limit = Mat<2>::Zero();
      for (std::size_t q = 0; q < force.model().quadrature.size(); ++q) {
        const Vec<2> X = force.model().quadrature[q].X / s.spacing;
        if (X(0) < -1e-9 || X(0) >= 1 - 1e-9 || X(1) < -1e-9 || X(1) >= 1 - 1e-9) continue;
        const ReferenceStencil<2>& st = force.stencil(q);
        const Mat<2> M = Mat<2>::Identity() - st.deformation_offset;
        const Mat<2> Fs = F * M + st.deformation_offset;
        const Tensor4<3> A = tangent_moduli(mat, embed_in_3d<2, double>(Fs), 2);
        const Vec<2> m = corrected ? N : Vec<2>(M.transpose() * N);
        for (int i = 0; i < 2; ++i)
          for (int k = 0; k < 2; ++k)
            for (int J = 0; J < 2; ++J)
              for (int L = 0; L < 2; ++L)
                limit(i, k) +=
                    force.model().quadrature[q].volume * A(i * 3 + J, k * 3 + L) * m(J) * m(L);
      }
      const Mat<2> Q = acoustic_tensor(tangent_moduli(mat, embed_in_3d<2, double>(F), 2), N) * V0;
      double prev = 1e300;
      for (double kh : {0.1, 0.01}) {
        const Vec<2> k = N * kh / s.spacing;
        const ComplexMat<2> D = dispersion_matrix<2>(blocks, k) / k.squaredNorm();
        const double err = (D.real() - limit).norm() / limit.norm();
        INFO("theta " << theta << ", kh " << kh << ": |D/k^2 - limit| / |limit| = " << err
                      << "; limit against V0 Q(N): " << (limit - Q).norm() / Q.norm());
        CHECK(err < 3.0 * kh * kh + 1e-6); // second-order consistency
        CHECK(err < prev);
        prev = err;
      }
      if (corrected) CHECK((limit - Q).norm() < 1e-9 * Q.norm());
    }
  }
}

TEST_CASE("general F: a rigid rotation changes nothing with corrected gradients (and is not "
          "objective without), a mirrored shear gives the mirrored verdict, and the material "
          "domain is isotropic") {
  const Material mat = PaperHyperelastic{};
  for (const Combination& c : all_combinations({2.0}, {WeightKind::quartic})) {
    if (c.arrangement == Arrangement::triangles) continue; // not mirror-symmetric in X1
    INFO(c.name());
    const StateAnalyser<2> an(c.spec(), mat);
    for (const Mat<2>& U : {plane_state(1.15, 0.95, 0.2, 0.0), plane_state(1.3, 1.1, -0.3, 0.4)}) {
      const StateResult<2> a = an.analyse(U);
      if (c.gradient == GradientKind::corrected) {
        // objectivity: x -> Q x rotates the current configuration only (both kernels)
        const StateResult<2> b = an.analyse(rotation(0.9) * U);
        INFO("verdicts " << to_string(a.verdict) << " / " << to_string(b.verdict) << ", growth "
                         << a.growth_rate << " / " << b.growth_rate << " 1/s");
        CHECK(a.verdict == b.verdict);
        CHECK(b.growth_rate == Approx(a.growth_rate).epsilon(1e-6).margin(1e-6));
        CHECK(b.min_normalised == Approx(a.min_normalised).epsilon(1e-6).margin(1e-9));
      } else if (c.frame == KernelFrame::lagrangian) {
        // The displacement form is not objective where M_q != I: a rigid rotation Q of the
        // lattice at U gives F_q = I + (Q U - I) M_q, not Q F_q(U) (documented; the analysis
        // follows the code).
        const Mat<2> Q = rotation(0.9);
        const auto at_U = cell_point_states<2>(c.spec(), mat, U);
        const auto at_QU = cell_point_states<2>(c.spec(), mat, Mat<2>(Q * U));
        for (std::size_t p = 0; p < at_U.size(); ++p) {
          // M_q from the unrotated state: F_q(U) = I + (U - I) M_q
          const Mat<2> M = (U - Mat<2>::Identity()).inverse() * (at_U[p].F - Mat<2>::Identity());
          const Mat<2> expected = Mat<2>::Identity() + (Q * U - Mat<2>::Identity()) * M;
          CHECK((at_QU[p].F - expected).norm() < 1e-12);
          CHECK((at_QU[p].F - Q * at_U[p].F).norm() > 1e-3);
        }
      }
      // the mirror X1 -> -X1 of the lattice maps F to R F R, R = diag(-1, 1)
      const Mat<2> R = plane_stretch(-1.0, 1.0);
      const StateResult<2> m = an.analyse(R * U * R);
      CHECK(m.verdict == a.verdict);
      CHECK(m.growth_rate == Approx(a.growth_rate).epsilon(1e-6).margin(1e-6));
    }
  }
  for (double theta : {0.3, 0.8, 1.4}) {
    const StateResult<2> a = exact_state<2>(mat, 1000.0, plane_stretch(2.2, 1.3));
    const StateResult<2> b = exact_state<2>(mat, 1000.0, plane_state(2.2, 1.3, 0.0, theta));
    CHECK(a.verdict == b.verdict);
    CHECK(b.min_normalised == Approx(a.min_normalised).epsilon(1e-3));
  }
  // a quarter turn of the stretch axes on the square lattice swaps the stretches
  const StateAnalyser<2> lag(Combination{KernelFrame::lagrangian, GradientKind::shepard,
                                         Integration::stress_points, Arrangement::centre,
                                         WeightKind::quartic, 2.0}
                                 .spec(),
                             mat);
  const StateResult<2> q = lag.analyse(plane_state(1.5, 1.8, 0.0, M_PI / 2));
  const StateResult<2> s = lag.analyse(plane_stretch(1.8, 1.5));
  CHECK(q.verdict == s.verdict);
  CHECK(q.growth_rate == Approx(s.growth_rate).epsilon(1e-6));
}

TEST_CASE("a map over (lambda1, gamma) evaluates plane_state at each node") {
  MapRequest r;
  r.axes = MapAxes::stretch_shear;
  r.lambda1 = {0.8, 1.2, 3};
  r.lambda2 = {-0.2, 0.2, 3};
  r.fixed_lambda2 = 0.9;
  r.rotation = 0.25;
  r.locate_boundary = false;
  r.threads = 1;
  std::vector<Mat<2>> seen;
  compute_map(r, [&](const Mat<2>& F) {
    seen.push_back(F);
    return StateResult<2>{};
  });
  REQUIRE(seen.size() == 9);
  for (int i2 = 0; i2 < 3; ++i2)
    for (int i1 = 0; i1 < 3; ++i1) {
      const Mat<2> expected = plane_state(r.lambda1.value(i1), 0.9, r.lambda2.value(i2), 0.25);
      bool found = false;
      for (const Mat<2>& F : seen)
        found = found || (F - expected).norm() < 1e-15;
      CHECK(found);
      // R U R^T keeps det U = lambda1 lambda2
      CHECK(expected.determinant() == Approx(0.9 * r.lambda1.value(i1)));
    }
  CHECK(r.axis_name(1) == "gamma");
  r.lambda2 = {-0.2, 0.2, 3};
  CHECK_NOTHROW(r.validate()); // negative shears are allowed, negative stretches are not
  r.lambda1 = {-0.2, 0.2, 3};
  CHECK_THROWS_AS(r.validate(), InvalidInput);
}

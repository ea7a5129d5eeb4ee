// The dispersion module: exact linearisation of the force routine (against finite differences on a
// periodic patch), long-wave limit, Hermitian symmetry, the Lagrangian closed form against the
// general path, 1D closed forms, Swegle's sign rule, rank deficiency, and eigenvalue fast paths vs
// LAPACK.
#include "mfstab/eigenvalues.hpp"
#include "mfstab/stability.hpp"
#include "mfstab/stability_map.hpp"
#include "mfstab/swegle.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace mfstab;

namespace {

DiscretisationSpec spec2(KernelFrame frame, Integration integ,
                         Arrangement arr = Arrangement::centre) {
  DiscretisationSpec s;
  s.dim = 2;
  s.kernel.frame = frame;
  s.integration = integ;
  s.arrangement = arr;
  return s;
}

// Minimal-image offset of particle J from particle 0 on a periodic patch.
Vec<2> offset_from_0(const ParticleModel<2>& m, int J) {
  Vec<2> d = m.X[J] - m.X[0];
  for (int a = 0; a < 2; ++a)
    d(a) -= m.box.cell(a, a) * std::round(d(a) / m.box.cell(a, a));
  return d;
}

} // namespace

TEST_CASE(
    "K_0J equals a finite-difference Jacobian of the force routine, both kernels and quadratures") {
  const Material mat = PaperHyperelastic{};
  for (KernelFrame frame : {KernelFrame::lagrangian, KernelFrame::eulerian})
    for (Integration integ : {Integration::nodal, Integration::stress_points})
      for (Arrangement arr : {Arrangement::centre, Arrangement::triangles}) {
        const DiscretisationSpec s = spec2(frame, integ, arr);
        const Mat<2> F = plane_stretch(1.15, 0.9);
        const std::vector<StiffnessBlock<2>> blocks = stiffness_blocks<2>(s, mat, F);
        const InternalForce<2> force(periodic_patch<2>(s, patch_cells_needed<2>(s, F)), s.kernel,
                                     mat);
        const Configuration<2> c = homogeneous_configuration(force.model(), F);
        double worst = 0, scale = 0;
        int matched = 0;
        for (std::size_t J = 0; J < force.model().X.size(); ++J) {
          const Vec<2> d = offset_from_0(force.model(), int(J));
          if (d.norm() > 3.2 * s.kernel.support_ratio * s.spacing) continue;
          Mat<2> fd;
          const double e = 1e-7 * s.spacing;
          for (int b = 0; b < 2; ++b) {
            Configuration<2> cp = c, cm = c;
            cp.x[J](b) += e;
            cm.x[J](b) -= e;
            fd.col(b) = (force.assemble(cp)[0] - force.assemble(cm)[0]) / (2 * e);
          }
          Mat<2> ad = Mat<2>::Zero();
          for (const auto& bl : blocks)
            if ((bl.offset - d).norm() < 1e-12 * s.spacing) ad = bl.K, ++matched;
          worst = std::max(worst, (ad - fd).cwiseAbs().maxCoeff());
          scale = std::max(scale, fd.cwiseAbs().maxCoeff());
        }
        INFO(to_string(frame) << ", " << to_string(integ) << ", " << to_string(arr)
                              << ": max |K_AD - K_FD| = " << worst << " of max |K| = " << scale
                              << ", blocks " << blocks.size());
        CHECK(matched == int(blocks.size()));
        CHECK(worst < 1e-6 * scale);
      }
}

TEST_CASE("the homogeneous base state is in equilibrium") {
  const Material mat = PaperHyperelastic{};
  for (KernelFrame frame : {KernelFrame::lagrangian, KernelFrame::eulerian})
    for (Arrangement arr : {Arrangement::centre, Arrangement::triangles}) {
      const DiscretisationSpec s = spec2(frame, Integration::stress_points, arr);
      const Mat<2> F = plane_stretch(1.3, 0.85);
      const double P = first_piola(mat, embed_in_3d<2, double>(F)).norm();
      CHECK(base_state_residual<2>(s, mat, F).norm() < 1e-9 * P * s.spacing);
    }
}

TEST_CASE("long-wave limit: D(k)/|k|^2 tends to V0 Q(N) for both kernels") {
  const Material mat = PaperHyperelastic{};
  for (KernelFrame frame : {KernelFrame::lagrangian, KernelFrame::eulerian})
    for (Arrangement arr : {Arrangement::centre, Arrangement::triangles}) {
      const DiscretisationSpec s = spec2(frame, Integration::stress_points, arr);
      const Mat<2> F = plane_stretch(1.1, 0.95);
      const auto blocks = stiffness_blocks<2>(s, mat, F);
      const Tensor4<3> A = tangent_moduli(mat, embed_in_3d<2, double>(F), 2);
      const double V0 = s.spacing * s.spacing;
      for (double theta : {0.0, 0.4, 1.1, 2.0}) {
        const Vec<2> N(std::cos(theta), std::sin(theta));
        const Mat<2> Q = acoustic_tensor<2>(A, N);
        double prev = 1e300;
        for (double kh : {0.1, 0.01}) {
          const Vec<2> k = N * kh / s.spacing;
          const ComplexMat<2> D = dispersion_matrix<2>(blocks, k) / (k.squaredNorm() * V0);
          const double err = (D.real() - Q).norm() / Q.norm();
          INFO(to_string(frame) << ", " << to_string(arr) << ", theta " << theta << ", kh " << kh
                                << ": relative error " << err);
          CHECK(err < 2.0 * kh * kh + 1e-6); // second-order consistency
          CHECK(err < prev);
          prev = err;
        }
      }
    }
}

TEST_CASE(
    "D(k) is Hermitian for the Lagrangian kernel and the closed form equals the general path") {
  const Material mat = NeoHookean{1e6, 3e6};
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (Integration integ : {Integration::nodal, Integration::stress_points})
    for (Arrangement arr : {Arrangement::centre, Arrangement::triangles}) {
      const DiscretisationSpec s = spec2(KernelFrame::lagrangian, integ, arr);
      const LagrangianSymbol<2> symbol(s);
      const Mat<2> F = plane_stretch(1.4, 0.8);
      const auto blocks = stiffness_blocks<2>(s, mat, F);
      const std::vector<Tensor4<3>> A = symbol.tangents(mat, F);
      for (int t = 0; t < 10; ++t) {
        const Vec<2> k = Vec<2>(u(rng), u(rng)) * M_PI / s.spacing;
        const ComplexMat<2> D = dispersion_matrix<2>(blocks, k);
        CHECK((D - D.adjoint()).norm() < 1e-9 * D.norm());
        CHECK((symbol.matrix(A, k) - D).norm() < 1e-9 * D.norm());
      }
    }
}

TEST_CASE("at F = I the Eulerian and Lagrangian kernels have the same D(k)") {
  // Stress-free: the kernel's motion contributes nothing to first order.
  const Material mat = PaperHyperelastic{};
  const auto lag = stiffness_blocks<2>(spec2(KernelFrame::lagrangian, Integration::stress_points),
                                       mat, Mat<2>::Identity());
  const auto eul = stiffness_blocks<2>(spec2(KernelFrame::eulerian, Integration::stress_points),
                                       mat, Mat<2>::Identity());
  for (const Vec<2>& k : {Vec<2>(700.0, 1300.0), Vec<2>(3141.59, 0.0), Vec<2>(-2000.0, 2500.0)}) {
    const ComplexMat<2> a = dispersion_matrix<2>(lag, k), b = dispersion_matrix<2>(eul, k);
    CHECK((a - b).norm() < 1e-9 * a.norm());
  }
}

TEST_CASE(
    "Lagrangian stress-point domain equals the exact material domain, near the boundary too") {
  // States on a grid and on both sides of the exact boundary along rays from (1, 1).
  const Material mat = PaperHyperelastic{};
  for (Arrangement arr : {Arrangement::centre, Arrangement::triangles}) {
    const StateAnalyser<2> an(spec2(KernelFrame::lagrangian, Integration::stress_points, arr), mat);
    int compared = 0;
    for (double l1 = 0.6; l1 <= 3.01; l1 += 0.3)
      for (double l2 = 0.6; l2 <= 3.01; l2 += 0.3) {
        const bool method = in_stable_domain(an.analyse(plane_stretch(l1, l2)).verdict);
        const bool exact =
            in_stable_domain(exact_state<2>(mat, 1000.0, plane_stretch(l1, l2)).verdict);
        INFO(to_string(arr) << " (" << l1 << ", " << l2 << ")");
        CHECK(method == exact);
        ++compared;
      }
    for (double angle : {0.2, 0.785, 1.3}) {
      // bisect the exact boundary along the ray, then test 0.2 % either side
      double lo = 1.0, hi = 3.5;
      auto at = [&](double t) {
        return plane_stretch(1 + (t - 1) * std::cos(angle), 1 + (t - 1) * std::sin(angle));
      };
      for (int it = 0; it < 50; ++it) {
        const double m = 0.5 * (lo + hi);
        (in_stable_domain(exact_state<2>(mat, 1000.0, at(m)).verdict) ? lo : hi) = m;
      }
      INFO(to_string(arr) << " ray " << angle << " boundary at t = " << lo);
      CHECK(in_stable_domain(an.analyse(at(lo * 0.998)).verdict));
      CHECK_FALSE(in_stable_domain(an.analyse(at(hi * 1.002)).verdict));
    }
    CHECK(compared == 81);
  }
}

TEST_CASE("1D nodal integration with nearest neighbours: D(k) = A sin^2(kh)/h, zero at kh = pi") {
  DiscretisationSpec s;
  s.dim = 1;
  s.integration = Integration::nodal;
  s.kernel.support_ratio = 1.5; // only the nearest neighbours
  const Material mat = NeoHookean{1e6, 2e6};
  const double lam = 1.2;
  const Mat<1> F = Mat<1>::Constant(lam);
  const auto blocks = stiffness_blocks<1>(s, mat, F);
  const double A = tangent_moduli(mat, embed_in_3d<1, double>(F), 1)(0, 0);
  for (double kh : {0.3, 1.0, 2.0, 2.9, M_PI}) {
    const Vec<1> k(kh / s.spacing);
    const double D = dispersion_matrix<1>(blocks, k)(0, 0).real();
    // the corrected gradient at a particle is (w_+1 - w_-1) / (2h): symbol i sin(kh)/h, V0 = h
    CHECK(D == Approx(A * std::sin(kh) * std::sin(kh) / s.spacing).margin(1e-9 * A / s.spacing));
  }
  const StateResult<1> r = StateAnalyser<1>(s, mat).analyse(F);
  CHECK(r.verdict == Verdict::neutral); // the zero-energy mode at kh = pi
  CHECK(r.k_critical(0) * s.spacing == Approx(M_PI));
  s.integration = Integration::stress_points; // midpoint stress points remove it
  CHECK(StateAnalyser<1>(s, mat).analyse(F).verdict == Verdict::stable);
}

TEST_CASE("rank deficiency: nodal integration on the square lattice has zero-energy modes") {
  const Material mat = PaperHyperelastic{};
  const StateAnalyser<2> nodal(spec2(KernelFrame::lagrangian, Integration::nodal), mat);
  const StateResult<2> r = nodal.analyse(plane_stretch(1.1, 0.9));
  CHECK(r.verdict == Verdict::neutral);
  CHECK(std::abs(r.min_normalised) < 1e-12);
  // the finite-element-mapped stress points of the triangulated lattice leave none
  const StateAnalyser<2> tri(
      spec2(KernelFrame::lagrangian, Integration::stress_points, Arrangement::triangles), mat);
  const StateResult<2> t = tri.analyse(plane_stretch(1.1, 0.9));
  INFO("triangles: min Re(mu)/s = " << t.min_normalised);
  CHECK(t.verdict == Verdict::stable);
}

TEST_CASE("Swegle's sign rule for uncorrected 1D SPH with nearest-neighbour support") {
  // Eulerian kernel, plain Shepard gradients, nodal integration, support 1.5 h: unstable exactly
  // where W''(r) sigma > 0 at the neighbour distance r = lambda h (tension on the convex part of
  // W).
  DiscretisationSpec s;
  s.dim = 1;
  s.integration = Integration::nodal;
  s.kernel.frame = KernelFrame::eulerian;
  s.kernel.gradient = GradientKind::shepard;
  s.kernel.support_ratio = 1.5;
  const Material mat = NeoHookean{1e6, 0.5e6};
  const StateAnalyser<1> an(s, mat);
  for (double lam : {0.8, 0.9, 0.95, 1.05, 1.1, 1.2, 1.3}) {
    const Mat3 F3 = embed_in_3d<1, double>(Mat<1>::Constant(lam));
    const double sigma = first_piola(mat, F3)(0, 0) * lam / F3.determinant();
    const SweglePrediction p =
        swegle_prediction(s.kernel.weight, lam, s.spacing, 1.5 * s.spacing, sigma);
    const StateResult<1> r = an.analyse(Mat<1>::Constant(lam));
    INFO("lambda " << lam << ": sigma " << sigma << ", W'' " << p.curvature << ", verdict "
                   << to_string(r.verdict));
    CHECK((r.verdict == Verdict::unstable) == p.destabilising);
  }
}

TEST_CASE("closed-form eigenvalues equal LAPACK's, Hermitian and general") {
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  for (int t = 0; t < 50; ++t) {
    ComplexMat<2> D;
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j)
        D(i, j) = {g(rng), g(rng)};
    const ComplexMat<2> H = D + D.adjoint();
    auto mh = small_eigenvalues<2>(H, true);
    auto lh = lapack_eigenvalues(H, true);
    CHECK(mh[0].real() == Approx(lh[0].real()).margin(1e-12));
    CHECK(mh[1].real() == Approx(lh[1].real()).margin(1e-12));
    auto mg = small_eigenvalues<2>(D, false);
    auto lg = lapack_eigenvalues(D, false);
    std::sort(lg.begin(), lg.end(), [](auto a, auto b) { return a.real() < b.real(); });
    CHECK(std::abs(mg[0] - lg[0]) < 1e-12 * (1 + std::abs(lg[0])));
    CHECK(std::abs(mg[1] - lg[1]) < 1e-12 * (1 + std::abs(lg[1])));
    const auto v = small_eigenvector<2>(D, mg[0]);
    CHECK((D * v - mg[0] * v).norm() < 1e-10 * D.norm());
  }
}

TEST_CASE("fast and general paths give the same verdicts and growth rates") {
  const Material mat = PaperHyperelastic{};
  StabilityOptions general;
  general.fast_path = false;
  const DiscretisationSpec s =
      spec2(KernelFrame::lagrangian, Integration::stress_points, Arrangement::triangles);
  const StateAnalyser<2> fast(s, mat), slow(s, mat, general);
  for (const Mat<2>& F :
       {plane_stretch(1.0, 1.0), plane_stretch(2.2, 1.6), plane_stretch(0.7, 1.3)}) {
    const StateResult<2> a = fast.analyse(F), b = slow.analyse(F);
    CHECK(a.verdict == b.verdict);
    CHECK(a.growth_rate == Approx(b.growth_rate).epsilon(1e-6).margin(1e-6));
    CHECK(a.min_normalised == Approx(b.min_normalised).epsilon(1e-6).margin(1e-9));
  }
}

TEST_CASE("the Eulerian kernel with a fixed support degenerates when stretched past its support") {
  const StateAnalyser<2> an(spec2(KernelFrame::eulerian, Integration::stress_points),
                            PaperHyperelastic{});
  const StateResult<2> r = an.analyse(plane_stretch(2.1, 1.0));
  CHECK(r.verdict == Verdict::degenerate);
  CHECK_THAT(r.reason, Catch::Contains("singular moment matrix"));
}

TEST_CASE("the quarter zone of a mirror-symmetric state gives the verdicts of the half zone") {
  const Material mat = PaperHyperelastic{};
  StabilityOptions half;
  half.use_symmetry = false;
  for (KernelFrame frame : {KernelFrame::lagrangian, KernelFrame::eulerian}) {
    const DiscretisationSpec s = spec2(frame, Integration::stress_points);
    const StateAnalyser<2> quarter_an(s, mat), half_an(s, mat, half);
    for (const Mat<2>& F :
         {plane_stretch(1.0, 1.0), plane_stretch(2.2, 1.4), plane_stretch(0.8, 0.8),
          plane_stretch(1.1, 1.0), plane_stretch(0.9, 1.2)}) {
      const StateResult<2> a = quarter_an.analyse(F), b = half_an.analyse(F);
      INFO(to_string(frame) << " (" << F(0, 0) << ", " << F(1, 1) << "): " << to_string(a.verdict)
                            << " vs " << to_string(b.verdict));
      CHECK(a.verdict == b.verdict);
      if (a.verdict == Verdict::degenerate) continue;
      CHECK(a.growth_rate == Approx(b.growth_rate).epsilon(1e-6).margin(1e-9));
      CHECK(a.min_normalised == Approx(b.min_normalised).epsilon(1e-6).margin(1e-9));
    }
  }
}

TEST_CASE("stability maps are identical for any thread count") {
  const StateAnalyser<2> an(spec2(KernelFrame::eulerian, Integration::stress_points),
                            PaperHyperelastic{});
  MapRequest r;
  r.lambda1 = {0.7, 1.3, 7};
  r.lambda2 = {0.7, 1.3, 7};
  r.boundary_tolerance = 1e-2;
  auto run_with = [&](int threads) {
    r.threads = threads;
    return compute_map(r, [&](const Mat<2>& F) { return an.analyse(F); });
  };
  const StabilityMap a = run_with(1), b = run_with(2);
  REQUIRE(a.states.size() == b.states.size());
  for (std::size_t i = 0; i < a.states.size(); ++i) {
    CHECK(a.states[i].verdict == b.states[i].verdict);
    CHECK(a.states[i].growth_rate == b.states[i].growth_rate); // bitwise
    CHECK(a.states[i].min_normalised == b.states[i].min_normalised);
  }
  REQUIRE(a.boundary.size() == b.boundary.size());
  for (std::size_t i = 0; i < a.boundary.size(); ++i)
    CHECK((a.boundary[i].a - b.boundary[i].a).norm() == 0.0);
}

TEST_CASE("boundary distance of a circle against a shifted circle") {
  auto circle = [](double cx, double r, int n) {
    std::vector<BoundarySegment> s;
    for (int i = 0; i < n; ++i) {
      const double a = 2 * M_PI * i / n, b = 2 * M_PI * (i + 1) / n;
      s.push_back({Vec<2>(cx + r * std::cos(a), r * std::sin(a)),
                   Vec<2>(cx + r * std::cos(b), r * std::sin(b))});
    }
    return s;
  };
  // concentric circles of radii 1 and 1.1: every point is 0.1 from the other curve
  const auto [mean, worst] = boundary_distance(circle(0, 1.0, 400), circle(0, 1.1, 400));
  CHECK(mean == Approx(0.1).epsilon(1e-3));
  CHECK(worst == Approx(0.1).epsilon(1e-3));
  CHECK(boundary_distance(circle(0, 1.0, 50), circle(0, 1.0, 50)).first ==
        Approx(0.0).margin(1e-14));
  CHECK(std::isinf(boundary_distance({}, circle(0, 1.0, 5)).first));
}

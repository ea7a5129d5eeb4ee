// The non-affine stabilisation (src/mfstab/stabilisation.hpp): zero on every affine field however
// large F and whatever the rotation, objective, its force the gradient of its energy, its tangent
// (closed form) equal to the AD tangent of the force routine, its plane-wave symbol equal to the
// assembled stiffness of a periodic patch (and the Lagrangian closed form with it equal to the
// general path), O(k^4) at long waves, and a short dynamics run conserving energy.
#include "mfstab/dispersion.hpp"
#include "mfstab/finite_element_mapping.hpp"
#include "mfstab/leapfrog.hpp"
#include "mfstab/particle_system.hpp"
#include "mfstab/sparse_tangent.hpp"

#include "test_helpers.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace mfstab;

namespace {

// A free 3 x 3 x 3 tetrahedral block (Kuhn), interior nodes jittered by up to 0.2 h; stress points
// by the finite-element mapping, h = 1 mm.
ParticleModel<3> jittered_block(unsigned seed) {
  const double h = 1e-3;
  SimplexMesh<3> mesh = make_tetrahedral_lattice_mesh(3, 3, 3, h, false);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.2 * h, 0.2 * h);
  for (Vec3& x : mesh.nodes) {
    bool boundary = false;
    for (int a = 0; a < 3; ++a)
      boundary = boundary || x(a) < 1e-12 || x(a) > 3 * h - 1e-12;
    if (!boundary) x += Vec3(u(rng), u(rng), u(rng));
  }
  return model_from_mesh<3>(mesh, Integration::stress_points, h);
}

KernelSettings stabilised(double alpha) {
  KernelSettings k;
  k.stabilisation = alpha;
  return k;
}

Configuration<3> jittered(const ParticleModel<3>& m, const Mat3& F, double amplitude,
                          unsigned seed) {
  Configuration<3> c;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  for (const Vec3& X : m.X)
    c.x.push_back(F * X + Vec3(u(rng), u(rng), u(rng)));
  return c;
}

double largest(const std::vector<Vec3>& f) {
  double n = 0.0;
  for (const Vec3& v : f)
    n = std::max(n, v.norm());
  return n;
}

Mat3 rotation(double a, double b, double c) {
  return (Eigen::AngleAxisd(a, Vec3::UnitZ()) * Eigen::AngleAxisd(b, Vec3::UnitY()) *
          Eigen::AngleAxisd(c, Vec3::UnitX()))
      .toRotationMatrix();
}

} // namespace

TEST_CASE("stabilisation: zero on affine fields with large F and rotation, and objective",
          "[stabilisation]") {
  const ParticleModel<3> m = jittered_block(1);
  const InternalForce<3> force(m, stabilised(0.1), NeoHookean{1e9, 2e9});
  const double h = m.spacing;
  // a scale: the same term for a non-affine field of amplitude 0.1 h
  const Configuration<3> wobble = jittered(m, Mat3::Identity(), 0.1 * h, 7);
  const double W_ref = force.stabilisation_energy(wobble);
  const double f_ref = largest(force.stabilisation_force(wobble));
  REQUIRE(W_ref > 0.0);
  Mat3 F;
  F << 2.1, 0.8, -0.3, 0.1, 0.6, 0.5, -0.4, 0.2, 1.4; // far from I
  const Mat3 R = rotation(0.7, -1.1, 2.3);
  Configuration<3> affine;
  for (const Vec3& X : m.X)
    affine.x.push_back(R * F * X + Vec3(0.03, -0.2, 1.5));
  const double W = force.stabilisation_energy(affine);
  const double f = largest(force.stabilisation_force(affine));
  INFO("affine: W = " << W << " J, |f| = " << f << " N; non-affine 0.1 h: W = " << W_ref
                      << " J, |f| = " << f_ref << " N");
  CHECK(std::abs(W) < 1e-20 * W_ref); // round-off of positions of size 3 h
  CHECK(f < 1e-10 * f_ref);

  // objectivity: W(R x + t) = W(x), f(R x + t) = R f(x), at a non-affine state far from I
  const Configuration<3> x = jittered(m, F, 0.2 * h, 11);
  Configuration<3> y;
  for (const Vec3& v : x.x)
    y.x.push_back(R * v + Vec3(-0.4, 0.1, 0.02));
  const std::vector<Vec3> fx = force.stabilisation_force(x), fy = force.stabilisation_force(y);
  CHECK(force.stabilisation_energy(y) == Approx(force.stabilisation_energy(x)).epsilon(1e-10));
  double worst = 0.0;
  for (std::size_t I = 0; I < fx.size(); ++I)
    worst = std::max(worst, (fy[I] - R * fx[I]).norm());
  CHECK(worst < 1e-9 * largest(fx));
  // off: nothing at all
  const InternalForce<3> plain(m, KernelSettings{}, NeoHookean{1e9, 2e9});
  CHECK(plain.stabilisation_energy(x) == 0.0);
  CHECK(largest(plain.stabilisation_force(x)) == 0.0);
}

TEST_CASE("stabilisation: its force is the gradient of its energy and part of f_int",
          "[stabilisation]") {
  const ParticleModel<3> m = jittered_block(2);
  const Material mat = NeoHookean{1e9, 2e9};
  const InternalForce<3> force(m, stabilised(0.05), mat), plain(m, KernelSettings{}, mat);
  Mat3 F;
  F << 1.2, 0.1, 0.0, -0.1, 0.9, 0.2, 0.05, 0.0, 1.1;
  const Configuration<3> c = jittered(m, F, 0.15 * m.spacing, 5);
  const std::vector<Vec3> f = force.stabilisation_force(c);
  // W_s is quadratic: the central difference is exact up to round-off
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double eps = 1e-3 * m.spacing;
  for (int t = 0; t < 5; ++t) {
    std::vector<Vec3> dir;
    double fd = 0.0;
    for (std::size_t I = 0; I < m.X.size(); ++I) {
      dir.emplace_back(u(rng), u(rng), u(rng));
      fd += f[I].dot(dir.back());
    }
    Configuration<3> plus = c, minus = c;
    for (std::size_t I = 0; I < m.X.size(); ++I)
      plus.x[I] += eps * dir[I], minus.x[I] -= eps * dir[I];
    const double dW =
        (force.stabilisation_energy(plus) - force.stabilisation_energy(minus)) / (2 * eps);
    INFO("direction " << t << ": dW/ds = " << dW << ", f . d = " << fd);
    CHECK(dW == Approx(fd).epsilon(1e-7));
  }
  // f_int = the material's part + the stabilisation's
  const std::vector<Vec3> total = force.assemble(c), material_part = plain.assemble(c);
  double worst = 0.0;
  for (std::size_t I = 0; I < f.size(); ++I)
    worst = std::max(worst, (total[I] - material_part[I] - f[I]).norm());
  CHECK(worst < 1e-9 * largest(material_part));
  CHECK(largest(f) > 1e-3 * largest(material_part)); // and it is not negligible here
  // the assembled K_s's rows split over threads: the same bits
  std::vector<Vec3> two;
  AssemblyWorkspace<3> ws;
  force.assemble(c, two, nullptr, nullptr, &ws, 2);
  bool same = true;
  for (std::size_t I = 0; I < f.size(); ++I)
    same = same && two[I] == total[I];
  CHECK(same);
}

TEST_CASE("stabilisation: the closed-form tangent equals the AD tangent, and is K_s u = f_s",
          "[stabilisation]") {
  const ParticleModel<3> m = jittered_block(3);
  const Material mat = NeoHookean{1e9, 2e9};
  const InternalForce<3> force(m, stabilised(0.2), mat), plain(m, KernelSettings{}, mat);
  Mat3 F;
  F << 1.1, 0.2, 0.0, 0.0, 0.95, 0.1, 0.1, 0.0, 1.05;
  const Configuration<3> c = jittered(m, F, 0.1 * m.spacing, 3);
  const Eigen::SparseMatrix<double> K_ad = assemble_tangent<3>(force, c);
  const Eigen::SparseMatrix<double> K_cf = assemble_lagrangian_tangent<3>(force, c);
  CHECK((K_ad - K_cf).norm() < 1e-10 * K_ad.norm());
  // K_s = K - K_material is constant: the same at another state, and f_s(x) = K_s (x - X)
  const Eigen::SparseMatrix<double> Ks = K_ad - assemble_tangent<3>(plain, c);
  const Configuration<3> c2 = jittered(m, Mat3::Identity(), 0.3 * m.spacing, 8);
  const Eigen::SparseMatrix<double> Ks2 =
      assemble_lagrangian_tangent<3>(force, c2) - assemble_lagrangian_tangent<3>(plain, c2);
  CHECK((Ks - Ks2).norm() < 1e-9 * Ks.norm());
  Eigen::VectorXd u(3 * m.X.size()), fs(3 * m.X.size());
  const std::vector<Vec3> f = force.stabilisation_force(c);
  for (std::size_t I = 0; I < m.X.size(); ++I)
    u.segment<3>(3 * I) = c.x[I] - m.X[I], fs.segment<3>(3 * I) = f[I];
  CHECK((Ks * u - fs).norm() < 1e-9 * fs.norm());
  // symmetric positive semi-definite: an energy
  CHECK((Ks - Eigen::SparseMatrix<double>(Ks.transpose())).norm() < 1e-12 * Ks.norm());
}

TEST_CASE("stabilisation: the plane-wave symbol equals the periodic patch's assembled stiffness",
          "[stabilisation]") {
  const Material mat = NeoHookean{1e6, 3e6};
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (Arrangement arr : {Arrangement::centre, Arrangement::tetrahedra}) {
    DiscretisationSpec s;
    s.dim = 3;
    s.arrangement = arr;
    s.kernel.support_ratio = 1.6;
    DiscretisationSpec on = s;
    on.kernel.stabilisation = 0.3;
    INFO(to_string(arr));
    CHECK_THROWS_WITH(LagrangianSymbol<3>(on), Catch::Contains("needs the material"));
    const LagrangianSymbol<3> symbol(on, mat);
    Mat3 F;
    F << 1.12, 0.15, -0.05, 0.02, 0.93, 0.1, 0.04, -0.08, 1.05;
    // the general path: AD of the force routine on the periodic patch, with and without
    const auto with = stiffness_blocks<3>(on, mat, F), without = stiffness_blocks<3>(s, mat, F);
    const auto A = symbol.tangents(mat, F);
    double worst_symbol = 0.0, worst_total = 0.0, sigma_max = 0.0;
    for (int t = 0; t < 6; ++t) {
      const Vec3 k = Vec3(u(rng), u(rng), u(rng)) * M_PI / s.spacing;
      const ComplexMat<3> D_on = dispersion_matrix<3>(with, k);
      const ComplexMat<3> Ds = D_on - dispersion_matrix<3>(without, k);
      const double sigma = symbol.stabilisation(k);
      sigma_max = std::max(sigma_max, sigma);
      worst_symbol = std::max(worst_symbol, (Ds - ComplexMat<3>::Identity() * sigma).norm() /
                                                std::max(sigma, 1e-300));
      worst_total = std::max(worst_total, (symbol.matrix(A, k) - D_on).norm() / D_on.norm());
    }
    INFO("largest sigma(k) " << sigma_max << " Pa m; |D_s - sigma I| / sigma " << worst_symbol
                             << ", |D_closed - D_AD| / |D| " << worst_total);
    CHECK(sigma_max > 0.0);
    CHECK(worst_symbol < 1e-8);
    CHECK(worst_total < 1e-9);
    // long waves: the residual of e^{i k.X} is O((k h)^2), so sigma(k) = O(k^4)
    const Vec3 k0 = Vec3(0.3, -0.2, 0.5) * 1e-2 / s.spacing;
    CHECK(symbol.stabilisation(k0) / symbol.stabilisation(0.5 * k0) == Approx(16.0).epsilon(1e-3));
    // without it the symbol adds nothing (no extra moment entry)
    CHECK(LagrangianSymbol<3>(s).moments(k0).size() == symbol.moments(k0).size() - 1);
  }
}

TEST_CASE("stabilisation: a short elastic dynamics run conserves energy", "[stabilisation]") {
  const ParticleModel<3> m = jittered_block(6);
  const double rho = 1000.0, mu = 1e6, lambda = 2e6;
  ParticleSystem<3> sys(InternalForce<3>(m, stabilised(0.5), NeoHookean{mu, lambda}), rho,
                        Mat3::Identity());
  LeapfrogState s;
  s.x = sys.homogeneous_positions();
  s.v = Eigen::VectorXd::Zero(s.x.size());
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (Eigen::Index i = 0; i < s.v.size(); ++i)
    s.v(i) = u(rng); // m/s: a non-affine jumble
  const double c = std::sqrt((lambda + 2 * mu) / rho), dt = 0.1 * m.spacing / c;
  Leapfrog lf(dt);
  lf.start(sys, s);
  auto energy = [&] { return 0.5 * s.v.cwiseProduct(sys.mass()).dot(s.v) + sys.stored_energy(); };
  const double E0 = energy();
  double worst = 0.0, stab = 0.0;
  for (int step = 0; step < 1500; ++step) {
    lf.advance(sys, s);
    sys.accept_step();
    worst = std::max(worst, std::abs(energy() - E0) / E0);
    stab = std::max(stab, sys.stabilisation_energy());
  }
  INFO("energy error " << worst << ", largest stabilisation energy " << stab / E0 << " of E0");
  CHECK(stab > 1e-3 * E0); // the term takes part
  CHECK(worst < 1e-3);
}

TEST_CASE("stabilisation: bad values are refused by name", "[stabilisation]") {
  KernelSettings k;
  k.stabilisation = -0.1;
  CHECK_THROWS_WITH(k.validate(), Catch::Contains("stabilisation alpha = -0.1"));
  k.stabilisation = 11.0;
  CHECK_THROWS_WITH(k.validate(), Catch::Contains("[0, 10]"));
  k.stabilisation = std::nan("");
  CHECK_THROWS_AS(k.validate(), InvalidInput);
  k.stabilisation = 0.1;
  k.frame = KernelFrame::eulerian;
  CHECK_THROWS_WITH(k.validate(), Catch::Contains("Lagrangian kernel with corrected gradients"));
  k.frame = KernelFrame::lagrangian;
  k.gradient = GradientKind::shepard;
  CHECK_THROWS_WITH(k.validate(), Catch::Contains("shepard"));
  k.gradient = GradientKind::corrected;
  CHECK_NOTHROW(k.validate());
}

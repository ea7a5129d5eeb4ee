// Patch tests of the internal force: a linear displacement field gives the exact F at every
// quadrature point, and a uniform stress gives zero net force on interior particles, for both
// kernels and both quadratures, on regular and irregular particle sets.
#include "mfstab/internal_force.hpp"
#include "test_helpers.hpp"

#include <catch2/catch.hpp>

using namespace mfstab;

namespace {

Mat<2> affine_map() {
  Mat<2> F;
  F << 1.12, 0.07, -0.05, 0.93;
  return F;
}

// A free block and a linear field x = F X + c.
template <class Model>
Configuration<2> affine_configuration(const Model& m, const Mat<2>& F) {
  Configuration<2> c;
  for (const Vec<2>& X : m.X)
    c.x.push_back(F * X + Vec<2>(3e-4, -2e-4));
  return c;
}

bool interior(const Vec<2>& X, double lo, double hi, double margin) {
  return X(0) > lo + margin && X(0) < hi - margin && X(1) > lo + margin && X(1) < hi - margin;
}

} // namespace

TEST_CASE("patch test: linear displacements give the exact F at every quadrature point") {
  const double h = 1e-3;
  const Mat<2> F = affine_map();
  for (KernelFrame frame : {KernelFrame::lagrangian, KernelFrame::eulerian})
    for (Integration integ : {Integration::nodal, Integration::stress_points}) {
      std::vector<ParticleModel<2>> models = {
          make_lattice(Arrangement::centre, 8, 8, h, integ, false),
          make_lattice(Arrangement::triangles, 8, 8, h, integ, false),
          model_from_mesh(test::perturbed_mesh(8, h, 0.2, 3), integ, h)};
      for (const ParticleModel<2>& m : models) {
        KernelSettings ks;
        ks.frame = frame;
        const InternalForce<2> force(m, ks, PaperHyperelastic{});
        const Configuration<2> c = affine_configuration(m, F);
        std::optional<NeighbourSearch<2>> search;
        if (frame == KernelFrame::eulerian) search.emplace(force.current_search(c));
        auto pos = [&](int J) -> const Vec<2>& { return c.x[J]; };
        double worst = 0;
        for (std::size_t q = 0; q < m.quadrature.size(); ++q) {
          const auto qc = force.contribution<double>(q, pos, c, search ? &*search : nullptr);
          worst = std::max(worst, (qc.F - F).norm());
        }
        INFO(to_string(frame) << ", " << to_string(integ) << ": max |F_q - F| = " << worst);
        CHECK(worst < 1e-10);
      }
    }
}

TEST_CASE("3D patch test: exact F from a linear field and zero interior force, both kernels") {
  Mat<3> F;
  F << 1.1, 0.05, 0.0, -0.03, 0.95, 0.02, 0.01, 0.0, 1.04;
  for (KernelFrame frame : {KernelFrame::lagrangian, KernelFrame::eulerian}) {
    const ParticleModel<3> m =
        make_cubic_lattice(10, 10, 10, 1e-3, Integration::stress_points, false);
    KernelSettings ks;
    ks.frame = frame;
    const InternalForce<3> force(m, ks, NeoHookean{1e6, 2e6});
    Configuration<3> c;
    for (const Vec<3>& X : m.X)
      c.x.push_back(F * X);
    std::vector<Vec<3>> f;
    std::vector<Mat<3>> Fq;
    force.assemble(c, f, &Fq);
    double worst = 0, interior = 0;
    int n_interior = 0;
    for (const Mat<3>& G : Fq)
      worst = std::max(worst, (G - F).norm());
    for (std::size_t I = 0; I < m.X.size(); ++I) // two supports (4 h) from every face
      if ((m.X[I].array() > 4.01e-3).all() && (m.X[I].array() < 5.99e-3).all()) {
        interior = std::max(interior, f[I].norm());
        ++n_interior;
      }
    CHECK(n_interior == 1);
    INFO(to_string(frame) << ": max |F_q - F| = " << worst << ", interior |f| = " << interior);
    CHECK(worst < 1e-10);
    CHECK(interior < 1e-9 * 1e6 * 1e-6);
  }
}

TEST_CASE("patch test: a uniform stress gives zero net force on interior particles") {
  const double h = 1e-3, n = 8;
  const Mat<2> F = affine_map();
  for (KernelFrame frame : {KernelFrame::lagrangian, KernelFrame::eulerian})
    for (Integration integ : {Integration::nodal, Integration::stress_points}) {
      const ParticleModel<2> m = make_lattice(Arrangement::centre, n, n, h, integ, false);
      KernelSettings ks;
      ks.frame = frame;
      const InternalForce<2> force(m, ks, PaperHyperelastic{});
      const std::vector<Vec<2>> f = force.assemble(affine_configuration(m, F));
      const Mat3 P = first_piola(Material(PaperHyperelastic{}), embed_in_3d<2, double>(F));
      const double scale = P.norm() * h; // force scale of one particle (N/m)
      double worst = 0, boundary = 0;
      for (std::size_t I = 0; I < m.X.size(); ++I) {
        // interior: no quadrature point within reach sees the free edge
        if (interior(m.X[I], 0.0, n * h, 2 * ks.support_ratio * h + 1e-9))
          worst = std::max(worst, f[I].norm());
        else
          boundary = std::max(boundary, f[I].norm());
      }
      INFO(to_string(frame) << ", " << to_string(integ) << ": interior |f| = " << worst
                            << ", boundary |f| = " << boundary << ", scale " << scale);
      CHECK(worst < 1e-9 * scale);
      CHECK(boundary > 1e-3 * scale); // the free edge carries the traction P N
    }
}

TEST_CASE(
    "forces of a rigid translation vanish and the Lagrangian force is the gradient of the energy") {
  const double h = 1e-3;
  const ParticleModel<2> m =
      make_lattice(Arrangement::triangles, 5, 5, h, Integration::stress_points, false);
  KernelSettings ks;
  const Material mat = NeoHookean{1e6, 2e6};
  const InternalForce<2> force(m, ks, mat);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-0.05 * h, 0.05 * h);
  Configuration<2> c;
  for (const Vec<2>& X : m.X)
    c.x.push_back(X + Vec<2>(u(rng), u(rng)));
  const std::vector<Vec<2>> f = force.assemble(c);
  // f_I = dE/dx_I with E = sum_q V_q psi(F_q): check one component by central differences
  auto energy = [&](const Configuration<2>& cc) {
    auto pos = [&](int J) -> const Vec<2>& { return cc.x[J]; };
    double E = 0;
    for (std::size_t q = 0; q < m.quadrature.size(); ++q)
      E += m.quadrature[q].volume *
           strain_energy(mat,
                         embed_in_3d<2, double>(force.contribution<double>(q, pos, cc, nullptr).F));
    return E;
  };
  for (int I : {0, 7, 18}) {
    const double e = 1e-9;
    Configuration<2> cp = c, cm = c;
    cp.x[I](1) += e;
    cm.x[I](1) -= e;
    const double fd = (energy(cp) - energy(cm)) / (2 * e);
    CHECK(f[I](1) == Approx(fd).epsilon(1e-5));
  }
  Vec<2> total = Vec<2>::Zero();
  for (const auto& fi : f)
    total += fi;
  CHECK(total.norm() < 1e-9 * f[7].norm() * m.X.size()); // momentum balance
}

TEST_CASE("det F <= 0 at a quadrature point stops with the point named") {
  const ParticleModel<1> m = make_chain(6, 1e-3, Integration::nodal, false);
  const InternalForce<1> force(m, KernelSettings{}, PaperHyperelastic{});
  Configuration<1> c = homogeneous_configuration<1>(m, Mat<1>(Mat<1>::Constant(1.0)));
  for (auto& x : c.x)
    x = -x; // mirror the chain: det F = -1 everywhere
  CHECK_THROWS_WITH(force.assemble(c),
                    Catch::Contains("det F = -1") && Catch::Contains("particle quadrature point"));
}

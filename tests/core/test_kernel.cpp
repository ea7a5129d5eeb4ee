// Shepard kernel and corrected gradients: partition of unity and both derivative-completeness
// identities, sum_J grad w_J = 0 and sum_J X_J (x) grad w_J = I, at particles and stress points of
// every arrangement and weight, regular and irregular; and the errors when the kernel breaks down.
#include "mfstab/internal_force.hpp"
#include "test_helpers.hpp"

#include <catch2/catch.hpp>

using namespace mfstab;

namespace {

template <int dim>
void check_identities(const ParticleModel<dim>& model, WeightKind weight, double ratio) {
  KernelSettings ks;
  ks.weight = weight;
  ks.support_ratio = ratio;
  const InternalForce<dim> f(model, ks, PaperHyperelastic{});
  double worst_pu = 0, worst_zero = 0, worst_lin = 0;
  for (std::size_t q = 0; q < model.quadrature.size(); ++q) {
    const ReferenceStencil<dim>& st = f.stencil(q);
    double sum_w = 0;
    Vec<dim> sum_g = Vec<dim>::Zero();
    Mat<dim> lin = Mat<dim>::Zero();
    for (std::size_t k = 0; k < st.particle.size(); ++k) {
      sum_w += st.w[k];
      sum_g += st.grad[k];
      lin += (st.offset[k] + model.quadrature[q].X) * st.grad[k].transpose();
    }
    worst_pu = std::max(worst_pu, std::abs(sum_w - 1.0));
    worst_zero = std::max(worst_zero, sum_g.norm() * model.spacing);
    worst_lin = std::max(worst_lin, (lin - Mat<dim>::Identity()).norm());
  }
  INFO("weight " << to_string(weight) << ", R0/h = " << ratio << ": |sum w - 1| = " << worst_pu
                 << ", h |sum grad w| = " << worst_zero << ", |sum X grad w - I| = " << worst_lin);
  CHECK(worst_pu < 1e-13);
  CHECK(worst_zero < 1e-11);
  CHECK(worst_lin < 1e-11);
}

} // namespace

TEST_CASE("completeness identities hold at particles and stress points of every arrangement") {
  const double h = 1e-3;
  for (WeightKind w : all_weight_kinds)
    for (double ratio : {1.6, 2.0, 3.0}) {
      check_identities<1>(make_chain(12, h, Integration::stress_points, true), w, ratio);
      check_identities<1>(make_chain(12, h, Integration::stress_points, false), w, ratio);
      for (Arrangement a : {Arrangement::centre, Arrangement::triangles})
        for (bool periodic : {true, false}) {
          INFO(to_string(a) << (periodic ? " periodic" : " free"));
          check_identities<2>(make_lattice(a, 8, 8, h, Integration::stress_points, periodic), w,
                              ratio);
        }
    }
}

TEST_CASE("completeness identities hold on the 3D cubic lattice with body-centre stress points") {
  for (WeightKind w : all_weight_kinds) {
    check_identities<3>(make_cubic_lattice(5, 5, 5, 1e-3, Integration::stress_points, true), w,
                        2.0);
    check_identities<3>(make_cubic_lattice(4, 4, 4, 1e-3, Integration::stress_points, false), w,
                        2.0);
  }
  const ParticleModel<3> m = make_cubic_lattice(3, 4, 5, 1e-3, Integration::stress_points, false);
  CHECK(m.quadrature_volume() == Approx(60e-9).epsilon(1e-12));
  CHECK(m.total_mass_volume() == Approx(60e-9).epsilon(1e-12));
}

TEST_CASE("completeness identities hold on an irregular particle set") {
  const double h = 1e-3;
  const SimplexMesh<2> mesh = test::perturbed_mesh(8, h, 0.25, 2024);
  for (WeightKind w : all_weight_kinds)
    check_identities<2>(model_from_mesh(mesh, Integration::stress_points, h), w, 2.2);
}

TEST_CASE("uncorrected Shepard gradients reproduce constants only") {
  const double h = 1e-3;
  KernelSettings ks;
  ks.gradient = GradientKind::shepard;
  const ParticleModel<2> model =
      make_lattice(Arrangement::triangles, 6, 6, h, Integration::stress_points, true);
  const InternalForce<2> f(model, ks, PaperHyperelastic{});
  double worst_lin = 0;
  for (std::size_t q = 0; q < model.quadrature.size(); ++q) {
    const ReferenceStencil<2>& st = f.stencil(q);
    Vec<2> sum_g = Vec<2>::Zero();
    Mat<2> lin = Mat<2>::Zero();
    for (std::size_t k = 0; k < st.particle.size(); ++k) {
      sum_g += st.grad[k];
      lin += st.offset[k] * st.grad[k].transpose();
    }
    CHECK(sum_g.norm() * h < 1e-11);
    worst_lin = std::max(worst_lin, (lin - Mat<2>::Identity()).norm());
  }
  CHECK(worst_lin > 1e-3); // the correction is needed for linear completeness
}

TEST_CASE("a support too small for the neighbours raises an error naming the point and the ratio") {
  // particles 1 apart along x but 3 apart along y: R0 = 2 h sees no neighbour across the rows
  SimplexMesh<2> mesh = make_triangulated_lattice_mesh(4, 4, 1.0, false);
  for (Vec<2>& x : mesh.nodes)
    x(1) *= 3.0;
  const ParticleModel<2> model = model_from_mesh(mesh, Integration::nodal, 1.0);
  KernelSettings ks;
  ks.support_ratio = 2.0;
  CHECK_THROWS_AS(InternalForce<2>(model, ks, PaperHyperelastic{}), DegenerateDiscretisation);
  CHECK_THROWS_WITH(InternalForce<2>(model, ks, PaperHyperelastic{}),
                    Catch::Contains("singular moment matrix") && Catch::Contains("X = (") &&
                        Catch::Contains("support ratio R0/h = 2"));
  ks.support_ratio = 3.5; // reaches the next row: fine
  CHECK_NOTHROW(InternalForce<2>(model, ks, PaperHyperelastic{}));
  ks.support_ratio = 0.5;
  CHECK_THROWS_WITH(InternalForce<2>(model, ks, PaperHyperelastic{}),
                    Catch::Contains("must lie in (1, 10]"));
}

TEST_CASE("a kernel with no neighbour in its support is reported as empty") {
  std::vector<Vec<2>> offsets = {Vec<2>(2.0, 0.0)};
  CHECK_THROWS_WITH(
      (evaluate_kernel<2, double>(offsets, WeightKind::quartic, 1.0, GradientKind::corrected)),
      Catch::Contains("kernel is empty"));
}

// Mirror (symmetry) planes (src/mfstab/mirror_planes.hpp): a quarter of a symmetric body with its
// mirror images is the whole body restricted to symmetric motions. On a lattice block symmetric
// about X_0 = 0 and X_1 = 0, for a random symmetric displacement, the whole body's force on
// every particle equals 2^k times the quarter's (k planes through the particle; along its
// planes, the normal components being zero in the whole body), for each kernel option, with and
// without the stabilisation; the stress points move alike, the stabilisation's energy is a
// quarter; the tangent by automatic differentiation equals the closed form with mirror signs;
// without the mirrors the same comparison fails (the test has teeth).
#include "mfstab/mesh_unfolding.hpp"
#include "mfstab/sparse_tangent.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace mfstab;

namespace {

// Particles on the grid i h, stress points at the cell centres; along the mirrored axes (the
// first two) i = -n..n for the whole body, 0..n for the quarter, else i = 0..n. Volumes: each
// particle V^0 = h^dim, the particle and stress-point quadrature h^dim / 2 each; in the quarter a
// particle on k planes carries 1 / 2^k of them.
template <int dim>
struct Block {
  ParticleModel<dim> model;
  std::vector<Eigen::Matrix<int, dim, 1>> index; // grid index of each particle
};

template <int dim>
Block<dim> lattice_block(int n, bool quarter, Integration integration) {
  const double h = 1e-3;
  Block<dim> b;
  ParticleModel<dim>& m = b.model;
  m.spacing = h;
  m.integration = integration;
  auto lower = [&](int a) { return a < 2 && !quarter ? -n : 0; };
  Eigen::Matrix<int, dim, 1> i = Eigen::Matrix<int, dim, 1>::Zero();
  for (int a = 0; a < dim; ++a)
    i(a) = lower(a);
  const bool stress = integration == Integration::stress_points;
  while (true) {
    int planes = 0;
    for (int a = 0; a < std::min(dim, 2); ++a)
      if (quarter && i(a) == 0) ++planes;
    const double share = 1.0 / double(1 << planes);
    const Vec<dim> X = i.template cast<double>() * h;
    m.X.push_back(X);
    b.index.push_back(i);
    m.mass_volume.push_back(std::pow(h, dim) * share);
    m.quadrature.push_back(
        {X, std::pow(h, dim) * share * (stress ? 0.5 : 1.0), int(m.X.size()) - 1});
    bool cell = stress; // the cell above-right of X is inside the block
    for (int a = 0; a < dim; ++a)
      cell = cell && i(a) < n;
    if (cell) m.quadrature.push_back({X + Vec<dim>::Constant(0.5 * h), 0.5 * std::pow(h, dim), -1});
    int a = 0;
    while (a < dim && ++i(a) > n)
      i(a) = lower(a), ++a;
    if (a == dim) break;
  }
  if (quarter)
    for (int a = 0; a < std::min(dim, 2); ++a)
      m.mirrors.mirrored[a] = true;
  return b;
}

// The quarter's index of a whole-body particle and the mask of the axes it is reflected across.
template <int dim>
std::pair<Eigen::Matrix<int, dim, 1>, unsigned> representative(Eigen::Matrix<int, dim, 1> i) {
  unsigned mask = 0;
  for (int a = 0; a < std::min(dim, 2); ++a)
    if (i(a) < 0) i(a) = -i(a), mask |= 1u << a;
  return {i, mask};
}

template <int dim>
int find_index(const Block<dim>& b, const Eigen::Matrix<int, dim, 1>& i) {
  for (std::size_t I = 0; I < b.index.size(); ++I)
    if (b.index[I] == i) return int(I);
  return -1;
}

// A symmetric configuration: x = F0 X + u, u random in the quarter (zero normal to a plane on
// it), reflected into the rest of the body.
template <int dim>
std::pair<Configuration<dim>, Configuration<dim>>
symmetric_states(const Block<dim>& whole, const Block<dim>& quarter, unsigned seed) {
  const double h = quarter.model.spacing;
  Mat<dim> F0 = Mat<dim>::Identity();
  for (int a = 0; a < dim; ++a)
    F0(a, a) = 1.0 + 0.04 * (a + 1) - 0.05 * (a == 1);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.06 * h, 0.06 * h);
  Configuration<dim> cq, cw;
  std::vector<Vec<dim>> du;
  for (std::size_t I = 0; I < quarter.model.X.size(); ++I) {
    Vec<dim> d;
    for (int a = 0; a < dim; ++a)
      d(a) = u(rng);
    for (int a = 0; a < std::min(dim, 2); ++a)
      if (quarter.index[I](a) == 0) d(a) = 0.0;
    du.push_back(d);
    cq.x.push_back(F0 * quarter.model.X[I] + d);
  }
  for (std::size_t I = 0; I < whole.model.X.size(); ++I) {
    const auto [i, mask] = representative<dim>(whole.index[I]);
    const int J = find_index(quarter, i);
    cw.x.push_back(F0 * whole.model.X[I] + MirrorPlanes<dim>::reflect_vector(du[J], mask));
  }
  return {cq, cw};
}

// max over the quarter's particles of |f_whole - 2^k f_quarter| along the particle's planes and
// |f_whole| normal to them, relative to the largest whole-body force.
template <int dim>
double symmetry_defect(const Block<dim>& whole, const Block<dim>& quarter,
                       const std::vector<Vec<dim>>& fw, const std::vector<Vec<dim>>& fq) {
  double scale = 0.0, defect = 0.0;
  for (const Vec<dim>& f : fw)
    scale = std::max(scale, f.norm());
  for (std::size_t I = 0; I < quarter.model.X.size(); ++I) {
    const int W = find_index(whole, quarter.index[I]);
    int k = 1;
    for (int a = 0; a < std::min(dim, 2); ++a)
      if (quarter.index[I](a) == 0) k *= 2;
    for (int a = 0; a < dim; ++a) {
      const bool normal = a < 2 && quarter.index[I](a) == 0;
      const double d = normal ? fw[W](a) : fw[W](a) - k * fq[I](a);
      defect = std::max(defect, std::abs(d));
    }
  }
  return defect / scale;
}

template <int dim>
void check_whole_equals_quarter(KernelSettings k, Integration integration) {
  const Block<dim> whole = lattice_block<dim>(3, false, integration);
  const Block<dim> quarter = lattice_block<dim>(3, true, integration);
  const NeoHookean material{2e9, 3e9};
  const InternalForce<dim> fw(whole.model, k, material), fq(quarter.model, k, material);
  const auto [cq, cw] = symmetric_states<dim>(whole, quarter, 11);
  CHECK(symmetry_defect<dim>(whole, quarter, fw.assemble(cw), fq.assemble(cq)) < 1e-11);
  // the same through the parallel two-phase assembly
  std::vector<Vec<dim>> f1, f2;
  AssemblyWorkspace<dim> ws;
  fq.assemble(cq, f1);
  fq.assemble(cq, f2, nullptr, nullptr, &ws, 2);
  for (std::size_t I = 0; I < f1.size(); ++I)
    CHECK((f1[I] - f2[I]).norm() == 0.0);
  if (k.stabilisation > 0.0) {
    // the point path of the stabilisation (the assembled K_s is what assemble used)
    CHECK(symmetry_defect<dim>(whole, quarter, fw.stabilisation_force(cw),
                               fq.stabilisation_force(cq)) < 1e-11);
    const double Ww = fw.stabilisation_energy(cw), Wq = fq.stabilisation_energy(cq);
    REQUIRE(Ww > 0.0);
    CHECK(std::abs(Ww - double(1 << std::min(dim, 2)) * Wq) < 1e-11 * Ww);
  }
  // the stress points move alike (eq. 2 with the mirror images)
  auto pos_q = [&](int J) -> const Vec<dim>& { return cq.x[J]; };
  auto pos_w = [&](int J) -> const Vec<dim>& { return cw.x[J]; };
  double worst = 0.0;
  for (std::size_t q = 0; q < quarter.model.quadrature.size(); ++q) {
    const Vec<dim>& X = quarter.model.quadrature[q].X;
    for (std::size_t p = 0; p < whole.model.quadrature.size(); ++p)
      if ((whole.model.quadrature[p].X - X).norm() < 1e-12)
        worst = std::max(worst,
                         (fq.template quadrature_position<double>(q, pos_q, Mat<dim>::Identity()) -
                          fw.template quadrature_position<double>(p, pos_w, Mat<dim>::Identity()))
                             .norm());
  }
  CHECK(worst < 1e-15);
}

// |f(c + eps dx) - f(c - eps dx)| / (2 eps) against K dx for a random direction dx: the defect
// |fd - K dx| and the scale |K dx|.
template <int dim>
std::pair<double, double> against_differences(const InternalForce<dim>& force,
                                              const Configuration<dim>& c,
                                              const Eigen::SparseMatrix<double>& K, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::VectorXd dx(dim * c.x.size());
  for (Eigen::Index i = 0; i < dx.size(); ++i)
    dx(i) = n(rng);
  const double eps = 1e-9;
  Configuration<dim> plus = c, minus = c;
  for (std::size_t I = 0; I < c.x.size(); ++I)
    plus.x[I] += eps * dx.template segment<dim>(dim * I),
        minus.x[I] -= eps * dx.template segment<dim>(dim * I);
  const std::vector<Vec<dim>> fp = force.assemble(plus), fm = force.assemble(minus);
  Eigen::VectorXd fd(dx.size());
  for (std::size_t I = 0; I < c.x.size(); ++I)
    fd.template segment<dim>(dim * I) = (fp[I] - fm[I]) / (2.0 * eps);
  const Eigen::VectorXd Kdx = K * dx;
  return {(fd - Kdx).norm(), Kdx.norm()};
}

} // namespace

TEST_CASE("mirror planes: the quarter is the whole body under symmetric motion", "[mirror]") {
  KernelSettings corrected;
  SECTION("3D, corrected gradients, stress points, stabilised (the Taylor bar's discretisation)") {
    corrected.stabilisation = 0.3;
    check_whole_equals_quarter<3>(corrected, Integration::stress_points);
  }
  SECTION("3D, corrected gradients, nodal integration") {
    check_whole_equals_quarter<3>(corrected, Integration::nodal);
  }
  SECTION("2D, corrected, stress points, stabilised") {
    corrected.stabilisation = 1.0;
    check_whole_equals_quarter<2>(corrected, Integration::stress_points);
  }
  SECTION("2D, Shepard gradients, stress points") {
    KernelSettings k;
    k.gradient = GradientKind::shepard;
    check_whole_equals_quarter<2>(k, Integration::stress_points);
  }
  SECTION("2D, SPH gradients (the neighbours' whole-body volumes), nodal") {
    KernelSettings k;
    k.gradient = GradientKind::sph;
    check_whole_equals_quarter<2>(k, Integration::nodal);
  }
  SECTION("2D and 3D, the Eulerian kernel (current mirror images)") {
    KernelSettings k;
    k.frame = KernelFrame::eulerian;
    check_whole_equals_quarter<2>(k, Integration::stress_points);
    check_whole_equals_quarter<3>(k, Integration::nodal);
  }
}

TEST_CASE("mirror planes: without the images the quarter is not the whole body", "[mirror]") {
  const Block<3> whole = lattice_block<3>(3, false, Integration::stress_points);
  Block<3> quarter = lattice_block<3>(3, true, Integration::stress_points);
  quarter.model.mirrors = MirrorPlanes<3>{}; // one-sided kernels at the planes
  const InternalForce<3> fw(whole.model, KernelSettings{}, NeoHookean{2e9, 3e9});
  const InternalForce<3> fq(quarter.model, KernelSettings{}, NeoHookean{2e9, 3e9});
  const auto [cq, cw] = symmetric_states<3>(whole, quarter, 11);
  CHECK(symmetry_defect<3>(whole, quarter, fw.assemble(cw), fq.assemble(cq)) > 1e-2);
}

TEST_CASE("mirror planes: the AD tangent equals the closed form with the mirror signs",
          "[mirror]") {
  KernelSettings k;
  k.stabilisation = 0.3;
  const Block<3> whole = lattice_block<3>(2, false, Integration::stress_points);
  const Block<3> quarter = lattice_block<3>(2, true, Integration::stress_points);
  const InternalForce<3> fq(quarter.model, k, NeoHookean{2e9, 3e9});
  const Configuration<3> cq = symmetric_states<3>(whole, quarter, 5).first;
  const Eigen::SparseMatrix<double> ad = assemble_tangent<3>(fq, cq);
  const Eigen::SparseMatrix<double> closed = assemble_lagrangian_tangent<3>(fq, cq);
  const Eigen::MatrixXd diff = Eigen::MatrixXd(ad) - Eigen::MatrixXd(closed);
  REQUIRE(Eigen::MatrixXd(ad).norm() > 0.0);
  CHECK(diff.norm() < 1e-10 * Eigen::MatrixXd(ad).norm());
  // and K is the derivative of the force: central differences along a random direction
  const auto [defect, scale] = against_differences<3>(fq, cq, ad, 3);
  CHECK(defect < 1e-6 * scale);
}

TEST_CASE("mirror planes: the Eulerian kernel's AD tangent is the derivative of its force",
          "[mirror]") {
  // its local unknowns include the current mirror images' particles (tangent.hpp)
  KernelSettings k;
  k.frame = KernelFrame::eulerian;
  const Block<2> whole = lattice_block<2>(3, false, Integration::stress_points);
  const Block<2> quarter = lattice_block<2>(3, true, Integration::stress_points);
  const InternalForce<2> fq(quarter.model, k, NeoHookean{2e9, 3e9});
  const Configuration<2> cq = symmetric_states<2>(whole, quarter, 9).first;
  const Eigen::SparseMatrix<double> K = assemble_tangent<2>(fq, cq);
  const auto [defect, scale] = against_differences<2>(fq, cq, K, 4);
  REQUIRE(scale > 0.0);
  CHECK(defect < 1e-6 * scale);
}

TEST_CASE("mirror planes: a model on both sides of a plane, or periodic, is refused", "[mirror]") {
  Block<2> whole = lattice_block<2>(2, false, Integration::nodal);
  whole.model.mirrors.mirrored[0] = true;
  CHECK_THROWS_WITH(InternalForce<2>(whole.model, KernelSettings{}, NeoHookean{}),
                    Catch::Contains("cuts the model") && Catch::Contains("X_0 = 0"));
  Block<2> quarter = lattice_block<2>(2, true, Integration::nodal);
  Block<2> far = quarter;
  far.model.mirrors.position(1) = -1e-2; // 10 h below the model: no kernel sees its images
  CHECK_THROWS_WITH(InternalForce<2>(far.model, KernelSettings{}, NeoHookean{}),
                    Catch::Contains("X_1 = -0.01") && Catch::Contains("beyond the support"));
  far.model.mirrors.position(1) = NAN;
  CHECK_THROWS_WITH(InternalForce<2>(far.model, KernelSettings{}, NeoHookean{}),
                    Catch::Contains("must be finite"));
  quarter.model.box.periodic[1] = true;
  CHECK_THROWS_WITH(InternalForce<2>(quarter.model, KernelSettings{}, NeoHookean{}),
                    Catch::Contains("periodic"));
}

TEST_CASE("unfold_mesh: the whole square from its quarter, one orientation, shared plane nodes",
          "[mirror]") {
  // the quarter [0, 2] x [0, 2] in 8 triangles -> the whole [-2, 2]^2: 25 nodes, 32 triangles
  SimplexMesh<2> quarter;
  for (int j = 0; j <= 2; ++j)
    for (int i = 0; i <= 2; ++i)
      quarter.nodes.emplace_back(i, j);
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      const int a = 3 * j + i;
      quarter.elements.push_back({a, a + 1, a + 4});
      quarter.elements.push_back({a, a + 4, a + 3});
    }
  MirrorPlanes<2> planes;
  planes.mirrored = {true, true};
  const SimplexMesh<2> whole = unfold_mesh<2>(quarter, planes, 1e-9);
  CHECK(whole.nodes.size() == 25);
  REQUIRE(whole.elements.size() == 32);
  for (std::size_t i = 0; i < quarter.nodes.size(); ++i) // the part's nodes first, in order
    CHECK(whole.nodes[i] == quarter.nodes[i]);
  double area = 0.0;
  for (const auto& e : whole.elements) {
    const Vec<2> u = whole.nodes[e[1]] - whole.nodes[e[0]],
                 v = whole.nodes[e[2]] - whole.nodes[e[0]];
    const double signed_area = 0.5 * (u(0) * v(1) - u(1) * v(0));
    CHECK(signed_area > 0.0); // every element keeps the part's orientation
    area += signed_area;
  }
  CHECK(area == Approx(16.0));
  const ParticleModel<2> m = model_from_mesh<2>(whole, Integration::stress_points, 1.0);
  CHECK(m.quadrature_volume() == Approx(16.0));
  // a mesh on both sides of a plane is not a part
  CHECK_THROWS_WITH(unfold_mesh<2>(whole, planes, 1e-9), Catch::Contains("both sides"));
}

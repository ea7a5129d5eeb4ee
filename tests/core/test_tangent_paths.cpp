// The solver's tangent and the analysis' are the same matrix, and it is the derivative of the
// solver's force, for every option combination with a hyperelastic material (force_path_cases.hpp:
// every combination InternalForce takes, and the 2D option table at each support). The analysis
// (finite-body modes) takes assemble_tangent, the AD of contribution<S>() point by point; the
// quasi-static solver (NewtonSolver) takes, where has_closed_form_tangent holds (Lagrangian kernel,
// no history), the closed form K_JaKb = sum_q V_q g_J,B A_aBbD(F_q) g_K,D on a fixed pattern
// (LagrangianTangent, restricted to its free unknowns), else assemble_tangent itself. For each
// combination at a seeded non-affine state:
//   - the closed form (assemble_lagrangian_tangent; LagrangianTangent with every unknown free, and
//     with every third one fixed) equals the AD tangent to 1e-11 of max |K| (round-off, as in
//     test_force_paths.cpp);
//   - the AD tangent times a seeded direction v equals the central difference of assemble() (the
//     solver's force, K = d f_int / dx) along v, (f(x + e v) - f(x - e v)) / 2e with e = 1e-6 h,
//     to 1e-6 of max |K v|: its truncation is O(e^2) ~ 1e-12, its round-off ~1e-14 |f| / (2e |K v|)
//     ~ 1e-9 at the states' 6 % stretch, far below any missing or mis-signed term of K.
// The J2 material (history) is not differentiated: the analysis refuses it with its message.
#include "force_path_cases.hpp"

#include "mfstab/sparse_tangent.hpp"

#include <catch2/catch.hpp>

using namespace mfstab;
using namespace mfstab::test;

namespace {

constexpr double round_off = 1e-11, difference_tolerance = 1e-6;

double max_abs(const Eigen::SparseMatrix<double>& K) {
  double m = 0.0;
  for (int k = 0; k < K.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, k); it; ++it)
      m = std::max(m, std::abs(it.value()));
  return m;
}

/// K on the unknowns with slot[i] >= 0 (row and column slot[i]), as NewtonSolver restricts it.
Eigen::SparseMatrix<double> restricted(const Eigen::SparseMatrix<double>& K,
                                       const std::vector<int>& slot, int free) {
  std::vector<Eigen::Triplet<double>> t;
  for (int k = 0; k < K.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, k); it; ++it)
      if (slot[it.row()] >= 0 && slot[it.col()] >= 0)
        t.emplace_back(slot[it.row()], slot[it.col()], it.value());
  Eigen::SparseMatrix<double> R(free, free);
  R.setFromTriplets(t.begin(), t.end());
  return R;
}

/// max |A - B| / max |A|.
double relative_difference(const Eigen::SparseMatrix<double>& A,
                           const Eigen::SparseMatrix<double>& B) {
  REQUIRE(A.rows() == B.rows());
  REQUIRE(A.cols() == B.cols());
  return max_abs(Eigen::SparseMatrix<double>(A - B)) / std::max(max_abs(A), 1e-300);
}

/// A seeded direction, components in [-1, 1] (none normal to a plane its particle lies on).
template <int dim>
std::vector<Vec<dim>> direction(const InternalForce<dim>& force, unsigned seed) {
  const ParticleModel<dim>& m = force.model();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec<dim>> v;
  for (const Vec<dim>& X : m.X) {
    Vec<dim> d;
    for (int a = 0; a < dim; ++a)
      d(a) = m.mirrors.on_plane(X, a, force.plane_tolerance()) ? 0.0 : u(rng);
    v.push_back(d);
  }
  return v;
}

/// max |K v - (f(x + e v) - f(x - e v)) / 2e| / max |K v|, f = assemble() (the solver's force).
template <int dim>
double difference_check(const InternalForce<dim>& force, const Configuration<dim>& c,
                        const Eigen::SparseMatrix<double>& K) {
  const std::vector<Vec<dim>> v = direction(force, 7);
  const double e = 1e-6 * force.model().spacing;
  Configuration<dim> plus = c, minus = c;
  Eigen::VectorXd vv(dim * v.size());
  for (std::size_t I = 0; I < v.size(); ++I) {
    plus.x[I] += e * v[I], minus.x[I] -= e * v[I];
    vv.segment<dim>(dim * I) = v[I];
  }
  const std::vector<Vec<dim>> fp = force.assemble(plus), fm = force.assemble(minus);
  const Eigen::VectorXd Kv = K * vv;
  double worst = 0.0;
  for (std::size_t I = 0; I < v.size(); ++I)
    worst = std::max(
        worst, (Kv.segment<dim>(dim * I) - (fp[I] - fm[I]) / (2.0 * e)).cwiseAbs().maxCoeff());
  return worst / std::max(Kv.cwiseAbs().maxCoeff(), 1e-300);
}

struct Tally {
  int compared = 0, closed_form = 0, history = 0;
  double worst_closed_form = 0.0, worst_difference = 0.0;
};

template <int dim>
void check_case(const Case& c, Tally& tally) {
  if (!c.refusal().empty()) return; // refused before any path runs (test_force_paths.cpp)
  INFO(c.name());
  const InternalForce<dim> force = build_force<dim>(c);
  const Configuration<dim> state = perturbed_state(force, 1.0, 5);
  if (c.j2) {
    CHECK_THROWS_WITH(assemble_tangent<dim>(force, state),
                      Catch::Contains("has history and is not differentiated"));
    ++tally.history;
    return;
  }
  const Eigen::SparseMatrix<double> K = assemble_tangent<dim>(force, state); // the analysis'
  const double d_fd = difference_check<dim>(force, state, K);
  INFO("AD tangent against differences of assemble(): " << d_fd);
  CHECK(d_fd < difference_tolerance);
  tally.worst_difference = std::max(tally.worst_difference, d_fd);
  ++tally.compared;
  CHECK(has_closed_form_tangent<dim>(force) == (c.frame == KernelFrame::lagrangian));
  if (!has_closed_form_tangent<dim>(force)) return; // the solver takes assemble_tangent itself
  std::vector<int> slot(K.rows());
  int free = 0;
  for (std::size_t i = 0; i < slot.size(); ++i)
    slot[i] = i % 3 == 2 ? -1 : free++;
  double worst = relative_difference(K, assemble_lagrangian_tangent<dim>(force, state));
  worst = std::max(worst, relative_difference(K, LagrangianTangent<dim>(force).assemble(state)));
  LagrangianTangent<dim> newton(force, slot); // twice: the pattern kept, the values refreshed
  newton.assemble(perturbed_state(force, 0.5, 3));
  worst = std::max(worst, relative_difference(restricted(K, slot, free), newton.assemble(state)));
  INFO("closed form against AD: " << worst);
  CHECK(worst < round_off);
  tally.worst_closed_form = std::max(tally.worst_closed_form, worst);
  ++tally.closed_form;
}

template <int dim>
Tally check_all(const std::vector<Case>& cases) {
  Tally tally;
  for (const Case& c : cases)
    check_case<dim>(c, tally);
  INFO(tally.compared << " combinations (" << tally.closed_form << " with the closed form), "
                      << tally.history << " with history; worst closed form "
                      << tally.worst_closed_form << ", worst difference "
                      << tally.worst_difference);
  CHECK(tally.worst_closed_form < round_off);
  CHECK(tally.worst_difference < difference_tolerance);
  return tally;
}

/// The accepted combinations of all_cases(dim) with one material (test_force_paths.cpp's count).
int accepted_per_material(int dim) {
  const int arrangements = dim == 1 ? 1 : 2, cracks = dim == 2 ? 3 : 1;
  return 2 * arrangements * int(all_weight_kinds.size()) * (4 * (2 * cracks + dim) + 4 * (2 + dim));
}

} // namespace

TEST_CASE("1D: the solver's tangent equals the analysis' AD tangent, the derivative of assemble()",
          "[tangent_paths]") {
  const Tally t = check_all<1>(all_cases(1));
  CHECK(t.compared == accepted_per_material(1));
  CHECK(t.history == accepted_per_material(1));
}

TEST_CASE("2D: the solver's tangent equals the analysis' AD tangent, the derivative of assemble()",
          "[tangent_paths]") {
  const Tally t = check_all<2>(all_cases(2));
  CHECK(t.compared == accepted_per_material(2));
  CHECK(t.history == accepted_per_material(2));
}

TEST_CASE("2D option table: the solver's tangent equals the analysis' at every support",
          "[tangent_paths]") {
  const Tally t = check_all<2>(table_cases());
  CHECK(t.compared == int(table_cases().size()));
  // the table's Lagrangian part, periodic and free: 3 gradients x 2 x 2 x the weights x 3 supports
  CHECK(t.closed_form == 2 * 3 * 2 * 2 * int(all_weight_kinds.size()) * 3);
}

TEST_CASE("3D: the solver's tangent equals the analysis' AD tangent, the derivative of assemble()",
          "[tangent_paths][slow]") {
  const Tally t = check_all<3>(all_cases(3));
  CHECK(t.compared == accepted_per_material(3));
  CHECK(t.history == accepted_per_material(3));
}

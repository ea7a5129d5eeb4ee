// The solver's internal force and the analysis' are the same numbers, for every option combination
// that InternalForce accepts. The solver calls assemble() (flat stencil arrays, the two phases
// F_q, P_q then the forces, OpenMP, the assembled stabilisation matrix K_s); the analysis
// differentiates contribution<S>() point by point (tangent.hpp, dispersion). For each combination
//   dimension 1, 2, 3 x kernel lagrangian / eulerian x integration nodal / stress points x
//   arrangement (chain; centre, triangles; centre, tetrahedra) x weight x gradient x Eulerian
//   support fixed / scaled x stabilisation 0 / 0.7 x periodic, free, 1 .. dim mirror planes x
//   cracks none / visibility / diffraction x hyperelastic / J2 with history,
// at a seeded random non-affine perturbation of a homogeneous stretch, assemble() with 1 and 2
// threads (with and without F_q, P_q asked for) equals the sum over the points of
// contribution<double>() and of the values of contribution<AD>() (the analysis' scalar), forces,
// F_q, P_q and the J2 history, to round-off; 1 and 2 threads give the same bits. The combinations
// the solver refuses are refused before either path runs, the kernel ones by the analysis' entry
// (StateAnalyser) with the solver's message; an inverted state names the same first point on
// every path. The same over the 2D option table (option_combination.hpp) at each of its supports
// R0/h = 1.5, 2, 2.7 (the combinations above take 2.1). The cases: force_path_cases.hpp.
#include "force_path_cases.hpp"

#include "mfstab/stability.hpp"
#include "mfstab/tangent.hpp"

#include <catch2/catch.hpp>

#include <optional>
#include <type_traits>

using namespace mfstab;
using namespace mfstab::test;

namespace {

using AD = tangent_detail::AD; // the analysis' scalar (tangent.hpp)

// Round-off bound, relative to the largest force (or |F|, |P|, |h|): the paths may add the same
// products in other orders (per point, then per particle; K_s u against the point-wise
// stabilisation), each compared number a sum of at most ~1e3 of them, so a correct reordering
// stays within ~1e3 x 2.2e-16 = 2e-13 of the largest term; 1e-11 allows terms 50 times the
// largest force. Seen: at most 3e-14 (3D). A divergence is far above it: the mutations tried
// (a lost mirror sign, offset C_q or K_s term, another point's history) gave 1e-2 to 1.
constexpr double tolerance = 1e-11;

template <int dim>
struct Forces {
  std::vector<Vec<dim>> f;
  std::vector<Mat<dim>> F, P;
  std::vector<double> h; // updated history
};

/// The analysis' path: contribution<S>() of every point, its forces summed.
template <int dim, class S>
Forces<dim> point_path(const InternalForce<dim>& force, const Configuration<dim>& c,
                       const std::vector<double>& h_in) {
  const std::size_t nq = force.model().quadrature.size(), nh = force.history_size();
  std::optional<NeighbourSearch<dim>> search;
  if (force.settings().frame == KernelFrame::eulerian) search.emplace(force.current_search(c));
  auto pos = [&](int J) {
    Vec<dim, S> x;
    for (int a = 0; a < dim; ++a)
      x(a) = S(c.x[J](a));
    return x;
  };
  Forces<dim> out;
  out.f.assign(c.x.size(), Vec<dim>::Zero());
  out.h.resize(h_in.size());
  for (std::size_t q = 0; q < nq; ++q) {
    const QuadratureContribution<dim, S> qc = force.template contribution<S>(
        q, pos, c, search ? &*search : nullptr, nh ? h_in.data() + q * nh : nullptr,
        nh ? out.h.data() + q * nh : nullptr);
    auto value = [](const auto& m) { return m.unaryExpr([](const S& s) { return value_of(s); }); };
    for (std::size_t k = 0; k < qc.particle.size(); ++k)
      out.f[qc.particle[k]] += Vec<dim>(value(qc.force[k]));
    out.F.push_back(Mat<dim>(value(qc.F)));
    out.P.push_back(Mat<dim>(value(qc.P)));
  }
  return out;
}

/// The solver's path: assemble() with `threads` (a workspace when threads > 1), F_q, P_q asked for
/// or left to the workspace.
template <int dim>
Forces<dim> solver_path(const InternalForce<dim>& force, const Configuration<dim>& c,
                        const std::vector<double>& h_in, int threads, bool ask_FP) {
  Forces<dim> out;
  AssemblyWorkspace<dim> ws;
  const bool history = force.history_size() > 0;
  force.assemble(c, out.f, ask_FP ? &out.F : nullptr, ask_FP ? &out.P : nullptr,
                 threads > 1 ? &ws : nullptr, threads, history ? &h_in : nullptr,
                 history ? &out.h : nullptr);
  return out;
}

/// max |x| over the components of a number or matrix.
template <class T>
double magnitude(const T& x) {
  if constexpr (std::is_arithmetic_v<T>)
    return std::abs(x);
  else
    return x.cwiseAbs().maxCoeff();
}

/// max |a - b| / max |a| over forces, F_q, P_q and history.
template <int dim>
double worst_difference(const Forces<dim>& a, const Forces<dim>& b) {
  double worst = 0.0;
  auto compare = [&](const auto& x, const auto& y) {
    REQUIRE(x.size() == y.size());
    double scale = 1e-300;
    for (const auto& xi : x)
      scale = std::max(scale, magnitude(xi));
    for (std::size_t i = 0; i < x.size(); ++i)
      worst = std::max(worst, magnitude(std::decay_t<decltype(x[i])>(x[i] - y[i])) / scale);
  };
  compare(a.f, b.f);
  compare(a.F, b.F);
  compare(a.P, b.P);
  compare(a.h, b.h);
  return worst;
}

/// The same numbers, to the bit.
template <int dim>
bool same_bits(const Forces<dim>& a, const Forces<dim>& b) {
  return a.f == b.f && a.F == b.F && a.P == b.P && a.h == b.h;
}

/// What a path gave: its numbers, or the message it refused with.
template <int dim>
struct Outcome {
  Forces<dim> forces;
  std::string refusal;
};
template <int dim, class Path>
Outcome<dim> attempt(const Path& path) {
  Outcome<dim> o;
  try {
    o.forces = path();
  } catch (const std::exception& e) {
    o.refusal = e.what();
  }
  return o;
}

struct Tally {
  int accepted = 0, refused = 0;
  double worst = 0.0;
};

/// The solver's path with 1 and 2 threads against the analysis' with doubles and (hyperelastic
/// materials) AD values at state c: the same refusal, or the same numbers (1 and 2 threads: the
/// same bits). Returns the worst relative difference.
template <int dim>
double compare_paths(const Case& c, const InternalForce<dim>& force,
                     const Configuration<dim>& state, const std::vector<double>& h) {
  auto solver = [&](int threads, bool ask_FP) {
    return attempt<dim>([&] { return solver_path<dim>(force, state, h, threads, ask_FP); });
  };
  const Outcome<dim> one = solver(1, true), two = solver(2, true), two_alone = solver(2, false);
  const Outcome<dim> by_double =
      attempt<dim>([&] { return point_path<dim, double>(force, state, h); });
  const Outcome<dim> by_ad = attempt<dim>([&] { return point_path<dim, AD>(force, state, h); });
  INFO("refusals: assemble '" << one.refusal << "', 2 threads '" << two.refusal
                              << "', contribution<double> '" << by_double.refusal
                              << "', contribution<AD> '" << by_ad.refusal << "'");
  CHECK(two.refusal == one.refusal);
  CHECK(two_alone.refusal == one.refusal);
  CHECK(by_double.refusal == one.refusal);
  if (c.j2) // the analysis takes hyperelastic materials only, and says so (unless refused before)
    CHECK((by_ad.refusal == one.refusal ||
           by_ad.refusal.find("has history and is not differentiated") != std::string::npos));
  else
    CHECK(by_ad.refusal == one.refusal);
  if (!one.refusal.empty() || !by_double.refusal.empty()) return 0.0;
  CHECK(same_bits(one.forces, two.forces)); // bit-identical for any thread count
  CHECK((two_alone.forces.f == one.forces.f && two_alone.forces.h == one.forces.h));
  if (!c.j2) CHECK(force.assemble(state) == one.forces.f);
  const double d_double = worst_difference(one.forces, by_double.forces);
  const double d_ad = c.j2 ? 0.0 : worst_difference(one.forces, by_ad.forces);
  INFO("worst relative difference: contribution<double> " << d_double << ", contribution<AD> "
                                                          << d_ad);
  CHECK(d_double < tolerance);
  CHECK(d_ad < tolerance);
  return std::max(d_double, d_ad);
}

template <int dim>
void check_case(const Case& c, Tally& tally) {
  INFO(c.name());
  const std::string rule = c.refusal();
  std::string message;
  std::optional<InternalForce<dim>> built;
  try {
    built.emplace(build_force<dim>(c));
  } catch (const InvalidInput& e) {
    message = e.what();
  }
  INFO("refusal expected: '" << rule << "', got: '" << message << "'");
  REQUIRE(message.empty() == rule.empty());
  if (!rule.empty()) { // refused before either path runs
    CHECK(message.find(rule) != std::string::npos);
    if (c.cracks == Cracks::none && c.planes == 0) { // the analysis' entry: the same message
      DiscretisationSpec spec;
      spec.dim = dim, spec.arrangement = c.arrangement, spec.integration = c.integration;
      spec.kernel = c.kernel();
      CHECK_THROWS_WITH(StateAnalyser<dim>(spec, NeoHookean{1e9, 2e9}), message);
    }
    ++tally.refused;
    return;
  }
  const InternalForce<dim>& force = *built;
  std::vector<double> h = force.initial_history();
  if (c.j2) { // a committed history from an earlier, half-way state
    const Outcome<dim> half = attempt<dim>(
        [&] { return solver_path<dim>(force, perturbed_state(force, 0.5, 11), h, 1, false); });
    INFO("half-way state: '" << half.refusal << "'");
    CHECK(half.refusal.empty());
    if (!half.refusal.empty()) return;
    h = half.forces.h;
  }
  const Configuration<dim> state = perturbed_state(force, 1.0, 5);
  tally.worst = std::max(tally.worst, compare_paths<dim>(c, force, state, h));
  // An inverted state, x_0 -> 2 L - x_0 (L = max x_0: the body stays on the planes' side):
  // every path refuses with the same first point (corrected gradients refuse; uncorrected ones
  // carry F_q = I + (F - I) M_q, which may keep det > 0). Not for a periodic Eulerian model: its
  // current cell would be inverted.
  if (!c.periodic || c.frame == KernelFrame::lagrangian) {
    Configuration<dim> inverted = state;
    double L = 0.0;
    for (const Vec<dim>& x : state.x)
      L = std::max(L, x(0));
    for (Vec<dim>& x : inverted.x)
      x(0) = 2.0 * L - x(0);
    inverted.cell_deformation = Mat<dim>::Identity();
    if (c.periodic) inverted.cell_deformation(0, 0) = -1.0;
    const std::string refusal =
        attempt<dim>([&] { return solver_path<dim>(force, inverted, h, 1, false); }).refusal;
    INFO("inverted: " << refusal);
    if (c.gradient == GradientKind::corrected)
      CHECK(refusal.find("must be positive") != std::string::npos);
    compare_paths<dim>(c, force, inverted, h);
  }
  ++tally.accepted;
}

template <int dim>
void check_all() {
  Tally tally;
  for (const Case& c : all_cases(dim))
    check_case<dim>(c, tally);
  INFO(dim << "D: " << tally.accepted << " combinations compared, " << tally.refused
           << " refused; worst relative difference " << tally.worst);
  CHECK(tally.worst < tolerance);
  // accepted: 2 integrations x arrangements x the weights x 2 materials x (4 Lagrangian kernels
  // (corrected with alpha 0 and 0.7, shepard, sph) x (periodic and free, each with 3 crack
  // options in 2D, + dim plane counts) + 4 Eulerian ones (corrected, shepard x fixed, scaled) x
  // (periodic, free, + dim plane counts))
  const int arrangements = dim == 1 ? 1 : 2, cracks = dim == 2 ? 3 : 1;
  const int weights = int(all_weight_kinds.size());
  CHECK(tally.accepted ==
        2 * arrangements * weights * 2 * (4 * (2 * cracks + dim) + 4 * (2 + dim)));
  CHECK(tally.accepted + tally.refused == int(all_cases(dim).size()));
}

} // namespace

TEST_CASE("2D option table: assemble() equals the summed contribution<double>() and "
          "contribution<AD>() at every support",
          "[force_paths]") {
  Tally tally;
  for (const Case& c : table_cases())
    check_case<2>(c, tally);
  INFO(tally.accepted << " combinations compared; worst relative difference " << tally.worst);
  CHECK(tally.refused == 0); // the table holds accepted combinations only
  CHECK(tally.accepted == int(table_cases().size()));
  // periodic and free x (3 Lagrangian + 2 Eulerian gradients) x 2 x 2 x the weights x 3 supports
  CHECK(tally.accepted == 2 * 5 * 2 * 2 * int(all_weight_kinds.size()) * 3);
}

TEST_CASE("1D: assemble() equals the summed contribution<double>() and contribution<AD>() for "
          "every accepted option combination",
          "[force_paths]") {
  check_all<1>();
}

TEST_CASE("2D: assemble() equals the summed contribution<double>() and contribution<AD>() for "
          "every accepted option combination",
          "[force_paths]") {
  check_all<2>();
}

TEST_CASE("3D: assemble() equals the summed contribution<double>() and contribution<AD>() for "
          "every accepted option combination",
          "[force_paths][slow]") {
  check_all<3>();
}

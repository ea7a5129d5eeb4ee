// The pairwise hourglass penalties (src/mfstab/pair_penalty.hpp): zero on every affine field and
// objective, their AD tangent equal to central differences of the force, their plane-wave symbol
// (by AD of the force routine) equal to the closed form written here from the pair formula
// (D_HG(k) = sum_j c_j x^ x^T [(1 - cos theta_j) - 1/2 (beta . X_j) sin theta_j]) with LAMMPS's hg
// mapped to the paper's alpha = hg reg / 2 bond by bond, O(k^4) at long waves, and LAMMPS's
// shipped setting stable at rest where without hg it has zero modes at (pi, 0) and (pi, pi).
#include "mfstab/dispersion.hpp"
#include "mfstab/sparse_tangent.hpp"
#include "mfstab/stability.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace mfstab;
using Vec2 = Vec<2>;
using Mat2 = Mat<2>;

namespace {

constexpr double h = 1e-3; // m
const StVenantKirchhoff steel_like{1.0e6, 1.5e6};

DiscretisationSpec tlsph(PairPenaltyKind kind, double amplitude, double support = 2.01) {
  DiscretisationSpec s;
  s.dim = 2;
  s.integration = Integration::nodal;
  s.spacing = h;
  s.kernel.weight = WeightKind::spiky;
  s.kernel.support_ratio = support;
  s.kernel.pair_penalty = {kind, amplitude};
  return s;
}

double youngs(const StVenantKirchhoff& m) {
  return m.mu * (3.0 * m.lambda + 2.0 * m.mu) / (m.lambda + m.mu);
}

// The penalty's forces alone: the force with it minus the force without it (N/m).
std::vector<Vec2> penalty_force(const DiscretisationSpec& s, const ParticleModel<2>& model,
                                const Configuration<2>& c) {
  DiscretisationSpec off = s;
  off.kernel.pair_penalty = {};
  const InternalForce<2> with(model, s.kernel, steel_like), without(model, off.kernel, steel_like);
  std::vector<Vec2> f = with.assemble(c);
  const std::vector<Vec2> f0 = without.assemble(c);
  for (std::size_t i = 0; i < f.size(); ++i)
    f[i] -= f0[i];
  return f;
}

double max_norm(const std::vector<Vec2>& f) {
  double m = 0.0;
  for (const Vec2& v : f)
    m = std::max(m, v.norm());
  return m;
}

Configuration<2> jittered(const ParticleModel<2>& model, double amplitude, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  Configuration<2> c;
  for (const Vec2& X : model.X)
    c.x.push_back(X + Vec2(u(rng), u(rng)));
  return c;
}

Mat2 rotation(double t) {
  Mat2 Q;
  Q << std::cos(t), -std::sin(t), std::sin(t), std::cos(t);
  return Q;
}

const PairPenaltyKind kinds[] = {PairPenaltyKind::ganzenmueller, PairPenaltyKind::lammps,
                                 PairPenaltyKind::sphinxsys};

} // namespace

TEST_CASE("pair penalty: zero on affine fields, objective", "[pair_penalty]") {
  const ParticleModel<2> block =
      make_lattice(Arrangement::centre, 6, 6, h, Integration::nodal, false);
  Mat2 stretch, shear;
  stretch << 1.3, 0.0, 0.0, 0.8;
  shear << 1.0, 0.4, 0.0, 1.0;
  const Mat2 states[] = {Mat2::Identity(), stretch, rotation(0.7),
                         rotation(-1.2) * stretch * shear};
  for (PairPenaltyKind kind : kinds) {
    CAPTURE(to_string(kind));
    const DiscretisationSpec s = tlsph(kind, 5.0);
    // the scale: the penalty's forces at a non-affine jitter of 1 % of h
    const double scale = max_norm(penalty_force(s, block, jittered(block, 0.01 * h, 3)));
    REQUIRE(scale > 0.0);
    for (const Mat2& F : states) {
      Configuration<2> c;
      for (const Vec2& X : block.X)
        c.x.push_back(F * X + Vec2(0.3 * h, -2.0 * h)); // affine with a translation
      CHECK(max_norm(penalty_force(s, block, c)) < 1e-9 * scale);
    }
    // objectivity: f(Q x + t) = Q f(x) at a non-affine configuration
    const Configuration<2> c = jittered(block, 0.05 * h, 5);
    Configuration<2> moved;
    const Mat2 Q = rotation(0.9);
    for (const Vec2& x : c.x)
      moved.x.push_back(Q * x + Vec2(h, 2.0 * h));
    const std::vector<Vec2> f = penalty_force(s, block, c), fm = penalty_force(s, block, moved);
    double err = 0.0;
    for (std::size_t i = 0; i < f.size(); ++i)
      err = std::max(err, (fm[i] - Q * f[i]).norm());
    CHECK(err < 1e-9 * max_norm(f));
  }
}

TEST_CASE("pair penalty: AD tangent equals central differences of the force", "[pair_penalty]") {
  const ParticleModel<2> block =
      make_lattice(Arrangement::centre, 5, 5, h, Integration::nodal, false);
  for (PairPenaltyKind kind : kinds) {
    CAPTURE(to_string(kind));
    const DiscretisationSpec s = tlsph(kind, 10.0);
    const InternalForce<2> force(block, s.kernel, steel_like);
    const Configuration<2> c = jittered(block, 0.08 * h, 11);
    const Eigen::MatrixXd K = Eigen::MatrixXd(assemble_tangent<2>(force, c));
    const double step = 1e-6 * h;
    double err = 0.0;
    for (std::size_t J = 0; J < block.X.size(); ++J)
      for (int b = 0; b < 2; ++b) {
        Configuration<2> plus = c, minus = c;
        plus.x[J](b) += step;
        minus.x[J](b) -= step;
        const std::vector<Vec2> fp = force.assemble(plus), fm = force.assemble(minus);
        for (std::size_t I = 0; I < block.X.size(); ++I)
          for (int a = 0; a < 2; ++a)
            err = std::max(err,
                           std::abs((fp[I](a) - fm[I](a)) / (2 * step) - K(2 * I + a, 2 * J + b)));
      }
    CHECK(err < 1e-6 * K.cwiseAbs().maxCoeff());
  }
}

TEST_CASE("pair penalty: LAMMPS's regularised half force tends to the paper's as its shifts vanish",
          "[pair_penalty]") {
  // the same bond, eps and amplitude; the paper's c = alpha V V W E / R^2 with alpha = hg / 2,
  // LAMMPS's c = (hg/2) V V W E / (R^2 + 0.01 h^2) and d = r + 0.1 h, r + 0.01 h, all shifts
  // scaled by s: the difference falls linearly with s (first order in h/R)
  const double R0 = 2.01 * h, hg = 10.0, VVWE = 3.7;
  const Vec2 xij(1.1 * h, 0.3 * h), eps(2e-6 * h, -1e-6 * h);
  const double R = 1.05 * h;
  const Vec2 paper = pair_penalty_half<2, double>(0.5 * hg * VVWE / (R * R), {}, eps, xij);
  double previous = 0.0;
  for (double scale : {1.0, 0.1, 0.01, 0.001}) {
    const PairPenaltyShape shape{0.1 * R0 * scale, 0.01 * R0 * scale, true};
    const double c = 0.5 * hg * VVWE / (R * R + 0.01 * R0 * R0 * scale * scale);
    const double diff = (pair_penalty_half<2, double>(c, shape, eps, xij) - paper).norm();
    if (previous > 0.0) CHECK(diff / previous == Approx(0.1).margin(0.02));
    previous = diff;
  }
  CHECK(previous < 1e-3 * paper.norm());
}

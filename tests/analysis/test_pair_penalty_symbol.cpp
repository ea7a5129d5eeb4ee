// The plane-wave symbol of the pairwise hourglass penalties (src/mfstab/pair_penalty.hpp), by AD of
// the force routine on a periodic patch (stiffness_blocks), against the closed form derived from
// the pair formula and written here independently (kernel constants typed in, not taken from
// weight_integral):
//   D_HG(k) = sum_j c_j x^_j x^_j^T [(1 - cos theta_j) - 1/2 (beta(k) . X_j) sin theta_j],
// theta_j = k . X_j, beta(k) = sum_j g_j sin theta_j (the corrected gradient's symbol), with
//   paper:     c_j = alpha V^2 W(R_j) E / R_j^2,
//   LAMMPS:    the same with alpha = hg reg_j / 2, reg = R^4 / ((R + 0.1h)(R + 0.01h)(R^2 +
//              0.01h^2)) (the mapping of pair_penalty.hpp, bond by bond),
//   SPHinXsys: c_j = xi V^2 G |W'(R_j)| / R_j.
// Then: the bracket is O(k^4) (long-wave speeds unchanged), and issue 25's acceptance: LAMMPS's
// shipped setting (hg = 10, h = 2.01 dx, spiky kernel, corrected gradient) is stable at zero
// prestress, and without hg has zero modes at (pi, 0) and (pi, pi).
#include "mfstab/dispersion.hpp"
#include "mfstab/stability.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace mfstab;
using Vec2 = Vec<2>;
using Mat2 = Mat<2>;

namespace {

constexpr double dx = 1e-3; // m
const StVenantKirchhoff material{1.0e6, 1.5e6};

DiscretisationSpec tlsph(PairPenaltyKind kind, double amplitude) {
  DiscretisationSpec s;
  s.dim = 2;
  s.integration = Integration::nodal;
  s.spacing = dx;
  s.kernel.weight = WeightKind::spiky;
  s.kernel.support_ratio = 2.01;
  s.kernel.pair_penalty = {kind, amplitude};
  return s;
}

ComplexMat<2> symbol(const DiscretisationSpec& s, const Vec2& k) {
  return dispersion_matrix<2>(stiffness_blocks<2>(s, material, Mat2::Identity()), k);
}

// The closed form above from the stencil of particle 0 of a periodic patch.
Mat2 closed_form(const DiscretisationSpec& s, const Vec2& k) {
  const InternalForce<2> patch(periodic_patch<2>(s, 7), s.kernel, material);
  const ReferenceStencil<2>& st = patch.stencil(0);
  const double h = s.kernel.support_ratio * dx, V = dx * dx, G = material.mu;
  const double E = G * (3.0 * material.lambda + 2.0 * G) / (material.lambda + G);
  Vec2 beta = Vec2::Zero();
  for (std::size_t j = 0; j < st.offset.size(); ++j)
    beta += st.grad[j] * std::sin(k.dot(st.offset[j]));
  Mat2 D = Mat2::Zero();
  const double a = s.kernel.pair_penalty.amplitude;
  for (std::size_t j = 0; j < st.offset.size(); ++j) {
    const Vec2 X = st.offset[j];
    const double R = X.norm(), q = R / h, theta = k.dot(X);
    if (R < 1e-12) continue;
    const double W = 10.0 / (M_PI * h * h) * std::pow(1.0 - q, 3);      // spiky, 2D, 1/m^2
    const double dW = 30.0 / (M_PI * h * h * h) * std::pow(1.0 - q, 2); // |W'|, 1/m^3
    const double reg = std::pow(R, 4) / ((R + 0.1 * h) * (R + 0.01 * h) * (R * R + 0.01 * h * h));
    double c = 0.0;
    switch (s.kernel.pair_penalty.kind) {
    case PairPenaltyKind::ganzenmueller:
      c = a * V * V * W * E / (R * R);
      break;
    case PairPenaltyKind::lammps:
      c = 0.5 * a * reg * V * V * W * E / (R * R);
      break;
    case PairPenaltyKind::sphinxsys:
      c = a * V * V * G * dW / R;
      break;
    case PairPenaltyKind::none:
      break;
    }
    const Vec2 e = X / R;
    D += c * e * e.transpose() * ((1.0 - std::cos(theta)) - 0.5 * beta.dot(X) * std::sin(theta));
  }
  return D;
}

} // namespace

TEST_CASE("pair penalty symbol: AD of the force equals the closed form, hg mapped to alpha",
          "[pair_penalty]") {
  const DiscretisationSpec off = tlsph(PairPenaltyKind::none, 0.0);
  for (const auto& [kind, amplitude] :
       {std::pair{PairPenaltyKind::ganzenmueller, 3.0}, std::pair{PairPenaltyKind::lammps, 10.0},
        std::pair{PairPenaltyKind::sphinxsys, 2.0}}) {
    CAPTURE(to_string(kind));
    const DiscretisationSpec s = tlsph(kind, amplitude);
    for (const Vec2& xi : {Vec2(1.0, 0.0), Vec2(1.0, 1.0), Vec2(0.3, 0.7), Vec2(-0.55, 0.2)}) {
      const Vec2 k = xi * M_PI / dx;
      const ComplexMat<2> D = symbol(s, k) - symbol(off, k);
      const Mat2 ref = closed_form(s, k);
      CHECK(D.imag().cwiseAbs().maxCoeff() < 1e-9 * ref.cwiseAbs().maxCoeff());
      CHECK((D.real() - ref).cwiseAbs().maxCoeff() < 1e-9 * ref.cwiseAbs().maxCoeff());
    }
  }
}

TEST_CASE("pair penalty symbol: O(k^4) at long waves, wave speeds unchanged", "[pair_penalty]") {
  const DiscretisationSpec s = tlsph(PairPenaltyKind::lammps, 10.0);
  const DiscretisationSpec off = tlsph(PairPenaltyKind::none, 0.0);
  const Vec2 dir = Vec2(0.8, 0.6);
  const double k1 = 0.02 * M_PI / dx;
  const double n1 = (symbol(s, dir * k1) - symbol(off, dir * k1)).norm();
  const double n2 = (symbol(s, dir * k1 / 2) - symbol(off, dir * k1 / 2)).norm();
  CHECK(n1 / n2 == Approx(16.0).epsilon(0.02)); // halving k divides the term by 2^4
  // relative to the elastic symbol, O(k^2): the long-wave speeds keep the material's
  const double elastic = symbol(off, dir * k1).norm();
  CHECK(n1 / elastic < 1e-2);
}

TEST_CASE("pair penalty symbol: LAMMPS's shipped setting stable at rest, zero modes without hg",
          "[pair_penalty]") {
  // hg = 10, h = 2.01 dx, spiky kernel, corrected gradient, nodal integration
  const StateAnalyser<2> with(tlsph(PairPenaltyKind::lammps, 10.0), material);
  const StateAnalyser<2> without(tlsph(PairPenaltyKind::none, 0.0), material);
  CHECK(with.analyse(Mat2::Identity()).verdict == Verdict::stable);
  CHECK(without.analyse(Mat2::Identity()).verdict == Verdict::neutral);
  const double scale = material.mu * dx * dx * std::pow(M_PI / dx, 2); // mu V0 |k|^2 at (pi, 0)
  for (const Vec2& xi : {Vec2(1.0, 0.0), Vec2(0.0, 1.0), Vec2(1.0, 1.0)}) {
    const Vec2 k = xi * M_PI / dx;
    const DiscretisationSpec off = tlsph(PairPenaltyKind::none, 0.0);
    const DiscretisationSpec on = tlsph(PairPenaltyKind::lammps, 10.0);
    const Eigen::SelfAdjointEigenSolver<Mat2> e0(symbol(off, k).real()), e1(symbol(on, k).real());
    CHECK(std::abs(e0.eigenvalues()(1)) < 1e-9 * scale); // both polarisations: zero energy
    CHECK(e1.eigenvalues()(0) > 1e-3 * scale);           // lifted by hg
  }
}

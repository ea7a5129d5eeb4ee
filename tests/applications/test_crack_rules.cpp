// The kernel's crack rules (particle_model.hpp, CrackRule): the visibility criterion and the
// diffraction rule of Organ, Fleming, Terry & Belytschko (1996). Checked against independent
// computations: the stencils hold exactly the neighbours an independent line-of-sight and bent-path
// count keeps; the Shepard gradients are the derivatives of the Shepard functions (finite
// differences) near the tip; diffraction makes the functions continuous across the shadow ray of
// the tip, where visibility makes them jump; the corrected gradients stay linearly complete; on the
// nanoplate the two rules bracket the strain energy and their gap closes with refinement.
#include "mfstab/arrangement.hpp"
#include "mfstab/internal_force.hpp"
#include "mfstab/nanoplate_scene.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <set>

using namespace mfstab;

namespace {

const double h = 1e-3;                                           // particle spacing (m)
const Vec<2> tip_a(3.3 * h, 6.43 * h), tip_b(8.7 * h, 6.43 * h); // the crack, inside the body

// A 12 x 12 triangle lattice with an interior crack and the given points as zero-volume
// evaluation points (their stencils carry the kernel there; they add no force).
InternalForce<2> probe(CrackRule rule, double lambda, GradientKind gradient,
                       const std::vector<Vec<2>>& points) {
  ParticleModel<2> m =
      make_lattice(Arrangement::triangles, 12, 12, h, Integration::stress_points, false);
  m.cracks.push_back({tip_a, tip_b});
  m.crack_rule = rule;
  m.diffraction_exponent = lambda;
  m.quadrature.clear();
  for (const Vec<2>& X : points)
    m.quadrature.push_back({X, 0.0, -1});
  KernelSettings ks;
  ks.gradient = gradient;
  return InternalForce<2>(std::move(m), ks, PaperHyperelastic{});
}

std::map<int, double> weights(const ReferenceStencil<2>& st) {
  std::map<int, double> w;
  for (std::size_t k = 0; k < st.particle.size(); ++k)
    w[st.particle[k]] = st.w[k];
  return w;
}

bool crosses(const Vec<2>& p, const Vec<2>& q) { // proper intersection with the crack
  auto side = [](const Vec<2>& a, const Vec<2>& b, const Vec<2>& c) {
    return (b(0) - a(0)) * (c(1) - a(1)) - (b(1) - a(1)) * (c(0) - a(0));
  };
  return side(p, q, tip_a) * side(p, q, tip_b) < 0.0 &&
         side(tip_a, tip_b, p) * side(tip_a, tip_b, q) < 0.0;
}

} // namespace

TEST_CASE("Crack rules: the stencils keep exactly the neighbours an independent count keeps",
          "[crack]") {
  std::vector<Vec<2>> points;
  for (double x = 1.05; x < 11.0; x += 0.37)
    for (double y = 4.11; y < 9.0; y += 0.29)
      points.push_back(Vec<2>(x * h, y * h));
  const double R0 = 2.0 * h;
  for (double lambda : {1.0, 2.0}) {
    const InternalForce<2> vis = probe(CrackRule::visibility, 1.0, GradientKind::corrected, points);
    const InternalForce<2> dif =
        probe(CrackRule::diffraction, lambda, GradientKind::corrected, points);
    const ParticleModel<2>& m = vis.model();
    int bent = 0;
    for (std::size_t q = 0; q < points.size(); ++q) {
      const Vec<2>& X = points[q];
      std::set<int> expect_vis, expect_dif;
      for (std::size_t J = 0; J < m.X.size(); ++J) {
        const double s0 = (m.X[J] - X).norm();
        if (!(s0 < R0)) continue;
        if (!crosses(X, m.X[J])) {
          expect_vis.insert(int(J)), expect_dif.insert(int(J));
          continue;
        }
        // around the nearer tip: r = ((s1 + s2)/s0)^lambda s0
        double r = 1e300;
        for (const Vec<2>& c : {tip_a, tip_b})
          r = std::min(r, std::pow(((m.X[J] - c).norm() + (X - c).norm()) / s0, lambda) * s0);
        if (r < R0) expect_dif.insert(int(J)), ++bent;
      }
      const ReferenceStencil<2>& sv = vis.stencil(q);
      const ReferenceStencil<2>& sd = dif.stencil(q);
      CHECK(std::set<int>(sv.particle.begin(), sv.particle.end()) == expect_vis);
      CHECK(std::set<int>(sd.particle.begin(), sd.particle.end()) == expect_dif);
      // linear completeness of the corrected gradients survives the bent weights
      Vec<2> sum_g = Vec<2>::Zero();
      Mat<2> moment = Mat<2>::Zero();
      for (std::size_t k = 0; k < sd.particle.size(); ++k)
        sum_g += sd.grad[k], moment += (m.X[sd.particle[k]] - X) * sd.grad[k].transpose();
      CHECK(sum_g.norm() * h < 1e-12);
      CHECK((moment - Mat<2>::Identity()).norm() < 1e-12);
    }
    INFO("lambda " << lambda);
    CHECK(bent > 20); // the rule kept neighbours across the crack near its tips
  }
}

TEST_CASE("Crack rules: diffracted Shepard gradients are the derivatives of the functions",
          "[crack]") {
  // points around the tip a, off the crack line, at 0.2 h to 1.6 h
  std::vector<Vec<2>> centres;
  for (double angle : {-2.6, -1.9, -0.7, 0.4, 1.3, 2.2, 2.9})
    for (double rho : {0.2, 0.7, 1.6})
      centres.push_back(tip_a + rho * h * Vec<2>(std::cos(angle), std::sin(angle)));
  const double delta = 1e-7 * h;
  for (double lambda : {1.0, 1.5, 2.0}) {
    std::vector<Vec<2>> points;
    for (const Vec<2>& X : centres)
      for (const Vec<2>& e : {Vec<2>(1, 0), Vec<2>(0, 1)})
        points.push_back(X + delta * e), points.push_back(X - delta * e);
    points.insert(points.end(), centres.begin(), centres.end());
    const InternalForce<2> f = probe(CrackRule::diffraction, lambda, GradientKind::shepard, points);
    double worst = 0.0;
    for (std::size_t c = 0; c < centres.size(); ++c) {
      const ReferenceStencil<2>& st = f.stencil(4 * centres.size() + c);
      for (int a = 0; a < 2; ++a) {
        std::map<int, double> plus = weights(f.stencil(4 * c + 2 * a)),
                              minus = weights(f.stencil(4 * c + 2 * a + 1));
        for (std::size_t k = 0; k < st.particle.size(); ++k) {
          const double fd = (plus[st.particle[k]] - minus[st.particle[k]]) / (2.0 * delta);
          worst = std::max(worst, std::abs(fd - st.grad[k](a)) * h);
        }
      }
    }
    INFO("lambda " << lambda << ": worst |finite difference - gradient| h = " << worst);
    CHECK(worst < 1e-6);
  }
}

TEST_CASE("Crack rules: diffraction is continuous across the tip's shadow ray, visibility jumps",
          "[crack]") {
  // particle J below the crack, behind tip a; the ray from X_J through the tip continues above the
  // crack line ahead of the tip: one side of it sees J past the tip, the other side through the crack
  const ParticleModel<2> lattice =
      make_lattice(Arrangement::triangles, 12, 12, h, Integration::stress_points, false);
  int J = -1;
  for (std::size_t I = 0; I < lattice.X.size(); ++I) {
    const Vec<2> d = lattice.X[I] - tip_a;
    if (d(0) > 0.3 * h && d(1) < -0.2 * h && d.norm() < 0.9 * h) J = int(I);
  }
  REQUIRE(J >= 0);
  const Vec<2> ray = (tip_a - lattice.X[J]).normalized(), normal(-ray(1), ray(0));
  const Vec<2> on_ray = tip_a + 0.5 * h * ray;
  const double eps = 1e-6 * h;
  const std::vector<Vec<2>> points = {on_ray + eps * normal, on_ray - eps * normal};
  for (CrackRule rule : {CrackRule::visibility, CrackRule::diffraction}) {
    const InternalForce<2> f = probe(rule, 1.0, GradientKind::corrected, points);
    const double w_plus = weights(f.stencil(0))[J], w_minus = weights(f.stencil(1))[J];
    INFO(to_string(rule) << ": w_J either side of the ray " << w_plus << ", " << w_minus);
    if (rule == CrackRule::visibility)
      CHECK(std::abs(w_plus - w_minus) > 1e-2); // one side does not see J at all
    else
      CHECK(std::abs(w_plus - w_minus) < 1e-4 * std::max(w_plus, w_minus));
  }
}

TEST_CASE("Crack rules: on the nanoplate visibility and diffraction bracket the strain energy and "
          "their gap closes with refinement",
          "[crack][nanoplate]") {
  NanoplateSettings p;
  p.atoms_x = 90, p.atoms_y = 108, p.crack_fraction = 0.5;
  p.strain = 0.001, p.steps = 1;
  p.validate();
  std::vector<double> gap;
  for (int n : {20, 40}) {
    double energy[2];
    for (CrackRule rule : {CrackRule::visibility, CrackRule::diffraction}) {
      NanoplateSettings q = p;
      q.crack_rule = rule;
      const NanoplateModel m = build_nanoplate(q, n);
      const NanoplateRun r = run_nanoplate(m, q, load_path(q));
      energy[int(rule)] = r.steps.back().energy - r.steps.front().energy;
    }
    INFO(n << " particles a side: strain energy visibility " << energy[0] << ", diffraction "
           << energy[1] << " epsilon");
    // the bent kernels keep couplings near the tips that visibility cuts: a stiffer plate
    CHECK(energy[0] < energy[1]);
    gap.push_back(energy[1] / energy[0] - 1.0);
  }
  INFO("relative gap " << gap[0] << " (20 a side), " << gap[1] << " (40 a side)");
  CHECK(gap[1] < 0.75 * gap[0]);
}

// The option combinations of the internal force, for the tests that prove the solver's paths equal
// to the analysis' (test_force_paths.cpp: forces, F_q, P_q, history; test_tangent_paths.cpp:
// tangents): every combination InternalForce is offered, refused ones included, and the 2D
// option table (option_combination.hpp) at each of its supports; the small models they are built
// on and a seeded non-affine state.
#pragma once

#include "option_combination.hpp"

#include "mfstab/arrangement.hpp"
#include "mfstab/history_material.hpp"
#include "mfstab/internal_force.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace mfstab::test {

enum class Cracks { none, visibility, diffraction };

struct Case {
  int dim;
  KernelFrame frame;
  Integration integration;
  Arrangement arrangement;
  WeightKind weight;
  GradientKind gradient;
  EulerianSupport support;
  double alpha; // stabilisation
  bool periodic;
  int planes; // mirror planes X_a = 0 for a < planes
  Cracks cracks;
  bool j2;              // J2 plasticity (history), else Neo-Hookean
  double support_ratio; // R0 / h

  KernelSettings kernel() const {
    KernelSettings k;
    k.frame = frame, k.weight = weight, k.gradient = gradient, k.eulerian_support = support;
    k.support_ratio = support_ratio, k.stabilisation = alpha;
    return k;
  }
  std::string name() const {
    const char* crack[] = {"none", "visibility", "diffraction"};
    return std::to_string(dim) + "D " + to_string(frame) + "/" + to_string(integration) + "/" +
           to_string(arrangement) + "/" + to_string(weight) + "/" + to_string(gradient) + "/" +
           to_string(support) + "/alpha=" + num(alpha) + (periodic ? "/periodic" : "/free") +
           "/planes=" + std::to_string(planes) + "/cracks=" + crack[int(cracks)] +
           (j2 ? "/J2" : "/neo-Hookean") + "/R0=" + num(support_ratio) + "h";
  }
  /// The rule of the solver that refuses this combination (a phrase of its message), or "".
  std::string refusal() const {
    if (frame == KernelFrame::eulerian && gradient == GradientKind::sph) return "gradient 'sph'";
    if (alpha > 0.0 && (frame != KernelFrame::lagrangian || gradient != GradientKind::corrected))
      return "offered for the Lagrangian kernel with corrected gradients only";
    if (cracks != Cracks::none && (dim != 2 || frame != KernelFrame::lagrangian))
      return "supported for the 2D Lagrangian kernel only";
    if (planes > 0 && periodic) return "mirror (symmetry) planes with periodic directions";
    if (planes > 0 && cracks != Cracks::none) return "mirror (symmetry) planes with cracks";
    return "";
  }
};

/// Every combination, refused ones included (Eulerian support varied for the Eulerian kernel
/// only, which alone reads it).
inline std::vector<Case> all_cases(int dim) {
  std::vector<Arrangement> arrangements = {Arrangement::centre};
  if (dim == 2) arrangements.push_back(Arrangement::triangles);
  if (dim == 3) arrangements.push_back(Arrangement::tetrahedra);
  std::vector<Case> out;
  for (KernelFrame fr : {KernelFrame::lagrangian, KernelFrame::eulerian})
    for (Integration in : {Integration::nodal, Integration::stress_points})
      for (Arrangement ar : arrangements)
        for (WeightKind w : all_weight_kinds)
          for (GradientKind g : {GradientKind::corrected, GradientKind::shepard, GradientKind::sph})
            for (EulerianSupport su : {EulerianSupport::fixed, EulerianSupport::scaled})
              for (double alpha : {0.0, 0.7})
                for (bool periodic : {true, false})
                  for (int planes = 0; planes <= dim; ++planes)
                    for (Cracks cr : {Cracks::none, Cracks::visibility, Cracks::diffraction})
                      for (bool j2 : {false, true}) {
                        if (fr == KernelFrame::lagrangian && su == EulerianSupport::scaled)
                          continue;
                        out.push_back(
                            {dim, fr, in, ar, w, g, su, alpha, periodic, planes, cr, j2, 2.1});
                      }
  return out;
}

/// The 2D option table (option_combination.hpp) at its supports R0/h = 1.5, 2, 2.7 with every
/// weight, on a periodic and on a free block (no stabilisation, planes or cracks; Neo-Hookean).
inline std::vector<Case> table_cases() {
  std::vector<Case> out;
  for (const Combination& t :
       all_combinations({1.5, 2.0, 2.7}, {all_weight_kinds.begin(), all_weight_kinds.end()}))
    for (bool periodic : {true, false})
      out.push_back({2, t.frame, t.integration, t.arrangement, t.weight, t.gradient,
                     EulerianSupport::fixed, 0.0, periodic, 0, Cracks::none, false, t.support});
  return out;
}

template <int dim>
ParticleModel<dim> build_model(const Case& c) {
  const double h = 1e-3;
  // a periodic cell at least twice the support wide (n h >= 2 R0)
  const int periodic_n = std::max(5, int(std::floor(2.0 * c.support_ratio)) + 1);
  const int n = c.periodic ? periodic_n : dim == 3 ? 3 : 4;
  ParticleModel<dim> m;
  if constexpr (dim == 1)
    m = make_chain(2 * n, h, c.integration, c.periodic);
  else if constexpr (dim == 2)
    m = make_lattice(c.arrangement, n, n, h, c.integration, c.periodic);
  else
    m = make_lattice(c.arrangement, n, n, n, h, c.integration, c.periodic);
  for (int a = 0; a < c.planes; ++a)
    m.mirrors.mirrored[a] = true; // the planes X_a = 0 through the block's lower faces
  if (c.cracks != Cracks::none) {
    // off the lattice's lines and diagonals; in the free block an edge crack (one tip)
    Vec<dim> a = Vec<dim>::Constant(1.3 * h), b = Vec<dim>::Constant(2.6 * h);
    a(0) = c.periodic ? 1.2 * h : -0.5 * h;
    b(dim - 1) = c.periodic ? 3.1 * h : 2.1 * h;
    m.cracks.push_back({a, b, c.periodic, true});
    m.crack_rule = c.cracks == Cracks::visibility ? CrackRule::visibility : CrackRule::diffraction;
    m.diffraction_exponent = 2.0;
  }
  return m;
}

template <int dim>
InternalForce<dim> build_force(const Case& c) {
  if (!c.j2) return InternalForce<dim>(build_model<dim>(c), c.kernel(), NeoHookean{1e9, 2e9});
  auto j2 = std::make_shared<J2HistoryMaterial>(J2Plasticity{});
  return InternalForce<dim>(build_model<dim>(c), c.kernel(), j2->elastic_equivalent(), j2);
}

/// x = F0 X + u, u seeded in +-0.04 h per component (none normal to a mirror plane a particle
/// lies on), the cell deformed by F0; `share` scales the perturbation and the stretch.
template <int dim>
Configuration<dim> perturbed_state(const InternalForce<dim>& force, double share, unsigned seed) {
  const ParticleModel<dim>& m = force.model();
  Mat<dim> F0 = Mat<dim>::Identity();
  const double stretch[3] = {0.06, -0.05, 0.03};
  for (int a = 0; a < dim; ++a)
    F0(a, a) += share * stretch[a];
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.04 * m.spacing, 0.04 * m.spacing);
  Configuration<dim> c;
  c.cell_deformation = F0;
  for (const Vec<dim>& X : m.X) {
    Vec<dim> d;
    for (int a = 0; a < dim; ++a)
      d(a) = m.mirrors.on_plane(X, a, force.plane_tolerance()) ? 0.0 : share * u(rng);
    c.x.push_back(F0 * X + d);
  }
  return c;
}

} // namespace mfstab::test

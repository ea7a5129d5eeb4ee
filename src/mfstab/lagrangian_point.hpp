// One quadrature point of the Lagrangian kernel (internal_force.hpp; included from there): its
// deformation gradient (eq. 15), stress and forces (eq. 8), and the non-affine stabilisation
// (stabilisation.hpp). Templated on the scalar: contribution<S>() runs these lines with automatic-
// differentiation numbers for the analysis, and assemble() runs them with doubles for the solver,
// on the stencils' flat arrays (flat_start_, flat_particle_, flat_grad_, flat_mirror_: point q's
// entries end to end, streamed from memory) in either case.
#pragma once

#include "mfstab/internal_force.hpp"

namespace mfstab {

template <int dim>
template <class S, class Positions>
void InternalForce<dim>::lagrangian_contribution(std::size_t q, const Positions& pos,
                                                 const Configuration<dim>& cfg,
                                                 QuadratureContribution<dim, S>& out,
                                                 const double* h_in, double* h_out) const {
  const ReferenceStencil<dim>& st = stencil_[q];
  const Mat<dim> cell_now = cfg.cell_deformation * model_.box.cell;
  lagrangian_stress<S>(q, pos, cfg.x, cell_now, out.F, out.P, h_in, h_out);
  // eq. 8 with the first Piola-Kirchhoff stress on the reference volume: G = V_q P_q
  const Mat<dim, S> G = out.P * S(model_.quadrature[q].volume);
  out.particle.resize(st.particle.size());
  out.force.resize(st.particle.size());
  lagrangian_forces<S>(q, G, [&](std::size_t j, int J, const Vec<dim, S>& f) {
    out.particle[j] = J;
    out.force[j] = f;
  });
  if (stabilisation_.active())
    stabilise<S>(q, pos, cfg.x, cell_now, out.F, [&](std::size_t k, const Vec<dim, S>& f) {
      out.force[k] += to_particle<S>(st, k, f); // S_m (a + b) = S_m a + S_m b exactly
    });
  if (pair_penalty_.active())
    penalise_pairs<S>(q, pos, cfg.x, cell_now, out.F, [&](std::size_t k, const Vec<dim, S>& f) {
      out.force[k] += to_particle<S>(st, k, f);
    });
}

template <int dim>
template <class S, class Positions>
void InternalForce<dim>::lagrangian_stress(std::size_t q, const Positions& pos,
                                           const std::vector<Vec<dim>>& x, const Mat<dim>& cell_now,
                                           Mat<dim, S>& F, Mat<dim, S>& P, const double* h_in,
                                           double* h_out) const {
  F = lagrangian_deformation_gradient<S>(q, pos, x, cell_now);
  if (!(value_of(F.determinant()) > 0.0))
    throw DegenerateDiscretisation("det F = " + num(value_of(F.determinant())) + " at " +
                                   describe(q) + ": must be positive");
  const Mat<3, S> P3 = point_stress<S>(embed_in_3d<dim, S>(F), h_in, h_out);
  P = P3.template topLeftCorner<dim, dim>();
}

template <int dim>
template <class S, class Positions>
Mat<dim, S> InternalForce<dim>::lagrangian_deformation_gradient(std::size_t q, const Positions& pos,
                                                                const std::vector<Vec<dim>>& x,
                                                                const Mat<dim>& cell_now) const {
  // F = I + sum_J (u_J - u_q) (x) g_J = sum_J (x_J + image - c) (x) g_J + C_q (eq. 15): c (any
  // constant, here the first neighbour) drops out since sum_J g_J = 0, and keeps round-off
  // independent of the distance to the origin.
  // The sum runs in a flat array of dim*dim scalars with the entry's kind (plain, mirror image,
  // periodic image) decided once per point: the same operations in the same order as
  // entry_offset() followed by F += d (x) g, so the same bits, without a matrix temporary per
  // neighbour.
  const ReferenceStencil<dim>& st = stencil_[q];
  const Vec<dim> c = entry_point(st, 0, x, cell_now);
  std::array<S, dim * dim> a;
  for (int i = 0; i < dim; ++i)
    for (int j = 0; j < dim; ++j)
      a[i * dim + j] = S(st.deformation_offset(i, j));
  const std::size_t begin = flat_start_[q], n = flat_start_[q + 1] - begin;
  const bool mirrored = st.any_mirror;
  const Vec<dim>& plane = model_.mirrors.position;
  auto add = [&](const Vec<dim, S>& xJ, const Vec<dim>& shift, unsigned m, const Vec<dim>& g) {
    for (int i = 0; i < dim; ++i) {
      // (R_m x_J - c)_i, or (x_J + (cell image - c))_i for a periodic image
      S d;
      if (m >> i & 1u)
        d = S(S(2.0 * plane(i)) - xJ(i)) - c(i);
      else
        d = xJ(i) + shift(i);
      for (int j = 0; j < dim; ++j)
        a[i * dim + j] += d * g(j);
    }
  };
  if (!periodic_) {
    const Vec<dim> minus_c = -c;
    for (std::size_t j = 0; j < n; ++j)
      add(pos(flat_particle_[begin + j]), minus_c, mirrored ? flat_mirror_[begin + j] : 0u,
          flat_grad_[begin + j]);
  } else {
    for (std::size_t j = 0; j < n; ++j) {
      const unsigned m = mirrored ? flat_mirror_[begin + j] : 0u; // a mirror image: R_m x_J - c
      const Vec<dim> shift = m ? -c : Vec<dim>(cell_now * st.image[j].template cast<double>() - c);
      add(pos(flat_particle_[begin + j]), shift, m, flat_grad_[begin + j]);
    }
  }
  Mat<dim, S> F;
  for (int i = 0; i < dim; ++i)
    for (int j = 0; j < dim; ++j)
      F(i, j) = a[i * dim + j];
  return F;
}

template <int dim>
template <class S, class Sink>
void InternalForce<dim>::lagrangian_forces(std::size_t q, const Mat<dim, S>& G,
                                           const Sink& sink) const {
  const std::size_t begin = flat_start_[q], n = flat_start_[q + 1] - begin;
  const bool mirrored = stencil_[q].any_mirror;
  quadrature_forces<S>(
      G, n, [&](std::size_t j) -> const Vec<dim>& { return flat_grad_[begin + j]; },
      [&](std::size_t j, const Vec<dim, S>& f) {
        const std::size_t k = begin + j;
        if (!mirrored || flat_mirror_[k] == 0)
          sink(j, flat_particle_[k], f);
        else
          sink(j, flat_particle_[k], MirrorPlanes<dim>::reflect_vector(f, flat_mirror_[k]));
      });
}

template <int dim>
template <class S, class Positions, class Sink>
S InternalForce<dim>::stabilise(std::size_t q, const Positions& pos, const std::vector<Vec<dim>>& x,
                                const Mat<dim>& cell_now, const Mat<dim, S>& F,
                                const Sink& sink) const {
  const ReferenceStencil<dim>& st = stencil_[q];
  // positions relative to the first neighbour, as in lagrangian_deformation_gradient, so that
  // F = sum_k y_k (x) g_k with the same round-off
  const Vec<dim> c = entry_point(st, 0, x, cell_now);
  auto y = [&](std::size_t k) { return entry_offset<S>(q, k, pos, cell_now, c); };
  return stabilisation_.template point<S>(q, st, F, y, sink);
}

template <int dim>
template <class S, class Positions, class Sink>
void InternalForce<dim>::penalise_pairs(std::size_t q, const Positions& pos,
                                        const std::vector<Vec<dim>>& x, const Mat<dim>& cell_now,
                                        const Mat<dim, S>& F, const Sink& sink) const {
  // positions relative to the first neighbour, as stabilise(): x_ij = y_j - y_i exactly
  const Vec<dim> c = entry_point(stencil_[q], 0, x, cell_now);
  auto y = [&](std::size_t k) { return entry_offset<S>(q, k, pos, cell_now, c); };
  pair_penalty_.template point<S>(q, stencil_[q], F, y, sink);
}

template <int dim>
template <class S, class Positions>
Vec<dim, S> InternalForce<dim>::entry_offset(std::size_t q, std::size_t j, const Positions& pos,
                                             const Mat<dim>& cell_now, const Vec<dim>& c) const {
  const std::size_t k = flat_start_[q] + j;
  const Vec<dim, S> xJ = pos(flat_particle_[k]);
  if (!flat_mirror_.empty() && flat_mirror_[k] != 0) // R_m x_J - c
    return Vec<dim, S>(model_.mirrors.reflect_point(xJ, flat_mirror_[k]) - c.template cast<S>());
  if (!periodic_) return Vec<dim, S>(xJ - c.template cast<S>());
  const Vec<dim> shift = cell_now * stencil_[q].image[j].template cast<double>() - c;
  return Vec<dim, S>(xJ + shift.template cast<S>());
}

} // namespace mfstab

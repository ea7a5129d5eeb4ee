// The exact tangent of the internal force, K = d f_int / d x, one quadrature point at a time, by
// forward-mode automatic differentiation of InternalForce::contribution (the routine the solver
// integrates): chunks of 8 directions (Eigen's AutoDiffScalar) over the point's local unknowns.
//
// The local unknowns of quadrature point q are the particles its contribution depends on: its
// reference stencil (Lagrangian kernel: F and the gradients; stress points: their motion, eq. 2)
// and, for the Eulerian kernel, its current neighbours.
#pragma once

#include "mfstab/internal_force.hpp"

#include <unsupported/Eigen/AutoDiff>

#include <algorithm>

#include <vector>

namespace mfstab {

template <int dim>
struct LocalTangent {
  std::vector<int> receivers;   // particles receiving force from q
  std::vector<int> sources;     // particles whose positions q depends on
  std::vector<Mat<dim>> blocks; // d f_receiver / d x_source, index r * sources.size() + s
};

/// Scratch space reused between calls (one per thread).
struct TangentScratch {
  std::vector<int> slot; // particle -> local index, -1 when not local
};

/// Local tangent of quadrature point q at configuration c; `search` = force.current_search(c) for
/// the Eulerian kernel, nullptr for the Lagrangian. With only_receiver >= 0 the blocks of the other
/// receivers are left zero. Throws DegenerateDiscretisation as the force does.
template <int dim>
LocalTangent<dim> quadrature_tangent(const InternalForce<dim>& force, std::size_t q,
                                     const Configuration<dim>& c,
                                     const NeighbourSearch<dim>* search, TangentScratch& scratch,
                                     int only_receiver = -1);

/// The local unknowns of q (see above).
template <int dim>
std::vector<int> quadrature_sources(const InternalForce<dim>& force, std::size_t q,
                                    const Configuration<dim>& c,
                                    const NeighbourSearch<dim>* search);

// ---- implementation (in the header so that each caller's translation unit inlines the AD) ----

namespace tangent_detail {
using Derivatives = Eigen::Matrix<double, 8, 1>; // one chunk of forward-mode directions
using AD = Eigen::AutoDiffScalar<Derivatives>;
constexpr int chunk = 8;
} // namespace tangent_detail

template <int dim>
std::vector<int> quadrature_sources(const InternalForce<dim>& force, std::size_t q,
                                    const Configuration<dim>& c,
                                    const NeighbourSearch<dim>* search) {
  const ParticleModel<dim>& m = force.model();
  const ReferenceStencil<dim>& st = force.stencil(q);
  std::vector<int> dofs;
  auto add = [&](int j) { // once each (a particle and its mirror images are one unknown)
    if (std::find(dofs.begin(), dofs.end(), j) == dofs.end()) dofs.push_back(j);
  };
  if (force.settings().frame == KernelFrame::lagrangian) {
    if (!st.any_mirror) return st.particle;
    for (int j : st.particle)
      add(j);
    return dofs;
  }
  if (m.quadrature[q].is_stress_point())
    for (int j : st.particle)
      add(j);
  else
    dofs.push_back(m.quadrature[q].particle);
  auto value_pos = [&](int J) -> const Vec<dim>& { return c.x[J]; };
  const Vec<dim> xq =
      force.template quadrature_position<double>(q, value_pos, c.cell_deformation * m.box.cell);
  // the current neighbours and their mirror images (a superset of the force's: no plane test)
  m.mirrors.for_each_neighbour(
      *search, xq, m.X, -1.0,
      [&](int j, const Vec<dim>&, const Eigen::Matrix<int, dim, 1>&, unsigned) { add(j); });
  return dofs;
}

template <int dim>
LocalTangent<dim>
quadrature_tangent(const InternalForce<dim>& force, std::size_t q, const Configuration<dim>& c,
                   const NeighbourSearch<dim>* search, TangentScratch& scratch, int only_receiver) {
  LocalTangent<dim> t;
  t.sources = quadrature_sources<dim>(force, q, c, search);
  std::vector<int>& slot = scratch.slot;
  if (slot.size() < c.x.size()) slot.assign(c.x.size(), -1);
  for (std::size_t k = 0; k < t.sources.size(); ++k)
    slot[t.sources[k]] = static_cast<int>(k);
  const int ndof = static_cast<int>(t.sources.size()) * dim;
  QuadratureContribution<dim, tangent_detail::AD> qc;
  for (int first = 0; first < ndof; first += tangent_detail::chunk) {
    // derivative slot s <-> unknown first + s = (source (first + s) / dim, component (first + s) %
    // dim)
    auto pos = [&](int J) {
      Vec<dim, tangent_detail::AD> x;
      for (int a = 0; a < dim; ++a) {
        x(a) = tangent_detail::AD(c.x[J](a), tangent_detail::Derivatives::Zero());
        const int s = slot[J] * dim + a - first;
        if (slot[J] >= 0 && s >= 0 && s < tangent_detail::chunk) x(a).derivatives()(s) = 1.0;
      }
      return x;
    };
    force.template contribution<tangent_detail::AD>(q, pos, c, search, qc);
    if (first == 0) {
      t.receivers = qc.particle;
      t.blocks.assign(t.receivers.size() * t.sources.size(), Mat<dim>::Zero());
    }
    for (std::size_t r = 0; r < qc.particle.size(); ++r) {
      if (only_receiver >= 0 && qc.particle[r] != only_receiver) continue;
      for (int s = 0; s < tangent_detail::chunk && first + s < ndof; ++s) {
        const int src = (first + s) / dim, b = (first + s) % dim;
        for (int a = 0; a < dim; ++a)
          t.blocks[r * t.sources.size() + src](a, b) += qc.force[r](a).derivatives()(s);
      }
    }
  }
  for (int J : t.sources)
    slot[J] = -1;
  return t;
}

} // namespace mfstab

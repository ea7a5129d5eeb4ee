// The exact tangent of the internal force, K = d f_int / d x, one quadrature point at a time, by
// forward-mode automatic differentiation of InternalForce::contribution (the routine the solver
// integrates): chunks of 8 directions (Eigen's AutoDiffScalar) over the point's local unknowns.
//
// The local unknowns of quadrature point q are the particles its contribution depends on: its
// reference stencil (Lagrangian kernel: F and the gradients; stress points: their motion, eq. 2)
// and, for the Eulerian kernel, its current neighbours.
#pragma once

#include "mfstab/internal_force.hpp"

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

} // namespace mfstab

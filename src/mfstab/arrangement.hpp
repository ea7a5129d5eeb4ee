// Regular particle arrangements with their quadrature points and volumes.
//
//   chain          1D, particles at i h, stress points at the midpoints (i + 1/2) h;
//                  V^M = V^S = h/2 (the Voronoi cells of the combined set), V^0 = h.
//   square/centre  2D square lattice, stress points at the cell centres; the combined set is a
//                  square lattice rotated by 45 degrees, so V^M = V^S = h^2/2, V^0 = h^2.
//   cubic/centre   3D simple cubic lattice, stress points at the cube centres (V^M = V^S = h^3/2).
//   tetrahedra     3D simple cubic lattice, each cube split into the six tetrahedra around its
//                  diagonal from (0,0,0) to (1,1,1) (Kuhn's triangulation, the same in every cube,
//                  so the lattice stays one particle per cell); stress points and volumes by the
//                  finite-element mapping: V^S = (101/128) h^3/6 at each centroid.
//   triangles      2D square lattice, each cell split into two triangles along the diagonal from
//                  (0,0) to (1,1); stress points and volumes by the finite-element mapping
//                  (eq. 11-12): V^S = h^2/3 at each centroid, V^M = h^2/3, V^0 = h^2.
// Nodal integration (eq. 7) keeps only the particles, with V^M = V^0. All arrangements can be
// periodic (a cell of n1 x n2 lattice cells, n h wide) or free-standing blocks of n + 1 particles
// per side.
#pragma once

#include "mfstab/finite_element_mapping.hpp"
#include "mfstab/particle_model.hpp"

#include <string>

namespace mfstab {

/// centre: cell-centre stress points (2D square, 3D cubic); triangles: 2D only; tetrahedra: 3D
/// only.
enum class Arrangement { centre, triangles, tetrahedra };
constexpr std::array<EnumName<Arrangement>, 3> names_of(Arrangement) {
  return {{{Arrangement::centre, "centre"},
           {Arrangement::triangles, "triangles", "2D"},
           {Arrangement::tetrahedra, "tetrahedra", "3D"}}};
}

/// 1D chain of n cells of spacing h (m). Periodic: n particles; free: n + 1 particles.
ParticleModel<1> make_chain(int n, double h, Integration integration, bool periodic);

/// 2D square lattice of n1 x n2 cells with cell-centre stress points (or nodal integration).
ParticleModel<2> make_square_lattice(int n1, int n2, double h, Integration integration,
                                     bool periodic);

/// 3D simple cubic lattice of n1 x n2 x n3 cells with stress points at the cube centres: the
/// combined set is a body-centred cubic lattice whose Voronoi cells (truncated octahedra) all hold
/// h^3/2, so V^M = V^S = h^3/2, V^0 = h^3 (shares of 1/2, 1/4, 1/8 on free faces, edges, corners).
ParticleModel<3> make_cubic_lattice(int n1, int n2, int n3, double h, Integration integration,
                                    bool periodic);

/// The triangle mesh of an n1 x n2 square lattice (two triangles per cell).
SimplexMesh<2> make_triangulated_lattice_mesh(int n1, int n2, double h, bool periodic);

/// The tetrahedral mesh of an n1 x n2 x n3 cubic lattice (six Kuhn tetrahedra per cube).
SimplexMesh<3> make_tetrahedral_lattice_mesh(int n1, int n2, int n3, double h, bool periodic);

/// Either 2D arrangement by name (centre, triangles).
ParticleModel<2> make_lattice(Arrangement arrangement, int n1, int n2, double h,
                              Integration integration, bool periodic);
/// Either 3D arrangement by name (centre, tetrahedra).
ParticleModel<3> make_lattice(Arrangement arrangement, int n1, int n2, int n3, double h,
                              Integration integration, bool periodic);

} // namespace mfstab

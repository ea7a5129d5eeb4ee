// Finite-element mapping of stress points and volumes (paper section 2.4, eq. 11-12).
//
// Each simplex (triangle in 2D, tetrahedron in 3D, segment in 1D) is the image of an equilateral
// parent simplex under the linear map X(xi) = sum_J N_J(xi) X_J (eq. 11). The stress point sits at
// the image of the parent centroid; its volume is det(dX/dxi) times the volume of the centroid's
// Voronoi cell in the parent (eq. 12), and each vertex receives det(dX/dxi) times its own parent
// Voronoi cell. In the equilateral parent of dimension d the Voronoi cell of a vertex is the corner
// simplex cut off at half the vertex-centroid distance, a fraction s^d of the parent with s = d /
// (2 (d + 1)):
//   d = 1: vertex 1/4, centroid 1/2;  d = 2: vertex 1/9, centroid 2/3;  d = 3: vertex 27/512,
//   centroid 101/128.
// Volumes therefore add up to the body exactly. The lumped mass volume V^0 of a particle is 1/(d+1)
// of every adjacent element.
//
// Example:
//   SimplexMesh<2> mesh{nodes, triangles};
//   ParticleModel<2> model = model_from_mesh(mesh, Integration::stress_points, h);
#pragma once

#include "mfstab/particle_model.hpp"

#include <array>
#include <vector>

namespace mfstab {

template <int dim>
struct SimplexMesh {
  std::vector<Vec<dim>> nodes;
  std::vector<std::array<int, dim + 1>> elements;
  PeriodicBox<dim> box; // for periodic meshes: element vertices are taken as minimal images
};

/// Fraction of the parent simplex's volume in the Voronoi cell of one vertex: (d / (2 (d + 1)))^d.
double parent_vertex_fraction(int d);
/// Fraction in the Voronoi cell of the centroid: 1 - (d + 1) * parent_vertex_fraction(d).
double parent_centroid_fraction(int d);

template <int dim>
struct MappedQuadrature {
  std::vector<Vec<dim>> stress_point;       // eq. (11): element centroids
  std::vector<double> stress_point_volume;  // eq. (12)
  std::vector<double> particle_volume;      // V^M of each node
  std::vector<double> particle_mass_volume; // V^0 of each node
};

/// Applies eq. (11)-(12) to every element: stress points at the centroids (m), volumes (m^dim). Throws DegenerateDiscretisation for an inverted or
/// degenerate element (naming it, its vertices and its volume) and InvalidInput for a bad node
/// index.
template <int dim>
MappedQuadrature<dim> map_stress_points(const SimplexMesh<dim>& mesh);

/// A particle model on the mesh nodes: stress points by the mapping, or nodal integration with V^0.
template <int dim>
ParticleModel<dim> model_from_mesh(const SimplexMesh<dim>& mesh, Integration integration,
                                   double spacing);

} // namespace mfstab

// Reading Gmsh meshes (.msh, ASCII formats 2.2 and 4.1): nodes and linear triangles (element type
// 2) or tetrahedra (type 4); other element types (points, lines, the boundary's triangles of a
// tetrahedral mesh) are skipped. A 2D mesh must lie in the plane z = const.
#pragma once

#include "mfstab/finite_element_mapping.hpp"

#include <string>

namespace mfstab {

/// 3 if the file holds tetrahedra, 2 if it holds triangles only. Throws InvalidInput with the file
/// and line on a malformed file.
int gmsh_dimension(const std::string& path);

template <int dim>
SimplexMesh<dim> read_gmsh(const std::string& path);

/// Nodes on the boundary of a simplex mesh: on a facet (edge in 2D, face in 3D) of a single
/// element.
template <int dim>
std::vector<int> boundary_nodes(const SimplexMesh<dim>& mesh);

/// The mean element edge length (m): the mesh's characteristic spacing h.
template <int dim>
double mean_edge_length(const SimplexMesh<dim>& mesh);

} // namespace mfstab

// The whole body's mesh from the mesh of its modelled part and its symmetry planes
// (mirror_planes.hpp): the part and its reflections across every set of planes, the nodes on a
// plane shared (a node on plane a is its own image across a), each reflected element's vertices
// reordered so that all elements keep one orientation. The first nodes are the part's own, in
// its order. It gives the whole-body model that a model with mirror images must equal under
// symmetric motion (the check of a quarter Taylor bar against the full bar on the same mesh).
//
// Example:
//   MirrorPlanes<3> planes;  planes.mirrored = {true, true, false};
//   SimplexMesh<3> full = unfold_mesh<3>(quarter_mesh, planes, 1e-9);
#pragma once

#include "mfstab/finite_element_mapping.hpp"
#include "mfstab/mirror_planes.hpp"

namespace mfstab {

/// The part reflected across every mask of `planes` (nodes within tol of a plane lie on it, m).
template <int dim>
SimplexMesh<dim> unfold_mesh(const SimplexMesh<dim>& part, const MirrorPlanes<dim>& planes,
                             double tol);

} // namespace mfstab

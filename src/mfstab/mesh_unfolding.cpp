#include "mfstab/mesh_unfolding.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace mfstab {

template <int dim>
SimplexMesh<dim> unfold_mesh(const SimplexMesh<dim>& part, const MirrorPlanes<dim>& planes,
                             double tol) {
  if (part.box.any_periodic())
    throw InvalidInput("unfolding a periodic mesh across symmetry planes: not offered");
  const std::size_t n = part.nodes.size();
  for (int a = 0; a < dim; ++a) { // the part lies on one side of each plane
    if (!planes.mirrored[a]) continue;
    double lo = INFINITY, hi = -INFINITY;
    for (const Vec<dim>& X : part.nodes)
      lo = std::min(lo, X(a) - planes.position(a)), hi = std::max(hi, X(a) - planes.position(a));
    if (lo < -tol && hi > tol)
      throw InvalidInput("unfolding across the plane X_" + std::to_string(a) + " = " +
                         num(planes.position(a)) + " m: the mesh has nodes on both sides of it (" +
                         num(lo) + " to " + num(hi) +
                         " m off it); a mesh of the modelled part alone is unfolded");
  }
  std::vector<unsigned> on(n, 0); // the planes each node lies on
  for (std::size_t i = 0; i < n; ++i)
    for (int a = 0; a < dim; ++a)
      if (planes.on_plane(part.nodes[i], a, tol)) on[i] |= 1u << a;
  std::vector<unsigned> masks{0u};
  for (unsigned m : planes.masks())
    masks.push_back(m);
  // node i's image under mask m is node i's image under m without the planes i lies on
  std::vector<std::vector<int>> id(std::size_t(1) << dim, std::vector<int>(n, -1));
  SimplexMesh<dim> whole;
  for (unsigned m : masks)
    for (std::size_t i = 0; i < n; ++i) {
      const unsigned c = m & ~on[i];
      if (id[c][i] < 0) {
        id[c][i] = int(whole.nodes.size());
        whole.nodes.push_back(planes.reflect_point(part.nodes[i], c));
      }
    }
  for (unsigned m : masks) {
    int reflections = 0;
    for (int a = 0; a < dim; ++a)
      reflections += (m >> a) & 1u;
    for (const std::array<int, dim + 1>& e : part.elements) {
      std::array<int, dim + 1> r;
      for (int v = 0; v <= dim; ++v)
        r[v] = id[m & ~on[e[v]]][e[v]];
      if (reflections % 2 == 1) std::swap(r[0], r[1]); // a reflection reverses the orientation
      whole.elements.push_back(r);
    }
  }
  return whole;
}

template SimplexMesh<1> unfold_mesh(const SimplexMesh<1>&, const MirrorPlanes<1>&, double);
template SimplexMesh<2> unfold_mesh(const SimplexMesh<2>&, const MirrorPlanes<2>&, double);
template SimplexMesh<3> unfold_mesh(const SimplexMesh<3>&, const MirrorPlanes<3>&, double);

} // namespace mfstab

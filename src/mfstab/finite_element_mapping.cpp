#include "mfstab/finite_element_mapping.hpp"

#include <cmath>

namespace mfstab {

double parent_vertex_fraction(int d) {
  return std::pow(d / (2.0 * (d + 1)), d);
}
double parent_centroid_fraction(int d) {
  return 1.0 - (d + 1) * parent_vertex_fraction(d);
}

namespace {

// Vertices of the equilateral parent simplex with unit edge: the parent configuration of Figure 3.
template <int dim>
std::array<Vec<dim>, dim + 1> equilateral_parent() {
  std::array<Vec<dim>, dim + 1> v;
  for (auto& p : v)
    p.setZero();
  if constexpr (dim >= 1) v[1](0) = 1.0;
  if constexpr (dim >= 2) {
    v[2](0) = 0.5;
    v[2](1) = std::sqrt(3.0) / 2.0;
  }
  if constexpr (dim >= 3) {
    v[3](0) = 0.5;
    v[3](1) = std::sqrt(3.0) / 6.0;
    v[3](2) = std::sqrt(2.0 / 3.0);
  }
  return v;
}

template <int dim>
double simplex_volume_factor() {
  double f = 1.0;
  for (int i = 2; i <= dim; ++i)
    f *= i;
  return 1.0 / f; // volume of a simplex = |det(edges)| / d!
}

} // namespace

template <int dim>
MappedQuadrature<dim> map_stress_points(const SimplexMesh<dim>& mesh) {
  const std::size_t n = mesh.nodes.size();
  MappedQuadrature<dim> out;
  out.particle_volume.assign(n, 0.0);
  out.particle_mass_volume.assign(n, 0.0);
  const auto parent = equilateral_parent<dim>();
  Mat<dim> parent_edges;
  for (int a = 0; a < dim; ++a)
    parent_edges.col(a) = parent[a + 1] - parent[0];
  const double parent_volume = std::abs(parent_edges.determinant()) * simplex_volume_factor<dim>();
  const Mat<dim> parent_edges_inv = parent_edges.inverse();
  const double f_vertex = parent_vertex_fraction(dim), f_centroid = parent_centroid_fraction(dim);
  const bool periodic = mesh.box.any_periodic();

  // Orientation of the mesh: the sign of its total signed volume.
  std::vector<double> jac_det(mesh.elements.size());
  std::vector<std::array<Vec<dim>, dim + 1>> vertex(mesh.elements.size());
  double signed_total = 0.0;
  for (std::size_t e = 0; e < mesh.elements.size(); ++e) {
    for (int a = 0; a <= dim; ++a) {
      const int node = mesh.elements[e][a];
      if (node < 0 || static_cast<std::size_t>(node) >= n)
        throw InvalidInput("element " + std::to_string(e) + " names node " + std::to_string(node) +
                           ": allowed are 0 to " + std::to_string(n) + " - 1");
      vertex[e][a] = mesh.nodes[node];
      if (periodic && a > 0) // minimal image relative to the first vertex
        vertex[e][a] = vertex[e][0] + minimal_image<dim>(mesh.box.cell, vertex[e][a] - vertex[e][0],
                                                         mesh.box.periodic);
    }
    Mat<dim> edges;
    for (int a = 0; a < dim; ++a)
      edges.col(a) = vertex[e][a + 1] - vertex[e][0];
    // dX/dxi of the linear map from the parent (eq. 12)
    jac_det[e] = (edges * parent_edges_inv).determinant();
    signed_total += jac_det[e];
  }
  const double orientation = signed_total >= 0.0 ? 1.0 : -1.0;
  const double mean_det = std::abs(signed_total) / std::max<std::size_t>(1, mesh.elements.size());

  for (std::size_t e = 0; e < mesh.elements.size(); ++e) {
    const double det = orientation * jac_det[e];
    if (!(det > 1e-10 * mean_det)) {
      std::string where;
      for (int a = 0; a <= dim; ++a)
        where += " " + format_point(vertex[e][a]);
      throw DegenerateDiscretisation(
          std::string(det < 0.0 ? "inverted" : "degenerate") + " element " + std::to_string(e) +
          " with vertices" + where + ": det(dX/dxi) = " + num(orientation * jac_det[e]) +
          " relative to the mesh's orientation; it must be positive (above 1e-10 of the mean " +
          num(mean_det) + ")");
    }
    Vec<dim> centroid = Vec<dim>::Zero();
    for (int a = 0; a <= dim; ++a)
      centroid += vertex[e][a] / double(dim + 1); // eq. (11)
    out.stress_point.push_back(centroid);
    out.stress_point_volume.push_back(det * f_centroid * parent_volume);
    for (int a = 0; a <= dim; ++a) {
      const int node = mesh.elements[e][a];
      out.particle_volume[node] += det * f_vertex * parent_volume;
      out.particle_mass_volume[node] += det * parent_volume / (dim + 1);
    }
  }
  return out;
}

template <int dim>
ParticleModel<dim> model_from_mesh(const SimplexMesh<dim>& mesh, Integration integration,
                                   double spacing) {
  if (!(spacing > 0.0))
    throw InvalidInput("particle spacing h = " + num(spacing) + " m: must be > 0");
  const MappedQuadrature<dim> mq = map_stress_points(mesh);
  ParticleModel<dim> model;
  model.X = mesh.nodes;
  model.mass_volume = mq.particle_mass_volume;
  model.box = mesh.box;
  model.spacing = spacing;
  model.integration = integration;
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i) {
    const double v =
        integration == Integration::nodal ? mq.particle_mass_volume[i] : mq.particle_volume[i];
    model.quadrature.push_back({mesh.nodes[i], v, static_cast<int>(i)});
  }
  if (integration == Integration::stress_points)
    for (std::size_t s = 0; s < mq.stress_point.size(); ++s)
      model.quadrature.push_back({mq.stress_point[s], mq.stress_point_volume[s], -1});
  return model;
}

template MappedQuadrature<1> map_stress_points(const SimplexMesh<1>&);
template MappedQuadrature<2> map_stress_points(const SimplexMesh<2>&);
template MappedQuadrature<3> map_stress_points(const SimplexMesh<3>&);
template ParticleModel<1> model_from_mesh(const SimplexMesh<1>&, Integration, double);
template ParticleModel<2> model_from_mesh(const SimplexMesh<2>&, Integration, double);
template ParticleModel<3> model_from_mesh(const SimplexMesh<3>&, Integration, double);

} // namespace mfstab

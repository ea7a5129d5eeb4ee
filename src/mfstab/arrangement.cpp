#include "mfstab/arrangement.hpp"

namespace mfstab {

namespace {

// Share of a lattice particle's Voronoi cell inside a free block, per direction: 1/2 on a face.
double free_share(int i, int n, bool periodic) {
  return (!periodic && (i == 0 || i == n)) ? 0.5 : 1.0;
}

void check_lattice_size(int n, double h, const char* name) {
  if (n < 1) throw InvalidInput(std::string(name) + " = " + std::to_string(n) + ": must be >= 1");
  if (!(h > 0.0) || !std::isfinite(h))
    throw InvalidInput("particle spacing h = " + num(h) + " m: must be positive");
}

} // namespace

ParticleModel<1> make_chain(int n, double h, Integration integration, bool periodic) {
  check_lattice_size(n, h, "number of cells n");
  ParticleModel<1> m;
  m.spacing = h;
  m.integration = integration;
  m.box.cell(0, 0) = n * h;
  m.box.periodic[0] = periodic;
  const int np = periodic ? n : n + 1;
  const bool sp = integration == Integration::stress_points;
  for (int i = 0; i < np; ++i) {
    const double share = free_share(i, n, periodic);
    Vec<1> X(i * h);
    m.X.push_back(X);
    m.mass_volume.push_back(share * h);
    m.quadrature.push_back({X, (sp ? 0.5 : 1.0) * share * h, i});
  }
  if (sp)
    for (int i = 0; i < n; ++i)
      m.quadrature.push_back({Vec<1>((i + 0.5) * h), 0.5 * h, -1});
  return m;
}

ParticleModel<2> make_square_lattice(int n1, int n2, double h, Integration integration,
                                     bool periodic) {
  check_lattice_size(n1, h, "number of cells n1");
  check_lattice_size(n2, h, "number of cells n2");
  ParticleModel<2> m;
  m.spacing = h;
  m.integration = integration;
  m.box.cell = Mat<2>::Identity();
  m.box.cell(0, 0) = n1 * h;
  m.box.cell(1, 1) = n2 * h;
  m.box.periodic = {periodic, periodic};
  const int p1 = periodic ? n1 : n1 + 1, p2 = periodic ? n2 : n2 + 1;
  const bool sp = integration == Integration::stress_points;
  for (int j = 0; j < p2; ++j)
    for (int i = 0; i < p1; ++i) {
      const double share = free_share(i, n1, periodic) * free_share(j, n2, periodic);
      const Vec<2> X(i * h, j * h);
      m.X.push_back(X);
      m.mass_volume.push_back(share * h * h);
      // With stress points the particle's Voronoi cell is the rotated square of area h^2/2;
      // cut by a free edge, it keeps the same share.
      m.quadrature.push_back(
          {X, share * (sp ? 0.5 : 1.0) * h * h, static_cast<int>(m.X.size() - 1)});
    }
  if (sp)
    for (int j = 0; j < n2; ++j)
      for (int i = 0; i < n1; ++i)
        m.quadrature.push_back({Vec<2>((i + 0.5) * h, (j + 0.5) * h), 0.5 * h * h, -1});
  return m;
}

ParticleModel<3> make_cubic_lattice(int n1, int n2, int n3, double h, Integration integration,
                                    bool periodic) {
  check_lattice_size(n1, h, "number of cells n1");
  check_lattice_size(n2, h, "number of cells n2");
  check_lattice_size(n3, h, "number of cells n3");
  ParticleModel<3> m;
  m.spacing = h;
  m.integration = integration;
  m.box.cell = Mat<3>::Identity();
  const int n[3] = {n1, n2, n3};
  for (int a = 0; a < 3; ++a) {
    m.box.cell(a, a) = n[a] * h;
    m.box.periodic[a] = periodic;
  }
  const int p1 = periodic ? n1 : n1 + 1, p2 = periodic ? n2 : n2 + 1, p3 = periodic ? n3 : n3 + 1;
  const bool sp = integration == Integration::stress_points;
  for (int k = 0; k < p3; ++k)
    for (int j = 0; j < p2; ++j)
      for (int i = 0; i < p1; ++i) {
        const double share =
            free_share(i, n1, periodic) * free_share(j, n2, periodic) * free_share(k, n3, periodic);
        const Vec<3> X(i * h, j * h, k * h);
        m.X.push_back(X);
        m.mass_volume.push_back(share * h * h * h);
        m.quadrature.push_back(
            {X, share * (sp ? 0.5 : 1.0) * h * h * h, static_cast<int>(m.X.size() - 1)});
      }
  if (sp)
    for (int k = 0; k < n3; ++k)
      for (int j = 0; j < n2; ++j)
        for (int i = 0; i < n1; ++i)
          m.quadrature.push_back(
              {Vec<3>((i + 0.5) * h, (j + 0.5) * h, (k + 0.5) * h), 0.5 * h * h * h, -1});
  return m;
}

SimplexMesh<2> make_triangulated_lattice_mesh(int n1, int n2, double h, bool periodic) {
  check_lattice_size(n1, h, "number of cells n1");
  check_lattice_size(n2, h, "number of cells n2");
  if (periodic &&
      (n1 < 3 || n2 < 3)) // element vertices are minimal images: unique only from 3 cells
    throw InvalidInput("periodic triangulated lattice of " + std::to_string(n1) + " x " +
                       std::to_string(n2) + " cells: at least 3 x 3 needed");
  SimplexMesh<2> mesh;
  mesh.box.cell = Mat<2>::Identity();
  mesh.box.cell(0, 0) = n1 * h;
  mesh.box.cell(1, 1) = n2 * h;
  mesh.box.periodic = {periodic, periodic};
  const int p1 = periodic ? n1 : n1 + 1, p2 = periodic ? n2 : n2 + 1;
  for (int j = 0; j < p2; ++j)
    for (int i = 0; i < p1; ++i)
      mesh.nodes.emplace_back(i * h, j * h);
  auto node = [&](int i, int j) { return (j % p2) * p1 + (i % p1); };
  for (int j = 0; j < n2; ++j)
    for (int i = 0; i < n1; ++i) {
      const int a = node(i, j), b = node(i + 1, j), c = node(i + 1, j + 1), d = node(i, j + 1);
      mesh.elements.push_back({a, b, c});
      mesh.elements.push_back({a, c, d});
    }
  return mesh;
}

ParticleModel<2> make_lattice(Arrangement arrangement, int n1, int n2, double h,
                              Integration integration, bool periodic) {
  if (arrangement == Arrangement::tetrahedra)
    throw InvalidInput("arrangement 'tetrahedra' is 3D: in 2D allowed are centre, triangles");
  if (arrangement == Arrangement::centre)
    return make_square_lattice(n1, n2, h, integration, periodic);
  return model_from_mesh(make_triangulated_lattice_mesh(n1, n2, h, periodic), integration, h);
}

SimplexMesh<3> make_tetrahedral_lattice_mesh(int n1, int n2, int n3, double h, bool periodic) {
  check_lattice_size(n1, h, "number of cells n1");
  check_lattice_size(n2, h, "number of cells n2");
  check_lattice_size(n3, h, "number of cells n3");
  if (periodic && (n1 < 3 || n2 < 3 || n3 < 3)) // vertices are minimal images
    throw InvalidInput("periodic tetrahedral lattice of " + std::to_string(n1) + " x " +
                       std::to_string(n2) + " x " + std::to_string(n3) +
                       " cells: at least 3 x 3 x 3 needed");
  SimplexMesh<3> mesh;
  mesh.box.cell = Mat<3>::Identity();
  const int n[3] = {n1, n2, n3};
  for (int a = 0; a < 3; ++a) {
    mesh.box.cell(a, a) = n[a] * h;
    mesh.box.periodic[a] = periodic;
  }
  const int p1 = periodic ? n1 : n1 + 1, p2 = periodic ? n2 : n2 + 1, p3 = periodic ? n3 : n3 + 1;
  for (int k = 0; k < p3; ++k)
    for (int j = 0; j < p2; ++j)
      for (int i = 0; i < p1; ++i)
        mesh.nodes.emplace_back(i * h, j * h, k * h);
  auto node = [&](int i, int j, int k) { return ((k % p3) * p2 + (j % p2)) * p1 + (i % p1); };
  // Kuhn: one tetrahedron per ordering (a, b, c) of the axes, the path 0 -> e_a -> e_a + e_b -> 1
  const int orders[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < n3; ++k)
    for (int j = 0; j < n2; ++j)
      for (int i = 0; i < n1; ++i)
        for (const auto& o : orders) {
          int c[3] = {i, j, k};
          std::array<int, 4> t;
          t[0] = node(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            ++c[o[s]];
            t[s + 1] = node(c[0], c[1], c[2]);
          }
          // the odd orderings are left-handed: swap two vertices for a positive volume
          const bool odd =
              (o[0] == 0 && o[1] == 2) || (o[0] == 1 && o[1] == 0) || (o[0] == 2 && o[1] == 1);
          if (odd) std::swap(t[1], t[2]);
          mesh.elements.push_back(t);
        }
  return mesh;
}

ParticleModel<3> make_lattice(Arrangement arrangement, int n1, int n2, int n3, double h,
                              Integration integration, bool periodic) {
  if (arrangement == Arrangement::triangles)
    throw InvalidInput("arrangement 'triangles' is 2D: in 3D allowed are centre, tetrahedra");
  if (arrangement == Arrangement::centre)
    return make_cubic_lattice(n1, n2, n3, h, integration, periodic);
  return model_from_mesh(make_tetrahedral_lattice_mesh(n1, n2, n3, h, periodic), integration, h);
}

} // namespace mfstab

// Finite-element mapping (eq. 11-12): parent Voronoi fractions checked by sampling the equilateral
// parent, volumes adding up to the body on irregular triangle and tetrahedron meshes, and errors
// for inverted or degenerate elements.
#include "mfstab/arrangement.hpp"
#include "mfstab/finite_element_mapping.hpp"
#include "test_helpers.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace mfstab;

TEST_CASE("parent Voronoi fractions agree with sampling the equilateral simplex") {
  // Independent check: sample points uniformly in the parent and count which of the vertices and
  // the centroid is nearest.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int samples = 200000;
  { // triangle
    const Vec<2> v[3] = {Vec<2>(0, 0), Vec<2>(1, 0), Vec<2>(0.5, std::sqrt(3.0) / 2)};
    const Vec<2> c = (v[0] + v[1] + v[2]) / 3;
    int centroid = 0;
    for (int s = 0; s < samples; ++s) {
      double a = u(rng), b = u(rng);
      if (a + b > 1) a = 1 - a, b = 1 - b;
      const Vec<2> x = v[0] + a * (v[1] - v[0]) + b * (v[2] - v[0]);
      double dc = (x - c).norm(), dv = 1e9;
      for (const auto& p : v)
        dv = std::min(dv, (x - p).norm());
      centroid += dc < dv;
    }
    CHECK(double(centroid) / samples == Approx(parent_centroid_fraction(2)).margin(0.005));
    CHECK(parent_centroid_fraction(2) == Approx(2.0 / 3.0));
  }
  { // tetrahedron
    const Vec3 v[4] = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, std::sqrt(3.0) / 2, 0),
                       Vec3(0.5, std::sqrt(3.0) / 6, std::sqrt(2.0 / 3.0))};
    const Vec3 c = (v[0] + v[1] + v[2] + v[3]) / 4;
    int centroid = 0, n = 0;
    while (n < samples) {
      double a = u(rng), b = u(rng), g = u(rng);
      if (a + b + g > 1) continue;
      ++n;
      const Vec3 x = v[0] + a * (v[1] - v[0]) + b * (v[2] - v[0]) + g * (v[3] - v[0]);
      double dc = (x - c).norm(), dv = 1e9;
      for (const auto& p : v)
        dv = std::min(dv, (x - p).norm());
      centroid += dc < dv;
    }
    CHECK(double(centroid) / samples == Approx(parent_centroid_fraction(3)).margin(0.005));
    CHECK(parent_centroid_fraction(3) == Approx(101.0 / 128.0));
  }
  CHECK(parent_vertex_fraction(1) == Approx(0.25));
}

TEST_CASE("mapped volumes add up to the body on an irregular triangle mesh") {
  const double h = 0.01;
  const SimplexMesh<2> mesh = test::perturbed_mesh(7, h, 0.3, 11);
  const MappedQuadrature<2> mq = map_stress_points(mesh);
  double sp = 0, pv = 0, mv = 0;
  for (double v : mq.stress_point_volume)
    sp += v;
  for (double v : mq.particle_volume)
    pv += v;
  for (double v : mq.particle_mass_volume)
    mv += v;
  const double body = 49 * h * h;
  CHECK(sp + pv == Approx(body).epsilon(1e-12));
  CHECK(mv == Approx(body).epsilon(1e-12));
  CHECK(sp == Approx(2.0 / 3.0 * body).epsilon(1e-12));
  // stress points sit at the element centroids (eq. 11)
  const auto& e = mesh.elements[5];
  CHECK((mq.stress_point[5] - (mesh.nodes[e[0]] + mesh.nodes[e[1]] + mesh.nodes[e[2]]) / 3).norm() <
        1e-15);
}

TEST_CASE("mapped volumes add up to the body on an irregular tetrahedron mesh") {
  // Unit cube of n^3 cells, each split into six tetrahedra around its main diagonal (Kuhn),
  // interior nodes jittered.
  const int n = 4;
  const double h = 0.25;
  SimplexMesh<3> mesh;
  auto id = [&](int i, int j, int k) { return (k * (n + 1) + j) * (n + 1) + i; };
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-0.2 * h, 0.2 * h);
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        Vec3 x(i * h, j * h, k * h);
        if (i > 0 && i < n && j > 0 && j < n && k > 0 && k < n) x += Vec3(u(rng), u(rng), u(rng));
        mesh.nodes.push_back(x);
      }
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  const bool odd[6] = {false, true,  true,
                       false, false, true}; // permutation parity flips orientation
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (int pi = 0; pi < 6; ++pi) {
          const auto& p = perms[pi];
          int c[3] = {i, j, k};
          std::array<int, 4> el;
          el[0] = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            ++c[p[s]];
            el[s + 1] = id(c[0], c[1], c[2]);
          }
          if (odd[pi]) std::swap(el[1], el[2]);
          mesh.elements.push_back(el);
        }
  const MappedQuadrature<3> mq = map_stress_points(mesh);
  double total = 0, mass = 0;
  for (double v : mq.stress_point_volume)
    total += v;
  for (double v : mq.particle_volume)
    total += v;
  for (double v : mq.particle_mass_volume)
    mass += v;
  CHECK(total == Approx(1.0).epsilon(1e-12));
  CHECK(mass == Approx(1.0).epsilon(1e-12));
}

TEST_CASE("an inverted or degenerate element is refused with its vertices") {
  SimplexMesh<2> mesh = make_triangulated_lattice_mesh(3, 3, 1.0, false);
  std::swap(mesh.elements[4][1], mesh.elements[4][2]); // flip one element
  CHECK_THROWS_WITH(map_stress_points(mesh),
                    Catch::Contains("inverted element 4") && Catch::Contains("vertices"));
  SimplexMesh<2> flat = make_triangulated_lattice_mesh(3, 3, 1.0, false);
  flat.nodes[flat.elements[2][2]] =
      0.5 * (flat.nodes[flat.elements[2][0]] + flat.nodes[flat.elements[2][1]]);
  CHECK_THROWS_AS(map_stress_points(flat), DegenerateDiscretisation);
  SimplexMesh<2> bad = make_triangulated_lattice_mesh(2, 2, 1.0, false);
  bad.elements[0][0] = 99;
  CHECK_THROWS_WITH(map_stress_points(bad), Catch::Contains("names node 99"));
}

TEST_CASE("lattice arrangements carry the documented volumes") {
  const double h = 2e-3;
  for (Arrangement a : {Arrangement::centre, Arrangement::triangles})
    for (bool periodic : {true, false}) {
      const ParticleModel<2> m = make_lattice(a, 5, 4, h, Integration::stress_points, periodic);
      INFO(to_string(a) << (periodic ? " periodic" : " free"));
      CHECK(m.quadrature_volume() == Approx(20 * h * h).epsilon(1e-12));
      CHECK(m.total_mass_volume() == Approx(20 * h * h).epsilon(1e-12));
      const ParticleModel<2> nodal = make_lattice(a, 5, 4, h, Integration::nodal, periodic);
      CHECK(nodal.quadrature_volume() == Approx(20 * h * h).epsilon(1e-12));
    }
  const ParticleModel<1> c = make_chain(9, h, Integration::stress_points, false);
  CHECK(c.quadrature_volume() == Approx(9 * h).epsilon(1e-12));
  CHECK_THROWS_WITH(make_chain(0, h, Integration::nodal, true), Catch::Contains("must be >= 1"));
  CHECK_THROWS_WITH(make_square_lattice(3, 3, -1.0, Integration::nodal, true),
                    Catch::Contains("spacing h = -1"));
}

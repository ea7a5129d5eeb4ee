// Gmsh input: the same two-triangle square in formats 2.2 and 4.1, boundary detection, and errors
// naming the file and line.
#include "mfstab/io/gmsh_reader.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace mfstab;

namespace {

std::string write_temp(const std::string& name, const std::string& text) {
  const auto p =
      std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()) + ".msh");
  std::ofstream(p) << text;
  return p.string();
}

const char* v22 =
    "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n5\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n"
    "9 5 5 0\n$EndNodes\n$Elements\n4\n1 15 2 0 1 1\n2 1 2 0 1 1 2\n3 2 2 0 1 1 2 3\n"
    "4 2 2 0 1 1 3 4\n$EndElements\n";
const char* v41 =
    "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n2 4 1 4\n0 1 0 1\n1\n0 0 0\n2 1 0 3\n"
    "2\n3\n4\n1 0 0\n1 1 0\n0 1 0\n$EndNodes\n$Elements\n2 3 1 3\n1 1 1 1\n1 1 2\n"
    "2 1 2 2\n2 1 2 3\n3 1 3 4\n$EndElements\n";

} // namespace

TEST_CASE("Gmsh 2.2 and 4.1 files give the same mesh, unused nodes dropped") {
  for (const char* text : {v22, v41}) {
    const std::string path = write_temp("square", text);
    CHECK(gmsh_dimension(path) == 2);
    const SimplexMesh<2> m = read_gmsh<2>(path);
    REQUIRE(m.nodes.size() == 4);
    REQUIRE(m.elements.size() == 2);
    CHECK((m.nodes[m.elements[0][1]] - Vec<2>(1, 0)).norm() == 0.0);
    CHECK((m.nodes[m.elements[1][2]] - Vec<2>(0, 1)).norm() == 0.0);
    CHECK(boundary_nodes<2>(m).size() == 4);
    CHECK(mean_edge_length<2>(m) == Approx((4.0 + 2.0 * std::sqrt(2.0)) / 6.0)); // diagonal in both
    const MappedQuadrature<2> mq = map_stress_points(m);
    double area = 0;
    for (double v : mq.stress_point_volume)
      area += v;
    for (double v : mq.particle_volume)
      area += v;
    CHECK(area == Approx(1.0));
  }
}

TEST_CASE("the shipped plate-with-hole mesh reads and maps") {
  const std::string path = std::string(MFSTAB_SOURCE_DIR) + "/analysis/meshes/plate_with_hole.msh";
  const SimplexMesh<2> m = read_gmsh<2>(path);
  CHECK(m.nodes.size() == 565);
  const MappedQuadrature<2> mq = map_stress_points(m);
  double area = 0;
  for (double v : mq.particle_mass_volume)
    area += v;
  CHECK(area > 0.024 * 0.024 - M_PI * 0.005 * 0.005 - 4e-5); // the hole's polygonal edge
  CHECK(area < 0.024 * 0.024 - M_PI * 0.005 * 0.005 + 4e-5);
  CHECK(boundary_nodes<2>(m).size() > 4 * 24); // outer edge and the hole
}

TEST_CASE("malformed mesh files are refused with the file and line") {
  CHECK_THROWS_WITH(read_gmsh<2>(write_temp("bad1", "$MeshFormat\n3.0 0 8\n$EndMeshFormat\n")),
                    Catch::Contains("line 2") && Catch::Contains("supported are 2.2 and 4.1"));
  CHECK_THROWS_WITH(
      read_gmsh<2>(
          write_temp("bad2", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1\n1 0 0 0\n$EndNodes\n"
                             "$Elements\n1\n1 2 0 1 2 3\n$EndElements\n")),
      Catch::Contains("names node 2"));
  CHECK_THROWS_WITH(read_gmsh<2>("/nonexistent/mesh.msh"), Catch::Contains("cannot open"));
  CHECK_THROWS_WITH(read_gmsh<2>(write_temp("bad3", "$MeshFormat\n2.2 1 8\n$EndMeshFormat\n")),
                    Catch::Contains("binary"));
}

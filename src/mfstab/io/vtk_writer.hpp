// VTK XML output for ParaView: one .vtu (unstructured grid of vertices) per output step and point
// set, and a .pvd collection listing the steps with their times. Files are written atomically
// (atomic_file.hpp).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Dense>

namespace mfstab {

/// The type a field is stored as: Float64 (exact), Float32 (7 digits: a derived quantity shown in
/// ParaView), or a small integer code in one byte (a verdict, a flag; values 0-255).
enum class VtkType { float64, float32, uint8 };

struct VtkField {
  std::string name;
  int components = 1;         // 1 (scalar), 3 (vector) or 9 (tensor, row major)
  std::vector<double> values; // points x components
  VtkType type = VtkType::float64;
};

/// How the arrays are encoded. `binary`: VTK's appended raw binary (exact, several times faster to
/// write and to load; ParaView and meshio read it, an XML parser does not) instead of ASCII text
/// with 12 significant digits.
/// `float32_points`: the coordinates as Float32 (for files that only show derived fields).
struct VtuEncoding {
  bool binary = false;
  bool float32_points = false;
};

/// Writes points (3D coordinates, m) with point data, and optional field data (one number per
/// name, e.g. the legend of an integer code: "verdict_2_unstable" = 2).
void write_vtu(const std::string& path, const std::vector<Eigen::Vector3d>& points,
               const std::vector<VtkField>& fields,
               const std::vector<std::pair<std::string, double>>& field_data = {},
               VtuEncoding encoding = {});

/// Cells of a .vtu, each its point indices: 1 (vertex), 2 (line), 3 (triangle), 4 (tetrahedron).
using VtkCells = std::vector<std::vector<int>>;
/// write_vtu with the given cells (empty: one vertex per point), so that ParaView draws a surface
/// (a mesh's triangles under its mode shapes).
void write_vtu_cells(const std::string& path, const std::vector<Eigen::Vector3d>& points,
                     const std::vector<VtkField>& fields, const VtkCells& cells,
                     const std::vector<std::pair<std::string, double>>& field_data = {},
                     VtuEncoding encoding = {});

/// Writes a .pvd collection: (time in s, file name relative to the .pvd).
void write_pvd(const std::string& path, const std::vector<std::pair<double, std::string>>& steps);

} // namespace mfstab

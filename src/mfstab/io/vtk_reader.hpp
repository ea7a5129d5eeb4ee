// Reading back the VTK XML files mfstab writes (vtk_writer.hpp): the points and the point data
// (Float64, Float32 or UInt8; ASCII or inline base64 binary) of a .vtu piece, its one-value FieldData
// arrays (as write_vtu writes them), and the (time, file) list of a .pvd collection. Not a general VTK
// reader: it accepts what write_vtu and write_pvd produce (and files edited by hand in the same
// form) and throws InvalidInput naming the file and what it expected for anything else.
#pragma once

#include <Eigen/Dense>

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace mfstab {

struct VtuFrame {
  std::vector<Eigen::Vector3d> points;               // m
  std::map<std::string, std::vector<double>> fields; // name -> points x components values
  std::map<std::string, int> components;             // name -> components per point
  std::map<std::string, double> field_data;          // one-value ascii FieldData arrays
  /// The field `name` with `components` values per point; throws InvalidInput naming the file
  /// when it is missing or has another shape.
  const std::vector<double>& field(const std::string& name, int components) const;
  std::string path;
};

/// Reads the points and the point data named in `wanted` (every array when empty).
VtuFrame read_vtu(const std::string& path, const std::vector<std::string>& wanted = {});

/// (time s, file path relative to the .pvd's folder) of each data set, in file order.
std::vector<std::pair<double, std::string>> read_pvd(const std::string& path);

} // namespace mfstab

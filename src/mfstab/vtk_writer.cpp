#include "mfstab/vtk_writer.hpp"

#include "mfstab/atomic_file.hpp"

#include <sstream>
#include <stdexcept>

namespace mfstab {

void write_vtu(const std::string& path, const std::vector<Eigen::Vector3d>& points,
               const std::vector<VtkField>& fields) {
  write_vtu(path, points, fields, {});
}

void write_vtu(const std::string& path, const std::vector<Eigen::Vector3d>& points,
               const std::vector<VtkField>& fields, const VtkCells& given_cells,
               const std::vector<std::pair<std::string, double>>& field_data) {
  const std::size_t n = points.size();
  VtkCells vertices;
  if (given_cells.empty())
    for (std::size_t i = 0; i < n; ++i)
      vertices.push_back({static_cast<int>(i)});
  const VtkCells& cells = given_cells.empty() ? vertices : given_cells;
  std::ostringstream s;
  s.precision(12);
  s << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" "
       "byte_order=\"LittleEndian\">\n<UnstructuredGrid>\n";
  if (!field_data.empty()) {
    s << "<FieldData>\n";
    for (const auto& [name, value] : field_data)
      s << "<DataArray type=\"Float64\" Name=\"" << name
        << "\" NumberOfTuples=\"1\" format=\"ascii\">\n"
        << value << "\n</DataArray>\n";
    s << "</FieldData>\n";
  }
  s << "<Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << cells.size()
    << "\">\n<PointData>\n";
  for (const VtkField& f : fields) {
    if (f.values.size() != n * f.components)
      throw std::invalid_argument("VTK field '" + f.name + "' has " +
                                  std::to_string(f.values.size()) + " values for " +
                                  std::to_string(n) + " points");
    s << "<DataArray type=\"Float64\" Name=\"" << f.name << "\" NumberOfComponents=\""
      << f.components << "\" format=\"ascii\">\n";
    for (double v : f.values)
      s << v << ' ';
    s << "\n</DataArray>\n";
  }
  s << "</PointData>\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" "
       "format=\"ascii\">\n";
  for (const auto& p : points)
    s << p(0) << ' ' << p(1) << ' ' << p(2) << ' ';
  s << "\n</DataArray>\n</Points>\n<Cells>\n"
       "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& c : cells)
    for (int i : c) {
      if (i < 0 || static_cast<std::size_t>(i) >= n)
        throw std::invalid_argument("VTK cell names point " + std::to_string(i) + " of " +
                                    std::to_string(n));
      s << i << ' ';
    }
  s << "\n</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  std::size_t offset = 0;
  for (const auto& c : cells)
    s << (offset += c.size()) << ' ';
  s << "\n</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (const auto& c : cells) {
    // VTK_VERTEX 1, VTK_LINE 3, VTK_TRIANGLE 5, VTK_TETRA 10
    const int type = c.size() == 1 ? 1 : c.size() == 2 ? 3 : c.size() == 3 ? 5 : 10;
    if (c.empty() || c.size() > 4)
      throw std::invalid_argument("VTK cell of " + std::to_string(c.size()) + " points");
    s << type << ' ';
  }
  s << "\n</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  write_file_atomically(path, s.str());
}

void write_pvd(const std::string& path, const std::vector<std::pair<double, std::string>>& steps) {
  std::ostringstream s;
  s.precision(12);
  s << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (const auto& [t, file] : steps)
    s << "<DataSet timestep=\"" << t << "\" part=\"0\" file=\"" << file << "\"/>\n";
  s << "</Collection>\n</VTKFile>\n";
  write_file_atomically(path, s.str());
}

} // namespace mfstab

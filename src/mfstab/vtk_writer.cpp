#include "mfstab/vtk_writer.hpp"

#include "mfstab/atomic_file.hpp"

#include <sstream>
#include <stdexcept>

namespace mfstab {

void write_vtu(const std::string& path, const std::vector<Eigen::Vector3d>& points,
               const std::vector<VtkField>& fields) {
  const std::size_t n = points.size();
  std::ostringstream s;
  s.precision(12);
  s << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" "
       "byte_order=\"LittleEndian\">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\""
    << n << "\" NumberOfCells=\"" << n << "\">\n<PointData>\n";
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
  for (std::size_t i = 0; i < n; ++i)
    s << i << ' ';
  s << "\n</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i)
    s << i + 1 << ' ';
  s << "\n</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < n; ++i)
    s << "1 "; // VTK_VERTEX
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

#include "mfstab/io/vtk_writer.hpp"

#include "mfstab/io/atomic_file.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace mfstab {

namespace {

// Appends v as printf's %.12g would (what the stream's precision 12 wrote), and a space; to_chars
// is several times faster than the stream for the frames' millions of numbers.
void append(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 12);
  out.append(buf, r.ptr);
  out.push_back(' ');
}

void append_integer(std::string& out, long long v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
  out.push_back(' ');
}

const char* type_name(VtkType t) {
  return t == VtkType::float64 ? "Float64" : t == VtkType::float32 ? "Float32" : "UInt8";
}

// The arrays of one file: their XML elements, and in binary mode their bytes in the appended
// block (VTK's "appended raw" layout: each array a UInt32 byte count and its little-endian values,
// the element giving its offset from the block's start; no encoding, so it is written and read at
// memory speed).
class Arrays {
public:
  Arrays(bool binary, std::size_t appended_bytes) : binary_(binary) {
    if (binary) appended_.reserve(appended_bytes);
  }

  // `values` stored as `type`; `components` 0 leaves the attribute out (cells' arrays)
  void add(std::string& xml, const std::string& name, int components,
           const std::vector<double>& values, VtkType type) {
    open(xml, type_name(type), name, components);
    if (!binary_) {
      xml.push_back('\n');
      xml.reserve(xml.size() + values.size() * 16);
      for (double x : values)
        if (type == VtkType::uint8)
          append_integer(xml, static_cast<long long>(x));
        else
          append(xml, type == VtkType::float32 ? double(float(x)) : x);
      xml += "\n</DataArray>\n";
    } else if (type == VtkType::float64) {
      block(values.data(), values.size() * sizeof(double));
    } else if (type == VtkType::float32) {
      const std::vector<float> f(values.begin(), values.end());
      block(f.data(), f.size() * sizeof(float));
    } else {
      std::vector<std::uint8_t> b(values.size());
      for (std::size_t i = 0; i < values.size(); ++i) {
        if (!(values[i] >= 0.0 && values[i] <= 255.0 && values[i] == std::floor(values[i])))
          throw std::invalid_argument("VTK field '" + name + "' holds " +
                                      std::to_string(values[i]) + ", not a UInt8 code");
        b[i] = static_cast<std::uint8_t>(values[i]);
      }
      block(b.data(), b.size());
    }
  }

  template <class T>
  void add_integers(std::string& xml, const std::string& name, const char* type,
                    const std::vector<T>& values) {
    open(xml, type, name, 0);
    if (binary_) return block(values.data(), values.size() * sizeof(T));
    xml.push_back('\n');
    for (const T x : values)
      append_integer(xml, static_cast<long long>(x));
    xml += "\n</DataArray>\n";
  }

  // closes the file: the appended block (binary) and the end tag
  void finish(std::string& xml) {
    if (binary_) {
      xml.reserve(xml.size() + appended_.size() + 64);
      xml += "<AppendedData encoding=\"raw\">\n_";
      xml += appended_;
      xml += "\n</AppendedData>\n";
    }
    xml += "</VTKFile>\n";
  }

private:
  void open(std::string& xml, const char* type, const std::string& name, int components) {
    xml += std::string("<DataArray type=\"") + type + "\"";
    if (!name.empty()) xml += " Name=\"" + name + "\"";
    if (components > 0) xml += " NumberOfComponents=\"" + std::to_string(components) + "\"";
    if (binary_)
      xml += " format=\"appended\" offset=\"" + std::to_string(appended_.size()) + "\"/>\n";
    else
      xml += " format=\"ascii\">";
  }
  void block(const void* data, std::size_t size) {
    if (size > 0xffffffffu) throw std::invalid_argument("VTK array larger than 4 GB");
    const std::uint32_t bytes = static_cast<std::uint32_t>(size);
    appended_.append(reinterpret_cast<const char*>(&bytes), sizeof bytes);
    appended_.append(static_cast<const char*>(data), size);
  }
  bool binary_;
  std::string appended_;
};

} // namespace

void write_vtu(const std::string& path, const std::vector<Eigen::Vector3d>& points,
               const std::vector<VtkField>& fields,
               const std::vector<std::pair<std::string, double>>& field_data,
               VtuEncoding encoding) {
  write_vtu_cells(path, points, fields, {}, field_data, encoding);
}

void write_vtu_cells(const std::string& path, const std::vector<Eigen::Vector3d>& points,
                     const std::vector<VtkField>& fields, const VtkCells& cells,
                     const std::vector<std::pair<std::string, double>>& field_data,
                     VtuEncoding encoding) {
  const std::size_t n = points.size();
  const std::size_t n_cells = cells.empty() ? n : cells.size();
  if (n > 0x7fffffffu) throw std::invalid_argument("VTK file of more than 2^31 points");
  // the appended block's size: each array a UInt32 count and its values
  std::size_t bytes = 4 * (fields.size() + 4) + 3 * n * (encoding.float32_points ? 4 : 8);
  for (const VtkField& f : fields)
    bytes += f.values.size() * (f.type == VtkType::float64   ? 8
                                : f.type == VtkType::float32 ? 4
                                                             : 1);
  std::size_t cell_points = cells.empty() ? n : 0;
  for (const auto& c : cells)
    cell_points += c.size();
  bytes += 4 * cell_points + 5 * n_cells;
  Arrays arrays(encoding.binary, bytes);
  std::string s;
  s += "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" "
       "byte_order=\"LittleEndian\"";
  s += encoding.binary ? " header_type=\"UInt32\">\n<UnstructuredGrid>\n"
                       : ">\n<UnstructuredGrid>\n";
  if (!field_data.empty()) {
    s += "<FieldData>\n";
    for (const auto& [name, value] : field_data) {
      s += "<DataArray type=\"Float64\" Name=\"" + name +
           "\" NumberOfTuples=\"1\" format=\"ascii\">";
      append(s, value);
      s.pop_back();
      s += "</DataArray>\n";
    }
    s += "</FieldData>\n";
  }
  s += "<Piece NumberOfPoints=\"" + std::to_string(n) + "\" NumberOfCells=\"" +
       std::to_string(n_cells) + "\">\n<PointData>\n";
  for (const VtkField& f : fields) {
    if (f.values.size() != n * f.components)
      throw std::invalid_argument("VTK field '" + f.name + "' has " +
                                  std::to_string(f.values.size()) + " values for " +
                                  std::to_string(n) + " points");
    arrays.add(s, f.name, f.components, f.values, f.type);
  }
  s += "</PointData>\n<Points>\n";
  std::vector<double> xyz;
  xyz.reserve(3 * n);
  for (const auto& p : points)
    xyz.insert(xyz.end(), {p(0), p(1), p(2)});
  arrays.add(s, "", 3, xyz,
             encoding.float32_points ? VtkType::float32 : VtkType::float64); // m
  // the cells given, or one vertex cell per point
  std::vector<std::int32_t> connectivity, offsets;
  std::vector<std::uint8_t> types;
  if (cells.empty()) {
    connectivity.resize(n), offsets.resize(n), types.assign(n, 1); // VTK_VERTEX
    for (std::size_t i = 0; i < n; ++i)
      connectivity[i] = std::int32_t(i), offsets[i] = std::int32_t(i + 1);
  }
  for (const auto& c : cells) {
    if (c.empty() || c.size() > 4)
      throw std::invalid_argument("VTK cell of " + std::to_string(c.size()) + " points");
    for (int i : c) {
      if (i < 0 || static_cast<std::size_t>(i) >= n)
        throw std::invalid_argument("VTK cell names point " + std::to_string(i) + " of " +
                                    std::to_string(n));
      connectivity.push_back(i);
    }
    offsets.push_back(std::int32_t(connectivity.size()));
    // VTK_VERTEX 1, VTK_LINE 3, VTK_TRIANGLE 5, VTK_TETRA 10
    types.push_back(c.size() == 1 ? 1 : c.size() == 2 ? 3 : c.size() == 3 ? 5 : 10);
  }
  s += "</Points>\n<Cells>\n";
  arrays.add_integers(s, "connectivity", "Int32", connectivity);
  arrays.add_integers(s, "offsets", "Int32", offsets);
  arrays.add_integers(s, "types", "UInt8", types);
  s += "</Cells>\n</Piece>\n</UnstructuredGrid>\n";
  arrays.finish(s);
  write_file_atomically(path, s);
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

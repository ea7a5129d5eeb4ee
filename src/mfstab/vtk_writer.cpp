#include "mfstab/vtk_writer.hpp"

#include "mfstab/atomic_file.hpp"

#include <charconv>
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

// VTK's inline binary: base64 of a UInt32 byte count followed by the raw little-endian values.
template <class T>
std::string base64_block(const std::vector<T>& values) {
  static const char table[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const std::uint32_t bytes = static_cast<std::uint32_t>(values.size() * sizeof(T));
  std::string raw(sizeof bytes + bytes, '\0');
  std::memcpy(raw.data(), &bytes, sizeof bytes);
  if (bytes) std::memcpy(raw.data() + sizeof bytes, values.data(), bytes);
  std::string out;
  out.reserve((raw.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < raw.size(); i += 3) {
    const unsigned v =
        (unsigned char)raw[i] << 16 | (unsigned char)raw[i + 1] << 8 | (unsigned char)raw[i + 2];
    out += {table[v >> 18], table[(v >> 12) & 63], table[(v >> 6) & 63], table[v & 63]};
  }
  if (i + 1 == raw.size()) {
    const unsigned v = (unsigned char)raw[i] << 16;
    out += {table[v >> 18], table[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == raw.size()) {
    const unsigned v = (unsigned char)raw[i] << 16 | (unsigned char)raw[i + 1] << 8;
    out += {table[v >> 18], table[(v >> 12) & 63], table[(v >> 6) & 63], '='};
  }
  return out;
}

} // namespace

void write_vtu(const std::string& path, const std::vector<Eigen::Vector3d>& points,
               const std::vector<VtkField>& fields,
               const std::vector<std::pair<std::string, double>>& field_data, bool binary) {
  write_vtu_cells(path, points, fields, {}, field_data, binary);
}

void write_vtu_cells(const std::string& path, const std::vector<Eigen::Vector3d>& points,
                     const std::vector<VtkField>& fields, const VtkCells& cells,
                     const std::vector<std::pair<std::string, double>>& field_data, bool binary) {
  const std::size_t n = points.size();
  const std::size_t n_cells = cells.empty() ? n : cells.size();
  const char* format = binary ? "binary" : "ascii";
  std::ostringstream s;
  s.precision(12);
  s << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" "
       "byte_order=\"LittleEndian\""
    << (binary ? " header_type=\"UInt32\"" : "") << ">\n<UnstructuredGrid>\n";
  if (!field_data.empty()) {
    s << "<FieldData>\n";
    for (const auto& [name, value] : field_data)
      s << "<DataArray type=\"Float64\" Name=\"" << name
        << "\" NumberOfTuples=\"1\" format=\"ascii\">" << value << "</DataArray>\n";
    s << "</FieldData>\n";
  }
  s << "<Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << n_cells << "\">\n<PointData>\n";
  auto doubles = [&](const std::vector<double>& v) {
    if (binary) {
      s << base64_block(v);
    } else {
      std::string text;
      text.reserve(v.size() * 16);
      for (double x : v)
        append(text, x);
      s << text;
    }
  };
  for (const VtkField& f : fields) {
    if (f.values.size() != n * f.components)
      throw std::invalid_argument("VTK field '" + f.name + "' has " +
                                  std::to_string(f.values.size()) + " values for " +
                                  std::to_string(n) + " points");
    s << "<DataArray type=\"Float64\" Name=\"" << f.name << "\" NumberOfComponents=\""
      << f.components << "\" format=\"" << format << "\">\n";
    doubles(f.values);
    s << "\n</DataArray>\n";
  }
  s << "</PointData>\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" "
       "format=\""
    << format << "\">\n";
  std::vector<double> xyz;
  xyz.reserve(3 * n);
  for (const auto& p : points)
    xyz.insert(xyz.end(), {p(0), p(1), p(2)});
  doubles(xyz);
  // the cells given, or one vertex cell per point
  std::vector<std::int64_t> connectivity, offsets;
  std::vector<std::uint8_t> types;
  if (cells.empty()) {
    connectivity.resize(n), offsets.resize(n), types.assign(n, 1); // VTK_VERTEX
    for (std::size_t i = 0; i < n; ++i)
      connectivity[i] = std::int64_t(i), offsets[i] = std::int64_t(i + 1);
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
    offsets.push_back(std::int64_t(connectivity.size()));
    // VTK_VERTEX 1, VTK_LINE 3, VTK_TRIANGLE 5, VTK_TETRA 10
    types.push_back(c.size() == 1 ? 1 : c.size() == 2 ? 3 : c.size() == 3 ? 5 : 10);
  }
  auto integers = [&](const auto& v) {
    if (binary) {
      s << base64_block(v);
    } else {
      for (const auto x : v)
        s << +x << ' ';
    }
  };
  s << "\n</DataArray>\n</Points>\n<Cells>\n"
       "<DataArray type=\"Int64\" Name=\"connectivity\" format=\""
    << format << "\">\n";
  integers(connectivity);
  s << "\n</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"" << format << "\">\n";
  integers(offsets);
  s << "\n</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"" << format << "\">\n";
  integers(types);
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

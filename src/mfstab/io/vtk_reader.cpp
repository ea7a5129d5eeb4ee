#include "mfstab/io/vtk_reader.hpp"

#include "mfstab/types.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string_view>

namespace mfstab {

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw InvalidInput("cannot read '" + path + "'");
  const std::streamoff size = in.tellg();
  std::string s(size > 0 ? std::size_t(size) : 0, '\0');
  in.seekg(0);
  if (!in.read(s.data(), std::streamsize(s.size())))
    throw InvalidInput("cannot read '" + path + "'");
  return s;
}

// The value of attribute `name` inside the tag text, or "" when absent.
std::string attribute(const std::string& tag, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const auto a = tag.find(key);
  if (a == std::string::npos) return "";
  const auto b = tag.find('"', a + key.size());
  if (b == std::string::npos) return "";
  return tag.substr(a + key.size(), b - a - key.size());
}

std::vector<double> numbers(const char* p, const char* stop, const std::string& path,
                            const std::string& what) {
  std::vector<double> v;
  while (true) {
    while (p < stop && (*p == ' ' || *p == '\n' || *p == '\t' || *p == '\r'))
      ++p;
    if (p >= stop) break;
    double x = 0.0;
    const auto [end, ec] = std::from_chars(p, stop, x);
    if (ec != std::errc() || end == p)
      throw InvalidInput(path + ": " + what + " holds '" +
                         std::string(p, std::size_t(std::min<std::ptrdiff_t>(20, stop - p))) +
                         "', expected numbers");
    v.push_back(x);
    p = end;
  }
  return v;
}

// Decodes base64 text (whitespace allowed; one block or several, each padded with '=') into bytes.
std::string base64_decode(const char* p, const char* stop, const std::string& where) {
  static const auto table = [] {
    std::array<signed char, 256> t{};
    t.fill(-1);
    const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    for (int i = 0; i < 64; ++i)
      t[static_cast<unsigned char>(digits[i])] = static_cast<signed char>(i);
    return t;
  }();
  std::string out(std::size_t(stop - p) / 4 * 3 + 3, '\0'); // at most 3 bytes per 4 characters
  char* o = out.data();
  // fast path: whole groups of four digits (what write_vtu writes: no whitespace inside a block)
  for (; p + 4 <= stop; p += 4, o += 3) {
    const int a = table[static_cast<unsigned char>(p[0])],
              b = table[static_cast<unsigned char>(p[1])],
              c = table[static_cast<unsigned char>(p[2])],
              d = table[static_cast<unsigned char>(p[3])];
    if ((a | b | c | d) < 0) break; // whitespace, padding or a stray character: the slow path
    const unsigned v = unsigned(a) << 18 | unsigned(b) << 12 | unsigned(c) << 6 | unsigned(d);
    o[0] = char(v >> 16), o[1] = char((v >> 8) & 0xff), o[2] = char(v & 0xff);
  }
  unsigned acc = 0;
  int bits = 0;
  for (; p < stop; ++p) {
    const unsigned char c = static_cast<unsigned char>(*p);
    if (c == ' ' || c == '\n' || c == '\r' || c == '\t') continue;
    if (c ==
        '=') { // padding ends one block; VTK itself writes the byte count as a block of its own
      acc = 0, bits = 0;
      continue;
    }
    const int v = table[c];
    if (v < 0) throw InvalidInput(where + " holds '" + std::string(1, char(c)) + "', not base64");
    acc = (acc << 6) | unsigned(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      *o++ = static_cast<char>((acc >> bits) & 0xff);
    }
  }
  out.resize(std::size_t(o - out.data()));
  return out;
}

// The values of a binary array: a byte count of `header_bytes`, then the raw little-endian values
// of `type`, as doubles. `raw` may go on beyond the array (the appended block holds them all).
std::vector<double> binary_values(std::string_view raw, const std::string& type,
                                  std::size_t header_bytes, const std::string& where) {
  if (raw.size() < header_bytes) throw InvalidInput(where + " is shorter than its byte count");
  std::uint64_t bytes = 0;
  std::memcpy(&bytes, raw.data(), header_bytes); // little endian
  const std::size_t size = type == "Float64" ? 8 : type == "Float32" ? 4 : 1;
  if (bytes > raw.size() - header_bytes || bytes % size)
    throw InvalidInput(where + " says " + std::to_string(bytes) + " bytes and holds " +
                       std::to_string(raw.size() - header_bytes));
  std::vector<double> v(bytes / size);
  const char* d = raw.data() + header_bytes;
  if (size == 8) {
    std::memcpy(v.data(), d, bytes);
  } else if (size == 4) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      float x;
      std::memcpy(&x, d + 4 * i, 4);
      v[i] = x;
    }
  } else {
    for (std::size_t i = 0; i < v.size(); ++i)
      v[i] = static_cast<unsigned char>(d[i]);
  }
  return v;
}

} // namespace

const std::vector<double>& VtuFrame::field(const std::string& name, int n) const {
  const auto it = fields.find(name);
  if (it == fields.end()) throw InvalidInput(path + ": no point data array '" + name + "'");
  if (components.at(name) != n || it->second.size() != points.size() * std::size_t(n))
    throw InvalidInput(
        path + ": point data '" + name + "' has " + std::to_string(components.at(name)) +
        " components and " + std::to_string(it->second.size()) + " values for " +
        std::to_string(points.size()) + " points, expected " + std::to_string(n) + " components");
  return it->second;
}

VtuFrame read_vtu(const std::string& path, const std::vector<std::string>& wanted) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw InvalidInput("cannot read '" + path + "'");
  const std::size_t file_size = std::size_t(std::max<std::streamoff>(0, in.tellg()));
  in.seekg(0);
  // The XML ends where the appended block begins (raw bytes may hold anything). A binary frame's
  // XML is short: read it alone, and later only the appended arrays asked for; otherwise the
  // whole file.
  std::string s(std::min<std::size_t>(file_size, 1 << 16), '\0');
  in.read(s.data(), std::streamsize(s.size()));
  std::size_t appended_tag = s.find("<AppendedData");
  std::size_t appended = std::string::npos; // file offset of the first appended byte
  if (appended_tag != std::string::npos) appended = s.find('_', s.find('>', appended_tag));
  if (appended == std::string::npos && s.size() < file_size) { // not in the first bytes
    s.resize(file_size);
    in.read(s.data() + (1 << 16), std::streamsize(file_size - (1 << 16)));
    appended_tag = s.find("<AppendedData");
    if (appended_tag != std::string::npos) appended = s.find('_', s.find('>', appended_tag));
  }
  if (!in) throw InvalidInput("cannot read '" + path + "'");
  if (appended != std::string::npos) ++appended;
  const std::size_t xml_end = appended_tag == std::string::npos ? s.size() : appended_tag;
  const std::string_view xml = std::string_view(s).substr(0, xml_end);
  VtuFrame f;
  f.path = path;
  auto find = [&](const char* what, std::size_t from = 0) { return xml.find(what, from); };
  const auto piece = find("<Piece ");
  if (piece == std::string::npos)
    throw InvalidInput(path + ": not a VTK unstructured grid (no <Piece>)");
  const std::string n_text =
      attribute(s.substr(piece, s.find('>', piece) - piece), "NumberOfPoints");
  char* end = nullptr;
  const long n = std::strtol(n_text.c_str(), &end, 10);
  if (n_text.empty() || *end || n < 0)
    throw InvalidInput(path + ": NumberOfPoints = '" + n_text + "', expected a count");
  const std::size_t points_begin = find("<Points>"), points_end = find("</Points>");
  const std::size_t field_begin = find("<FieldData>"), field_end = find("</FieldData>");
  const std::size_t cells_begin = find("<Cells>");
  const std::size_t file_tag = find("<VTKFile");
  const std::string header_type =
      file_tag == std::string::npos
          ? ""
          : attribute(s.substr(file_tag, s.find('>', file_tag) - file_tag), "header_type");
  if (!header_type.empty() && header_type != "UInt32" && header_type != "UInt64")
    throw InvalidInput(path + ": header_type = '" + header_type + "', expected UInt32 or UInt64");
  const std::size_t header_bytes = header_type == "UInt64" ? 8 : 4;
  if (appended_tag != std::string::npos) {
    const std::size_t close = s.find('>', appended_tag);
    const std::string encoding =
        close == std::string::npos
            ? ""
            : attribute(s.substr(appended_tag, close - appended_tag), "encoding");
    if (encoding != "raw")
      throw InvalidInput(path + ": AppendedData encoding = '" + encoding + "', expected raw");
    if (appended == std::string::npos) throw InvalidInput(path + ": AppendedData without '_'");
  }
  // one appended array: its byte count, then its values read from the file at its offset (Float64
  // straight into the result)
  auto appended_values = [&](unsigned long long offset, const std::string& type,
                             const std::string& where) {
    const std::size_t value_size = type == "Float64" ? 8 : type == "Float32" ? 4 : 1;
    if (offset > file_size - appended)
      throw InvalidInput(where + " has offset " + std::to_string(offset) +
                         ", outside the appended data");
    in.seekg(std::streamoff(appended + offset));
    std::uint64_t count = 0;
    in.read(reinterpret_cast<char*>(&count), std::streamsize(header_bytes)); // little endian
    if (!in || count > file_size - appended - offset - header_bytes || count % value_size)
      throw InvalidInput(where + " says " + std::to_string(count) +
                         " bytes: more than the file holds after its offset " +
                         std::to_string(offset) + " (a truncated file?)");
    std::vector<double> v(count / value_size);
    if (value_size == 8) {
      in.read(reinterpret_cast<char*>(v.data()), std::streamsize(count));
    } else {
      std::string raw(count, '\0');
      in.read(raw.data(), std::streamsize(count));
      for (std::size_t i = 0; i < v.size(); ++i) {
        if (value_size == 4) {
          float x;
          std::memcpy(&x, raw.data() + 4 * i, 4);
          v[i] = x;
        } else {
          v[i] = static_cast<unsigned char>(raw[i]);
        }
      }
    }
    if (!in) throw InvalidInput(where + ": cannot read its " + std::to_string(count) + " bytes");
    return v;
  };
  std::size_t pos = 0;
  while ((pos = find("<DataArray", pos)) != std::string::npos) {
    const auto close = xml.find('>', pos);
    if (close == std::string::npos) throw InvalidInput(path + ": unterminated <DataArray>");
    const bool self_closing = s[close - 1] == '/';
    const auto stop = self_closing ? close : find("</DataArray>", close);
    if (stop == std::string::npos) throw InvalidInput(path + ": unterminated <DataArray>");
    const std::string tag = s.substr(pos, close - pos);
    const std::string name = attribute(tag, "Name");
    const bool in_points = pos > points_begin && pos < points_end;
    const bool in_field_data = pos > field_begin && pos < field_end; // not per point
    const bool in_cells = cells_begin != std::string::npos && pos > cells_begin;
    pos = stop + 1;
    if (in_field_data && !self_closing) { // one value per array, as write_vtu writes them
      const std::vector<double> v =
          numbers(s.data() + close + 1, s.data() + stop, path, "FieldData array '" + name + "'");
      if (v.size() == 1) f.field_data[name] = v[0];
    }
    if (in_field_data || in_cells) continue;
    if (!in_points && !wanted.empty() &&
        std::find(wanted.begin(), wanted.end(), name) == wanted.end())
      continue;
    const std::string type = attribute(tag, "type"), format = attribute(tag, "format");
    const std::string where = path + ": DataArray '" + name + "'";
    if (type != "Float64" && type != "Float32" && type != "UInt8")
      throw InvalidInput(where + " has type '" + type + "', expected Float64, Float32 or UInt8");
    const std::string nc = attribute(tag, "NumberOfComponents");
    const int comps = nc.empty() ? 1 : std::atoi(nc.c_str());
    std::vector<double> v;
    if (format == "ascii") {
      v = numbers(s.data() + close + 1, s.data() + stop, path, "DataArray '" + name + "'");
    } else if (format == "binary") {
      v = binary_values(base64_decode(s.data() + close + 1, s.data() + stop, where), type,
                        header_bytes, where);
    } else if (format == "appended") {
      const std::string offset = attribute(tag, "offset");
      const unsigned long long at = std::strtoull(offset.c_str(), &end, 10);
      if (appended == std::string::npos || offset.empty() || *end)
        throw InvalidInput(where + " has offset '" + offset + "' outside the appended data");
      v = appended_values(at, type, where);
    } else {
      throw InvalidInput(where + " has format '" + format +
                         "', expected ascii, binary or appended");
    }
    if (comps < 1 || v.size() != std::size_t(n) * std::size_t(comps))
      throw InvalidInput(where + " holds " + std::to_string(v.size()) + " values, expected " +
                         std::to_string(n) + " x " + std::to_string(comps));
    if (in_points) {
      if (comps != 3) throw InvalidInput(path + ": points must have 3 components");
      f.points.resize(std::size_t(n));
      for (long i = 0; i < n; ++i)
        f.points[std::size_t(i)] = Eigen::Vector3d(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
    } else {
      f.components[name] = comps;
      f.fields[name] = std::move(v);
    }
  }
  if (f.points.size() != std::size_t(n)) throw InvalidInput(path + ": no <Points> array");
  return f;
}

std::vector<std::pair<double, std::string>> read_pvd(const std::string& path) {
  const std::string s = slurp(path);
  if (s.find("<Collection>") == std::string::npos)
    throw InvalidInput(path + ": not a VTK collection (no <Collection>)");
  std::vector<std::pair<double, std::string>> out;
  std::size_t pos = 0;
  while ((pos = s.find("<DataSet", pos)) != std::string::npos) {
    const auto close = s.find('>', pos);
    if (close == std::string::npos) throw InvalidInput(path + ": unterminated <DataSet>");
    const std::string tag = s.substr(pos, close - pos);
    const std::string t = attribute(tag, "timestep"), file = attribute(tag, "file");
    char* end = nullptr;
    const double time = std::strtod(t.c_str(), &end);
    if (t.empty() || *end || !std::isfinite(time))
      throw InvalidInput(path + ": DataSet timestep = '" + t + "', expected a finite number");
    if (file.empty()) throw InvalidInput(path + ": DataSet without a file");
    out.emplace_back(time, file);
    pos = close;
  }
  return out;
}

} // namespace mfstab

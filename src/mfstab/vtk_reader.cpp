#include "mfstab/vtk_reader.hpp"

#include "mfstab/types.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

namespace mfstab {

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidInput("cannot read '" + path + "'");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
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
  const std::string s = slurp(path);
  VtuFrame f;
  f.path = path;
  const auto piece = s.find("<Piece ");
  if (piece == std::string::npos)
    throw InvalidInput(path + ": not a VTK unstructured grid (no <Piece>)");
  const std::string n_text =
      attribute(s.substr(piece, s.find('>', piece) - piece), "NumberOfPoints");
  char* end = nullptr;
  const long n = std::strtol(n_text.c_str(), &end, 10);
  if (n_text.empty() || *end || n < 0)
    throw InvalidInput(path + ": NumberOfPoints = '" + n_text + "', expected a count");
  const std::size_t points_begin = s.find("<Points>"), points_end = s.find("</Points>");
  const std::size_t field_begin = s.find("<FieldData>"), field_end = s.find("</FieldData>");
  std::size_t pos = 0;
  while ((pos = s.find("<DataArray", pos)) != std::string::npos) {
    const auto close = s.find('>', pos);
    const auto stop = s.find("</DataArray>", close);
    if (close == std::string::npos || stop == std::string::npos)
      throw InvalidInput(path + ": unterminated <DataArray>");
    const std::string tag = s.substr(pos, close - pos);
    const std::string name = attribute(tag, "Name");
    const bool in_points = pos > points_begin && pos < points_end;
    pos = stop;
    if (attribute(tag, "type") != "Float64") continue;  // cells: connectivity, offsets, types
    if (pos > field_begin && pos < field_end) continue; // field data: not per point
    if (!in_points && !wanted.empty() &&
        std::find(wanted.begin(), wanted.end(), name) == wanted.end())
      continue;
    if (attribute(tag, "format") != "ascii")
      throw InvalidInput(path + ": DataArray '" + name + "' is not ascii");
    const std::string nc = attribute(tag, "NumberOfComponents");
    const int comps = nc.empty() ? 1 : std::atoi(nc.c_str());
    std::vector<double> v =
        numbers(s.data() + close + 1, s.data() + stop, path, "DataArray '" + name + "'");
    if (comps < 1 || v.size() != std::size_t(n) * std::size_t(comps))
      throw InvalidInput(path + ": DataArray '" + name + "' holds " + std::to_string(v.size()) +
                         " values, expected " + std::to_string(n) + " x " + std::to_string(comps));
    if (in_points) {
      if (comps != 3) throw InvalidInput(path + ": points must have 3 components");
      for (long i = 0; i < n; ++i)
        f.points.emplace_back(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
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

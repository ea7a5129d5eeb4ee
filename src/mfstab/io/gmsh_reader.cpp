#include "mfstab/io/gmsh_reader.hpp"

#include <algorithm>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <unordered_map>

namespace mfstab {

namespace {

struct RawMesh {
  std::vector<std::array<double, 3>> nodes;
  std::vector<std::vector<int>> triangles, tetrahedra; // node indices (0-based, in `nodes`)
};

class Reader {
public:
  explicit Reader(const std::string& path) : path_(path), in_(path) {
    if (!in_) throw InvalidInput("cannot open mesh file '" + path + "'");
    in_.seekg(0, std::ios::end);
    bytes_ = static_cast<long>(in_.tellg());
    in_.seekg(0, std::ios::beg);
  }
  /// An announced count: each entry takes at least one line of two bytes, so a count above half
  /// the file's size (or below zero) is refused before anything is allocated for it.
  long count(long n, const std::string& what) const {
    if (n < 0 || n > bytes_ / 2)
      fail("announces " + std::to_string(n) + " " + what + ": allowed 0 to " +
           std::to_string(bytes_ / 2) + " for a file of " + std::to_string(bytes_) + " bytes");
    return n;
  }
  bool next(std::string& line) {
    while (std::getline(in_, line)) {
      ++line_;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (!line.empty()) return true;
    }
    return false;
  }
  std::istringstream fields() {
    std::string line;
    if (!next(line)) fail("unexpected end of file");
    return std::istringstream(line);
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw InvalidInput("mesh file '" + path_ + "', line " + std::to_string(line_) + ": " + what);
  }

private:
  std::string path_;
  std::ifstream in_;
  long line_ = 0, bytes_ = 0;
};

RawMesh read_raw(const std::string& path) {
  Reader r(path);
  RawMesh m;
  std::unordered_map<long, int> index; // node tag -> index
  double version = 0.0;
  std::string line;
  auto node_of = [&](long tag) {
    auto it = index.find(tag);
    if (it == index.end())
      r.fail("element names node " + std::to_string(tag) + ", which is not defined");
    return it->second;
  };
  auto add_node = [&](long tag, const std::array<double, 3>& x) {
    index[tag] = static_cast<int>(m.nodes.size());
    m.nodes.push_back(x);
  };
  auto nodes_per = [](int type) {
    switch (type) {
    case 15:
      return 1;
    case 1:
      return 2;
    case 2:
      return 3;
    case 3:
      return 4;
    case 4:
      return 4;
    case 8:
      return 3;
    case 9:
      return 6;
    case 11:
      return 10;
    default:
      return -1;
    }
  };
  // the node tags of one element of `type` from the rest of its line; keeps triangles and
  // tetrahedra
  auto read_element = [&](std::istringstream& f, int type, long tag) {
    const int k = nodes_per(type);
    if (k < 0) r.fail("unsupported element type " + std::to_string(type));
    std::vector<int> nodes(k);
    for (int j = 0; j < k; ++j) {
      long t;
      if (!(f >> t)) r.fail("element " + std::to_string(tag) + " has too few nodes");
      nodes[j] = node_of(t);
    }
    if (type == 2) m.triangles.push_back(nodes);
    if (type == 4) m.tetrahedra.push_back(nodes);
  };
  while (r.next(line)) {
    if (line == "$MeshFormat") {
      std::istringstream f = r.fields();
      int file_type = 0;
      f >> version >> file_type;
      if (!(version == 2.2 || (version >= 4.0 && version < 5.0)))
        r.fail("mesh format " + std::to_string(version) + ": supported are 2.2 and 4.1 (ASCII)");
      if (file_type != 0) r.fail("binary mesh files are not supported: save as ASCII");
    } else if (line == "$Nodes") {
      if (version == 0.0) r.fail("$Nodes before $MeshFormat");
      if (version < 3.0) {
        long n = 0;
        if (!(r.fields() >> n)) r.fail("expected the number of nodes");
        r.count(n, "nodes");
        for (long i = 0; i < n; ++i) {
          long tag;
          std::array<double, 3> x{};
          std::istringstream f = r.fields();
          if (!(f >> tag >> x[0] >> x[1] >> x[2])) r.fail("expected: tag x y z");
          add_node(tag, x);
        }
      } else {
        long blocks = 0, total = 0, lo = 0, hi = 0;
        if (!(r.fields() >> blocks >> total >> lo >> hi))
          r.fail("expected: numEntityBlocks numNodes minNodeTag maxNodeTag");
        r.count(blocks, "node blocks"), r.count(total, "nodes");
        for (long b = 0; b < blocks; ++b) {
          int edim, etag, parametric;
          long count;
          std::istringstream f = r.fields();
          if (!(f >> edim >> etag >> parametric >> count)) r.fail("expected a node block header");
          r.count(count, "nodes in a block");
          if (parametric) r.fail("parametric nodes are not supported");
          std::vector<long> tags(count);
          for (long i = 0; i < count; ++i)
            r.fields() >> tags[i];
          for (long i = 0; i < count; ++i) {
            std::array<double, 3> x{};
            std::istringstream g = r.fields();
            if (!(g >> x[0] >> x[1] >> x[2])) r.fail("expected: x y z");
            add_node(tags[i], x);
          }
        }
      }
    } else if (line == "$Elements") {
      if (version < 3.0) {
        long n = 0;
        if (!(r.fields() >> n)) r.fail("expected the number of elements");
        r.count(n, "elements");
        for (long i = 0; i < n; ++i) {
          std::istringstream f = r.fields();
          long tag;
          int type, ntags;
          if (!(f >> tag >> type >> ntags)) r.fail("expected: tag type ntags ...");
          for (int t = 0; t < ntags; ++t) {
            long skip;
            f >> skip;
          }
          read_element(f, type, tag);
        }
      } else {
        long blocks = 0, total = 0, lo = 0, hi = 0;
        if (!(r.fields() >> blocks >> total >> lo >> hi))
          r.fail("expected: numEntityBlocks numElements minElementTag maxElementTag");
        r.count(blocks, "element blocks"), r.count(total, "elements");
        for (long b = 0; b < blocks; ++b) {
          int edim, etag, type;
          long count;
          std::istringstream f = r.fields();
          if (!(f >> edim >> etag >> type >> count)) r.fail("expected an element block header");
          r.count(count, "elements in a block");
          for (long i = 0; i < count; ++i) {
            std::istringstream g = r.fields();
            long tag;
            g >> tag;
            read_element(g, type, tag);
          }
        }
      }
    }
  }
  if (m.nodes.empty()) throw InvalidInput("mesh file '" + path + "' has no $Nodes section");
  if (m.triangles.empty() && m.tetrahedra.empty())
    throw InvalidInput("mesh file '" + path + "' has no triangles (type 2) or tetrahedra (type 4)");
  return m;
}

} // namespace

int gmsh_dimension(const std::string& path) {
  return read_raw(path).tetrahedra.empty() ? 2 : 3;
}

template <int dim>
SimplexMesh<dim> read_gmsh(const std::string& path) {
  const RawMesh raw = read_raw(path);
  const auto& cells = dim == 3 ? raw.tetrahedra : raw.triangles;
  if (cells.empty())
    throw InvalidInput("mesh file '" + path + "' has no " +
                       (dim == 3 ? "tetrahedra" : "triangles"));
  // keep only nodes used by the cells, in file order
  std::vector<int> renumber(raw.nodes.size(), -1);
  for (const auto& c : cells)
    for (int n : c)
      renumber[n] = 0;
  SimplexMesh<dim> mesh;
  double zmin = std::numeric_limits<double>::max(), zmax = std::numeric_limits<double>::lowest();
  for (std::size_t i = 0; i < raw.nodes.size(); ++i) {
    if (renumber[i] < 0) continue;
    renumber[i] = static_cast<int>(mesh.nodes.size());
    Vec<dim> x;
    for (int a = 0; a < dim; ++a)
      x(a) = raw.nodes[i][a];
    mesh.nodes.push_back(x);
    zmin = std::min(zmin, raw.nodes[i][2]);
    zmax = std::max(zmax, raw.nodes[i][2]);
  }
  for (const auto& c : cells) {
    std::array<int, dim + 1> e;
    for (int a = 0; a <= dim; ++a)
      e[a] = renumber[c[a]];
    mesh.elements.push_back(e);
  }
  if (dim == 2 && zmax - zmin > 1e-9 * (1.0 + std::abs(zmax)))
    throw InvalidInput("mesh file '" + path + "' is a 2D triangle mesh but not planar: z from " +
                       num(zmin) + " to " + num(zmax));
  return mesh;
}

template <int dim>
std::vector<int> boundary_nodes(const SimplexMesh<dim>& mesh) {
  std::map<std::vector<int>, int> facets;
  for (const auto& e : mesh.elements)
    for (int skip = 0; skip <= dim; ++skip) {
      std::vector<int> f;
      for (int a = 0; a <= dim; ++a)
        if (a != skip) f.push_back(e[a]);
      std::sort(f.begin(), f.end());
      ++facets[f];
    }
  std::vector<char> on(mesh.nodes.size(), 0);
  for (const auto& [f, count] : facets)
    if (count == 1)
      for (int n : f)
        on[n] = 1;
  std::vector<int> out;
  for (std::size_t i = 0; i < on.size(); ++i)
    if (on[i]) out.push_back(static_cast<int>(i));
  return out;
}

template <int dim>
double mean_edge_length(const SimplexMesh<dim>& mesh) {
  double sum = 0.0;
  long count = 0;
  for (const auto& e : mesh.elements)
    for (int a = 0; a <= dim; ++a)
      for (int b = a + 1; b <= dim; ++b)
        sum += (mesh.nodes[e[a]] - mesh.nodes[e[b]]).norm(), ++count;
  return count ? sum / count : 0.0;
}

template SimplexMesh<2> read_gmsh<2>(const std::string&);
template SimplexMesh<3> read_gmsh<3>(const std::string&);
template std::vector<int> boundary_nodes<2>(const SimplexMesh<2>&);
template std::vector<int> boundary_nodes<3>(const SimplexMesh<3>&);
template double mean_edge_length<2>(const SimplexMesh<2>&);
template double mean_edge_length<3>(const SimplexMesh<3>&);

} // namespace mfstab

#include "mfstab/map_tiles.hpp"

#include "mfstab/io/atomic_file.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <sstream>

namespace mfstab {

std::size_t read_verdicts(const std::string& rows, StabilityMap& map, std::size_t row,
                          const std::string& file, long first_line) {
  std::istringstream in(rows);
  std::string line;
  const std::string header = map_csv_header(map.request);
  const int n1 = map.request.lambda1.n;
  long line_no = first_line - 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    auto fail = [&](const std::string& what) {
      throw InvalidInput(file + ", line " + std::to_string(line_no) + ": " + what);
    };
    if (row >= map.states.size())
      fail("the tiles hold more rows than the grid has states (" +
           std::to_string(map.states.size()) + ")");
    std::vector<std::string> cells;
    std::istringstream fields(line);
    for (std::string c; std::getline(fields, c, ',');)
      cells.push_back(c);
    if (line.back() == ',') cells.emplace_back();
    if (cells.size() != 13)
      fail("expected the 13 columns " + header + ", found " + std::to_string(cells.size()));
    for (std::size_t k = 0; k < cells.size(); ++k) {
      if (k == 2) continue;
      char* end = nullptr;
      std::strtod(cells[k].c_str(), &end);
      if (cells[k].empty() || end != cells[k].c_str() + cells[k].size())
        fail("column " + std::to_string(k + 1) + " = '" + cells[k].substr(0, 40) +
             "': expected a number");
    }
    Verdict verdict = Verdict::degenerate;
    bool known = false;
    for (Verdict w : {Verdict::stable, Verdict::neutral, Verdict::unstable, Verdict::degenerate})
      if (to_string(w) == cells[2]) verdict = w, known = true;
    if (!known)
      fail("verdict '" + cells[2].substr(0, 40) +
           "': expected stable, neutral, unstable or degenerate");
    const int i1 = static_cast<int>(row % n1), i2 = static_cast<int>(row / n1);
    const std::string a = fmt(map.request.lambda1.value(i1)),
                      b = fmt(map.request.lambda2.value(i2));
    if (cells[0] != a || cells[1] != b)
      fail("state (" + cells[0] + ", " + cells[1] + "): the grid's state " + std::to_string(row) +
           " is (" + a + ", " + b + ")");
    map.states[row++].verdict = verdict;
  }
  return row;
}

double finish_joined_map(StabilityMap& map, const std::string& csv, const DiscretisationSpec& spec,
                         const Material& material, const StabilityOptions& options,
                         nlohmann::json sidecar, const std::string& output) {
  const MapStates states = map_states(spec, material, options, map.request.lambda3);
  locate_boundary(map, states.method);
  const StabilityMap exact = compute_map(map.request, states.exact);
  const double area = misclassified_area(map, exact);
  if (!sidecar.contains("columns")) sidecar["columns"] = map_columns(map.request);
  sidecar["misclassified_area_vs_exact"] = area;
  sidecar["outputs"] = {{"states", output}, {"boundary", boundary_path(output)}};
  sidecar["verdict_counts"] = verdict_counts(map);
  sidecar["boundary_segments"] = map.boundary.size();
  write_files_atomically({{output, csv},
                          {boundary_path(output), boundary_csv(map)},
                          {output + ".json", sidecar.dump(2) + "\n"}});
  return area;
}

void parse_tile(const std::string& text, MapRequest& request) {
  const auto slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t a = 0, b = 0;
    request.tile_index = std::stoi(text.substr(0, slash), &a);
    request.tile_count = std::stoi(text.substr(slash + 1), &b);
    if (a != slash || b != text.size() - slash - 1) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    throw InvalidInput("--tile = '" + text + "': expected i/n, e.g. 0/4");
  }
  request.validate();
}

namespace {

// A value of a sidecar, by its path of keys; a missing key or a wrong type names the file.
template <class T>
T field(const nlohmann::json& j, std::initializer_list<const char*> keys, const std::string& file) {
  const nlohmann::json* p = &j;
  std::string name;
  for (const char* k : keys) {
    name += (name.empty() ? "" : ".") + std::string(k);
    if (!p->is_object() || !p->contains(k))
      throw InvalidInput("sidecar '" + file + "': missing key '" + name + "'");
    p = &p->at(k);
  }
  try {
    return p->get<T>();
  } catch (const nlohmann::json::exception&) {
    throw InvalidInput("sidecar '" + file + "': key '" + name + "' = " + p->dump().substr(0, 60) +
                       ": wrong type");
  }
}

// One of the sidecar's records read by `read`; its InvalidInput or JSON error names the file.
template <class F>
auto record(const nlohmann::json& j, const char* key, const std::string& file, F read) {
  if (!j.is_object() || !j.contains(key))
    throw InvalidInput("sidecar '" + file + "': missing key '" + key + "'");
  try {
    return read(j.at(key));
  } catch (const nlohmann::json::exception& e) {
    throw InvalidInput("sidecar '" + file + "': record '" + key + "': " + e.what());
  } catch (const InvalidInput& e) {
    throw InvalidInput("sidecar '" + file + "': " + e.what());
  }
}

} // namespace

JoinedTiles join_tiles(const std::vector<std::string>& paths, int threads,
                       const SidecarReaders& read) {
  struct Tile {
    std::string csv, json;
    nlohmann::json sidecar;
    int index = 0, count = 0;
  };
  std::vector<Tile> tiles;
  for (const std::string& path : paths) {
    Tile t{path, path + ".json", {}};
    std::ifstream in(t.json);
    if (!in) throw InvalidInput("tile '" + path + "' has no sidecar '" + t.json + "'");
    try {
      t.sidecar = nlohmann::json::parse(in);
    } catch (const nlohmann::json::parse_error& e) {
      throw InvalidInput("sidecar '" + t.json + "' is not valid JSON (byte " +
                         std::to_string(e.byte) + ")");
    } catch (const nlohmann::json::exception& e) { // e.g. a number beyond double (1e+706)
      throw InvalidInput("sidecar '" + t.json + "' is not valid JSON (" + e.what() + ")");
    }
    if (!t.sidecar.is_object() || !t.sidecar.contains("tile"))
      throw InvalidInput("'" + t.json + "' is not the sidecar of a tile (mfstab map --tile i/n)");
    t.index = field<int>(t.sidecar, {"tile", "index"}, t.json);
    t.count = field<int>(t.sidecar, {"tile", "count"}, t.json);
    for (const char* key : {"discretisation", "material", "analysis", "grid", "version"})
      if (!t.sidecar.contains(key))
        throw InvalidInput("sidecar '" + t.json + "': missing key '" + key + "'");
    tiles.push_back(std::move(t));
  }
  std::sort(tiles.begin(), tiles.end(),
            [](const Tile& a, const Tile& b) { return a.index < b.index; });
  JoinedTiles out;
  out.first_sidecar = tiles[0].sidecar;
  const nlohmann::json& first = out.first_sidecar;
  const std::string& first_json = tiles[0].json;
  const int count = tiles[0].count;
  if (static_cast<int>(tiles.size()) != count)
    throw InvalidInput("got " + std::to_string(tiles.size()) + " tiles of a map split into " +
                       std::to_string(count) + " ('" + first_json + "')");
  for (int i = 0; i < count; ++i) {
    const Tile& t = tiles[i];
    if (t.index != i || t.count != count)
      throw InvalidInput("tile " + std::to_string(i) + " of " + std::to_string(count) +
                         " is missing or repeated ('" + t.json + "' is tile " +
                         std::to_string(t.index) + " of " + std::to_string(t.count) + ")");
    for (const char* key : {"discretisation", "material", "analysis", "grid", "version"})
      if (t.sidecar.at(key) != first.at(key))
        throw InvalidInput("tile '" + t.csv + "' differs from tile 0 in '" + key + "'");
  }
  out.count = count;
  for (const Tile& t : tiles)
    if (t.sidecar.contains("seconds") && t.sidecar["seconds"].is_number())
      out.tile_seconds.push_back(t.sidecar["seconds"].get<double>());
  if (out.tile_seconds.size() != tiles.size()) out.tile_seconds.clear();
  out.spec = record(first, "discretisation", first_json, read.spec);
  out.material = record(first, "material", first_json, read.material);
  out.options = record(first, "analysis", first_json, read.options);
  MapRequest request = record(first, "grid", first_json, [&](const nlohmann::json& g) {
    MapRequest r = request_from_json(g);
    r.threads = threads;
    r.validate();
    return r;
  });
  // Join the rows, each checked against the grid; the verdicts are all the boundary needs.
  StabilityMap& map = out.map;
  map.request = request;
  map.states.resize(static_cast<std::size_t>(request.lambda1.n) * request.lambda2.n);
  const std::string header = map_csv_header(request);
  std::size_t row = 0;
  for (const Tile& t : tiles) {
    std::ifstream in(t.csv);
    if (!in) throw InvalidInput("cannot read tile '" + t.csv + "'");
    std::string head, rows, line;
    std::getline(in, head);
    if (head != header)
      throw InvalidInput("tile '" + t.csv + "', line 1: expected the header " + header);
    if (out.csv.empty()) out.csv = header + "\n";
    while (std::getline(in, line))
      rows += line + "\n";
    row = read_verdicts(rows, map, row, "tile '" + t.csv + "'", 2);
    out.csv += rows;
  }
  if (row != map.states.size())
    throw InvalidInput("tiles hold " + std::to_string(row) + " states, the grid " +
                       std::to_string(map.states.size()));
  return out;
}

LoadedMap load_map(const std::string& path, const SidecarReaders& read, int threads) {
  LoadedMap out;
  out.csv = path;
  const std::string json = path + ".json";
  std::ifstream side(json);
  if (!side) throw InvalidInput("map '" + path + "' has no sidecar '" + json + "'");
  try {
    out.sidecar = nlohmann::json::parse(side);
  } catch (const nlohmann::json::parse_error& e) {
    throw InvalidInput("sidecar '" + json + "' is not valid JSON (byte " + std::to_string(e.byte) +
                       ")");
  } catch (const nlohmann::json::exception& e) { // e.g. a number beyond double (1e+706)
    throw InvalidInput("sidecar '" + json + "' is not valid JSON (" + e.what() + ")");
  }
  if (out.sidecar.is_object() && out.sidecar.contains("tile"))
    throw InvalidInput("'" + path + "' is one tile of a map: join the tiles with mfstab merge");
  out.spec = record(out.sidecar, "discretisation", json, read.spec);
  out.material = record(out.sidecar, "material", json, read.material);
  out.options = record(out.sidecar, "analysis", json, read.options);
  out.map.request = record(out.sidecar, "grid", json, [&](const nlohmann::json& g) {
    MapRequest r = request_from_json(g);
    r.threads = threads;
    r.validate();
    return r;
  });
  const MapRequest& request = out.map.request;
  out.map.states.resize(static_cast<std::size_t>(request.lambda1.n) * request.lambda2.n);
  std::ifstream in(path);
  if (!in) throw InvalidInput("cannot read map '" + path + "'");
  std::string head, rows, line;
  std::getline(in, head);
  if (head != map_csv_header(request))
    throw InvalidInput("map '" + path + "', line 1: expected the header " +
                       map_csv_header(request));
  while (std::getline(in, line))
    rows += line + "\n";
  const std::size_t n = read_verdicts(rows, out.map, 0, "map '" + path + "'", 2);
  if (n != out.map.states.size())
    throw InvalidInput("map '" + path + "' holds " + std::to_string(n) + " states, its grid " +
                       std::to_string(out.map.states.size()));
  return out;
}

} // namespace mfstab

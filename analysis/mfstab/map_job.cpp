#include "map_job.hpp"

#include "options.hpp"
#include "progress.hpp"

#include "mfstab/timing.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <memory>
#include <sstream>

namespace mfstab::cli {

nlohmann::json to_json(const MapRequest& r) {
  nlohmann::json j = {
      {"axes", to_string(r.axes)},
      {"lambda1", {{"lo", r.lambda1.lo}, {"hi", r.lambda1.hi}, {"n", r.lambda1.n}}},
      {r.axis_name(1), {{"lo", r.lambda2.lo}, {"hi", r.lambda2.hi}, {"n", r.lambda2.n}}},
      {"lambda3", r.lambda3},
      {"rotation_rad", r.rotation},
      {"state", "F = R(rotation) [[lambda1, gamma], [0, lambda2]] R(rotation)^T"},
      {"boundary_tolerance", r.boundary_tolerance},
      {"threads", r.threads}};
  if (r.axes == MapAxes::stretch_shear) j["lambda2"] = r.fixed_lambda2;
  return j;
}

MapRequest request_from_json(const nlohmann::json& g) {
  MapRequest r;
  r.axes = map_axes_from_string(g.value("axes", std::string("lambda1:lambda2")));
  auto range = [&](const char* key) {
    const nlohmann::json& a = g.at(key);
    return GridRange{a.at("lo").get<double>(), a.at("hi").get<double>(), a.at("n").get<int>()};
  };
  r.lambda1 = range("lambda1");
  r.lambda2 = range(r.axes == MapAxes::stretches ? "lambda2" : "gamma");
  if (r.axes == MapAxes::stretch_shear) r.fixed_lambda2 = g.at("lambda2").get<double>();
  r.rotation = g.value("rotation_rad", 0.0);
  r.lambda3 = g.value("lambda3", 1.0);
  r.boundary_tolerance = g.at("boundary_tolerance").get<double>();
  return r;
}

nlohmann::json verdict_counts(const StabilityMap& m) {
  return {{"stable", m.count(Verdict::stable)},
          {"neutral", m.count(Verdict::neutral)},
          {"unstable", m.count(Verdict::unstable)},
          {"degenerate", m.count(Verdict::degenerate)}};
}

MapStates map_states(const DiscretisationSpec& spec, const Material& material,
                     const StabilityOptions& options, double lambda3) {
  MapStates s;
  const double rho0 = spec.density, tol = options.zero_tolerance;
  if (spec.dim == 3) {
    auto analyser = std::make_shared<const StateAnalyser<3>>(spec, material, options);
    s.method = in_plane([analyser](const Mat<3>& F) { return analyser->analyse(F); }, lambda3);
    s.exact = in_plane(
        [material, rho0, tol](const Mat<3>& F) { return exact_state<3>(material, rho0, F, tol); },
        lambda3);
    return s;
  }
  if (lambda3 != 1.0)
    throw InvalidInput("lambda3 = " + num(lambda3) +
                       " with a 2D analysis: plane strain has "
                       "lambda3 = 1 (use --dimension 3)");
  auto analyser = std::make_shared<const StateAnalyser<2>>(spec, material, options);
  s.method = [analyser](const Mat<2>& F) { return analyser->analyse(F); };
  s.exact = [material, rho0, tol](const Mat<2>& F) {
    return exact_state<2>(material, rho0, F, tol);
  };
  return s;
}

MapRun run_method_map(const DiscretisationSpec& spec, const Material& material,
                      const StabilityOptions& options, const MapRequest& request) {
  MapRun r;
  const auto t0 = std::chrono::steady_clock::now();
  const MapStates states = map_states(spec, material, options, request.lambda3);
  // a terminal bar over the grid's states; the boundary's bisections follow as a count
  const std::pair<int, int> rows = request.tile_rows();
  const int row0 = rows.first, row1 = rows.second;
  Progress bar(to_string(spec.kernel.frame) + " map", long(row1 - row0) * request.lambda1.n);
  const StateFunction& method = states.method;
  r.map = compute_map(request, [&](const Mat<2>& F) {
    StateResult<2> x = method(F);
    bar.tick();
    return x;
  });
  bar.finish();
  r.seconds = seconds_since(t0);
  if (request.tile_count > 1) return r; // compared with the exact domain once merged
  const auto t1 = std::chrono::steady_clock::now();
  r.exact = compute_map(request, states.exact);
  r.exact_seconds = seconds_since(t1);
  r.area = misclassified_area(r.map, r.exact);
  return r;
}

namespace {

// The files of one output, all or none: each written to <path>.part first (a failure removes the
// parts), then renamed; a failed rename removes the files renamed so far and the other parts, so
// no CSV is left without its boundary and sidecar.
void write_all_or_nothing(const std::vector<std::pair<std::string, std::string>>& files) {
  namespace fs = std::filesystem;
  std::vector<std::string> parts;
  try {
    for (const auto& [path, content] : files) {
      if (fs::is_directory(path))
        throw std::runtime_error("cannot write '" + path + "': it is a folder");
      write_file_atomically(path + ".part", content);
      parts.push_back(path + ".part");
    }
  } catch (...) {
    for (const std::string& p : parts)
      fs::remove(p);
    throw;
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::error_code ec;
    fs::rename(parts[i], files[i].first, ec);
    if (ec) {
      for (std::size_t k = 0; k < files.size(); ++k)
        fs::remove(k < i ? files[k].first : parts[k], ec);
      throw std::runtime_error("cannot write '" + files[i].first + "': " + ec.message() +
                               "; none of its outputs was written");
    }
  }
}

} // namespace

// Writes <csv>, <csv stem>_boundary.csv and <csv>.json, all or none.
void write_map(const std::string& csv, const StabilityMap& map, nlohmann::json sidecar,
               const std::string& header) {
  sidecar["outputs"] = {{"states", csv}, {"boundary", boundary_path(csv)}};
  sidecar["verdict_counts"] = verdict_counts(map);
  sidecar["boundary_segments"] = map.boundary.size();
  if (!sidecar.contains("columns")) sidecar["columns"] = map_columns(map.request);
  if (map.count(Verdict::degenerate) > 0) {
    sidecar["degenerate_states"] = degenerate_states(map);
    sidecar["degenerate_states_note"] = "the first 1000 degenerate states with the reason of each";
  }
  write_all_or_nothing({{csv, map_csv(map, header)},
                        {boundary_path(csv), boundary_csv(map)},
                        {csv + ".json", sidecar.dump(2) + "\n"}});
}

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
  sidecar["misclassified_area_vs_exact"] = area;
  sidecar["outputs"] = {{"states", output}, {"boundary", boundary_path(output)}};
  sidecar["verdict_counts"] = verdict_counts(map);
  sidecar["boundary_segments"] = map.boundary.size();
  write_all_or_nothing({{output, csv},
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

JoinedTiles join_tiles(const std::vector<std::string>& paths, int threads) {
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
  out.spec = record(first, "discretisation", first_json, spec_from_json);
  out.material = record(first, "material", first_json, material_from_json);
  out.options = record(first, "analysis", first_json, options_from_json);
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

} // namespace mfstab::cli

namespace mfstab::cli {

LoadedMap load_map(const std::string& path, int threads) {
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
  out.spec = record(out.sidecar, "discretisation", json, spec_from_json);
  out.material = record(out.sidecar, "material", json, material_from_json);
  out.options = record(out.sidecar, "analysis", json, options_from_json);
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

} // namespace mfstab::cli

#include "map_job.hpp"

#include "mfstab/timing.hpp"

#include <sstream>

namespace mfstab::cli {

nlohmann::json to_json(const MapRequest& r) {
  return {{"lambda1", {{"lo", r.lambda1.lo}, {"hi", r.lambda1.hi}, {"n", r.lambda1.n}}},
          {"lambda2", {{"lo", r.lambda2.lo}, {"hi", r.lambda2.hi}, {"n", r.lambda2.n}}},
          {"lambda3", 1.0},
          {"boundary_tolerance", r.boundary_tolerance},
          {"threads", r.threads}};
}

nlohmann::json verdict_counts(const StabilityMap& m) {
  return {{"stable", m.count(Verdict::stable)},
          {"neutral", m.count(Verdict::neutral)},
          {"unstable", m.count(Verdict::unstable)},
          {"degenerate", m.count(Verdict::degenerate)}};
}

MapRun run_method_map(const DiscretisationSpec& spec, const Material& material,
                      const StabilityOptions& options, const MapRequest& request) {
  MapRun r;
  const auto t0 = std::chrono::steady_clock::now();
  const StateAnalyser<2> analyser(spec, material, options);
  r.map = compute_map(request, [&](const Mat<2>& F) { return analyser.analyse(F); });
  r.seconds = seconds_since(t0);
  if (request.tile_count > 1) return r; // compared with the exact domain once merged
  const auto t1 = std::chrono::steady_clock::now();
  r.exact = compute_map(request, [&](const Mat<2>& F) {
    return exact_state<2>(material, spec.density, F, options.zero_tolerance);
  });
  r.exact_seconds = seconds_since(t1);
  r.area = misclassified_area(r.map, r.exact);
  return r;
}

// Writes <csv>, <csv stem>_boundary.csv and <csv>.json.
void write_map(const std::string& csv, const StabilityMap& map, nlohmann::json sidecar) {
  write_file_atomically(csv, map_csv(map));
  write_file_atomically(boundary_path(csv), boundary_csv(map));
  sidecar["outputs"] = {{"states", csv}, {"boundary", boundary_path(csv)}};
  sidecar["verdict_counts"] = verdict_counts(map);
  sidecar["boundary_segments"] = map.boundary.size();
  write_file_atomically(csv + ".json", sidecar.dump(2) + "\n");
}

std::size_t read_verdicts(const std::string& rows, StabilityMap& map, std::size_t row) {
  std::istringstream in(rows);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (row >= map.states.size())
      throw InvalidInput("the tiles hold more rows than the grid has states");
    const auto c1 = line.find(','), c2 = line.find(',', c1 + 1), c3 = line.find(',', c2 + 1);
    const std::string v = line.substr(c2 + 1, c3 - c2 - 1);
    Verdict verdict = Verdict::degenerate;
    for (Verdict w : {Verdict::stable, Verdict::neutral, Verdict::unstable, Verdict::degenerate})
      if (to_string(w) == v) verdict = w;
    map.states[row++].verdict = verdict;
  }
  return row;
}

double finish_joined_map(StabilityMap& map, const std::string& csv, const DiscretisationSpec& spec,
                         const Material& material, const StabilityOptions& options,
                         nlohmann::json sidecar, const std::string& output) {
  const StateAnalyser<2> analyser(spec, material, options);
  locate_boundary(map, [&](const Mat<2>& F) { return analyser.analyse(F); });
  const StabilityMap exact = compute_map(map.request, [&](const Mat<2>& F) {
    return exact_state<2>(material, spec.density, F, options.zero_tolerance);
  });
  const double area = misclassified_area(map, exact);
  sidecar["misclassified_area_vs_exact"] = area;
  write_file_atomically(output, csv);
  write_file_atomically(boundary_path(output), boundary_csv(map));
  sidecar["outputs"] = {{"states", output}, {"boundary", boundary_path(output)}};
  sidecar["verdict_counts"] = verdict_counts(map);
  sidecar["boundary_segments"] = map.boundary.size();
  write_file_atomically(output + ".json", sidecar.dump(2) + "\n");
  return area;
}

} // namespace mfstab::cli

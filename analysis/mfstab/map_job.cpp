#include "mfstab/map_job.hpp"

#include "mfstab/io/atomic_file.hpp"
#include "mfstab/timing.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <memory>
#include <sstream>

namespace mfstab {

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
                      const StabilityOptions& options, const MapRequest& request,
                      const MapProgress& progress) {
  MapRun r;
  const auto t0 = std::chrono::steady_clock::now();
  const MapStates states = map_states(spec, material, options, request.lambda3);
  const StateFunction& method = states.method;
  r.map = compute_map(request, [&](const Mat<2>& F) {
    StateResult<2> x = method(F);
    if (progress.tick) progress.tick();
    return x;
  });
  if (progress.grid_done) progress.grid_done();
  r.seconds = seconds_since(t0);
  if (request.tile_count > 1) return r; // compared with the exact domain once merged
  const auto t1 = std::chrono::steady_clock::now();
  r.exact = compute_map(request, states.exact);
  r.exact_seconds = seconds_since(t1);
  r.area = misclassified_area(r.map, r.exact);
  return r;
}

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
  write_files_atomically({{csv, map_csv(map, header)},
                          {boundary_path(csv), boundary_csv(map)},
                          {csv + ".json", sidecar.dump(2) + "\n"}});
}

} // namespace mfstab

#include "mfstab/audit.hpp"

#include "mfstab/audit_reading.hpp"
#include "mfstab/audit_report.hpp"
#include "mfstab/io/atomic_file.hpp"
#include "mfstab/io/vtk_writer.hpp"
#include "mfstab/scene_settings.hpp"
#include "mfstab/stability_map.hpp"
#include "mfstab/timing.hpp"

#include <cstdio>

namespace mfstab {

bool RunAudit::failed(FailOn f) const {
  for (const AuditSample& s : samples)
    if (fails(s.state, f)) return true;
  return false;
}

namespace {

// What the audit gathers frame by frame, in order: each frame's statistics and picture, and over
// the run the first point to leave the stable domain, the first method-only instability and the
// fastest growth.
struct AuditTally {
  int dim = 2;
  double dt = 0.0;
  double min_softness = 1e-3;
  nlohmann::json frame_rows = nlohmann::json::array(), first_left, first_method, first_soft, worst;
  nlohmann::json first_plastic_method, first_plastic_soft; // among plastically loading J2 points
  double worst_growth = -1.0;
  long method_only_total = 0, soft_total = 0;
  std::size_t n_points = 0;
  std::vector<std::pair<double, std::string>> series; // (time, audit_NNNNNN.vtu)

  void add(const detail::AnyAuditor& auditor, const FrameInput& in, const detail::FrameAudit& fa,
           std::size_t f, double t, std::vector<AuditSample>& samples) {
    const std::size_t n = in.points.size();
    for (std::size_t p = 0; p < n; ++p) {
      const AuditedState& s = auditor.state(fa.cluster[p]);
      const bool soft = s.soft_mode(min_softness), plastic = s.plastic == 1;
      const bool new_plastic_method =
          plastic && first_plastic_method.is_null() && s.method_only_unstable();
      const bool new_plastic_soft = plastic && first_plastic_soft.is_null() && soft;
      if (!(first_left.is_null() && !in_stable_domain(s.verdict)) &&
          !(first_method.is_null() && s.method_only_unstable()) &&
          !(first_soft.is_null() && soft) && !new_plastic_method && !new_plastic_soft &&
          !(s.growth_rate > worst_growth))
        continue;
      AuditSample here;
      here.time = t;
      here.frame = long(f);
      here.F = auditor.centre(fa.cluster[p]);
      here.history = auditor.history(fa.cluster[p]);
      here.state = s;
      const nlohmann::json w = detail::where_json(here, long(p), in.points[p], dim, dt);
      if (first_left.is_null() && !in_stable_domain(s.verdict)) first_left = w;
      if (first_method.is_null() && s.method_only_unstable()) first_method = w;
      if (first_soft.is_null() && soft) first_soft = w;
      if (new_plastic_method) first_plastic_method = w;
      if (new_plastic_soft) first_plastic_soft = w;
      if (s.growth_rate > worst_growth) worst_growth = s.growth_rate, worst = w;
    }
    frame_rows.push_back(detail::stats_json(fa.stats, fa.total_volume, long(f), t, long(n), dt));
    method_only_total += fa.stats.method_only_unstable;
    soft_total += fa.stats.soft_modes;
    for (const AuditSample& a : fa.samples)
      samples.push_back(a);
    char name[64];
    std::snprintf(name, sizeof name, "audit_%06zu.vtu", f);
    series.emplace_back(t, name);
  }
};

struct AuditTimes {
  double read = 0.0, write = 0.0, cache = 0.0;
};

// Frames [c0, c0 + nc): read in parallel, clustered and analysed in order, pictured in parallel.
void audit_chunk(const FrameSeries& frames, std::size_t c0, std::size_t nc,
                 detail::AnyAuditor& auditor, const AuditOptions& options, const PartialFolder& tmp,
                 AuditTally& tally, AuditTimes& times, RunAudit& out) {
  auto t0 = Clock::now();
  std::vector<FrameInput> in(nc);
  parallel_for(int(nc), options.threads, [&](int i) { in[i] = read_frame(frames, c0 + i); });
  times.read += seconds_since(t0);
  std::vector<detail::FrameAudit> audited(nc);
  for (std::size_t i = 0; i < nc; ++i) {
    const std::size_t f = c0 + i;
    const double t = frames.frames()[f].first;
    const std::size_t n = in[i].points.size();
    if (f == 0) tally.n_points = n;
    if (n != tally.n_points)
      throw InvalidInput(in[i].path + ": frame " + std::to_string(f) + " has " + std::to_string(n) +
                         " quadrature points, frame 0 has " + std::to_string(tally.n_points) +
                         " (frames of one run share their points)");
    if (n == 0) throw InvalidInput(in[i].path + ": no frame of the run carries F");
    try {
      audited[i] = detail::audit_frame(auditor, in[i].F, in[i].history, in[i].volume, long(f), t,
                                       options.min_softness);
    } catch (const InvalidInput& e) {
      throw InvalidInput(in[i].path + ": " + e.what());
    }
    tally.add(auditor, in[i], audited[i], f, t, out.samples);
  }
  t0 = Clock::now();
  parallel_for(int(nc), options.threads, [&](int i) {
    write_audit_vtu(tmp.path(tally.series[c0 + i].second), in[i].points, auditor,
                    audited[i].cluster, tally.dt);
  });
  times.write += seconds_since(t0);
}

// audit.json's contents but its timings.
nlohmann::json audit_report(const RunRecord& run, const RunAudit& out, const AuditTally& tally,
                            const detail::AnyAuditor& auditor, const AuditOptions& options,
                            std::size_t frames) {
  nlohmann::json r;
  r["run"] = run.folder;
  r["run_status"] = run.summary.value("status", "unknown");
  r["scene"] = run.summary.at("scene");
  r["discretisation"] = discretisation_json(out.spec, out.material);
  r["dt_s"] = run.dt;
  r["frames"] = tally.frame_rows;
  r["points_per_frame"] = tally.n_points;
  r["first_left_stable_domain"] = tally.first_left;
  r["first_method_only_instability"] = tally.first_method;
  r["worst"] = tally.worst;
  r["method_only_unstable_point_frames"] = tally.method_only_total;
  r["first_soft_mode"] = tally.first_soft;
  r["first_plastic_method_only_instability"] = tally.first_plastic_method;
  r["first_plastic_soft_mode"] = tally.first_plastic_soft;
  r["soft_mode_point_frames"] = tally.soft_total;
  r["min_softness"] = options.min_softness;
  r["history"] = out.j2 ? "each point's own J2 state (F, C^p^-1, eps_p of the frame), consistent "
                          "tangent of the solver's return, history frozen"
                        : "none: the scene's material at each point's F";
  r["clusters"] = {{"tolerance_on_F", options.tolerance},
                   {"max_deviation_from_centre", 0.5 * options.tolerance},
                   {"distinct_states", auditor.clusters()},
                   {"analysed", auditor.analysed()},
                   {"from_cache", auditor.from_cache()},
                   {"point_frames", long(tally.n_points * frames)}};
  r["analysis"] = {{"k_samples_per_half_axis", options.stability.k_samples},
                   {"refine", options.stability.refine},
                   {"threads", options.threads},
                   {"local_state", "infinite lattice of the run's arrangement at each point's F"}};
  r["legend"] = {{"verdict", "0 stable, 1 neutral, 2 unstable, 3 degenerate"},
                 {"method_only", "1: discretisation unstable where the material is stable"},
                 {"soft_mode", "min Re(mu)/(mu0 V0 |k|^2) below min_softness times the "
                               "material's min Q/mu0, method stable or neutral, material stable"}};
  return r;
}

} // namespace

RunAudit audit_run(const std::string& folder, const SceneKinds& kinds,
                   const AuditOptions& options) {
  options.validate();
  const auto t_start = Clock::now();
  const RunRecord run = read_run_record(folder);
  check_scene_unchanged(run, kinds);
  RunAudit out;
  out.dim = run.dim;
  const Scene recorded = scene_from_values(run.values, run.summary_path);
  out.spec = read_discretisation(recorded, out.dim);
  out.material = read_material(recorded);
  const FrameSeries frames = list_frames(folder);
  const std::size_t n_frames = frames.frames().size();
  out.j2 = read_frame(frames, 0).j2; // a J2 run's frames carry its constants and histories

  auto auditor = detail::make_auditor(out.dim, out.spec, out.material, options, out.j2);
  AuditTimes times;
  auto t0 = Clock::now();
  if (options.cache) auditor->load_cache(folder + "/audit_cache.bin");
  times.cache = seconds_since(t0);
  PartialFolder tmp(folder); // removed with what it holds unless committed
  AuditTally tally;
  tally.dim = out.dim, tally.dt = run.dt, tally.min_softness = options.min_softness;
  const std::size_t chunk = 16;
  for (std::size_t c0 = 0; c0 < n_frames; c0 += chunk) {
    const std::size_t nc = std::min(chunk, n_frames - c0);
    audit_chunk(frames, c0, nc, *auditor, options, tmp, tally, times, out);
    if (options.progress) options.progress(double(c0 + nc) / double(n_frames));
  }
  t0 = Clock::now();
  write_pvd(tmp.path("audit.pvd"), tally.series);
  write_file_atomically(tmp.path("audit_states.csv"), states_csv(out.samples, out.dim, run.dt));
  out.report = audit_report(run, out, tally, *auditor, options, n_frames);
  times.write += seconds_since(t0);
  t0 = Clock::now();
  if (options.cache) auditor->save_cache(tmp.path("audit_cache.bin")); // moved in below
  out.j2_points = auditor->j2_points();
  times.cache += seconds_since(t0);
  const nlohmann::json& s = run.summary;
  const double run_wall =
      s.contains("timing") ? s["timing"].value("wall_s_this_session", 0.0) : 0.0;
  out.report["timing"] = {
      {"read_s", times.read},   {"analysis_s", auditor->seconds()},  {"write_s", times.write},
      {"cache_s", times.cache}, {"total_s", seconds_since(t_start)}, {"run_wall_s", run_wall}};
  write_file_atomically(tmp.path("audit.json"), out.report.dump(2) + "\n");
  tmp.commit();
  return out;
}

} // namespace mfstab

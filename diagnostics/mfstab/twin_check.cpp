#include "mfstab/twin_check.hpp"

#include "mfstab/audit.hpp"

#include <algorithm>
#include <thread>

#include "mfstab/io/atomic_file.hpp"

#include <cmath>

namespace mfstab {

template <int dim>
nlohmann::json to_json(const PatchPrediction<dim>& p) {
  const StateResult<dim>& zone = p.zone;
  nlohmann::json j = {
      {"zone_verdict", to_string(zone.verdict)},
      {"zone_growth_rate_per_s", zone.growth_rate},
      {"zone_critical_k_rad_m",
       std::vector<double>(zone.k_critical.data(), zone.k_critical.data() + dim)},
      {"zone_max_omega_rad_s", zone.max_omega},
      {"patch_fastest_growth_rate_per_s", p.fastest_patch},
      {"seeded_k_rad_m", std::vector<double>(p.seeded.k.data(), p.seeded.k.data() + dim)},
      {"seeded_omega2_rad2_s2", {p.seeded.mu.real() / p.mass, p.seeded.mu.imag() / p.mass}},
      {"growth_rate_per_s", p.growth_rate},
      {"verdict", p.unstable ? "unstable" : to_string(zone.verdict)}};
  if (zone.verdict == Verdict::degenerate) j["reason"] = zone.reason;
  return j;
}

template <int dim>
PatchSeed patch_seed(const PatchPrediction<dim>& p) {
  PatchSeed s;
  s.k.assign(p.seeded.k.data(), p.seeded.k.data() + dim);
  s.g.assign(p.seeded.g.data(), p.seeded.g.data() + dim);
  s.omega_max = p.zone.max_omega;
  s.growth_rate = p.unstable ? p.growth_rate : 0.0;
  return s;
}

std::string twin_check(bool predicted_unstable, double predicted_growth,
                       const PerturbationGrowth& measured, nlohmann::json& summary) {
  bool agree;
  if (predicted_unstable) {
    const double rel = std::abs(measured.fit_slope - predicted_growth) / predicted_growth;
    summary["measured"]["relative_error_growth_rate"] = rel;
    agree = measured.grew && measured.fit_samples >= 3 && rel <= 0.05;
  } else {
    agree = !measured.grew;
  }
  return agree ? "agree" : "disagree";
}

namespace {

template <int dim>
RunResult run_patch(Scene scene, const RunOptions& options) {
  const PatchSettings<dim> s = read_patch_settings<dim>(scene);
  PatchSeedChoice choice;
  choice.noise = s.kind == "noise";
  choice.by_index = s.mode == "index";
  choice.m1 = s.m1, choice.m2 = s.m2;
  const PatchPrediction<dim> p = predict_patch<dim>(s.spec, s.material, s.F, s.cells, choice);
  RunResult r = run_scene(std::move(scene), options, patch_seed<dim>(p));
  if (!r.growth) return r; // dry run or interrupted: nothing measured yet
  r.summary["prediction"] = to_json<dim>(p);
  r.summary["twin_check"] = twin_check(p.unstable, p.growth_rate, *r.growth, r.summary);
  write_file_atomically(r.summary["output_dir"].get<std::string>() + "/summary.json",
                        r.summary.dump(2) + "\n");
  return r;
}

} // namespace

namespace {

RunResult dispatch(Scene scene, const RunOptions& options) {
  if (scene.text("scene.kind", "") == "periodic_patch") {
    const long dim = scene.integer("scene.dimension", 2, 1, 3);
    if (dim == 1) return run_patch<1>(std::move(scene), options);
    if (dim == 2) return run_patch<2>(std::move(scene), options);
  }
  return run_scene(std::move(scene), options);
}

} // namespace

RunResult run_scene_with_twin_check(Scene scene, const RunOptions& options) {
  // [audit] every = N: the in-run audit on the threads the solver leaves free
  AuditOptions audit_options;
  const long solver_threads = scene.integer("run.threads", 1, 1, 1024);
  audit_options.threads =
      int(std::max<long>(1, long(std::thread::hardware_concurrency()) - solver_threads));
  auto audit = std::make_shared<InRunAudit>(scene, audit_options, options.log);
  if (!audit->active()) return dispatch(std::move(scene), options);
  RunOptions opt = options;
  opt.frame_hook = [audit](long f, double t, const std::vector<Mat3>& F,
                           const std::vector<double>& V) { audit->frame(f, t, F, V); };
  RunResult r = dispatch(std::move(scene), opt);
  if (r.status != RunResult::Status::dry_run && r.summary.contains("output_dir")) {
    audit->finish(r.summary);
    write_file_atomically(r.summary["output_dir"].get<std::string>() + "/summary.json",
                          r.summary.dump(2) + "\n");
  }
  return r;
}

template nlohmann::json to_json<1>(const PatchPrediction<1>&);
template nlohmann::json to_json<2>(const PatchPrediction<2>&);
template PatchSeed patch_seed<1>(const PatchPrediction<1>&);
template PatchSeed patch_seed<2>(const PatchPrediction<2>&);

} // namespace mfstab

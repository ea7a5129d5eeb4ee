#include "mfstab/in_run_audit.hpp"

#include "mfstab/audit_keys.hpp"
#include "mfstab/scene_settings.hpp"
#include "mfstab/timing.hpp"

#include <algorithm>
#include <thread>

namespace mfstab {

InRunAudit::InRunAudit(Scene& scene, const SceneKinds& kinds, const AuditOptions& options,
                       std::function<void(const std::string&)> log)
    : log_(std::move(log)) {
  const AuditKeys keys = read_audit_keys(scene);
  every_ = keys.every;
  if (every_ == 0) return;
  options.validate();
  const int dim = int(kinds.dimension(scene, kinds.find(scene.text("scene.kind", ""))));
  dim_ = dim;
  auditor_ =
      detail::make_auditor(dim, read_discretisation(scene, dim), read_material(scene), options);
}

void InRunAudit::frame(long frame, double t, const std::vector<Mat3>& F,
                       const std::vector<double>& volume) {
  if (every_ == 0 || frame % every_ != 0) return;
  const auto t0 = Clock::now();
  const detail::FrameAudit fa = detail::audit_frame(*auditor_, F, {}, volume, frame, t, 0.0);
  seconds_ += seconds_since(t0);
  nlohmann::json row = detail::stats_json(fa.stats, fa.total_volume, frame, t, long(F.size()), 0.0);
  row.erase("max_e_foldings_per_step");
  frames_.push_back(row);
  if (fa.stats.method_only_unstable > 0) ++method_only_frames_;
  if (first_.is_null() && fa.stats.method_only_unstable > 0) {
    for (std::size_t p = 0; p < F.size(); ++p) {
      const AuditedState& s = auditor_->state(fa.cluster[p]);
      if (!s.method_only_unstable()) continue;
      AuditSample here;
      here.time = t;
      here.frame = frame;
      here.F = auditor_->centre(fa.cluster[p]);
      here.state = s;
      first_ = detail::where_json(here, long(p), Eigen::Vector3d::Zero(), dim_, 0.0);
      first_.erase("position_m");
      first_.erase("e_foldings_per_step");
      if (log_)
        log_("audit: first method-only instability at frame " + std::to_string(frame) +
             ", t = " + num(t) + " s, quadrature point " + std::to_string(p) + ": growth " +
             num(s.growth_rate) + " 1/s while the material is " + to_string(s.material) + " (" +
             std::to_string(fa.stats.method_only_unstable) + " of " + std::to_string(F.size()) +
             " points)");
      break;
    }
  }
}

void InRunAudit::finish(nlohmann::json& summary) const {
  if (every_ == 0) return;
  const double dt = summary.contains("time_step") ? summary["time_step"].value("dt_s", 0.0) : 0.0;
  nlohmann::json first = first_;
  if (!first.is_null()) first["e_foldings_per_step"] = first["growth_rate_1_s"].get<double>() * dt;
  summary["audit"] = {{"every_output_frame", every_},
                      {"frames_audited", frames_.size()},
                      {"frames_with_method_only_instability", method_only_frames_},
                      {"first_method_only_instability", first},
                      {"analysis_s", seconds_},
                      {"distinct_states", auditor_->clusters()},
                      {"frames", frames_}};
}

RunResult run_scene_with_audit(Scene scene, const RunOptions& options, const SceneKinds& kinds) {
  // [audit] every = N: the in-run audit on the threads the solver leaves free
  AuditOptions audit_options;
  const long solver_threads = scene.integer("run.threads", 1, 1, 1024);
  audit_options.threads =
      int(std::max<long>(1, long(std::thread::hardware_concurrency()) - solver_threads));
  auto audit = std::make_shared<InRunAudit>(scene, kinds, audit_options, options.log);
  if (!audit->active()) return run_scene(std::move(scene), options, kinds);
  RunOptions opt = options;
  opt.frame_hook = [audit](long f, double t, const std::vector<Mat3>& F,
                           const std::vector<double>& V) { audit->frame(f, t, F, V); };
  opt.complete_summary = [audit, then = options.complete_summary](nlohmann::json& summary) {
    audit->finish(summary);
    if (then) then(summary);
  };
  return run_scene(std::move(scene), opt, kinds);
}

} // namespace mfstab

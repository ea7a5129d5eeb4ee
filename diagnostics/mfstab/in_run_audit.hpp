// The in-run audit of `[audit] every = N` (N >= 1; 0: off): every N-th output frame of a run is
// audited as it is written (audit_frames.hpp), on the threads the solver leaves free, and the
// first method-only instability is logged when it appears; summary.json gains "audit" (frames
// audited, those with a method-only instability, the first one, per-frame statistics).
//
//   RunResult r = run_scene_with_audit(Scene::from_file("plate_pull.toml"), {}, all_scene_kinds());
#pragma once

#include "mfstab/audit_frames.hpp"
#include "mfstab/run.hpp"

#include <nlohmann/json.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace mfstab {

/// The frame hook of RunOptions for the in-run audit; `finish` adds "audit" to the summary. Reads
/// the [audit] keys from `scene` (its dimension by its kind in `kinds`).
class InRunAudit {
public:
  InRunAudit(Scene& scene, const SceneKinds& kinds, const AuditOptions& options,
             std::function<void(const std::string&)> log);
  bool active() const { return every_ > 0; }
  void frame(long frame, double t, const std::vector<Mat3>& F, const std::vector<double>& volume);
  void finish(nlohmann::json& summary) const;

private:
  long every_ = 0;
  int dim_ = 2;
  std::function<void(const std::string&)> log_;
  std::shared_ptr<detail::AnyAuditor> auditor_;
  nlohmann::json first_, frames_ = nlohmann::json::array();
  double seconds_ = 0.0;
  long method_only_frames_ = 0;
};

/// run_scene with the in-run audit when the scene asks for it ([audit] every > 0).
RunResult run_scene_with_audit(Scene scene, const RunOptions& options, const SceneKinds& kinds);

} // namespace mfstab

// What a front end asks of a run (RunOptions) and what it gets back (RunResult, with the scene
// kind's typed SceneResult). summary.json is written once per run, by run_scene, from the typed
// result: the set-up, the kind's results, what complete_summary adds and the provenance.
#pragma once

#include "mfstab/types.hpp"

#include <nlohmann/json.hpp>

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace mfstab {

struct RunOptions {
  std::string output_dir; // overrides run.output when not empty
  bool dry_run = false;   // parse and set up, print, do not integrate
  bool resume = true;     // continue from output_dir/checkpoint.bin if present
  bool overwrite = false; // replace the files of another run in output_dir (else refused)
  const std::atomic<bool>* stop = nullptr; // set asynchronously to request a checkpoint and stop
  std::function<void(double)> progress;    // fraction of the run done
  std::function<void(const std::string&)> log; // one line of information
  /// The --set overrides applied to the scene file, recorded in summary.json (scene.overrides) so
  /// that the run can be rebuilt from its file (mfstab audit).
  std::vector<std::string> overrides;
  /// Called at every output frame (frame index, time s) with the deformation gradient of every
  /// quadrature point (embedded in 3D) and its reference volume (m^dim): the in-run audit.
  std::function<void(long, double, const std::vector<Mat3>&, const std::vector<double>&)>
      frame_hook;
  /// Called with the complete summary just before summary.json is written (what the frame hook
  /// gathered, e.g. the in-run audit's "audit").
  std::function<void(nlohmann::json&)> complete_summary;
  /// Keys summary.json records beside the run's own: who ran it (program, version, git revision,
  /// command line, time), given by the front end.
  nlohmann::json provenance = nlohmann::json::object();
};

class SceneResult;

/// What run_scene returns.
struct RunResult {
  enum class Status { finished, interrupted, fault, dry_run } status = Status::finished;
  /// summary.json's contents as written (a dry run: the set-up it would run).
  nlohmann::json summary;
  std::string message;                       // fault or interruption, in words
  std::string output_dir;                    // where it wrote (none for a dry run)
  std::shared_ptr<const SceneResult> result; // the kind's typed result (none for a dry run)
};

/// The typed result of one run of a kind.
class SceneResult {
public:
  virtual ~SceneResult() = default;
  RunResult::Status status = RunResult::Status::finished;
  std::string message; // why it stopped (interrupted, fault)
  /// Adds the run's results to summary.json's contents (the set-up is there already).
  virtual void write_summary(nlohmann::json& summary) const = 0;
  /// What a front end prints of it, a few lines each ending in a newline; `dir` is the run's
  /// folder.
  virtual std::string report(const std::string& dir) const = 0;
};

} // namespace mfstab

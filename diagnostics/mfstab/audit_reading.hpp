// Reading a run back for its audit: summary.json (its dimension, scene, recorded values and time
// step), the check that the scene file (with the recorded overrides) still gives those values,
// and the output frames that carry F: particles.pvd (nodal integration, or particles that are
// quadrature points beside the stress points) and stress_points.pvd, listed with the same times.
// Every error names the file and what is wrong with it (InvalidInput).
#pragma once

#include "mfstab/j2_plasticity.hpp"
#include "mfstab/scene.hpp"
#include "mfstab/scene_kind.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace mfstab {

/// A run's summary.json and what the audit takes from it.
struct RunRecord {
  std::string folder, summary_path;
  nlohmann::json summary;
  int dim = 2;
  nlohmann::json values; // scene_values: "section.key" -> the value used
  double dt = 0.0;       // s, the run's (first) time step
};
RunRecord read_run_record(const std::string& folder);

/// The scene of the recorded "section.key" -> value strings (summary.json's scene_values).
Scene scene_from_values(const nlohmann::json& values, const std::string& where);

/// Throws InvalidInput when the scene file (with the recorded overrides) no longer gives the
/// values the run used; a scene given as text is not checked. The file is read by its kind in
/// `kinds` (a dry run).
void check_scene_unchanged(const RunRecord& run, const SceneKinds& kinds);

/// The frame series of a run: per .pvd its (time, file) list, all of the same length.
struct FrameSeries {
  std::vector<std::string> pvds;
  std::vector<std::vector<std::pair<double, std::string>>> lists;
  const std::vector<std::pair<double, std::string>>& frames() const { return lists.front(); }
};
FrameSeries list_frames(const std::string& folder);

/// The quadrature points of one frame (of every series carrying F): positions (m), F (embedded
/// in 3D) and reference volumes (m^dim; 1 each for a run that wrote none); for a J2 run (frames
/// with plastic_metric_inverse, equivalent_plastic_strain and the j2_* constants in their field
/// data, run_output.cpp) each point's committed history and the material.
struct FrameInput {
  std::vector<Eigen::Vector3d> points;
  std::vector<Mat3> F;
  std::vector<double> volume;
  std::vector<J2State> history; // empty for a run without history
  std::optional<J2Plasticity> j2;
  std::string path; // the last file read, for messages
};
FrameInput read_frame(const FrameSeries& series, std::size_t frame);

} // namespace mfstab

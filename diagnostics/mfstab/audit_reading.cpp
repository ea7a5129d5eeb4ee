#include "mfstab/audit_reading.hpp"

#include "mfstab/audit_keys.hpp"
#include "mfstab/io/vtk_reader.hpp"
#include "mfstab/run.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>

namespace mfstab {

namespace fs = std::filesystem;

RunRecord read_run_record(const std::string& folder) {
  RunRecord r;
  r.folder = folder;
  r.summary_path = folder + "/summary.json";
  if (!fs::is_directory(folder)) throw InvalidInput("run folder '" + folder + "' does not exist");
  if (!fs::exists(r.summary_path))
    throw InvalidInput("'" + folder + "' is not a run of mfstab run: it holds no summary.json");
  {
    std::ifstream in(r.summary_path);
    try {
      in >> r.summary;
    } catch (const nlohmann::json::exception& e) {
      throw InvalidInput(r.summary_path + ": not valid JSON (" + e.what() + ")");
    }
  }
  try {
    r.dim = r.summary.at("scene").at("dimension").get<int>();
    r.values = r.summary.at("scene_values");
    r.dt = r.summary.at("time_step").at("dt_s").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw InvalidInput(r.summary_path + ": not the summary of a run (" + e.what() + ")");
  }
  if (!(std::isfinite(r.dt) && r.dt > 0.0))
    throw InvalidInput(r.summary_path + ": time_step.dt_s = " + num(r.dt) + ", expected > 0");
  return r;
}

/// The scene of the recorded "section.key" -> value strings (summary.json's scene_values).
Scene scene_from_values(const nlohmann::json& values, const std::string& where) {
  Scene s = Scene::from_string("", where);
  try {
    for (auto it = values.begin(); it != values.end(); ++it)
      s.set(it.key() + "=" + it.value().get<std::string>());
  } catch (const nlohmann::json::exception& e) {
    throw InvalidInput(where + ": scene_values must map keys to strings (" + e.what() + ")");
  }
  return s;
}

void check_scene_unchanged(const RunRecord& run, const SceneKinds& kinds) {
  const nlohmann::json& scene_info = run.summary.at("scene");
  const nlohmann::json& values = run.values;
  const std::string& folder = run.folder;
  std::string file = scene_info.value("absolute_path", scene_info.value("file", std::string()));
  if (file.empty() || file[0] == '<') return; // a scene given as text: nothing to compare
  if (!fs::exists(file))
    throw InvalidInput("the scene file '" + file + "' of the run in '" + folder +
                       "' is missing: restore it (the audit checks that the run still matches it)");
  Scene scene = Scene::from_file(file);
  for (const auto& o : scene_info.value("overrides", std::vector<std::string>{}))
    scene.set(o);
  read_audit_keys(scene);
  RunOptions dry;
  dry.dry_run = true;
  const RunResult r = run_scene(std::move(scene), dry, kinds);
  const nlohmann::json& now = r.summary.at("scene_values");
  for (auto it = values.begin(); it != values.end(); ++it) {
    if (it.key() == "run.output") continue; // may be replaced by --output
    const std::string then = it.value().get<std::string>();
    const std::string current =
        now.contains(it.key()) ? now.at(it.key()).get<std::string>() : "(absent)";
    if (current != then)
      throw InvalidInput("the scene file '" + file + "' changed since the run in '" + folder +
                         "': " + it.key() + " = " + current + ", the run used " + then +
                         " (audit the run with the scene it ran, or run it again)");
  }
}

FrameSeries list_frames(const std::string& folder) {
  FrameSeries s;
  for (const char* name : {"/particles.pvd", "/stress_points.pvd"})
    if (fs::exists(folder + name)) s.pvds.push_back(folder + name);
  if (s.pvds.empty())
    throw InvalidInput("run '" + folder +
                       "' has no frames: particles.pvd and stress_points.pvd are missing (was "
                       "run.vtk false?)");
  for (const std::string& p : s.pvds)
    s.lists.push_back(read_pvd(p));
  const auto& frames = s.frames();
  if (frames.empty()) throw InvalidInput(s.pvds.front() + ": no frames listed");
  for (std::size_t i = 1; i < s.lists.size(); ++i)
    if (s.lists[i].size() != frames.size())
      throw InvalidInput(s.pvds[i] + " lists " + std::to_string(s.lists[i].size()) + " frames, " +
                         s.pvds.front() + " " + std::to_string(frames.size()));
  return s;
}

namespace {

// The J2 constants of a frame's field data (J2HistoryMaterial::constants), if it has them.
std::optional<J2Plasticity> j2_constants(const VtuFrame& frame) {
  const auto& d = frame.field_data;
  const char* names[] = {"j2_youngs_modulus_Pa", "j2_poisson_ratio", "j2_yield_stress_Pa",
                         "j2_hardening_modulus_Pa"};
  for (const char* n : names)
    if (!d.count(n)) return std::nullopt;
  J2Plasticity m{d.at(names[0]), d.at(names[1]), d.at(names[2]), d.at(names[3])};
  try {
    m.validate();
  } catch (const InvalidInput& e) {
    throw InvalidInput(frame.path + ": field data " + e.what());
  }
  return m;
}

// Each point's committed history (C^p^-1 row by row, eps_p) when the frame carries it.
void read_history(const VtuFrame& frame, FrameInput& in) {
  const std::optional<J2Plasticity> j2 = j2_constants(frame);
  if (!j2) return;
  in.j2 = j2;
  const std::vector<double>& C9 = frame.field("plastic_metric_inverse", 9);
  const std::vector<double>& eps = frame.field("equivalent_plastic_strain", 1);
  for (std::size_t p = 0; p < frame.points.size(); ++p) {
    J2State h;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        h.plastic_metric_inverse(i, j) = C9[9 * p + 3 * i + j];
    h.eps_p = eps[p];
    in.history.push_back(h);
  }
}

} // namespace

FrameInput read_frame(const FrameSeries& series, std::size_t f) {
  FrameInput in;
  for (std::size_t src = 0; src < series.lists.size(); ++src) {
    const std::string& file = series.lists[src][f].second;
    in.path = fs::path(series.pvds[src]).parent_path().string() + "/" + file;
    if (!fs::exists(in.path))
      throw InvalidInput(series.pvds[src] + " lists '" + file + "', which is missing");
    const VtuFrame frame = read_vtu(
        in.path, {"F", "reference_volume", "plastic_metric_inverse", "equivalent_plastic_strain"});
    if (!frame.fields.count("F")) continue; // particles that are not quadrature points
    read_history(frame, in);
    const std::vector<double>& F9 = frame.field("F", 9);
    const std::size_t n = frame.points.size();
    in.F.reserve(in.F.size() + n), in.points.reserve(in.points.size() + n);
    for (std::size_t p = 0; p < n; ++p) {
      Mat3 x;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          x(i, j) = F9[9 * p + 3 * i + j];
      in.F.push_back(x);
      in.points.push_back(frame.points[p]);
    }
    if (frame.fields.count("reference_volume")) {
      const auto& v = frame.field("reference_volume", 1);
      in.volume.insert(in.volume.end(), v.begin(), v.end());
    } else {
      in.volume.insert(in.volume.end(), n, 1.0); // an older run: points weigh the same
    }
  }
  if (!in.history.empty() && in.history.size() != in.F.size())
    throw InvalidInput(in.path + ": " + std::to_string(in.history.size()) + " of the frame's " +
                       std::to_string(in.F.size()) +
                       " quadrature points carry a J2 history (every series of a J2 run does)");
  return in;
}

} // namespace mfstab

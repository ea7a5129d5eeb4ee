#include "mfstab/scene_kind.hpp"

namespace mfstab {

SceneStates PreparedScene::initial_states() {
  throw InvalidInput("this scene kind offers no initial states for the preflight");
}

SceneBody2D PreparedScene::modes_body() {
  throw InvalidInput("this scene kind offers no body for the modes");
}

SceneKinds SceneKinds::operator+(const SceneKinds& more) const {
  SceneKinds all = *this;
  all.kinds_.insert(all.kinds_.end(), more.kinds_.begin(), more.kinds_.end());
  return all;
}

const SceneKind* SceneKinds::find(const std::string& name) const {
  for (const SceneKind& k : kinds_)
    if (k.name == name) return &k;
  return nullptr;
}

const SceneKind& SceneKinds::at(const std::string& name) const {
  if (const SceneKind* k = find(name)) return *k;
  throw InvalidInput("scene.kind = '" + name + "': allowed are " +
                     kind_names(*this, false, [](const SceneKind&) { return true; }));
}

namespace {

std::string dimension_list(const SceneKind& k) {
  std::string s;
  for (int d : k.dimensions)
    s += (s.empty() ? "" : ", ") + std::to_string(d);
  return s;
}

} // namespace

bool allows_dimension(const SceneKind& kind, long dim) {
  for (int d : kind.dimensions)
    if (d == dim) return true;
  return false;
}

long SceneKinds::dimension(const Scene& scene, const SceneKind* kind) const {
  const int fallback = !kind                          ? 2
                       : kind->default_dimension != 0 ? kind->default_dimension
                                                      : kind->dimensions.front();
  return scene.integer("scene.dimension", fallback, 1, 3);
}

void check_dimension(const SceneKind& kind, long dim) {
  if (!allows_dimension(kind, dim))
    throw InvalidInput("scene.dimension = " + std::to_string(dim) + " for " + kind.name +
                       ": allowed " + dimension_list(kind) + kind.dimension_note);
}

bool SceneKinds::is_run_file(const std::string& name) const {
  auto frame = [&](const std::string& stem) {
    return name.rfind(stem + "_", 0) == 0 && name.size() > 4 &&
           name.compare(name.size() - 4, 4, ".vtu") == 0;
  };
  // the files of the run loop and of every run: summary, series, checkpoint, VTK frames
  if (name == "summary.json" || name == "time_series.csv" || name == "checkpoint.bin" ||
      name == "particles.pvd" || name == "stress_points.pvd" || frame("particles") ||
      frame("stress_points"))
    return true;
  for (const SceneKind& k : kinds_)
    for (const std::string& f : k.files) {
      const bool prefix = !f.empty() && f.back() == '*';
      if (prefix ? name.rfind(f.substr(0, f.size() - 1), 0) == 0 : name == f) return true;
    }
  return false;
}

std::string kind_names(const SceneKinds& kinds, bool with_dimensions,
                       const std::function<bool(const SceneKind&)>& keep) {
  std::string s;
  for (const SceneKind& k : kinds.list()) {
    if (!keep(k)) continue;
    s += (s.empty() ? "" : ", ") + k.name;
    if (with_dimensions) s += " (" + dimension_list(k) + ")";
  }
  return s;
}

} // namespace mfstab

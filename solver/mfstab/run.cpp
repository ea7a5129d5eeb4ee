#include "mfstab/run.hpp"

#include "mfstab/io/atomic_file.hpp"

#include <filesystem>

namespace mfstab {

namespace {

// A folder holding another run (no checkpoint to resume) is refused unless opt.overwrite, which
// removes that run's files first, so that no stale frame or summary sits beside the new run.
void prepare_output_dir(const std::string& dir, const RunOptions& opt, const SceneKinds& kinds) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  if (!opt.overwrite && opt.resume && fs::exists(dir + "/checkpoint.bin"))
    return; // resumed (a checkpoint of another scene is refused by the run loop)
  std::vector<fs::path> old;
  for (const fs::directory_entry& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && kinds.is_run_file(e.path().filename().string()))
      old.push_back(e.path());
  if (old.empty()) return;
  if (!opt.overwrite)
    throw InvalidInput("output folder '" + dir + "' holds another run (" +
                       old.front().filename().string() + " and " + std::to_string(old.size() - 1) +
                       " more files" +
                       (fs::exists(dir + "/checkpoint.bin") ? ", a checkpoint not resumed"
                                                            : ", no checkpoint to resume") +
                       "): pass --overwrite to replace it, or choose another --output");
  for (const fs::path& p : old)
    fs::remove(p);
}

// summary.json, written once: the set-up, the kind's results, what the front end's hook adds
// (the in-run audit) and who ran it.
RunResult summarise(const std::string& dir, nlohmann::json summary,
                    std::shared_ptr<const SceneResult> result, const RunOptions& opt) {
  result->write_summary(summary);
  if (opt.complete_summary) opt.complete_summary(summary);
  for (auto it = opt.provenance.begin(); it != opt.provenance.end(); ++it)
    summary[it.key()] = it.value();
  write_file_atomically(dir + "/summary.json", summary.dump(2) + "\n");
  RunResult r;
  r.status = result->status;
  r.message = result->message;
  r.summary = std::move(summary);
  r.output_dir = dir;
  r.result = std::move(result);
  return r;
}

} // namespace

RunResult run_scene(Scene scene, const RunOptions& opt, const SceneKinds& kinds) {
  const std::string name = scene.text("scene.kind", "");
  const SceneKind* kind = kinds.find(name);
  const long dim = kinds.dimension(scene, kind);
  std::string stem = std::filesystem::path(scene.name()).stem().string();
  if (stem.empty() || stem[0] == '<') stem = name;
  const RunSettings rs = read_run(scene, "out/" + stem);
  nlohmann::json info;
  info["scene"] = {
      {"file", scene.name()}, {"kind", name}, {"dimension", dim}, {"overrides", opt.overrides}};
  if (std::filesystem::exists(scene.name()))
    info["scene"]["absolute_path"] = std::filesystem::absolute(scene.name()).string();
  if (!kind) kinds.at(name); // throws, naming the kinds
  check_dimension(*kind, dim);
  const std::unique_ptr<PreparedScene> prepared = kind->read(scene, int(dim), rs);
  scene.reject_unused();
  info["scene_values"] = scene.used();
  if (opt.dry_run) {
    prepared->describe(info);
    RunResult r;
    r.status = RunResult::Status::dry_run;
    r.summary = std::move(info);
    return r;
  }
  RunTarget target;
  target.dir = opt.output_dir.empty() ? prepared->output_dir() : opt.output_dir;
  for (const auto& [k, v] : scene.used())
    target.fingerprint += k + "=" + v + ";";
  target.prepare = [&] { prepare_output_dir(target.dir, opt, kinds); };
  info["output_dir"] = target.dir;
  std::shared_ptr<const SceneResult> result = prepared->run(target, opt, info);
  return summarise(target.dir, std::move(info), std::move(result), opt);
}

namespace {

// The kind of a scene (nullptr when unknown or when it does not offer what `offers` asks) and its
// dimension.
template <class Offers>
std::pair<const SceneKind*, long> kind_offering(const Scene& scene, const SceneKinds& kinds,
                                                Offers offers) {
  const SceneKind* kind = kinds.find(scene.text("scene.kind", ""));
  const long dim = kinds.dimension(scene, kind);
  if (kind && !offers(*kind, dim)) kind = nullptr;
  return {kind, dim};
}

} // namespace

SceneStates scene_initial_states(Scene scene, const SceneKinds& kinds) {
  const auto [kind, dim] = kind_offering(scene, kinds, [](const SceneKind& k, long d) {
    return k.preflight && allows_dimension(k, d);
  });
  const RunSettings rs = read_run(scene, "out");
  if (!kind)
    throw InvalidInput("scene.kind = '" + scene.text("scene.kind", "") +
                       "' with scene.dimension = " + std::to_string(dim) + ": allowed are " +
                       kind_names(kinds, true, [](const SceneKind& k) { return k.preflight; }));
  const std::unique_ptr<PreparedScene> prepared = kind->read(scene, int(dim), rs);
  scene.reject_unused();
  return prepared->initial_states();
}

SceneBody2D scene_modes_body(Scene scene, const SceneKinds& kinds) {
  const auto [kind, dim] =
      kind_offering(scene, kinds, [](const SceneKind& k, long d) { return k.modes && d == 2; });
  if (!kind) {
    std::string names = kind_names(kinds, false, [](const SceneKind& k) { return k.modes; });
    const auto last = names.rfind(", ");
    if (last != std::string::npos) names.replace(last, 2, " or ");
    throw InvalidInput("scene " + scene.name() + " (kind '" + scene.text("scene.kind", "") +
                       "', dimension " + std::to_string(dim) + "): modes take 2D " + names +
                       " scenes");
  }
  const RunSettings rs = read_run(scene, "out"); // its keys belong to the scene
  const std::unique_ptr<PreparedScene> prepared = kind->read(scene, 2, rs);
  scene.reject_unused();
  return prepared->modes_body();
}

} // namespace mfstab

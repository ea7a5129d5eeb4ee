#include "mfstab/run.hpp"

#include "mfstab/bar_scene.hpp"
#include "mfstab/chain_scene.hpp"
#include "mfstab/nanoplate_scene.hpp"
#include "mfstab/plate_scene.hpp"
#include "mfstab/taylor_bar_scene.hpp"

#include <filesystem>

namespace mfstab {

namespace {

// The files a run writes into its folder.
bool is_run_file(const std::string& name) {
  auto frame = [&](const std::string& stem) {
    return name.rfind(stem + "_", 0) == 0 && name.size() > 4 &&
           name.compare(name.size() - 4, 4, ".vtu") == 0;
  };
  return name == "summary.json" || name == "energy.csv" || name == "time_series.csv" ||
         name == "snapshots.csv" || name == "checkpoint.bin" || name == "particles.pvd" ||
         name == "stress_points.pvd" || frame("particles") || frame("stress_points") ||
         (name.rfind("mid_section_", 0) == 0); // taylor_bar
}

// A folder holding another run (no checkpoint to resume) is refused unless opt.overwrite, which
// removes that run's files first, so that no stale frame or summary sits beside the new run.
void prepare_output_dir(const std::string& dir, const RunOptions& opt) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  if (!opt.overwrite && opt.resume && fs::exists(dir + "/checkpoint.bin"))
    return; // resumed (a checkpoint of another scene is refused by the run loop)
  std::vector<fs::path> old;
  for (const fs::directory_entry& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && is_run_file(e.path().filename().string())) old.push_back(e.path());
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

RunResult dry_run_result(nlohmann::json info) {
  RunResult r;
  r.status = RunResult::Status::dry_run;
  r.summary = std::move(info);
  return r;
}

// A scene kind that does not go through the run loop (chain, nanoplate): a dry run's answer, or
// its output folder prepared and body(dir, info) run; the summary is info with what body adds.
template <class Body>
RunResult run_outside_loop(const RunOptions& opt, const std::string& default_output,
                           nlohmann::json info, Body body) {
  if (opt.dry_run) return dry_run_result(std::move(info));
  const std::string dir = opt.output_dir.empty() ? default_output : opt.output_dir;
  prepare_output_dir(dir, opt);
  body(dir, info);
  info["output_dir"] = dir;
  RunResult r;
  r.summary = std::move(info);
  return r;
}

// The scene's values as the checkpoint fingerprint, a dry run's answer, or the run.
template <int dim>
RunResult finish(SceneSetup<dim> setup, const Scene& scene, const RunSettings& rs,
                 const RunOptions& opt, nlohmann::json info) {
  scene.reject_unused();
  std::string fingerprint;
  for (const auto& [k, v] : scene.used())
    fingerprint += k + "=" + v + ";";
  info["scene_values"] = scene.used();
  info["time_step"]["end_time_s"] = setup.end_time;
  if (opt.dry_run) return dry_run_result(info);
  setup.system->set_threads(int(rs.threads)); // the force assembly of every step
  info["threads"] = setup.system->threads();
  const std::string dir = opt.output_dir.empty() ? rs.output : opt.output_dir;
  prepare_output_dir(dir, opt);
  info["output_dir"] = dir;
  return RunLoop<dim>(setup, rs, dir, fingerprint, opt).run(info);
}

} // namespace

SceneSystem2D scene_system_2d(Scene scene) {
  const std::string kind = scene.text("scene.kind", "");
  const long dim = scene.integer("scene.dimension", 2, 1, 3);
  if (dim != 2 || (kind != "periodic_patch" && kind != "plate"))
    throw InvalidInput("scene " + scene.name() + " (kind '" + kind + "', dimension " +
                       std::to_string(dim) + "): modes take 2D periodic_patch or plate scenes");
  read_run(scene, "out"); // its keys belong to the scene
  SceneSystem2D out;
  if (kind == "plate")
    out.system = std::move(build_plate<2>(read_plate_settings(scene, 2)).system);
  else
    out.system = build_patch_system<2>(read_patch_settings<2>(scene));
  scene.reject_unused();
  out.density = scene.number("material.density", 1000.0);
  out.x = out.system->homogeneous_positions(); // the unperturbed state
  return out;
}

namespace {

template <int dim>
void collect_states(ParticleSystem<dim>& sys, SceneStates& out) {
  const Eigen::VectorXd x = sys.homogeneous_positions();
  Eigen::VectorXd a(x.size());
  sys.acceleration(0.0, x, a); // fills the quadrature points' F
  const auto& qps = sys.force().model().quadrature;
  for (std::size_t q = 0; q < qps.size(); ++q) {
    out.F.push_back(embed_in_3d<dim, double>(sys.quadrature_F()[q]));
    out.volume.push_back(qps[q].volume);
  }
}

} // namespace

SceneStates scene_initial_states(Scene scene) {
  const std::string kind = scene.text("scene.kind", "");
  const long dim = scene.integer("scene.dimension", kind == "bar" ? 1 : 2, 1, 3);
  const RunSettings rs = read_run(scene, "out");
  SceneStates out;
  out.dim = int(dim);
  nlohmann::json info;
  if (kind == "periodic_patch" && dim == 1) {
    collect_states<1>(*build_patch_system<1>(read_patch_settings<1>(scene)), out);
  } else if (kind == "periodic_patch" && dim == 2) {
    collect_states<2>(*build_patch_system<2>(read_patch_settings<2>(scene)), out);
  } else if (kind == "bar" && dim == 1) {
    collect_states<1>(*setup_bar(scene, rs, info).system, out);
  } else if (kind == "plate" && dim == 2) {
    collect_states<2>(*build_plate<2>(read_plate_settings(scene, 2)).system, out);
  } else if (kind == "plate" && dim == 3) {
    collect_states<3>(*build_plate<3>(read_plate_settings(scene, 3)).system, out);
  } else {
    throw InvalidInput("scene.kind = '" + kind + "' with scene.dimension = " + std::to_string(dim) +
                       ": allowed are periodic_patch (1, 2), bar (1), plate (2, 3)");
  }
  out.spec = read_discretisation(scene, int(dim));
  out.material = read_material(scene);
  scene.reject_unused();
  return out;
}

RunResult run_scene(Scene scene, const RunOptions& opt, const PatchSeed& seed) {
  const std::string kind = scene.text("scene.kind", "");
  const long dim = scene.integer("scene.dimension",
                                 kind == "bar"          ? 1
                                 : kind == "taylor_bar" ? 3
                                                        : 2,
                                 1, 3);
  std::string stem = std::filesystem::path(scene.name()).stem().string();
  if (stem.empty() || stem[0] == '<') stem = kind;
  const RunSettings rs = read_run(scene, "out/" + stem);
  nlohmann::json info;
  info["scene"] = {
      {"file", scene.name()}, {"kind", kind}, {"dimension", dim}, {"overrides", opt.overrides}};
  if (std::filesystem::exists(scene.name()))
    info["scene"]["absolute_path"] = std::filesystem::absolute(scene.name()).string();
  // (each setup fills `info` before finish() takes it)
  if (kind == "periodic_patch") {
    if (dim == 1) {
      SceneSetup<1> st = setup_patch<1>(read_patch_settings<1>(scene), rs, seed, info);
      return finish<1>(std::move(st), scene, rs, opt, info);
    }
    if (dim == 2) {
      SceneSetup<2> st = setup_patch<2>(read_patch_settings<2>(scene), rs, seed, info);
      return finish<2>(std::move(st), scene, rs, opt, info);
    }
    throw InvalidInput("scene.dimension = " + std::to_string(dim) +
                       " for periodic_patch: allowed 1, 2");
  }
  if (kind == "bar") {
    if (dim != 1)
      throw InvalidInput("scene.dimension = " + std::to_string(dim) + " for bar: allowed 1");
    SceneSetup<1> st = setup_bar(scene, rs, info);
    return finish<1>(std::move(st), scene, rs, opt, info);
  }
  if (kind == "plate") {
    if (dim == 2) {
      SceneSetup<2> st = setup_plate<2>(read_plate_settings(scene, 2), rs, info);
      return finish<2>(std::move(st), scene, rs, opt, info);
    }
    if (dim == 3) {
      SceneSetup<3> st = setup_plate<3>(read_plate_settings(scene, 3), rs, info);
      return finish<3>(std::move(st), scene, rs, opt, info);
    }
    throw InvalidInput("scene.dimension = " + std::to_string(dim) +
                       " for plate: allowed 2, 3 (a block)");
  }
  if (kind == "chain") { // the molecular chain of example 4.2 (chain_scene.hpp), no checkpoints
    if (dim != 1)
      throw InvalidInput("scene.dimension = " + std::to_string(dim) + " for chain: allowed 1");
    const ChainSettings cs = read_chain_settings(scene);
    const ChainRunSettings cr = read_chain_run(scene);
    scene.reject_unused();
    info["scene_values"] = scene.used();
    ChainModel model(cs);
    info["chain"] = {{"model", to_string(cs.kind)},
                     {"unknowns", model.num_unknowns()},
                     {"constraints", model.num_constraints()},
                     {"overlap_start_sigma", model.overlap_start()},
                     {"molecular_end_sigma", model.molecular_end()},
                     {"wave_speed_sigma_per_tau", model.wave_speed()}};
    return run_outside_loop(opt, rs.output, info, [&](const std::string& dir, nlohmann::json& i) {
      const ChainRunRecord rec = run_chain(model, cr);
      write_chain_outputs(rec, dir, i);
      i["result"] = rec.summary();
    });
  }
  if (kind == "nanoplate") { // quasi-static, Newton on the exact tangent (nanoplate_scene.hpp)
    if (dim != 2)
      throw InvalidInput("scene.dimension = " + std::to_string(dim) + " for nanoplate: allowed 2");
    const NanoplateSettings ns = read_nanoplate_settings(scene);
    scene.reject_unused();
    info["scene_values"] = scene.used();
    return run_outside_loop(opt, ns.output, info, [&](const std::string& dir, nlohmann::json& i) {
      i["result"] = run_nanoplate_scene(ns, dir);
    });
  }
  if (kind == "taylor_bar") {
    if (dim != 3)
      throw InvalidInput("scene.dimension = " + std::to_string(dim) + " for taylor_bar: allowed 3");
    SceneSetup<3> st = setup_taylor_bar(scene, rs, info);
    return finish<3>(std::move(st), scene, rs, opt, info);
  }
  throw InvalidInput("scene.kind = '" + kind +
                     "': allowed are periodic_patch, bar, plate, chain, taylor_bar, nanoplate");
}

} // namespace mfstab

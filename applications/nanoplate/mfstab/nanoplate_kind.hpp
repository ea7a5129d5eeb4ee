// The nanoplate as a scene kind (scene_kind.hpp): `mfstab run solver/scenes/nanoplate.toml` loads
// the meshfree plate quasi-statically along its load path (nanoplate_scene.hpp), writes
// energy.csv (per step: top displacement, strain, strain energy, Newton's iterations and final
// residual) and returns a NanoplateSceneResult; `mfstab modes --scene` takes the plate in
// equilibrium at the end of its load path, its bottom and top rows held.
#pragma once

#include "mfstab/nanoplate_scene.hpp"
#include "mfstab/scene_kind.hpp"

namespace mfstab {

/// What a nanoplate run measured (summary.json's "result").
struct NanoplateSceneResult : SceneResult {
  int particles = 0, stress_points = 0;
  double width = 0.0, height = 0.0, crack_length = 0.0; // sigma
  CrackRule crack_rule = CrackRule::visibility;
  double diffraction_exponent = 1.0;
  double seconds = 0.0;                                    // building and every Newton solve
  double unloaded_energy = 0.0, final_strain_energy = 0.0; // epsilon
  bool newton_converged_every_step = true;
  std::string output_dir;
  void write_summary(nlohmann::json& summary) const override;
  std::string report(const std::string& dir) const override;
};

/// Runs the plate of `p` along load_path(p): writes output_dir/energy.csv.
NanoplateSceneResult run_nanoplate_scene(const NanoplateSettings& p, const std::string& output_dir);

/// The kind nanoplate (dimension 2; modes offered).
SceneKind nanoplate_kind();

} // namespace mfstab

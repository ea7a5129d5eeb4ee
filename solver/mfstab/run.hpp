// Running a scene: build the particle system, integrate with the leapfrog scheme, observe, write
// outputs (CSV time series, VTK XML), checkpoint, and summarise in summary.json.
//
// Scene kinds (solver/scenes/), one builder each:
//   periodic_patch  a few cells of a periodic lattice under the homogeneous stretch
//                   (lambda1, lambda2) with a seeded Bloch mode or noise (patch_scene.hpp); the
//                   dynamic twin of `mfstab point`: twin/ hands in the dispersion prediction as a
//                   PatchSeed and compares the measured growth rate with it.
//   bar             a 1D bar carrying a velocity pulse; measured wave speed against the continuum
//                   (bar_scene.hpp).
//   plate           a 2D plate with symmetry planes on its left and bottom edges, pulled
//                   (prescribed velocity) or loaded (traction) on its right edge; in 3D a block
//                   (plate_scene.hpp).
// A run stopped by a request (SIGINT/SIGTERM in the program) writes a checkpoint and returns
// `interrupted`; the same scene run again resumes from it and reaches bit-identical results
// (run_loop.hpp).
//
//   Scene scene = Scene::from_file("solver/scenes/bar_wave.toml");
//   const RunResult r = run_scene(std::move(scene), RunOptions{});
//   double c = r.summary["measured_wave_speed_m_per_s"];
#pragma once

#include "mfstab/particle_system.hpp"
#include "mfstab/patch_scene.hpp"
#include "mfstab/run_loop.hpp"
#include "mfstab/scene.hpp"

#include <memory>

namespace mfstab {

/// Runs the scene. Throws InvalidInput for bad scene values (before any output is written).
/// `seed` is used by periodic_patch scenes only.
RunResult run_scene(Scene scene, const RunOptions& options, const PatchSeed& seed = {});

/// The particle system a 2D scene (periodic_patch or plate) sets up, at its unperturbed initial
/// state, without running it (no time step, no prediction): for `mfstab modes --scene`. Its
/// prescribed unknowns are the fixed ones.
struct SceneSystem2D {
  std::unique_ptr<ParticleSystem<2>> system;
  Eigen::VectorXd x; // positions of the state analysed (m)
  double density = 0.0;
};
SceneSystem2D scene_system_2d(Scene scene);

/// A scene's discretisation, material and the deformation gradient (embedded in 3D) and reference
/// volume (m^dim) of every quadrature point at its initial state, without running it: what the
/// preflight audit analyses. Every scene key must be known (InvalidInput otherwise).
struct SceneStates {
  int dim = 2;
  DiscretisationSpec spec;
  Material material;
  std::vector<Mat3> F;
  std::vector<double> volume;
};
SceneStates scene_initial_states(Scene scene);

} // namespace mfstab

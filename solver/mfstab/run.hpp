// Running a scene: its kind looked up in a list of scene kinds (scene_kind.hpp), its settings read
// completely and its unknown keys refused, then built, integrated (or solved) and observed into
// its output folder, and summarised once, in summary.json, from the kind's typed result.
//
// The solver's kinds (solver_scene_kinds.hpp):
//   periodic_patch  a few cells of a periodic lattice under the homogeneous stretch
//                   (lambda1, lambda2) with a seeded Bloch mode or noise (patch_scene.hpp); the
//                   dynamic twin of `mfstab point`: diagnostics/ hands in the dispersion
//                   prediction as a PatchSeed and compares the measured growth rate with it.
//   bar             a 1D bar carrying a velocity pulse; measured wave speed against the continuum
//                   (bar_scene.hpp).
//   plate           a 2D plate with symmetry planes on its left and bottom edges, pulled
//                   (prescribed velocity) or loaded (traction) on its right edge; in 3D a block
//                   (plate_scene.hpp).
// The applications' (taylor_bar, nanoplate, chain) register above the solver (applications/).
// A run stopped by a request (SIGINT/SIGTERM in the program) writes a checkpoint and returns
// `interrupted`; the same scene run again resumes from it and reaches bit-identical results
// (run_loop.hpp).
//
//   Scene scene = Scene::from_file("solver/scenes/bar_wave.toml");
//   const RunResult r = run_scene(std::move(scene), RunOptions{}, solver_scene_kinds());
//   double c = r.summary["measured_wave_speed_m_per_s"];
#pragma once

#include "mfstab/scene_kind.hpp"

namespace mfstab {

/// Runs the scene as its kind in `kinds` does and writes summary.json. Throws InvalidInput for
/// bad scene values (before any output is written).
RunResult run_scene(Scene scene, const RunOptions& options, const SceneKinds& kinds);

/// The initial states of a scene's quadrature points, without running it: what the preflight
/// audit analyses. Every scene key must be known (InvalidInput otherwise).
SceneStates scene_initial_states(Scene scene, const SceneKinds& kinds);

/// A 2D scene's body for `mfstab modes --scene`: its unperturbed initial state (a dynamic scene)
/// or its loaded state (the nanoplate), its held unknowns. Every scene key must be known.
SceneBody2D scene_modes_body(Scene scene, const SceneKinds& kinds);

} // namespace mfstab

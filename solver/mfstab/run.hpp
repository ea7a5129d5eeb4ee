// Running a scene: build the particle system, integrate with the leapfrog scheme, observe, write
// outputs (CSV time series, VTK XML), checkpoint, and summarise in summary.json.
//
// Scene kinds (solver/scenes/):
//   periodic_patch  a few cells of a periodic lattice under the homogeneous stretch (lambda1,
//   lambda2)
//                   with a seeded Bloch mode or noise; the dynamic twin of `mfstab point`: the
//                   summary compares the measured growth rate with the dispersion prediction.
//   bar             a 1D bar carrying a velocity pulse; measured wave speed against the continuum.
//   plate           a 2D plate with symmetry planes on its left and bottom edges, pulled
//   (prescribed
//                   velocity) or loaded (traction) on its right edge.
// A run stopped by a request (SIGINT/SIGTERM in the program) writes a checkpoint and returns
// `interrupted`; the same scene run again resumes from it and reaches bit-identical results.
#pragma once

#include "mfstab/particle_system.hpp"
#include "mfstab/scene.hpp"

#include <nlohmann/json.hpp>

#include <atomic>
#include <functional>
#include <memory>
#include <string>

namespace mfstab {

struct RunOptions {
  std::string output_dir;                  // overrides run.output when not empty
  bool dry_run = false;                    // parse and set up, print, do not integrate
  bool resume = true;                      // continue from output_dir/checkpoint.bin if present
  const std::atomic<bool>* stop = nullptr; // set asynchronously to request a checkpoint and stop
  std::function<void(double)> progress;    // fraction of the run done
  std::function<void(const std::string&)> log; // one line of information
};

struct RunResult {
  enum class Status { finished, interrupted, fault, dry_run } status = Status::finished;
  nlohmann::json summary;
  std::string message; // fault description
};

/// Runs the scene. Throws InvalidInput for bad scene values (before any output is written).
RunResult run_scene(Scene scene, const RunOptions& options);

/// The particle system a 2D scene (periodic_patch or plate) sets up, at its unperturbed initial
/// state, without running it: for `mfstab modes --scene`. Its prescribed unknowns are the fixed
/// ones.
struct SceneSystem2D {
  std::unique_ptr<ParticleSystem<2>> system;
  Eigen::VectorXd x; // positions of the state analysed (m)
  double density = 0.0;
};
SceneSystem2D scene_system_2d(Scene scene);

} // namespace mfstab

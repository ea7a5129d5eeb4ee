// The sections every scene shares: [discretisation] and [material] (the same keys as `mfstab map`)
// and [run] (duration, time step, output and checkpoint intervals). Each reader validates what it
// reads and throws InvalidInput naming the key, the value and the allowed range.
#pragma once

#include "mfstab/discretisation.hpp"
#include "mfstab/scene.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace mfstab {

/// [discretisation] and material.density: dim from scene.dimension.
DiscretisationSpec read_discretisation(const Scene& s, int dim);

/// The discretisation as recorded in JSON outputs (summary, audit, point and map sidecars): kernel,
/// integration, arrangement, weight, support ratio, gradient, Eulerian support, spacing (m) and
/// density (kg/m^3).
nlohmann::json discretisation_json(const DiscretisationSpec& s);

/// [material]: name, mu and lame_lambda (MPa).
Material read_material(const Scene& s);

/// [run]: how long, with which time step, what to write and how often.
struct RunSettings {
  double end_time = 0.0, periods = 100.0, dt = 0.0, dt_safety = 0.5;
  bool force_dt = false, vtk = true;
  /// run.vtk_format: "binary" (inline base64, exact, the default: several times faster to write
  /// and to read back) or "ascii" (12 significant digits, readable as text).
  bool vtk_binary = true;
  /// dt_n = dt * min(1, smallest principal stretch of F over the quadrature points): the critical
  /// step of a total-Lagrangian model shrinks with the current spacing (large compression).
  bool adaptive_dt = false;
  long output_every = 50, checkpoint_every = 5000, max_steps = 5000000, threads = 1;
  std::string output;
};

RunSettings read_run(const Scene& s, const std::string& default_output);

/// A lower estimate of the memory a particle of a scene takes (positions, velocities, masses,
/// neighbour lists, stress points, workspaces), in bytes: what the model-size budget multiplies
/// by the particle count before anything is allocated (measured: see the README's run section).
double bytes_per_particle(int dim);

} // namespace mfstab

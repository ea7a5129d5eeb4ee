// Scene kind plate: a 2D plate (or a 3D block) of [plate] cells1 x cells2 (x cells3) cells, with
// symmetry planes X_a = 0 for every a (the left face and, for a >= 1, the bottom faces), pulled at
// pull_velocity (m/s) or loaded by traction (MPa, times each particle's tributary face area) on the
// right face X_1 = L, both ramped up over ramp_time (s). The observer reports the mean
// displacement of the right face. plate.velocity_noise (m/s, seed plate.seed) starts the free
// particles with random velocities, the irregularity that seeds an instability in a real run.
#pragma once

#include "mfstab/scene_settings.hpp"
#include "mfstab/scene_setup.hpp"

#include <nlohmann/json.hpp>

namespace mfstab {

/// The keys of a plate scene beyond [run].
struct PlateSettings {
  DiscretisationSpec spec;
  Material material;
  long n1 = 20, n2 = 10, n3 = 1; // cells per direction (n3: 3D only)
  double pull = 0.05;            // m/s
  double traction = 0.0;         // Pa; non-zero replaces the pull
  double ramp = 2e-4;            // s
  double velocity_noise = 0.0;   // m/s: initial velocities uniform in [-a, a] (0: at rest)
  long seed = 1;                 // of the noise
};

/// Reads and validates the plate's keys for dim 2 (plate) or 3 (block).
PlateSettings read_plate_settings(const Scene& s, int dim);

/// The plate's system with its symmetry planes and its pull or load, and its observer.
template <int dim>
SceneSetup<dim> build_plate(const PlateSettings& p);

/// The run set-up: build_plate at rest, dt and the end time (4 ramp times); records the plate and
/// the time step in info.
template <int dim>
SceneSetup<dim> setup_plate(const PlateSettings& p, const RunSettings& rs, nlohmann::json& info);

} // namespace mfstab
